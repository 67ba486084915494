// magDEM: history carry-over across rebuilds; see HistoryTransfer.hpp.
#include "magDEM/neighbour/HistoryTransfer.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace magDEM {

void HistoryTransfer::clear()
{
    entries_.clear();
    cursor_ = 0;
}

void HistoryTransfer::mapOldToNew(const std::vector<ParticleId>& oldIds,
                                  const std::vector<ParticleId>& newIds)
{
    const std::size_t nOld = oldIds.size();
    newIndexOfOld_.resize(nOld);

    // Same order (possibly with particles appended): identity.
    if (newIds.size() >= nOld && std::equal(oldIds.begin(), oldIds.end(), newIds.begin())) {
        std::iota(newIndexOfOld_.begin(), newIndexOfOld_.end(), Index(0));
        return;
    }
    if (newIds.empty()) {
        std::fill(newIndexOfOld_.begin(), newIndexOfOld_.end(), Index(-1));
        return;
    }

    const auto [minIt, maxIt] = std::minmax_element(newIds.begin(), newIds.end());
    // Unsigned arithmetic: offsets from the smallest id without overflow.
    const auto offset = [minId = static_cast<std::uint64_t>(*minIt)](ParticleId id) {
        return static_cast<std::uint64_t>(id) - minId;
    };
    const std::uint64_t span = offset(*maxIt);
    if (span < 4 * newIds.size() + 1024) {
        // Dense table over the id range of the new particles.
        denseIdTable_.assign(span + 1, Index(-1));
        for (std::size_t k = 0; k < newIds.size(); ++k)
            denseIdTable_[offset(newIds[k])] = static_cast<Index>(k);
        for (std::size_t o = 0; o < nOld; ++o) {
            const std::uint64_t s = offset(oldIds[o]);
            newIndexOfOld_[o] = s <= span ? denseIdTable_[s] : Index(-1);
        }
    } else {
        std::unordered_map<ParticleId, Index> table;
        table.reserve(newIds.size());
        for (std::size_t k = 0; k < newIds.size(); ++k)
            table.emplace(newIds[k], static_cast<Index>(k));
        for (std::size_t o = 0; o < nOld; ++o) {
            const auto it = table.find(oldIds[o]);
            newIndexOfOld_[o] = it == table.end() ? Index(-1) : it->second;
        }
    }
}

void HistoryTransfer::collect(const std::vector<Index>& offsets,
                              const std::vector<Index>& neighbours,
                              const std::vector<Vec3>& history,
                              const std::vector<ParticleId>& oldIds,
                              const std::vector<ParticleId>& newIds)
{
    if (history.size() != neighbours.size() || offsets.size() != oldIds.size() + 1)
        throw std::logic_error("magDEM::HistoryTransfer: the history array must stay aligned "
                               "with the neighbour list (one entry per pair; do not resize it)");
    clear();
    mapOldToNew(oldIds, newIds);

    const Index nOld = static_cast<Index>(oldIds.size());
    for (Index i = 0; i < nOld; ++i) {
        const Index a = newIndexOfOld_[i];
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            if (history[k] == Vec3::Zero()) continue;
            const Index b = newIndexOfOld_[neighbours[k]];
            if (a < 0 || b < 0) continue;
            // The value is the row's displacement relative to the column's
            // (vRel = v_row - v_column): seen from the other particle it is negated.
            entries_.push_back({std::min(a, b), std::max(a, b), a < b ? history[k] : Vec3(-history[k])});
        }
    }

    const auto byRow = [](const Entry& l, const Entry& r) { return l.row < r.row; };
    if (!std::is_sorted(entries_.begin(), entries_.end(), byRow))
        std::sort(entries_.begin(), entries_.end(), byRow);
}

void HistoryTransfer::restoreRow(Index i, const Index* neighbours, Index count, Vec3* history)
{
    const Index* end = neighbours + count;
    for (; cursor_ < entries_.size() && entries_[cursor_].row <= i; ++cursor_) {
        const Entry& e = entries_[cursor_];
        if (e.row < i) continue; // row skipped by the caller: nothing to restore
        const Index* hit = std::find(neighbours, end, e.column);
        if (hit != end) history[hit - neighbours] = e.value;
    }
}

} // namespace magDEM
