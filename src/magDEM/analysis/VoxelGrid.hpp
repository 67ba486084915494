// magDEM: the uniform Cartesian grid on which the cake is analysed.
//
// Description
//     nx * ny * nz cells of edges (lx, ly, lz) from the lower corner lo,
//     numbered z-major with x fastest, like CellGrid:
//
//         c = (iz * ny + iy) * nx + ix
//
//     so that the nx * ny cells of one layer (fixed iz) are contiguous. The
//     grid is periodic along x and y where the Domain is; its periodic
//     length is then count * edge and must equal the Domain's length. z is
//     bounded: layer 0 sits on the filter medium (z = lo.z).
//
//     In couplingLib the grid is the case mesh (uniform, cells of edge
//     l > d); stand-alone it covers a Domain.
//
// Usage
//     const VoxelGrid grid = VoxelGrid::covering(domain, {{8, 8, 60}});
//     const VoxelGrid mesh = VoxelGrid::make(lo, {{nx, ny, nz}}, edge, domain);
//     const VoxelGrid coarse = VoxelGrid::withEdge(domain, 2.0 * d);
//
// Documentation: doc/theory/cakeAnalysis.md
// SourceFiles: VoxelGrid.cpp (factories and validation)
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Types.hpp"

#include <array>

namespace magDEM {

struct VoxelGrid {
    Vec3 lo = Vec3::Zero();                // lower corner, m
    std::array<Index, 3> count{{1, 1, 1}}; // cells along x, y, z
    Vec3 edge = Vec3::Ones();              // cell edges (lx, ly, lz), m
    bool periodicX = true;
    bool periodicY = true;

    // count cells filling the Domain box exactly, periodic as the Domain is.
    static VoxelGrid covering(const Domain& domain, const std::array<Index, 3>& count);
    // Cells as close to cubes of edge targetEdge as fill the Domain box:
    // n_a = max(1, round(L_a / targetEdge)) along each axis.
    static VoxelGrid withEdge(const Domain& domain, double targetEdge);
    // A given grid (e.g. the case mesh) with the Domain's periodic flags.
    // Throws std::invalid_argument if it is malformed (validate()) or a
    // periodic length count * edge differs from the Domain's by more than
    // 1e-9 relative.
    static VoxelGrid make(const Vec3& lo, const std::array<Index, 3>& count, const Vec3& edge,
                          const Domain& domain);

    // Throws std::invalid_argument unless every count >= 1 and every edge is
    // positive and finite.
    void validate() const;

    Index size() const { return count[0] * count[1] * count[2]; }
    Index layerSize() const { return count[0] * count[1]; }
    Index layers() const { return count[2]; }
    double cellVolume() const { return edge.x() * edge.y() * edge.z(); }
    Vec3 length() const
    {
        return Vec3(count[0] * edge.x(), count[1] * edge.y(), count[2] * edge.z());
    }
    Vec3 hi() const { return lo + length(); }
    bool periodic(int axis) const { return axis == 0 ? periodicX : axis == 1 && periodicY; }
    Index index(Index ix, Index iy, Index iz) const { return (iz * count[1] + iy) * count[0] + ix; }
};

} // namespace magDEM
