// magDEM: linked cells; the algorithm is described in LinkedCells.hpp.
#include "magDEM/neighbour/LinkedCells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace magDEM {

CellGrid CellGrid::make(const Domain& domain, double minEdge, std::int64_t maxCells)
{
    if (!(minEdge > 0.0) || !std::isfinite(minEdge)) {
        std::ostringstream msg;
        msg << "magDEM::CellGrid: the minimum cell edge must be positive and finite, got "
            << minEdge << " m";
        throw std::invalid_argument(msg.str());
    }
    maxCells = std::clamp<std::int64_t>(maxCells, 1, std::numeric_limits<Index>::max());

    CellGrid grid;
    grid.lo = domain.lo;
    grid.length = domain.length();
    grid.periodicX = domain.periodicX;
    grid.periodicY = domain.periodicY;
    const bool periodic[3] = {domain.periodicX, domain.periodicY, false};
    for (int a = 0; a < 3; ++a) {
        const double L = grid.length[a];
        if (periodic[a] && !(L > 0.0 && std::isfinite(L))) {
            std::ostringstream msg;
            msg << "magDEM::CellGrid: the periodic box length along " << "xyz"[a]
                << " must be positive and finite, got " << L << " m";
            throw std::invalid_argument(msg.str());
        }
        const double n = std::floor(L / minEdge); // NaN or < 1 gives one cell
        grid.count[a] = n >= 1.0 ? static_cast<Index>(std::min<double>(n, maxCountPerAxis)) : 1;
    }

    // Cap the total: halving a count only enlarges that axis' cells.
    auto total = [&] {
        return std::int64_t(grid.count[0]) * grid.count[1] * grid.count[2];
    };
    while (total() > maxCells) {
        const auto largest = std::max_element(grid.count.begin(), grid.count.end());
        *largest = std::max<Index>(1, *largest / 2);
    }

    for (int a = 0; a < 3; ++a) {
        const double L = grid.length[a];
        grid.inverseEdge[a] = (L > 0.0 && std::isfinite(L)) ? grid.count[a] / L : 0.0;
    }
    return grid;
}

Vec3 CellGrid::edge() const
{
    return Vec3(length.x() / count[0], length.y() / count[1], length.z() / count[2]);
}

std::vector<LinkedCells::AxisStencil> LinkedCells::axisStencils(Index count, bool periodic,
                                                                double length, bool mergeRuns)
{
    std::vector<AxisStencil> stencils(count);
    for (Index i = 0; i < count; ++i) {
        AxisStencil& st = stencils[i];
        for (Index d = -1; d <= 1; ++d) {
            Index j = i + d;
            double shift = 0.0;
            if (j < 0 || j >= count) {
                if (!periodic) continue;
                shift = j < 0 ? -length : length;
                j = j < 0 ? j + count : j - count;
            }
            AxisRun* last = st.size > 0 ? &st.run[st.size - 1] : nullptr;
            if (mergeRuns && last && last->shift == shift && last->first + last->count == j)
                ++last->count;
            else
                st.run[st.size++] = {j, 1, int(d), shift};
        }
    }
    return stencils;
}

void LinkedCells::build(const std::vector<Vec3>& positions, const Domain& domain,
                        double minCellSize)
{
    const Index n = static_cast<Index>(positions.size());
    // About 8 cells per particle at most: plenty for a dense bed (tens of
    // particles per cell), and bounded for dilute or very tall boxes.
    const std::int64_t maxCells = std::max<std::int64_t>(8 * std::int64_t(n), 4096);
    grid_ = CellGrid::make(domain, minCellSize, maxCells);
    const Index cells = grid_.size();
    edge_ = grid_.edge();
    stencil_[0] = axisStencils(grid_.count[0], grid_.periodicX, grid_.length.x(), true);
    stencil_[1] = axisStencils(grid_.count[1], grid_.periodicY, grid_.length.y(), false);
    stencil_[2] = axisStencils(grid_.count[2], false, grid_.length.z(), false);

    // Counting sort by cell; iterating i upwards keeps each cell ascending.
    cellOf_.resize(n);
    cellStart_.assign(cells + 1, 0);
    for (Index i = 0; i < n; ++i) {
        const Index c = grid_.index(grid_.coordinates(domain.wrap(positions[i])));
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    for (Index c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];

    cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
    slotOf_.resize(n);
    binned_.resize(n);
    for (Index i = 0; i < n; ++i) {
        const Index slot = cursor_[cellOf_[i]]++;
        const Vec3 w = domain.wrap(positions[i]);
        slotOf_[i] = slot;
        binned_[slot] = {w.x(), w.y(), w.z(), i};
    }
}

} // namespace magDEM
