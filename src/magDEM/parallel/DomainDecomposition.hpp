// magDEM: which processor owns a bead, and which beads it sees as ghosts.
//
// Slabs along x (doc/theory/parallel.md): processor r owns the beads whose
// centre lies in [bounds[r], bounds[r+1]); the slabs tile the box in rank
// order. The x axis may be periodic: then the last slab's neighbour on the
// right is the first. In magFiltFoam the bounds are those of the mesh's
// processors (decomposeParDict: method simple, n (N 1 1)), so that every
// bead's cells are its owner's or within one list radius of it.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

#include <vector>

namespace magDEM {

struct DomainDecomposition {
    std::vector<double> bounds; // size processors + 1, ascending; bounds.front() = box lo.x, back() = hi.x

    int processors() const { return static_cast<int>(bounds.size()) - 1; }
    // Equal slabs of the box.
    static DomainDecomposition equalSlabs(const Domain& box, int processors);
    // The owner of a bead at (wrapped) x.
    int ownerOf(double x) const;
    // Throws std::invalid_argument unless the bounds tile [box lo.x, hi.x]
    // in ascending slabs each at least 2 * listRadius wide.
    void check(const Domain& box, double listRadius) const;
};

// The beads of `all` that processor `rank` owns, in their order.
Particles ownedBy(const Particles& all, const DomainDecomposition& slabs, int rank);

} // namespace magDEM
