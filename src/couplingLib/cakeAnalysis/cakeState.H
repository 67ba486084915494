/*---------------------------------------------------------------------------*\
Description
    The cake analysis of magDEM on the case mesh: the mesh, a uniform
    Cartesian block with cells larger than the particles, is the voxel grid
    (doc/theory/cakeAnalysis.md).

SourceFiles
    cakeState.C

\*---------------------------------------------------------------------------*/

#ifndef cakeState_H
#define cakeState_H

#include "fvMesh.H"
#include "dictionary.H"

#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Domain.hpp"

namespace Foam
{

class magDEMCloud;

//- What the flow models use of the cake
struct cakeState
{
    scalar height = 0;             // h_c [m]
    scalar porosity = 1;           // eps_c
    scalar tortuosity = 1;         // tau (path rule)
    scalar specificResistance = 0; // r_c [1/m^2], mean over the cake: resistance/height
    scalar resistance = 0;         // R_c [1/m], layers in series (C-R below)
    scalar layerHeight = 0;        // edge of a voxel layer [m]
};

//- The case mesh as magDEM's voxel grid, and the mesh cell of every voxel:
//  the grid covers the whole case; in a parallel run the voxels of the
//  other processors' cells map to -1. Fatal error unless the mesh is a
//  uniform Cartesian block.
class meshVoxels
{
    magDEM::VoxelGrid grid_;
    labelList meshCellOfVoxel_;

public:

    meshVoxels(const fvMesh& mesh, const magDEM::Domain& domain);

    const magDEM::VoxelGrid& grid() const { return grid_; }
    const labelList& meshCellOfVoxel() const { return meshCellOfVoxel_; }
};

//- Settings of the analysis from cakeAnalysisProps
magDEM::CakeSettings readCakeSettings(const dictionary& dict);

//- Cake height, porosity, tortuosity and resistance of the cloud. The
//  resistance adds the Kozeny-Carman resistances of the voxel layers in
//  series, R_c = sum_k l_z r_c(eps_k, tau, d_32) over the layers holding
//  solid (doc/theory/cakeAnalysis.md): for a homogeneous cake it is h_c r_c
//  of (S16), and it grows smoothly while a layer fills, where h_c r_c jumps.
cakeState analyseCake(const magDEMCloud& cloud, const dictionary& dict);

//- The same from an analysis already made
cakeState cakeStateOf
(
    const magDEM::CakeProperties& cake,
    const magDEM::VoxelGrid& grid,
    const magDEM::CakeSettings& settings
);

} // End namespace Foam

#endif
