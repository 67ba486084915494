/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Description
    The slabs of the distributed DEM from the decomposed mesh
    (doc/theory/parallel.md, "Decomposition from the mesh"): processor r
    owns the beads whose centre lies in the x-extent of its cells, so that a
    bead and the cells it overlaps are on one processor or within one list
    radius of it. The processors' cells must therefore be slabs along x:
    each processor's bounding box spans the whole mesh in y and z, and the
    boxes follow one another along x in rank order without gap or overlap
    (decomposeParDict: method simple; coeffs { n (N 1 1); }). Anything else
    is a FatalError naming system/decomposeParDict. A serial run is one
    slab, the mesh's x-extent.

SourceFiles
    meshSlabs.C

\*---------------------------------------------------------------------------*/

#ifndef meshSlabs_H
#define meshSlabs_H

#include "fvMesh.H"

#include "magDEM/parallel/DomainDecomposition.hpp"

namespace Foam
{

//- The bounds along x of every processor's cells, in rank order, checked
//  to be slabs of the whole mesh (identical on every processor)
magDEM::DomainDecomposition meshSlabs(const fvMesh& mesh);

} // End namespace Foam

#endif
