#include "meshSlabs.H"
#include "boundBox.H"
#include "Pstream.H"

namespace
{

// What is wrong with the processors' boxes as slabs along x, empty if
// nothing: each spans the whole mesh in y and z, and they tile its x-extent
// in rank order
Foam::string slabProblem
(
    const Foam::List<Foam::boundBox>& boxes,
    const Foam::boundBox& whole
)
{
    using namespace Foam;
    const scalar tol = 1e-9*cmptMax(whole.span());
    OStringStream problem;
    forAll(boxes, proci)
    {
        const boundBox& b = boxes[proci];
        for (const direction a : {vector::Y, vector::Z})
        {
            if (mag(b.min()[a] - whole.min()[a]) > tol || mag(b.max()[a] - whole.max()[a]) > tol)
            {
                problem
                    << "processor " << proci << " spans " << b.min()[a] << " - " << b.max()[a]
                    << " m along " << vector::componentNames[a] << ", the mesh "
                    << whole.min()[a] << " - " << whole.max()[a] << " m";
                return problem.str();
            }
        }
        const scalar expectedLow = proci == 0 ? whole.min().x() : boxes[proci - 1].max().x();
        if (mag(b.min().x() - expectedLow) > tol)
        {
            problem
                << "processor " << proci << " starts at x = " << b.min().x()
                << " m, where " << (proci == 0 ? "the mesh starts" : "the processor before ends")
                << " at x = " << expectedLow << " m";
            return problem.str();
        }
    }
    if (mag(boxes.last().max().x() - whole.max().x()) > tol)
    {
        problem
            << "the last processor ends at x = " << boxes.last().max().x()
            << " m, the mesh at x = " << whole.max().x() << " m";
    }
    return problem.str();
}

} // End anonymous namespace


magDEM::DomainDecomposition Foam::meshSlabs(const fvMesh& mesh)
{
    const boundBox& whole = mesh.bounds();  // of all processors
    List<boundBox> boxes(Pstream::nProcs());
    if (mesh.nCells() > 0)
    {
        boxes[Pstream::myProcNo()] = boundBox(mesh.points(), false);
    }
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);

    forAll(boxes, proci)
    {
        if (boxes[proci].empty())
        {
            FatalErrorInFunction
                << "Processor " << proci << " holds no cells of the mesh: the distributed DEM"
                << " needs slabs along x, one per processor; in system/decomposeParDict use"
                << " method simple; coeffs { n (" << Pstream::nProcs() << " 1 1); }"
                << exit(FatalError);
        }
    }
    const string problem(slabProblem(boxes, whole));
    if (!problem.empty())
    {
        FatalErrorInFunction
            << "The decomposed mesh is not split into slabs along x, one per processor"
            << " in rank order: " << problem.c_str() << "." << nl
            << "    The distributed DEM owns the beads of a processor's x-extent"
            << " (doc/theory/parallel.md); in system/decomposeParDict use" << nl
            << "    method simple; coeffs { n (" << Pstream::nProcs() << " 1 1); }" << nl
            << "    with a number of cells along x that " << Pstream::nProcs()
            << " divides (simple splits the cells, not the layers, evenly)" << nl
            << exit(FatalError);
    }

    // the ends exactly the mesh's, the DEM box (readMagDEMSettings.C)
    magDEM::DomainDecomposition slabs;
    slabs.bounds.push_back(whole.min().x());
    for (label proci = 1; proci < boxes.size(); ++proci)
    {
        slabs.bounds.push_back(boxes[proci].min().x());
    }
    slabs.bounds.push_back(whole.max().x());
    return slabs;
}
