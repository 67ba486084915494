// magDEM: the filter cake seen through a porosity field: height, porosity,
// tortuosity, and the 1D filtration laws that use them.
//
// Description
//     doc/theory/cakeAnalysis.md (C6)-(C13); doc/theory/physics.md section 5.
//
//     Layers. eps_k is the mean porosity of layer k (cells with iz = k), the
//     lateral average eps(z) (C7). Scanning up from the filter medium, the
//     layers k = 0, 1, ... are cake while eps_k < porosityThreshold; the
//     first layer at or above the threshold ends the cake (C8):
//
//         n_c = number of cake layers,  h_c = n_c l_z,
//         eps_c = mean of eps_k over the cake layers (cells of equal volume).
//
//     The default threshold 0.75 lies between random packings, structured
//     or not (eps ~ 0.4 ... 0.7), and the suspensions of the source
//     (eps = 1 - c_v ~ 0.9); see the theory page for when to change it.
//
//     Pore paths (C9). One path starts above each column (ix, iy) of the
//     cake's top face and makes n_c moves, one per cake layer, each into the
//     most porous of the 9 cells of the next layer down around the current
//     column (straight, 4 face-diagonal, 4 corner-diagonal; periodic along
//     periodic axes, cells beyond a bounded side are not candidates), never
//     upward. Ties go to the first candidate in the order straight, face
//     (-x, +x, -y, +y), corner (-x-y, +x-y, -x+y, +x+y). Move lengths:
//
//         straight l_z,  face sqrt(l_x^2 + l_z^2) or sqrt(l_y^2 + l_z^2),
//         corner sqrt(l_x^2 + l_y^2 + l_z^2)    (cubic cells: l, sqrt2 l, sqrt3 l)
//
//     h_eff = mean path length over the n_x n_y paths; tau = h_eff / h_c
//     (S18) (C10), both from the move counts summed over the paths, so that
//     a cake of straight paths only has tau = 1 exactly. Without cake:
//     h_c = 0, eps_c = 1, h_eff = 0, tau = 1.
//
//     Kozeny-Carman (S17) and Ruth (S16), (C11)-(C13):
//
//         r_c = 1/P_c = 36 k_0 tau^2 (1 - eps)^2 / (d^2 eps^3)
//         v   = dp / (eta (R_m + h_c r_c))
//
//     with d the Sauter mean diameter d_32 = sum d^3 / sum d^2 of the
//     particles whose centre lies in the cake (lo.z <= z < lo.z + h_c).
//
// Usage
//     const CakeProperties cake = analyseCake(particles, grid);   // defaults
//     const double v = ruthVelocity(dp, eta, Rm, cake.geometry.height,
//                                   cake.specificResistance);
//
// Documentation: doc/theory/cakeAnalysis.md
// SourceFiles: CakeAnalysis.cpp
#pragma once

#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

#include <cstdint>
#include <vector>

namespace magDEM {

struct CakeSettings {
    double porosityThreshold = 0.75; // a layer is cake while its eps < this (C8)
    double kozenyConstant = 2.5;     // k_0 of (S17)
};

// One pore path (C9): a straight, b = bx + by face-diagonal and c
// corner-diagonal moves; length l_z a + l_xz bx + l_yz by + l_xyz c.
struct PorePath {
    Index straight = 0;       // a
    Index faceDiagonalX = 0;  // bx: in the x-z plane
    Index faceDiagonalY = 0;  // by: in the y-z plane
    Index cornerDiagonal = 0; // c
    double length = 0.0;      // m
    Index endX = 0;           // column of the cell reached in layer 0
    Index endY = 0;

    Index faceDiagonal() const { return faceDiagonalX + faceDiagonalY; } // b
};

struct CakeGeometry {
    std::vector<double> layerPorosity; // eps_k, k = 0 (filter medium) ... n_z - 1
    Index layers = 0;                  // n_c, cake layers
    double height = 0.0;               // h_c, m
    double porosity = 1.0;             // eps_c
    double effectivePathLength = 0.0;  // h_eff, m
    double tortuosity = 1.0;           // tau = h_eff / h_c
    // Moves of each kind summed over all n_x n_y paths.
    std::int64_t straightMoves = 0;
    std::int64_t faceDiagonalXMoves = 0;
    std::int64_t faceDiagonalYMoves = 0;
    std::int64_t cornerDiagonalMoves = 0;
};

struct CakeProperties {
    CakeGeometry geometry;
    Index particles = 0;             // particles with their centre in the cake
    double sauterDiameter = 0.0;     // d_32 of those, m (0 if none)
    double specificResistance = 0.0; // r_c, 1/m^2 (0 without cake particles)
};

// Lateral average eps_k of each layer (C7).
std::vector<double> layerPorosity(const std::vector<double>& cellPorosity, const VoxelGrid& grid);

// n_c: layers from the bottom up to, excluding, the first one with
// eps_k >= threshold (C8).
Index cakeLayerCount(const std::vector<double>& layerPorosity, double porosityThreshold);

// The path (C9) that enters the top face of layer `layers` - 1 above column
// (startX, startY) and descends to layer 0. Throws std::invalid_argument for
// a column outside the grid or layers outside [0, n_z].
PorePath tracePorePath(const std::vector<double>& cellPorosity, const VoxelGrid& grid,
                       Index layers, Index startX, Index startY);

// Height n_c l_z, porosity, pore paths and tortuosity (C8)-(C10) of a cake
// of the given number of layers (0 ... n_z; throws std::invalid_argument
// outside) of a porosity field (one value per cell, VoxelGrid::index).
CakeGeometry cakeGeometryOfLayers(const std::vector<double>& cellPorosity, const VoxelGrid& grid,
                                  Index layers);

// The same with n_c from the threshold rule (C8).
CakeGeometry analyseCakeGeometry(const std::vector<double>& cellPorosity, const VoxelGrid& grid,
                                 double porosityThreshold = CakeSettings{}.porosityThreshold);

// d_32 = sum d^3 / sum d^2 of the particles with zMin <= z < zMax (m; 0 if
// none); their number in *count if given.
double sauterMeanDiameter(const Particles& particles, double zMin, double zMax,
                          Index* count = nullptr);

// The whole analysis: porosity by exact proration (SphereBoxOverlap.hpp),
// or of a given porosity field, then geometry, d_32 and r_c.
CakeProperties analyseCake(const Particles& particles, const VoxelGrid& grid,
                           const CakeSettings& settings = {});
CakeProperties analyseCake(const Particles& particles, const std::vector<double>& cellPorosity,
                           const VoxelGrid& grid, const CakeSettings& settings = {});

// (S17) P_c = d^2 eps^3 / (36 k_0 tau^2 (1 - eps)^2), m^2; d in m.
double kozenyCarmanPermeability(double porosity, double diameter, double tortuosity,
                                double kozenyConstant = 2.5);
// (S17) r_c = 1 / P_c, 1/m^2.
double specificCakeResistance(double porosity, double diameter, double tortuosity,
                              double kozenyConstant = 2.5);

// (S16) filtrate velocity v = dp / (eta (R_m + h_c r_c)), m/s; dp in Pa,
// eta in Pa s, R_m in 1/m, h_c in m, r_c in 1/m^2.
double ruthVelocity(double pressureDifference, double viscosity, double mediumResistance,
                    double cakeHeight, double specificResistance);

} // namespace magDEM
