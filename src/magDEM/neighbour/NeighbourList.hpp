// magDEM: Verlet half neighbour list with per-pair contact history.
//
// Storage (CSR, each pair once, i < j by storage index):
//     for (Index i = 0; i < n; ++i)
//         for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
//             const Index j = neighbours[k];
//             const Vec3 d = domain.minimumImage(x[i] - x[j]);
//             ... history[k] is the pair's tangential displacement ...
//         }
// The minimum image is the right one because the periodic box lengths must
// be >= 2 * listRadius (checked by build()).
//
// Algorithm
//   build(): linked cells of edge >= listRadius = cutoff + skin
//     (LinkedCells.hpp). Row i scans the cells of the 27-cell stencil of
//     i's cell that reach within listRadius of x_i and keeps, by a
//     branchless compaction, the j > i with |x_i - x_j|^2 < listRadius^2.
//     Where i's cell is crowded (dense bed) each cell is scanned on its own
//     after a binary search that skips its j <= i half (cells are ascending
//     in storage index), so a pair is tested about once; where cells are
//     sparse, runs of cells along x are scanned as one slot range and j > i
//     is tested per candidate, which costs less per cell. Rows come out in
//     storage order; a spatial sort (SpatialSort.hpp) keeps them local.
//   needsRebuild(): true once any particle moved more than skin / 2 since the
//     last build (displacements by minimum image, so wrapping a particle
//     across a periodic face is no motion), or the particle count or storage
//     order (ids) changed. Between rebuilds every pair closer than `cutoff`
//     is then in the list: it was closer than cutoff + skin at the build.
//   History: one Vec3 per list entry, zero for a new pair. A rebuild carries
//     every nonzero entry to the same pair of particle ids in the new list
//     (HistoryTransfer.hpp); a pair that left the list loses its history.
//     Reset an entry (contact opened) by writing zero: resetHistory(k).
//   Rows: build(particles, domain, rows) gives rows to the first `rows`
//     particles only (a processor's own beads; the ghosts after them have
//     none, so a pair of two ghosts is not in the list).
//   Restart: springs() gives the nonzero entries by pair ids; restore()
//     builds the list again at the positions and box of the last build
//     (buildPositions(), buildDomain()), so the list, its row order and the
//     next rebuild are those of the uninterrupted run, and puts the springs
//     back.
//
// Usage
//     NeighbourList list(cutoff, skin);    // metres, centre to centre
//     list.update(particles, domain);      // each step: rebuilds when needed
//     list.update(particles, domain, true); // forced (slow cadence, resort)
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"
#include "magDEM/neighbour/HistoryTransfer.hpp"
#include "magDEM/neighbour/LinkedCells.hpp"

#include <cstdint>
#include <vector>

namespace magDEM {

// A nonzero tangential spring of the list, by the ids of its two particles.
struct PairSpring {
    ParticleId first, second;
    Vec3 value;
};

class NeighbourList {
public:
    // cutoff > 0 and skin >= 0 in metres. Without history, history() stays
    // empty (e.g. for a long-range list that has no contact forces).
    NeighbourList(double cutoff, double skin, bool withHistory = true);

    // Rebuild from scratch, carrying history over by particle ids. Throws
    // std::invalid_argument if a periodic box length is < 2 * listRadius().
    void build(const Particles& particles, const Domain& domain);
    // The same with rows for the first `rows` particles only (see above).
    void build(const Particles& particles, const Domain& domain, Index rows);

    // True if the list may miss a pair closer than cutoff (see above).
    bool needsRebuild(const Particles& particles) const;

    // Build if forced or needed; returns whether it built.
    bool update(const Particles& particles, const Domain& domain, bool forceRebuild = false);

    double cutoff() const { return cutoff_; }
    double skin() const { return skin_; }
    double listRadius() const { return cutoff_ + skin_; }
    bool withHistory() const { return withHistory_; }

    const std::vector<Index>& offsets() const { return offsets_; }    // size N + 1
    const std::vector<Index>& neighbours() const { return neighbours_; } // size pairCount()
    // Tangential displacement (m) per entry, aligned with neighbours(); the
    // caller updates the values in place but must not resize the array.
    std::vector<Vec3>& history() { return history_; }
    const std::vector<Vec3>& history() const { return history_; }
    void resetHistory(Index k) { history_[k].setZero(); } // contact opened

    // The nonzero history entries, in list order; a value is the tangential
    // displacement of `first` relative to `second`.
    std::vector<PairSpring> springs() const;
    // Put springs (of any orientation) into the entries of their pairs, with
    // onlyUnset those still zero only; returns the springs whose pair is not
    // in the list.
    std::vector<PairSpring> setSprings(const std::vector<PairSpring>& springs, bool onlyUnset);
    // The list as built from `atBuild` (the particles in their current
    // order at their positions of the last build) in `domain`, having been
    // built `builds` times, with the given springs. Throws
    // std::invalid_argument if a spring's pair is not in the list.
    void restore(const Particles& atBuild, const Domain& domain, std::int64_t builds,
                 const std::vector<PairSpring>& springs, Index rows);
    const std::vector<Vec3>& buildPositions() const { return refPositions_; }
    const Domain& buildDomain() const { return domain_; }

    Index particleCount() const { return static_cast<Index>(refIds_.size()); }
    Index rowCount() const { return rows_; } // particles with a row
    Index pairCount() const { return static_cast<Index>(neighbours_.size()); }
    std::int64_t rebuildCount() const { return rebuilds_; } // builds so far
    const LinkedCells& cells() const { return cells_; }

private:
    void checkDomain(const Domain& domain) const;
    // The entry of the pair of storage indices a, b (-1: not in the list).
    Index entryOf(Index a, Index b) const;
    // Neighbours j > i of particle i into rowScratch_; returns their count.
    Index searchRow(Index i);

    double cutoff_;
    double skin_;
    bool withHistory_;

    std::vector<Index> offsets_;
    std::vector<Index> neighbours_;
    std::vector<Vec3> history_;

    // State of the last build, for needsRebuild() and the history carry-over.
    bool built_ = false;
    Index rows_ = 0;
    Domain domain_;
    std::vector<Vec3> refPositions_;
    std::vector<ParticleId> refIds_;
    std::int64_t rebuilds_ = 0;

    LinkedCells cells_;
    HistoryTransfer transfer_;
    std::vector<Index> rowScratch_;
};

} // namespace magDEM
