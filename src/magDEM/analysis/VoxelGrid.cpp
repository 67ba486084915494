// magDEM: factories and validation of VoxelGrid (VoxelGrid.hpp).
#include "magDEM/analysis/VoxelGrid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace magDEM {

void VoxelGrid::validate() const
{
    for (int a = 0; a < 3; ++a) {
        if (count[a] >= 1 && edge[a] > 0.0 && std::isfinite(edge[a]) && std::isfinite(lo[a]))
            continue;
        std::ostringstream msg;
        msg << "magDEM::VoxelGrid: along " << "xyz"[a]
            << " the cell count must be >= 1 and the cell edge positive and finite, got "
            << count[a] << " cells of " << edge[a] << " m from " << lo[a] << " m";
        throw std::invalid_argument(msg.str());
    }
}

VoxelGrid VoxelGrid::covering(const Domain& domain, const std::array<Index, 3>& count)
{
    const Vec3 L = domain.length();
    VoxelGrid grid;
    grid.lo = domain.lo;
    grid.count = count;
    for (int a = 0; a < 3; ++a) grid.edge[a] = count[a] >= 1 ? L[a] / count[a] : 0.0;
    grid.periodicX = domain.periodicX;
    grid.periodicY = domain.periodicY;
    grid.validate();
    return grid;
}

VoxelGrid VoxelGrid::withEdge(const Domain& domain, double targetEdge)
{
    if (!(targetEdge > 0.0) || !std::isfinite(targetEdge)) {
        std::ostringstream msg;
        msg << "magDEM::VoxelGrid: the target cell edge must be positive and finite, got "
            << targetEdge << " m";
        throw std::invalid_argument(msg.str());
    }
    const Vec3 L = domain.length();
    std::array<Index, 3> count{{1, 1, 1}};
    for (int a = 0; a < 3; ++a) {
        const double n = std::round(L[a] / targetEdge); // NaN or < 1 gives one cell
        count[a] = n >= 1.0 ? static_cast<Index>(std::min(n, 1e6)) : 1;
    }
    return covering(domain, count);
}

VoxelGrid VoxelGrid::make(const Vec3& lo, const std::array<Index, 3>& count, const Vec3& edge,
                          const Domain& domain)
{
    VoxelGrid grid;
    grid.lo = lo;
    grid.count = count;
    grid.edge = edge;
    grid.periodicX = domain.periodicX;
    grid.periodicY = domain.periodicY;
    grid.validate();
    const Vec3 L = domain.length();
    for (int a = 0; a < 2; ++a) {
        const double gridLength = count[a] * edge[a];
        if (!grid.periodic(a) || std::abs(gridLength - L[a]) <= 1e-9 * std::abs(L[a])) continue;
        std::ostringstream msg;
        msg << "magDEM::VoxelGrid: the domain is periodic along " << "xy"[a]
            << " with length " << L[a] << " m, but the grid spans " << count[a] << " x "
            << edge[a] << " = " << gridLength
            << " m; a periodic grid must span the periodic length exactly";
        throw std::invalid_argument(msg.str());
    }
    return grid;
}

} // namespace magDEM
