/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::cakeAnalysis

Description
    Analyses the particle cake on the case mesh as the voxel grid
    (doc/theory/cakeAnalysis.md): porosity per cell by exact geometric
    prorating of every sphere (written as the volScalarField 'porosity'),
    the lateral average eps(z), cake height, porosity, path tortuosity,
    specific resistance, the structuring parameter E_S (S19) and the
    agglomerate size distribution.

    During a magFiltFoam run it analyses the particles in memory; with
    postProcess it reads <time>/uniform/magDEM/particles.dat and, for E_S,
    the filtrate velocity of <time>/uniform/ruth1D.

    Output under postProcessing/<name>/<startTime>/:
    - cake.dat: time series (one row per execution)
    - porosityProfile.dat: time, z of the layer centre, eps
    - agglomerateSizes.dat: time, particles per agglomerate, agglomerates

Usage
    \verbatim
    cake
    {
        type            cakeAnalysis;
        libs            ("libmagFiltCoupling.so");
        writeControl    writeTime;      // fields; tables at every execution
        executeControl  timeStep;
        executeInterval 10;
        cakeThreshold   0.75;           // porosity below which a layer is cake
        kozenyConstant  2.5;
        agglomerateGap  0.01;           // bonded if gap <= f (d_i + d_j)/2
    }
    \endverbatim

SourceFiles
    cakeAnalysisFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cakeAnalysis_H
#define functionObjects_cakeAnalysis_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "caseTable.H"

#include "magDEM/analysis/Agglomerates.hpp"
#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/scene/SceneSettings.hpp"

#include <memory>

namespace Foam
{

class meshVoxels;
struct cakeState;

namespace functionObjects
{

class cakeAnalysis
:
    public fvMeshFunctionObject
{
    magDEM::CakeSettings cakeSettings_;
    magDEM::AgglomerateSettings agglomerateSettings_;
    magDEM::SceneSettings scene_;
    std::unique_ptr<meshVoxels> voxels_;
    volScalarField porosity_;
    caseTable cakeTable_;
    caseTable profileTable_;
    caseTable sizeTable_;

    void openTables();

    //- One time's rows of the three tables
    void appendRows
    (
        const Foam::cakeState& state,
        const magDEM::CakeProperties& cake,
        const magDEM::Agglomerates& groups,
        scalar liquidSpeed,
        scalar structuring
    );

public:

    TypeName("cakeAnalysis");

    cakeAnalysis(const word& name, const Time& runTime, const dictionary& dict);

    ~cakeAnalysis() override;

    bool read(const dictionary& dict) override;

    bool execute() override;

    bool write() override;
};

} // End namespace functionObjects
} // End namespace Foam

#endif
