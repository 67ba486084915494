#include "magDEM/parallel/DomainDecomposition.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace magDEM {

DomainDecomposition DomainDecomposition::equalSlabs(const Domain& box, int processors)
{
    if (processors < 1)
        throw std::invalid_argument("magDEM: a decomposition needs at least one processor, not "
                                    + std::to_string(processors));
    DomainDecomposition slabs;
    slabs.bounds.resize(processors + 1);
    const double width = box.length().x() / processors;
    for (int r = 0; r < processors; ++r) slabs.bounds[r] = box.lo.x() + r * width;
    slabs.bounds.back() = box.hi.x();
    return slabs;
}

int DomainDecomposition::ownerOf(double x) const
{
    // The first slab whose upper bound lies above x; beyond the box: the end slabs.
    const auto above = std::upper_bound(bounds.begin() + 1, bounds.end() - 1, x);
    return static_cast<int>(above - (bounds.begin() + 1));
}

void DomainDecomposition::check(const Domain& box, double listRadius) const
{
    std::ostringstream problem;
    if (bounds.size() < 2) problem << "it has no slab";
    else if (bounds.front() != box.lo.x() || bounds.back() != box.hi.x())
        problem << "its slabs span x = " << bounds.front() << " .. " << bounds.back()
                << " m, the box " << box.lo.x() << " .. " << box.hi.x() << " m";
    else
        for (int r = 0; r < processors(); ++r)
            if (processors() > 1 && !(bounds[r + 1] - bounds[r] >= 2.0 * listRadius)) {
                problem << "slab " << r << " is " << bounds[r + 1] - bounds[r]
                        << " m wide, less than two list radii (" << 2.0 * listRadius
                        << " m); use fewer processors along x";
                break;
            }
    if (!problem.str().empty())
        throw std::invalid_argument("magDEM: the domain decomposition does not fit the box: " + problem.str());
}

Particles ownedBy(const Particles& all, const DomainDecomposition& slabs, int rank)
{
    std::vector<Index> mine;
    for (Index i = 0; i < all.size(); ++i)
        if (slabs.ownerOf(all.position[i].x()) == rank) mine.push_back(i);
    Particles owned = all;
    owned.permute(mine);
    return owned;
}

} // namespace magDEM
