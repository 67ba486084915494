/*---------------------------------------------------------------------------*\
Description
    The cake analysis of magDEM for the flow models and the cakeAnalysis
    function object (doc/theory/cakeAnalysis.md): the cake is the deposit,
    the beads joined through contacts to the filter medium and slower than
    a fraction of the filtrate velocity (C21)-(C23), resolved on a voxel
    grid of its own, finer than a bead (C24)-(C28). The case mesh, a
    uniform Cartesian block with cells larger than the particles, is the
    coarse grid of the source's path rule (C9)-(C10).

    Settings (cakeAnalysisProps, or the function object's dictionary):
    \verbatim
    kozenyConstant        2.5;       // k_0 of (S17)
    voxelDiameters        0.25;      // fine voxel edge / d_32 (C24)
    bulkMarginDiameters   1;         // left out at each end of the bulk (C27)
    fluidVoxelPorosity    0.5;       // a voxel is pore space above it (C29)
    resistanceLayerDiameters 1;      // slabs of R_c in series, in d_32 (C28)
    depositSpeedFraction  0.01;      // slow: |v| < f_v v_ref (C21)
    contactTolerance      0.01;      // contact: r <= (1 + t)(d_i + d_j)/2 (C21)
    resistanceTortuosity  pathRule;  // pathRule | geometric: the tau of r_c
    \endverbatim

SourceFiles
    cakeState.C

\*---------------------------------------------------------------------------*/

#ifndef cakeState_H
#define cakeState_H

#include "fvMesh.H"
#include "dictionary.H"

#include "magDEM/analysis/DepositCake.hpp"
#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Domain.hpp"
#include "magDEM/scene/SceneSettings.hpp"

namespace Foam
{

class magDEMCloud;

//- What the flow models and the tables use of the cake
struct cakeState
{
    scalar height = 0;             // h_c, deposit top above the medium [m] (C23)
    scalar top = 0;                // z of the deposit top [m] (the medium without one)
    scalar bedTop = 0;             // z of the top of the beads on the medium, any speed (C23b)
    scalar porosity = 1;           // eps_c, whole deposit (C26)
    scalar bulkPorosity = 1;       // eps_bulk (C27)
    scalar tortuosity = 1;         // the tau of r_c and R_c
    word tortuosityRule = "pathRule"; // its rule: pathRule | geometric
    scalar pathTortuosity = 1;     // (C9)-(C10), on the mesh
    scalar geometricTortuosity = 1; // tau_geo (C31), on the fine grid (nan: no percolation)
    scalar specificResistance = 0; // r_c = R_c / h_c [1/m^2]
    scalar bulkSpecificResistance = 0; // r_c(eps_bulk) [1/m^2]
    scalar resistance = 0;         // R_c, the deposit's slabs in series [1/m] (C28)
    label depositParticles = 0;
    std::vector<scalar> slabPorosity; // eps_j of the slabs of R_c, from the medium up (C28)
    scalar slabThickness = 0;         // their thickness [m] (the top one may be thinner)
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

//- Settings of the analysis, each checked against its range; entries
//  absent from dict keep the defaults given
magDEM::DepositCakeSettings readCakeSettings
(
    const dictionary& dict,
    const magDEM::DepositCakeSettings& defaults = {}
);

//- The settings as cakeAnalysisProps, every entry readCakeSettings reads
dictionary cakeSettingsDict(const magDEM::DepositCakeSettings& s);

//- v_ref of (C21): the filtrate velocity, or without flow (0) the Stokes
//  settling velocity |rho_s - rho_l| |g| d_32^2 / (18 eta) of the beads
scalar depositReferenceSpeed
(
    scalar filtrateVelocity,
    const magDEM::SceneSettings& scene,
    const magDEM::Particles& particles
);

//- The deposit of the particles on the fine grid, the path rule on grid
magDEM::DepositCake analyseDeposit
(
    const magDEM::Particles& particles,
    const magDEM::SceneSettings& scene,
    const magDEM::VoxelGrid& grid,
    scalar filtrateVelocity,
    const magDEM::DepositCakeSettings& settings
);

//- The cake of the cloud at its filtrate velocity, of the whole scene on
//  every processor
cakeState analyseCake(const magDEMCloud& cloud, const magDEM::DepositCakeSettings& settings);

//- The same from an analysis already made
cakeState cakeStateOf(const magDEM::DepositCake& cake, const magDEM::Domain& domain);

//- The last analysis in a flow model's restart state (uniform/<model>):
//  its time, and the cake as the sub-dictionary 'cake' (a value that is not
//  finite, e.g. geometricTortuosity without percolation, is left out and
//  reads back as nan)
void addAnalysisState(dictionary& state, scalar analysisTime, const cakeState& cake);

//- Read it back; false, with nothing read, for a state without it (one
//  written by an older version)
bool readAnalysisState(const dictionary& state, scalar& analysisTime, cakeState& cake);

} // End namespace Foam

#endif
