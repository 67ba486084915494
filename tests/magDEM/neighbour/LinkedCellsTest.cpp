// Linked cells: binning, clamping, the grid cap, and the periodic stencil
// with 1, 2, 3 and many cells per periodic axis (every image pair within the
// radius found exactly once, checked against the brute-force search).
#include "magDEM/neighbour/BruteForcePairs.hpp"
#include "magDEM/neighbour/LinkedCells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <random>
#include <string>
#include <utility>

using namespace magDEM;

namespace {

Domain makeBox(const Vec3& lo, const Vec3& length)
{
    Domain box;
    box.lo = lo;
    box.hi = lo + length;
    return box;
}

// Uniform positions; z spills `spill` beyond both walls, x and y are
// scattered over three periodic images so the binning has to wrap them.
Particles randomParticles(const Domain& box, Index n, double spill, std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 L = box.length();
    Particles p;
    for (Index i = 0; i < n; ++i) {
        const Vec3 x(box.lo.x() + (3.0 * u(rng) - 1.0) * L.x(),
                     box.lo.y() + (3.0 * u(rng) - 1.0) * L.y(),
                     box.lo.z() - spill + u(rng) * (L.z() + 2.0 * spill));
        p.add(x, 0.1 + 0.2 * u(rng), 1000.0);
    }
    return p;
}

struct StencilCase {
    const char* name;
    Vec3 length;
    double minCellSize;
    double radius;
    std::array<Index, 3> expectedCells;
};

void PrintTo(const StencilCase& tc, std::ostream* os) { *os << tc.name; }

} // namespace

class NeighbourLinkedCellsStencil : public ::testing::TestWithParam<StencilCase> {};

TEST_P(NeighbourLinkedCellsStencil, EveryImagePairWithinRadiusFoundExactlyOnce)
{
    const StencilCase& tc = GetParam();
    const Domain box = makeBox(Vec3(-0.7, 1.3, 0.2), tc.length);
    std::mt19937_64 rng(42);
    const Particles p = randomParticles(box, 250, 0.3, rng);

    LinkedCells cells;
    cells.build(p.position, box, tc.minCellSize);
    ASSERT_EQ(cells.grid().count, tc.expectedCells);

    // Ordered pairs (i, j) found through the stencil, with multiplicity,
    // by the cell-by-cell and the merged-range traversal.
    std::map<std::pair<Index, Index>, int> byCell, byRange;
    const auto& binned = cells.binned();
    for (Index i = 0; i < p.size(); ++i) {
        const BinnedParticle& self = binned[cells.slotOf(i)];
        const Vec3 xi(self.x, self.y, self.z);
        auto scan = [&](Index begin, Index end, double sx, double sy, auto& found) {
            for (Index s = begin; s < end; ++s) {
                const Vec3 xj(binned[s].x + sx, binned[s].y + sy, binned[s].z);
                if ((xj - xi).norm() < tc.radius && binned[s].index != i)
                    ++found[{i, binned[s].index}];
            }
        };
        cells.forEachCellNear(xi, tc.radius, [&](Index c, double sx, double sy) {
            scan(cells.cellBegin(c), cells.cellEnd(c), sx, sy, byCell);
        });
        cells.forEachRangeNear(xi, tc.radius, [&](Index begin, Index end, double sx, double sy) {
            scan(begin, end, sx, sy, byRange);
        });
    }

    std::map<std::pair<Index, Index>, int> expected;
    for (const auto& [i, j] : bruteForcePairs(p, box, tc.radius)) {
        expected[{i, j}] = 1;
        expected[{j, i}] = 1;
    }
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(byCell, expected);
    EXPECT_EQ(byRange, expected);
}

// Box length >= 2 radius and cell edge >= radius in every case.
INSTANTIATE_TEST_SUITE_P(
    CellsPerAxis, NeighbourLinkedCellsStencil,
    ::testing::Values(StencilCase{"x1_y1_z1", Vec3(2.5, 2.5, 2.0), 2.4, 1.0, {{1, 1, 1}}},
                      StencilCase{"x2_y1_z2", Vec3(2.5, 2.2, 3.1), 1.2, 1.0, {{2, 1, 2}}},
                      StencilCase{"x3_y2_z2", Vec3(3.7, 2.5, 3.5), 1.2, 1.0, {{3, 2, 2}}},
                      StencilCase{"x2_y7_z2", Vec3(2.1, 7.3, 2.5), 1.0, 1.0, {{2, 7, 2}}},
                      StencilCase{"x9_y8_z1", Vec3(9.1, 8.4, 1.5), 1.0, 0.9, {{9, 8, 1}}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(NeighbourLinkedCells, EachParticleBinnedOnceWrappedAndClamped)
{
    const Domain box = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(4.0, 3.0, 5.0));
    std::mt19937_64 rng(7);
    const Particles p = randomParticles(box, 500, 0.4, rng);
    LinkedCells cells;
    cells.build(p.position, box, 1.0);
    ASSERT_EQ(cells.grid().count, (std::array<Index, 3>{{4, 3, 5}}));

    std::vector<int> seen(p.size(), 0);
    for (Index c = 0; c < cells.cellCount(); ++c) {
        for (Index s = cells.cellBegin(c); s < cells.cellEnd(c); ++s) {
            const Index i = cells.binned()[s].index;
            ++seen[i];
            EXPECT_EQ(cells.cellOf(i), c);
            EXPECT_EQ(cells.slotOf(i), s);
            if (s > cells.cellBegin(c)) {
                EXPECT_LT(cells.binned()[s - 1].index, i); // ascending within a cell
            }

            const Vec3 w(cells.binned()[s].x, cells.binned()[s].y, cells.binned()[s].z);
            EXPECT_EQ(w, box.wrap(p.position[i]));
            EXPECT_GE(w.x(), box.lo.x());
            EXPECT_LT(w.x(), box.hi.x());
            // Unit cells in z; below and above the walls clamp to the end cells.
            const double zCell = std::clamp(std::floor(w.z() - box.lo.z()), 0.0, 4.0);
            EXPECT_EQ(c / (4 * 3), static_cast<Index>(zCell));
        }
    }
    for (Index i = 0; i < p.size(); ++i) EXPECT_EQ(seen[i], 1) << "particle " << i;
}

TEST(NeighbourLinkedCells, GridCapOnlyEnlargesCells)
{
    const Domain box = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 100.0));
    const CellGrid grid = CellGrid::make(box, 0.01, 5000);
    EXPECT_LE(grid.size(), 5000);
    const Vec3 edge = grid.edge();
    for (int a = 0; a < 3; ++a) EXPECT_GE(edge[a], 0.01);
    EXPECT_THROW(CellGrid::make(box, 0.0, 100), std::invalid_argument);
}
