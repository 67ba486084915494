// magDEM: carries per-pair contact history across a neighbour-list rebuild.
//
// Per-pair history (a Vec3 tangential displacement) lives in an array aligned
// with the CSR half list, so it has to be moved whenever the list is rebuilt.
// A pair is identified by its two stable particle ids, so history survives
// both the rebuild and any re-sorting of the particle storage in between.
//
// Algorithm (O(N + contacts), no hashing per list entry)
//   collect(): every nonzero entry of the old list is re-expressed in the new
//     storage indices, as (row = min, column = max, value),
//     the value negated when the pair's two particles swapped order (a spring
//     is the row's tangential displacement relative to the column's). The id -> new index
//     map is the identity when the storage order did not change (the common
//     case: only positions moved), else a dense table over the id range, or a
//     hash map when ids are sparse. Entries whose particle no longer exists
//     are dropped. The entries come out sorted by row when the order did not
//     change; otherwise they are sorted once.
//   restoreRow(): while the new list is being built row by row, the few
//     carried entries of row i are matched against that row (still in cache)
//     by a linear search for the column. Entries whose pair is no longer in
//     the list are dropped: the pair separated beyond the list radius, so the
//     contact is open and its history must start from zero anyway.
//   Zero entries are not carried: zero is the initial state of a new contact.
#pragma once

#include "magDEM/core/Types.hpp"

#include <vector>

namespace magDEM {

class HistoryTransfer {
public:
    // Gather the nonzero entries of the old list (offsets, neighbours, history
    // built with particle ids oldIds) in the storage order given by newIds.
    void collect(const std::vector<Index>& offsets, const std::vector<Index>& neighbours,
                 const std::vector<Vec3>& history, const std::vector<ParticleId>& oldIds,
                 const std::vector<ParticleId>& newIds);

    // Forget everything collected.
    void clear();

    // Copy the carried values of row i into the new row (count entries at
    // `neighbours`, history at `history`). Call for rows in ascending order.
    void restoreRow(Index i, const Index* neighbours, Index count, Vec3* history);

    Index carriedCount() const { return static_cast<Index>(entries_.size()); }

private:
    struct Entry {
        Index row;
        Index column;
        Vec3 value;
    };

    void mapOldToNew(const std::vector<ParticleId>& oldIds,
                     const std::vector<ParticleId>& newIds);

    std::vector<Entry> entries_;
    std::size_t cursor_ = 0;
    std::vector<Index> newIndexOfOld_; // -1: the particle is gone
    std::vector<Index> denseIdTable_;  // scratch for mapOldToNew
};

} // namespace magDEM
