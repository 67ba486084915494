// Spatial sort: Morton keys, and the order is a permutation that groups each
// cell contiguously along the Z-order curve (stable, so sorting twice is the
// identity).
#include "magDEM/neighbour/LinkedCells.hpp"
#include "magDEM/neighbour/SpatialSort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

using namespace magDEM;

TEST(SpatialSort, MortonKeyInterleavesBitsXLowest)
{
    EXPECT_EQ(mortonKey(0, 0, 0), 0u);
    EXPECT_EQ(mortonKey(1, 0, 0), 1u);
    EXPECT_EQ(mortonKey(0, 1, 0), 2u);
    EXPECT_EQ(mortonKey(0, 0, 1), 4u);
    EXPECT_EQ(mortonKey(3, 3, 3), 63u);
    EXPECT_EQ(mortonKey(2, 0, 0), 8u);
    const std::uint32_t top = (1u << 21) - 1;
    EXPECT_EQ(mortonKey(top, top, top), (std::uint64_t(1) << 63) - 1);
    EXPECT_EQ(mortonKey(0, 0, 1u << 20), std::uint64_t(1) << 62);
}

TEST(SpatialSort, OrderGroupsCellsAlongZOrderCurve)
{
    Domain box;
    box.lo = Vec3(-1.0, 0.0, 0.0);
    box.hi = Vec3(3.0, 5.0, 6.0);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 1.5); // outside the box too
    Particles p;
    for (int i = 0; i < 2000; ++i)
        p.add(box.lo + box.length().cwiseProduct(Vec3(u(rng), u(rng), u(rng))), 0.1, 1000.0);

    const double cellSize = 0.5;
    const std::vector<Index> order = spatialSortOrder(p, box, cellSize);
    std::vector<Index> sorted(order);
    std::sort(sorted.begin(), sorted.end());
    std::vector<Index> identity(p.size());
    std::iota(identity.begin(), identity.end(), Index(0));
    ASSERT_EQ(sorted, identity);

    const std::vector<ParticleId> idsBefore = p.id;
    p.permute(order);

    const CellGrid grid = CellGrid::make(box, cellSize, 1 << 20);
    std::uint64_t previousKey = 0;
    std::set<Index> finishedCells;
    Index previousCell = -1;
    for (Index k = 0; k < p.size(); ++k) {
        const auto c = grid.coordinates(box.wrap(p.position[k]));
        const std::uint64_t key = mortonKey(c[0], c[1], c[2]);
        const Index cell = grid.index(c);
        EXPECT_GE(key, previousKey);
        if (cell != previousCell) {
            EXPECT_TRUE(finishedCells.insert(cell).second) << "cell " << cell << " split";
            previousCell = cell;
        } else {
            EXPECT_LT(idsBefore[order[k - 1]], idsBefore[order[k]]); // stable in a cell
        }
        previousKey = key;
    }

    const std::vector<Index> again = spatialSortOrder(p, box, cellSize);
    EXPECT_EQ(again, identity);
}
