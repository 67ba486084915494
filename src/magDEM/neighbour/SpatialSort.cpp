// magDEM: Morton-order spatial sort; see SpatialSort.hpp.
#include "magDEM/neighbour/SpatialSort.hpp"

#include "magDEM/neighbour/LinkedCells.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace magDEM {

namespace {
// Spread the low 21 bits of v so that bit b moves to bit 3 b.
std::uint64_t spreadBits(std::uint32_t v)
{
    std::uint64_t x = v & 0x1fffffu;
    x = (x | x << 32) & 0x001f00000000ffffull;
    x = (x | x << 16) & 0x001f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
}
} // namespace

std::uint64_t mortonKey(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz)
{
    return spreadBits(ix) | spreadBits(iy) << 1 | spreadBits(iz) << 2;
}

std::vector<Index> spatialSortOrder(const Particles& particles, const Domain& domain,
                                    double cellSize)
{
    // No memory is allocated per cell, so the grid may be as fine as asked.
    const CellGrid grid =
        CellGrid::make(domain, cellSize, std::numeric_limits<std::int64_t>::max());

    const Index n = particles.size();
    std::vector<std::pair<std::uint64_t, Index>> keyed(n);
    for (Index i = 0; i < n; ++i) {
        const auto c = grid.coordinates(domain.wrap(particles.position[i]));
        keyed[i] = {mortonKey(c[0], c[1], c[2]), i};
    }
    std::sort(keyed.begin(), keyed.end());

    std::vector<Index> order(n);
    for (Index k = 0; k < n; ++k) order[k] = keyed[k].second;
    return order;
}

} // namespace magDEM
