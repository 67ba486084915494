// magDEM: Verlet half neighbour list; the algorithm is described in
// NeighbourList.hpp.
#include "magDEM/neighbour/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

namespace magDEM {

namespace {
// From this many particles in its own cell on, a particle's row is searched
// cell by cell with a binary search for j > i (halves the distance tests);
// below it, merged slot ranges with an index test cost less per cell.
constexpr Index denseCellPopulation = 12;
} // namespace

NeighbourList::NeighbourList(double cutoff, double skin, bool withHistory)
    : cutoff_(cutoff), skin_(skin), withHistory_(withHistory)
{
    if (!(cutoff > 0.0) || !std::isfinite(cutoff) || !(skin >= 0.0) || !std::isfinite(skin)) {
        std::ostringstream msg;
        msg << "magDEM::NeighbourList: need cutoff > 0 and skin >= 0 (finite, metres), got "
            << "cutoff = " << cutoff << " m, skin = " << skin << " m";
        throw std::invalid_argument(msg.str());
    }
}

void NeighbourList::checkDomain(const Domain& domain) const
{
    const Vec3 L = domain.length();
    const bool periodic[2] = {domain.periodicX, domain.periodicY};
    for (int a = 0; a < 2; ++a) {
        if (!periodic[a] || L[a] >= 2.0 * listRadius()) continue;
        std::ostringstream msg;
        msg << "magDEM::NeighbourList: the periodic box length along " << "xy"[a] << " is "
            << L[a] << " m but must be at least 2 * list radius = 2 * (cutoff + skin) = 2 * "
            << listRadius() << " m = " << 2.0 * listRadius()
            << " m, so that the minimum image is the only periodic image within the list "
               "radius; enlarge the box or reduce the cutoff or the skin";
        throw std::invalid_argument(msg.str());
    }
}

void NeighbourList::build(const Particles& particles, const Domain& domain)
{
    build(particles, domain, particles.size());
}

void NeighbourList::build(const Particles& particles, const Domain& domain, Index rows)
{
    checkDomain(domain);
    const Index n = particles.size();
    rows_ = std::min(rows, n);

    if (withHistory_ && built_)
        transfer_.collect(offsets_, neighbours_, history_, refIds_, particles.id);
    else
        transfer_.clear();

    cells_.build(particles.position, domain, listRadius());
    offsets_.resize(n + 1);
    offsets_[0] = 0;
    neighbours_.clear();
    history_.clear();

    constexpr auto maxPairs = static_cast<std::size_t>(std::numeric_limits<Index>::max());
    for (Index i = 0; i < n; ++i) {
        const Index found = i < rows_ ? searchRow(i) : 0;
        if (neighbours_.size() + found > maxPairs)
            throw std::length_error("magDEM::NeighbourList: more pairs than Index can count");
        neighbours_.insert(neighbours_.end(), rowScratch_.begin(), rowScratch_.begin() + found);
        offsets_[i + 1] = static_cast<Index>(neighbours_.size());

        if (withHistory_) {
            history_.resize(neighbours_.size(), Vec3::Zero());
            transfer_.restoreRow(i, neighbours_.data() + offsets_[i], found,
                                 history_.data() + offsets_[i]);
        }
    }

    domain_ = domain;
    refPositions_ = particles.position;
    refIds_ = particles.id;
    built_ = true;
    ++rebuilds_;
}

Index NeighbourList::searchRow(Index i)
{
    const BinnedParticle* const binned = cells_.binned().data();
    const BinnedParticle& self = binned[cells_.slotOf(i)];
    const Vec3 xi(self.x, self.y, self.z);
    const double r2 = listRadius() * listRadius();
    Index found = 0;

    // Append every slot in [begin, end) within the list radius of i (through
    // the image shift) and, if testIndex, with j > i. Branchless: always
    // write, advance only on a hit.
    auto scan = [&](Index begin, Index end, double sx, double sy, auto testIndex) {
        const auto needed = static_cast<std::size_t>(found + end - begin);
        if (rowScratch_.size() < needed) rowScratch_.resize(2 * needed);
        Index* const out = rowScratch_.data();
        const double ax = xi.x() - sx, ay = xi.y() - sy, az = xi.z();
        for (Index s = begin; s < end; ++s) {
            const BinnedParticle& b = binned[s];
            const double dx = b.x - ax, dy = b.y - ay, dz = b.z - az;
            const bool within = dx * dx + dy * dy + dz * dz < r2;
            out[found] = b.index;
            if constexpr (decltype(testIndex)::value)
                found += within & (b.index > i);
            else
                found += within;
        }
    };

    const Index ci = cells_.cellOf(i);
    if (cells_.cellEnd(ci) - cells_.cellBegin(ci) >= denseCellPopulation) {
        // Crowded cells: each cell is ascending in storage index, so a
        // binary search skips its j <= i half.
        const auto indexBelow = [](Index v, const BinnedParticle& b) { return v < b.index; };
        cells_.forEachCellNear(xi, listRadius(), [&](Index c, double sx, double sy) {
            const Index end = cells_.cellEnd(c);
            const BinnedParticle* first =
                std::upper_bound(binned + cells_.cellBegin(c), binned + end, i, indexBelow);
            scan(static_cast<Index>(first - binned), end, sx, sy, std::false_type{});
        });
    } else {
        // Sparse cells: fewer, longer scans over merged x runs of cells.
        cells_.forEachRangeNear(xi, listRadius(),
                                [&](Index begin, Index end, double sx, double sy) {
                                    scan(begin, end, sx, sy, std::true_type{});
                                });
    }
    return found;
}

bool NeighbourList::needsRebuild(const Particles& particles) const
{
    if (!built_ || particles.position.size() != refPositions_.size()) return true;
    if (particles.id != refIds_) return true; // re-sorted or replaced
    const double limit2 = 0.25 * skin_ * skin_;
    const Index n = particles.size();
    for (Index i = 0; i < n; ++i) {
        // The minimum image is never longer than the plain difference, so
        // it is needed only for the few particles that moved far or wrapped.
        const Vec3 d = particles.position[i] - refPositions_[i];
        if (d.squaredNorm() > limit2 && domain_.minimumImage(d).squaredNorm() > limit2) return true;
    }
    return false;
}

bool NeighbourList::update(const Particles& particles, const Domain& domain, bool forceRebuild)
{
    if (!forceRebuild && !needsRebuild(particles)) return false;
    build(particles, domain);
    return true;
}

std::vector<PairSpring> NeighbourList::springs() const
{
    std::vector<PairSpring> found;
    for (Index i = 0; i + 1 < static_cast<Index>(offsets_.size()); ++i)
        for (Index k = offsets_[i]; k < offsets_[i + 1]; ++k)
            if (withHistory_ && history_[k] != Vec3::Zero())
                found.push_back({refIds_[i], refIds_[neighbours_[k]], history_[k]});
    return found;
}

void NeighbourList::restore(const Particles& atBuild, const Domain& domain, std::int64_t builds,
                            const std::vector<PairSpring>& springs, Index rows)
{
    built_ = false; // nothing to carry over: the springs are set below
    build(atBuild, domain, rows);
    rebuilds_ = builds;
    const auto missing = setSprings(springs, false);
    if (!missing.empty())
        throw std::invalid_argument("magDEM::NeighbourList: the spring of particles "
                                    + std::to_string(missing.front().first) + " and "
                                    + std::to_string(missing.front().second)
                                    + " has no pair in the list built at the"
                                      " state's positions");
}

std::vector<PairSpring> NeighbourList::setSprings(const std::vector<PairSpring>& springs,
                                                  bool onlyUnset)
{
    std::vector<PairSpring> missing;
    if (springs.empty()) return missing;
    std::unordered_map<ParticleId, Index> indexOf;
    for (Index i = 0; i < particleCount(); ++i) indexOf.emplace(refIds_[i], i);
    for (const PairSpring& spring : springs) {
        const auto a = indexOf.find(spring.first), b = indexOf.find(spring.second);
        const bool known = a != indexOf.end() && b != indexOf.end();
        const Index k = known ? entryOf(a->second, b->second) : -1;
        if (!withHistory_ || k < 0) {
            missing.push_back(spring);
            continue;
        }
        if (onlyUnset && history_[k] != Vec3::Zero()) continue;
        // the value is first's displacement relative to second's
        history_[k] = a->second < b->second ? spring.value : Vec3(-spring.value);
    }
    return missing;
}

Index NeighbourList::entryOf(Index a, Index b) const
{
    const Index i = std::min(a, b), j = std::max(a, b); // the half list holds j > i in row i
    const auto first = neighbours_.begin() + offsets_[i];
    const auto last = neighbours_.begin() + offsets_[i + 1];
    const auto hit = std::find(first, last, j);
    return hit == last ? -1 : static_cast<Index>(hit - neighbours_.begin());
}

} // namespace magDEM
