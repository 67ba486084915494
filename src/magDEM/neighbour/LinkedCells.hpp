// magDEM: linked cells (cell binning) over the periodic simulation box.
//
// Algorithm
//   The box is cut into a uniform grid, nx * ny * nz cells of edge
//   L_a / n_a >= minCellSize along each axis a, numbered z-major
//   (c = (iz * ny + iy) * nx + ix, x fastest). Positions are wrapped into the
//   primary box along the periodic axes and binned by a counting sort, so the
//   particles of cell c sit in the slots [cellBegin(c), cellEnd(c)) of the
//   binned array, in ascending storage index; each slot holds the wrapped
//   position and the storage index, so a scan over a cell streams one
//   contiguous block of memory.
//
//   Bounded axes (always z, and x or y when the Domain says they are not
//   periodic) clamp positions that sit outside [lo, hi] into the end cells;
//   clamping is 1-Lipschitz, so two particles closer than one cell edge still
//   land in the same or adjacent cells.
//
//   forEachCellNear(x, r, f) visits the 3 x 3 x 3 block of lattice offsets
//   around the cell c of point x (per-axis tables built with the grid) and
//   hands f each cell with the periodic shift (sx, sy) to add to its binned
//   positions to get the image next to c; cells whose box is at least r away
//   from x are skipped (about a quarter of the stencil when the edge is r).
//   The variant forEachRangeNear hands out slot ranges instead: cells
//   consecutive along x with the same shift are contiguous in the slots, so
//   they form one range (at most 9 per stencil, cheaper when cells hold few
//   particles).
//
//   Correctness with few cells: with 1 or 2 cells along a periodic axis the
//   same cell is visited more than once, each time with a different shift,
//   i.e. a different image. Because the cell edge is >= the search radius r,
//   the image of j within r of i lies in one of the 27 lattice neighbours of
//   i's cell, and when the box length is >= 2 r at most one image of j lies
//   within r, so a radius search over the stencil finds every pair exactly
//   once (never twice, never missed).
//
//   The total number of cells is capped (by halving the largest count, which
//   only enlarges cells) so a dilute or very tall box cannot exhaust memory.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Types.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace magDEM {

// A uniform grid over a Domain, periodic along the axes the Domain says.
struct CellGrid {
    Vec3 lo = Vec3::Zero();
    Vec3 length = Vec3::Ones();
    Vec3 inverseEdge = Vec3::Ones(); // cells per metre along each axis
    std::array<Index, 3> count{{1, 1, 1}};
    bool periodicX = true;
    bool periodicY = true;

    // Largest count along one axis (Morton keys interleave 21 bits per axis).
    static constexpr Index maxCountPerAxis = Index(1) << 21;

    // Cells of edge >= minEdge along every axis, at most maxCells in total.
    // Throws std::invalid_argument if minEdge is not positive or a periodic
    // axis has no positive length.
    static CellGrid make(const Domain& domain, double minEdge, std::int64_t maxCells);

    Index size() const { return count[0] * count[1] * count[2]; }
    Vec3 edge() const;

    // Cell coordinates of a position already wrapped into the primary box;
    // coordinates outside the grid are clamped into the end cells.
    std::array<Index, 3> coordinates(const Vec3& wrapped) const
    {
        return {{axisCoordinate(wrapped.x(), 0), axisCoordinate(wrapped.y(), 1),
                 axisCoordinate(wrapped.z(), 2)}};
    }
    Index index(const std::array<Index, 3>& c) const
    {
        return (c[2] * count[1] + c[1]) * count[0] + c[0];
    }

private:
    Index axisCoordinate(double x, int axis) const
    {
        const double s = (x - lo[axis]) * inverseEdge[axis];
        if (!(s >= 0.0)) return 0; // also catches NaN
        if (s >= count[axis]) return count[axis] - 1;
        return static_cast<Index>(s);
    }
};

// One slot of the binned array: a wrapped position (m) and its storage index.
struct BinnedParticle {
    double x, y, z;
    Index index;
};

class LinkedCells {
public:
    // Bin `positions` (any image; wrapped here) into cells of edge >= minCellSize.
    void build(const std::vector<Vec3>& positions, const Domain& domain, double minCellSize);

    const CellGrid& grid() const { return grid_; }
    Index cellCount() const { return grid_.size(); }
    Index particleCount() const { return static_cast<Index>(cellOf_.size()); }

    // Slots of cell c in the binned array.
    Index cellBegin(Index c) const { return cellStart_[c]; }
    Index cellEnd(Index c) const { return cellStart_[c + 1]; }

    // Per storage index: its cell and its slot in the binned array.
    Index cellOf(Index i) const { return cellOf_[i]; }
    Index slotOf(Index i) const { return slotOf_[i]; }

    // Per slot: the wrapped position and the storage index.
    const std::vector<BinnedParticle>& binned() const { return binned_; }

    // For a point `wrapped` inside the box along the periodic axes (e.g. a
    // binned position) in cell c, visit the cells of the 27-cell stencil of c
    // that can hold a particle image closer than `radius` (<= the cell edge)
    // to it, each lattice offset at most once; cells whose box lies at least
    // `radius` away are skipped. Adding the shift to a binned position of a
    // visited cell gives that particle's image next to cell c.
    // f(Index neighbourCell, double shiftX, double shiftY), cell by cell:
    template <class F>
    void forEachCellNear(const Vec3& wrapped, double radius, F&& f) const;
    // f(Index beginSlot, Index endSlot, double shiftX, double shiftY), with
    // cells adjacent along x under the same shift merged into one slot range
    // (at most 9 ranges instead of 27 cells, cheaper when cells are sparse):
    template <class F>
    void forEachRangeNear(const Vec3& wrapped, double radius, F&& f) const;

private:
    // A run of `count` consecutive cells from `first` along one axis, at
    // lattice offsets offset, offset + 1, ... (each -1, 0 or +1) from the
    // stencil centre, seen through the periodic image shift `shift` (m).
    struct AxisRun {
        Index first;
        Index count;
        int offset;
        double shift;
    };
    // The lattice neighbours (offsets -1, 0, +1) of one cell coordinate.
    struct AxisStencil {
        std::array<AxisRun, 3> run;
        int size = 0;
    };
    static std::vector<AxisStencil> axisStencils(Index count, bool periodic, double length,
                                                 bool mergeRuns);

    // Squared distances from coordinate x (in cell i along axis a) to the
    // neighbouring cells at lattice offsets -1, 0, +1.
    std::array<double, 3> squaredGaps(double x, int axis, Index i) const
    {
        const double lower = grid_.lo[axis] + i * edge_[axis];
        const double below = std::max(0.0, x - lower);
        const double above = std::max(0.0, lower + edge_[axis] - x);
        return {{below * below, 0.0, above * above}};
    }

    // g(Index firstCellOfRow, const AxisRun& xRun, double shiftY,
    //   const std::array<double, 3>& gapX2, double budget2) for each x run of
    // a (z, y) stencil row within reach; a cell at x offset o is within reach
    // if gapX2[o + 1] < budget2.
    template <class G>
    void forEachStencilRun(const Vec3& wrapped, double radius, G&& g) const;

    CellGrid grid_;
    Vec3 edge_ = Vec3::Ones();
    std::array<std::vector<AxisStencil>, 3> stencil_; // per axis, per cell coordinate
    std::vector<Index> cellStart_;                    // size cellCount() + 1
    std::vector<Index> cursor_;                       // scratch for the counting sort
    std::vector<Index> cellOf_;
    std::vector<Index> slotOf_;
    std::vector<BinnedParticle> binned_;
};

template <class G>
void LinkedCells::forEachStencilRun(const Vec3& wrapped, double radius, G&& g) const
{
    const Index nx = grid_.count[0];
    const Index ny = grid_.count[1];
    const auto [ix, iy, iz] = grid_.coordinates(wrapped);
    const std::array<double, 3> gx = squaredGaps(wrapped.x(), 0, ix);
    const std::array<double, 3> gy = squaredGaps(wrapped.y(), 1, iy);
    const std::array<double, 3> gz = squaredGaps(wrapped.z(), 2, iz);
    // A hair above radius^2: rounding in the binning must never cost a pair.
    const double reach2 = radius * radius * (1.0 + 1e-9);

    const AxisStencil& sx = stencil_[0][ix];
    const AxisStencil& sy = stencil_[1][iy];
    const AxisStencil& sz = stencil_[2][iz];
    for (int kz = 0; kz < sz.size; ++kz) {
        const double budgetZ = reach2 - gz[sz.run[kz].offset + 1];
        if (budgetZ <= 0.0) continue;
        for (int ky = 0; ky < sy.size; ++ky) {
            const double budget = budgetZ - gy[sy.run[ky].offset + 1];
            if (budget <= 0.0) continue;
            const Index row = (sz.run[kz].first * ny + sy.run[ky].first) * nx;
            for (int kx = 0; kx < sx.size; ++kx) g(row, sx.run[kx], sy.run[ky].shift, gx, budget);
        }
    }
}

template <class F>
void LinkedCells::forEachCellNear(const Vec3& wrapped, double radius, F&& f) const
{
    forEachStencilRun(wrapped, radius,
                      [&](Index row, const AxisRun& x, double shiftY,
                          const std::array<double, 3>& gapX2, double budget2) {
                          for (Index k = 0; k < x.count; ++k)
                              if (gapX2[x.offset + k + 1] < budget2)
                                  f(row + x.first + k, x.shift, shiftY);
                      });
}

template <class F>
void LinkedCells::forEachRangeNear(const Vec3& wrapped, double radius, F&& f) const
{
    forEachStencilRun(wrapped, radius,
                      [&](Index row, const AxisRun& x, double shiftY,
                          const std::array<double, 3>& gapX2, double budget2) {
                          // The nearest cell of the run decides.
                          const int last = x.offset + x.count - 1;
                          const double gap2 = (x.offset <= 0 && last >= 0)
                                                  ? 0.0
                                                  : std::min(gapX2[x.offset + 1], gapX2[last + 1]);
                          if (gap2 < budget2)
                              f(cellStart_[row + x.first], cellStart_[row + x.first + x.count],
                                x.shift, shiftY);
                      });
}

} // namespace magDEM
