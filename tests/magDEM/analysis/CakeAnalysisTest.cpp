// Cake analysis (C6)-(C13) on constructed porosity fields with known
// answers: layers, height and mean porosity; tortuosity of layered fields
// (exactly 1), of straight channels, face- and corner-diagonal staircases
// (hand-computed path mixtures, and their staircase paths exactly
// sqrt(l_x^2 + l_z^2)/l_z and sqrt(l_x^2 + l_y^2 + l_z^2)/l_z), tie-breaks and
// bounded sides; Kozeny-Carman and Ruth against hand values, and the whole
// chain on a prescribed particle cake.
#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/analysis/SphereBoxOverlap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

using namespace magDEM;

namespace {

constexpr double pi = constants::pi;

// Non-cubic cells, so that every move kind has its own length.
const Vec3 edge(2e-6, 3e-6, 2.5e-6);
const double lz = edge.z();
const double lxz = std::sqrt(edge.x() * edge.x() + edge.z() * edge.z());
const double lyz = std::sqrt(edge.y() * edge.y() + edge.z() * edge.z());
const double lxyz = std::sqrt(edge.x() * edge.x() + edge.y() * edge.y() + edge.z() * edge.z());

VoxelGrid makeGrid(Index nx, Index ny, Index nz, bool periodic = true)
{
    VoxelGrid grid;
    grid.lo = Vec3(1e-6, -2e-6, 0.5e-6);
    grid.count = {{nx, ny, nz}};
    grid.edge = edge;
    grid.periodicX = grid.periodicY = periodic;
    return grid;
}

std::vector<double> field(const VoxelGrid& grid, const std::function<double(Index, Index, Index)>& f)
{
    std::vector<double> eps(grid.size());
    for (Index iz = 0; iz < grid.count[2]; ++iz)
        for (Index iy = 0; iy < grid.count[1]; ++iy)
            for (Index ix = 0; ix < grid.count[0]; ++ix) eps[grid.index(ix, iy, iz)] = f(ix, iy, iz);
    return eps;
}

} // namespace

TEST(CakeGeometry, LayersHeightAndMeanPorosity)
{
    const VoxelGrid grid = makeGrid(4, 3, 10);
    // Layer means; layer 7 is dense again but lies above the first
    // non-cake layer, so it is not cake. Lateral pattern of zero mean.
    const std::vector<double> mean = {0.40, 0.45, 0.50, 0.60, 0.74, 0.80, 0.90, 0.50, 0.95, 1.0};
    const auto eps = field(grid, [&](Index ix, Index iy, Index iz) {
        return mean[iz] + 0.02 * (ix - 1.5) + 0.01 * (iy - 1.0);
    });
    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    ASSERT_EQ(cake.layerPorosity.size(), mean.size());
    for (std::size_t k = 0; k < mean.size(); ++k)
        EXPECT_NEAR(cake.layerPorosity[k], mean[k], 1e-15);
    EXPECT_EQ(cake.layers, 5);
    EXPECT_DOUBLE_EQ(cake.height, 5 * lz);
    EXPECT_NEAR(cake.porosity, (0.40 + 0.45 + 0.50 + 0.60 + 0.74) / 5.0, 1e-15);
    EXPECT_EQ(cake.straightMoves + cake.faceDiagonalXMoves + cake.faceDiagonalYMoves
                  + cake.cornerDiagonalMoves,
              5 * 12);

    // Another threshold; a layer exactly at the threshold is not cake.
    EXPECT_EQ(analyseCakeGeometry(eps, grid, 0.55).layers, 3);
    EXPECT_EQ(cakeLayerCount(mean, 0.6), 3);
    EXPECT_EQ(cakeLayerCount(mean, 0.6000001), 4);
    EXPECT_EQ(cakeLayerCount(mean, 2.0), 10);
}

TEST(CakeGeometry, NoCake)
{
    const VoxelGrid grid = makeGrid(3, 3, 6);
    const auto eps = field(grid, [](Index, Index, Index iz) { return iz == 2 ? 0.3 : 0.9; });
    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    EXPECT_EQ(cake.layers, 0);
    EXPECT_EQ(cake.height, 0.0);
    EXPECT_EQ(cake.porosity, 1.0);
    EXPECT_EQ(cake.effectivePathLength, 0.0);
    EXPECT_EQ(cake.tortuosity, 1.0);

    Particles none;
    const CakeProperties empty = analyseCake(none, VoxelGrid::covering(Domain{}, {{2, 2, 4}}));
    EXPECT_EQ(empty.geometry.height, 0.0);
    EXPECT_EQ(empty.geometry.tortuosity, 1.0);
    EXPECT_EQ(empty.specificResistance, 0.0);
}

TEST(Tortuosity, LayeredFieldIsExactlyOne)
{
    // Every candidate of a layer is equally porous: ties go straight.
    const VoxelGrid grid = makeGrid(5, 4, 9);
    const auto eps = field(grid, [](Index, Index, Index iz) { return 0.3 + 0.05 * iz; });
    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    ASSERT_EQ(cake.layers, 9);
    EXPECT_EQ(cake.tortuosity, 1.0);
    EXPECT_DOUBLE_EQ(cake.effectivePathLength, cake.height);
    EXPECT_EQ(cake.straightMoves, 9 * 20);
}

TEST(Tortuosity, StraightChannelsHandComputed)
{
    // One porous channel at column (0, 0) through 6 cake layers of a 4 x 4
    // periodic grid. Paths from the channel, and from the 7 columns not next
    // to it, go straight down; the 8 columns around it first step into it
    // (face along x: 2, face along y: 2, corner: 4), then straight.
    const Index n = 6;
    const VoxelGrid grid = makeGrid(4, 4, n + 2);
    const auto eps = field(grid, [&](Index ix, Index iy, Index iz) {
        if (iz >= n) return 1.0;
        return ix == 0 && iy == 0 ? 0.9 : 0.4;
    });
    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    ASSERT_EQ(cake.layers, n);
    const double straight = n * lz;
    const double hEff = (8 * straight + 2 * (lxz + (n - 1) * lz) + 2 * (lyz + (n - 1) * lz)
                         + 4 * (lxyz + (n - 1) * lz))
                        / 16.0;
    EXPECT_NEAR(cake.effectivePathLength, hEff, 1e-15 * hEff);
    EXPECT_NEAR(cake.tortuosity, hEff / (n * lz), 1e-15);
    EXPECT_EQ(cake.faceDiagonalXMoves, 2);
    EXPECT_EQ(cake.faceDiagonalYMoves, 2);
    EXPECT_EQ(cake.cornerDiagonalMoves, 4);

    // The path down the channel itself is straight: tau = 1.
    const PorePath inChannel = tracePorePath(eps, grid, n, 0, 0);
    EXPECT_EQ(inChannel.straight, n);
    EXPECT_EQ(inChannel.length, n * lz);
    const PorePath beside = tracePorePath(eps, grid, n, 3, 1); // corner neighbour across x = 0
    EXPECT_EQ(beside.cornerDiagonal, 1);
    EXPECT_EQ(beside.endX, 0);
    EXPECT_EQ(beside.endY, 0);
}

TEST(Tortuosity, FaceDiagonalStaircase)
{
    // Porous cells at (ix + iz) mod 3 == 0 (a sheet leaning along x), 3 x 2
    // columns. From the layer above the cake, every column reaches the sheet
    // in one move (straight from ix = 1, face-diagonal from ix = 0 and 2)
    // and then steps face-diagonally (+x) down the sheet.
    const Index n = 7;
    const VoxelGrid grid = makeGrid(3, 2, n + 1);
    const auto eps = field(grid, [&](Index ix, Index, Index iz) {
        if (iz >= n) return 1.0;
        return (ix + iz) % 3 == 0 ? 0.9 : 0.3;
    });
    // Porous column of the top cake layer: (ix + n - 1) % 3 == 0.
    const Index onSheet = (3 - (n - 1) % 3) % 3;
    const Index above = (onSheet + 2) % 3; // its -x neighbour: moves +x onto it
    const PorePath stair = tracePorePath(eps, grid, n, above, 1);
    EXPECT_EQ(stair.faceDiagonalX, n);
    EXPECT_NEAR(stair.length / (n * lz), lxz / lz, 1e-15);

    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    ASSERT_EQ(cake.layers, n);
    const double hEff = (2 * n * lxz + (lz + (n - 1) * lxz)) / 3.0; // each y row alike
    EXPECT_NEAR(cake.effectivePathLength, hEff, 1e-15 * hEff);
    EXPECT_NEAR(cake.tortuosity, hEff / (n * lz), 1e-15);
    EXPECT_EQ(cake.faceDiagonalYMoves, 0);
    EXPECT_EQ(cake.cornerDiagonalMoves, 0);
}

TEST(Tortuosity, CornerDiagonalStaircase)
{
    // One porous cell per layer at (c, c), c = -iz mod 3, in a 3 x 3 grid:
    // every cell of a layer is a candidate, so each path reaches the chain
    // in its first move (1 straight, 2 + 2 face, 4 corner among the 9
    // columns) and then descends corner-diagonally.
    const Index n = 5;
    const VoxelGrid grid = makeGrid(3, 3, n + 3);
    const auto eps = field(grid, [&](Index ix, Index iy, Index iz) {
        if (iz >= n) return 0.99;
        return (ix + iz) % 3 == 0 && (iy + iz) % 3 == 0 ? 0.95 : 0.35;
    });
    const Index c = (3 - (n - 1) % 3) % 3;
    const PorePath stair = tracePorePath(eps, grid, n, (c + 2) % 3, (c + 2) % 3);
    EXPECT_EQ(stair.cornerDiagonal, n);
    EXPECT_NEAR(stair.length / (n * lz), lxyz / lz, 1e-15);

    const CakeGeometry cake = analyseCakeGeometry(eps, grid);
    ASSERT_EQ(cake.layers, n);
    const double hEff = (lz + 2 * lxz + 2 * lyz + 4 * lxyz) / 9.0 + (n - 1) * lxyz;
    EXPECT_NEAR(cake.effectivePathLength, hEff, 1e-15 * hEff);
    EXPECT_NEAR(cake.tortuosity, hEff / (n * lz), 1e-15);
}

TEST(Tortuosity, TiesAreDeterministic)
{
    const VoxelGrid grid = makeGrid(5, 5, 1);
    // Faces tie: -x wins. Corners tie (faces less porous): -x-y wins.
    auto faces = field(grid, [](Index ix, Index iy, Index) {
        return (iy == 2 && (ix == 1 || ix == 3)) || (ix == 2 && (iy == 1 || iy == 3)) ? 0.8 : 0.4;
    });
    PorePath p = tracePorePath(faces, grid, 1, 2, 2);
    EXPECT_EQ(p.faceDiagonalX, 1);
    EXPECT_EQ(p.endX, 1);
    EXPECT_EQ(p.endY, 2);
    auto corners = field(grid, [](Index ix, Index iy, Index) {
        return (ix == 1 || ix == 3) && (iy == 1 || iy == 3) ? 0.8 : 0.4;
    });
    p = tracePorePath(corners, grid, 1, 2, 2);
    EXPECT_EQ(p.cornerDiagonal, 1);
    EXPECT_EQ(p.endX, 1);
    EXPECT_EQ(p.endY, 1);
    // A straight candidate tying with the best goes straight.
    corners[grid.index(2, 2, 0)] = 0.8;
    p = tracePorePath(corners, grid, 1, 2, 2);
    EXPECT_EQ(p.straight, 1);
}

TEST(Tortuosity, BoundedSidesHaveNoImages)
{
    // The porous column is across the x face from column 0: taken when x is
    // periodic, not when it is bounded.
    for (bool periodic : {true, false}) {
        const VoxelGrid grid = makeGrid(4, 1, 3, periodic);
        const auto eps = field(grid, [](Index ix, Index, Index) { return ix == 3 ? 0.9 : 0.5; });
        const PorePath p = tracePorePath(eps, grid, 3, 0, 0);
        EXPECT_EQ(p.faceDiagonalX, periodic ? 1 : 0);
        EXPECT_EQ(p.endX, periodic ? 3 : 0);
    }
    const VoxelGrid grid = makeGrid(2, 2, 2);
    EXPECT_THROW(tracePorePath(std::vector<double>(8, 0.5), grid, 3, 0, 0), std::invalid_argument);
    EXPECT_THROW(tracePorePath(std::vector<double>(7, 0.5), grid, 1, 0, 0), std::invalid_argument);
}

TEST(RuthKozenyCarman, HandValues)
{
    // eps = 0.4, d = 5 um, tau = 1.2, k_0 = 2.5:
    // r_c = 36 * 2.5 * 1.44 * 0.36 / (25e-12 * 0.064) = 46.656 / 1.6e-12.
    const double rc = 2.916e13;
    EXPECT_NEAR(specificCakeResistance(0.4, 5e-6, 1.2, 2.5), rc, 1e-12 * rc);
    EXPECT_NEAR(kozenyCarmanPermeability(0.4, 5e-6, 1.2), 1.0 / rc, 1e-12 / rc);
    // Empty filter of the reference scene: dp/(eta R_m) = 6e4/(1e-3 * 1e9).
    EXPECT_NEAR(ruthVelocity(6e4, 1e-3, 1e9, 0.0, rc), 0.06, 1e-15);
    // 40 um of that cake: R = 1e9 + 4e-5 * 2.916e13 = 2.1664e9.
    EXPECT_NEAR(ruthVelocity(6e4, 1e-3, 1e9, 4e-5, rc), 6e4 / (1e-3 * 2.1664e9), 1e-15);
}

TEST(RuthKozenyCarman, PrescribedParticleCake)
{
    // A simple cubic lattice, spacing s = 6 um, of beads d = 5 um: cells of
    // edge 2 s hold 8 whole beads each, so eps = 1 - 8 (pi d^3/6) / (2 s)^3
    // exactly; 3 cake layers on the medium, suspension-free above; tau = 1
    // (laterally uniform), d_32 = d.
    const double d = 5e-6, s = 6e-6, l = 2.0 * s;
    Domain box;
    box.lo = Vec3::Zero();
    box.hi = Vec3(4 * l, 3 * l, 8 * l);
    const VoxelGrid grid = VoxelGrid::covering(box, {{4, 3, 8}});
    Particles p;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 8; ++i) p.add(Vec3((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s), d, 1400.0);
    const CakeProperties cake = analyseCake(p, grid);

    const double eps = 1.0 - 8.0 * (pi * d * d * d / 6.0) / (l * l * l);
    const double hc = 3 * l;
    const double rc = 36.0 * 2.5 * (1.0 - eps) * (1.0 - eps) / (d * d * eps * eps * eps);
    const double v = 6e4 / (1e-3 * (1e9 + hc * rc));
    EXPECT_EQ(cake.geometry.layers, 3);
    EXPECT_NEAR(cake.geometry.height, hc, 1e-15 * hc);
    EXPECT_NEAR(cake.geometry.porosity, eps, 1e-14);
    EXPECT_EQ(cake.geometry.tortuosity, 1.0);
    EXPECT_EQ(cake.particles, p.size());
    EXPECT_NEAR(cake.sauterDiameter, d, 1e-13 * d); // sums of 288 equal terms
    EXPECT_NEAR(cake.specificResistance, rc, 1e-12 * rc);
    const double vCake =
        ruthVelocity(6e4, 1e-3, 1e9, cake.geometry.height, cake.specificResistance);
    EXPECT_NEAR(vCake, v, 1e-12 * v);
}

TEST(RuthKozenyCarman, SauterDiameterOfTheCakeParticles)
{
    Particles p;
    p.add(Vec3(0, 0, 1e-6), 2e-6, 1000.0);
    p.add(Vec3(0, 0, 2e-6), 4e-6, 1000.0);
    p.add(Vec3(0, 0, 9e-6), 8e-6, 1000.0); // above the cake
    Index n = 0;
    // (8 + 64) / (4 + 16) um = 3.6 um
    EXPECT_NEAR(sauterMeanDiameter(p, 0.0, 5e-6, &n), 3.6e-6, 1e-21);
    EXPECT_EQ(n, 2);
    EXPECT_EQ(sauterMeanDiameter(p, 20e-6, 30e-6), 0.0);
}

TEST(RuthKozenyCarman, BidisperseLatticeCake)
{
    // A square-lattice arrangement of two sizes, spacing s = 6 um: beads of
    // d_L = 5 um at the sites ((i + 1/2) s, (j + 1/2) s, (k + 1/2) s) and of
    // d_S = 3 um in the middle of each square of a layer, ((i + 1) s,
    // (j + 1) s, (k + 1/2) s) (centre distance s/sqrt 2 = 4.24 um > (d_L +
    // d_S)/2 = 4 um: no overlap). Per lattice cell s^3 one bead of each size:
    // eps = 1 - pi/6 (d_L^3 + d_S^3)/s^3 exactly in cells of s x s x 2 s (the
    // small beads on the cells' corners are split among them, periodic in x
    // and y); d_32 = (d_L^3 + d_S^3)/(d_L^2 + d_S^2) = 152/34 um; 3 cake layers.
    const double dL = 5e-6, dS = 3e-6, s = 6e-6;
    Domain box;
    box.lo = Vec3::Zero();
    box.hi = Vec3(6 * s, 4 * s, 16 * s);
    const VoxelGrid grid = VoxelGrid::covering(box, {{6, 4, 8}});
    Particles p;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 6; ++i) {
                p.add(Vec3((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s), dL, 1400.0);
                p.add(Vec3((i + 1.0) * s, (j + 1.0) * s, (k + 0.5) * s), dS, 1400.0);
            }
    const CakeProperties cake = analyseCake(p, grid);

    const double eps = 1.0 - pi / 6.0 * (dL * dL * dL + dS * dS * dS) / (s * s * s);
    const double d32 = (dL * dL * dL + dS * dS * dS) / (dL * dL + dS * dS);
    const double rc = 36.0 * 2.5 * (1.0 - eps) * (1.0 - eps) / (d32 * d32 * eps * eps * eps);
    EXPECT_EQ(cake.geometry.layers, 3);
    EXPECT_NEAR(cake.geometry.porosity, eps, 1e-12);
    EXPECT_EQ(cake.particles, p.size());
    EXPECT_NEAR(cake.sauterDiameter, d32, 1e-12 * d32);
    EXPECT_NEAR(cake.specificResistance, rc, 1e-10 * rc);
}
