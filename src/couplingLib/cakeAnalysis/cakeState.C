#include "cakeState.H"
#include "magDEMCloud.H"
#include "dictionaryChecks.H"
#include "volFields.H"

Foam::meshVoxels::meshVoxels(const fvMesh& mesh, const magDEM::Domain& domain)
{
    // edge lengths from the first cell's bounding box; bounds and cell count
    // of the whole mesh, so that a decomposed mesh maps its cells into the
    // one grid of the whole case
    const boundBox cellBox(mesh.points(), mesh.cellPoints()[0], false);
    const vector edge = cellBox.span();
    const boundBox& bb = mesh.bounds();
    const vector length = bb.span();
    std::array<magDEM::Index, 3> count;
    for (direction a = 0; a < 3; ++a)
    {
        count[a] = label(std::round(length[a]/edge[a]));
    }
    const label meshCells = returnReduce(mesh.nCells(), sumOp<label>());
    if (count[0]*count[1]*count[2] != meshCells)
    {
        FatalErrorInFunction
            << "The cake analysis needs a uniform Cartesian mesh (blockMesh, one"
            << " block, no grading): " << meshCells << " cells, but the first"
            << " cell's edges " << edge << " give " << count[0] << " x " << count[1]
            << " x " << count[2] << exit(FatalError);
    }
    grid_ = magDEM::VoxelGrid::make
    (
        magDEM::Vec3(bb.min().x(), bb.min().y(), bb.min().z()),
        count,
        magDEM::Vec3(length.x()/count[0], length.y()/count[1], length.z()/count[2]),
        domain
    );
    meshCellOfVoxel_.setSize(grid_.size(), -1);
    forAll(mesh.C(), celli)
    {
        const vector local = mesh.C()[celli] - bb.min();
        const label ix = min(count[0] - 1, label(local.x()/grid_.edge.x()));
        const label iy = min(count[1] - 1, label(local.y()/grid_.edge.y()));
        const label iz = min(count[2] - 1, label(local.z()/grid_.edge.z()));
        meshCellOfVoxel_[grid_.index(ix, iy, iz)] = celli;
    }
}


magDEM::CakeSettings Foam::readCakeSettings(const dictionary& dict)
{
    magDEM::CakeSettings s;
    s.porosityThreshold = magDEMInput::checkedScalar
    (
        dict, "cakeThreshold", 0, 1, s.porosityThreshold
    );
    s.kozenyConstant = magDEMInput::checkedScalar(dict, "kozenyConstant", 1e-3, 1e3, s.kozenyConstant);
    return s;
}


Foam::cakeState Foam::cakeStateOf
(
    const magDEM::CakeProperties& cake,
    const magDEM::VoxelGrid& grid,
    const magDEM::CakeSettings& settings
)
{
    cakeState state;
    state.height = cake.geometry.height;
    state.porosity = cake.geometry.porosity;
    state.tortuosity = cake.geometry.tortuosity;
    state.layerHeight = grid.edge.z();
    if (cake.sauterDiameter > 0)
    {
        for (const double eps : cake.geometry.layerPorosity)
        {
            if (eps < 1)
            {
                state.resistance += state.layerHeight*magDEM::specificCakeResistance
                (
                    eps, cake.sauterDiameter, state.tortuosity, settings.kozenyConstant
                );
            }
        }
    }
    state.specificResistance = state.height > 0 ? state.resistance/state.height : 0;
    return state;
}


Foam::cakeState Foam::analyseCake(const magDEMCloud& cloud, const dictionary& dict)
{
    const magDEM::CakeSettings settings = readCakeSettings(dict);
    const magDEM::VoxelGrid& grid = cloud.voxels().grid();
    return cakeStateOf
    (
        magDEM::analyseCake(cloud.simulation().particles(), grid, settings), grid, settings
    );
}
