// magDEM: exact volume of a sphere cut by axis-aligned planes, and the
// solid volume and porosity of each cell of a VoxelGrid.
//
// Description
//     doc/theory/cakeAnalysis.md (C1)-(C5). Coordinates relative to the
//     sphere centre, radius R. The closed form is the orthant volume
//
//         W(a, b, c) = |{ x^2 + y^2 + z^2 <= R^2, x >= a, y >= b, z >= c }|
//
//     for 0 <= a, b, c: the exact z integral, from c to sqrt(R^2 - a^2 - b^2),
//     of the area of the disc of radius rho(z) = sqrt(R^2 - z^2) beyond the
//     two lines x = a, y = b (C2), (C3). Every other piece follows by
//     reflection symmetry of the ball and inclusion-exclusion: along one axis
//     the indicator of [A, B] is a sum of at most three terms, each "the
//     whole ball" (void) or "beyond a plane at distance u >= 0" (C4), and the
//     product of the three axes expands into terms
//
//         2^(number of void axes) W(u or 0, v or 0, w or 0).
//
//     No sampling: the result is exact up to round-off (about 1e-16 of the
//     sphere volume, absolute).
//
//     Proration (C5): each particle's volume goes to the cells it overlaps,
//     through its periodic images along the periodic axes of the grid; along
//     a bounded axis (always z) the part outside the grid is dropped (at the
//     filter medium and the liquid surface the walls bound the particle, so
//     only the allowed contact overlap is lost). The W of one particle are
//     computed once per combination of the planes that cut it (8 for a
//     sphere that crosses one plane per axis, cells of edge l > d) and
//     shared by the cells it overlaps.
//
// Usage
//     const double v = sphereBoxOverlap(x, 0.5 * d, boxLo, boxHi);      // m^3
//     const std::vector<double> eps = porosityPerCell(particles, grid); // per cell
//
// Documentation: doc/theory/cakeAnalysis.md
// SourceFiles: SphereBoxOverlap.cpp
#pragma once

#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

#include <vector>

namespace magDEM {

// Volume (m^3) of the ball of radius R (m) with x >= a, y >= b, z >= c,
// a, b, c offsets (m, any sign) from the centre. R <= 0 gives 0.
double sphereOrthantVolume(double radius, double a, double b, double c);

// Volume (m^3) of the intersection of the ball (centre, radius) with the box
// [boxLo, boxHi] (empty if boxHi <= boxLo along an axis).
double sphereBoxOverlap(const Vec3& centre, double radius, const Vec3& boxLo, const Vec3& boxHi);

// Solid volume (m^3) per cell of the grid (index VoxelGrid::index), the
// particles prorated by geometry (C5).
std::vector<double> solidVolumePerCell(const Particles& particles, const VoxelGrid& grid);

// Porosity per cell, eps = 1 - solid / cellVolume (C6); not clipped.
std::vector<double> porosityFromSolidVolume(const std::vector<double>& solidVolume,
                                            const VoxelGrid& grid);
std::vector<double> porosityPerCell(const Particles& particles, const VoxelGrid& grid);

} // namespace magDEM
