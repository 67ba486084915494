/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::flowModel

Description
    Run-time selectable model of the liquid flow that the particles feel:
    - none   : quiescent liquid (free-suspension scenes)
    - ruth1D : uniform filtrate velocity from the Ruth law (S16)
    - cfd3D  : volume-averaged flow through the cake (OpenFOAM solve)

    Selected by the entry \c flowModel of constant/magDEMProperties.

    advance() is one coupling step: the model's evolve(), then the DEM. The
    wall time of its stages (DEM, and those the model adds: e.g. mapping
    and liquid solve) is cumulated and written per step to
    postProcessing/<model>/<startTime>/timing.dat; reportCost() prints
    the split at the end of the run.

    Restart: a model keeps what determines its next steps (the liquid
    column, the last cake analysis and its time, the filtrate velocity) in
    <time>/uniform/<model> with all digits and continues from it, so that
    a continued run is the uninterrupted one to the last bit
    (doc/userGuide/magDEMProperties.md, "Restart").

Usage
    \verbatim
    flowModel   none;
    \endverbatim

SourceFiles
    flowModel.C
    flowModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef flowModel_H
#define flowModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "caseTable.H"
#include "stageWallTimes.H"

namespace Foam
{

class magDEMCloud;

class flowModel
{
    label demStage_;
    const word startTimeName_;
    mutable caseTable costTable_;

    //- One row of timing.dat: the cumulated wall time of every stage
    void writeCostRow();

protected:

    const fvMesh& mesh_;
    const dictionary& dict_;

    //- Wall time of the coupling step's stages; a model adds its own
    stageWallTimes cost_;

public:

    TypeName("flowModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        flowModel,
        dictionary,
        (const fvMesh& mesh, const dictionary& dict),
        (mesh, dict)
    );

    flowModel(const fvMesh& mesh, const dictionary& dict);

    //- Select the model named by the entry 'flowModel' of dict
    static autoPtr<flowModel> New(const fvMesh& mesh, const dictionary& dict);

    virtual ~flowModel() = default;

    //- Liquid speed that characterises the scene [m/s], for the force
    //  audit and the contact force scale (e.g. the filtrate velocity
    //  through the clean filter medium)
    virtual scalar characteristicSpeed() const = 0;

    //- Largest pressure the flow puts across the cake [Pa] when all
    //  nParticles beads of the given diameter lie in it: with the bed's
    //  weight, the load of a bead at the filter medium (the force audit's
    //  cake load, doc/models/contact.md (C-L)), held by forceScale auto
    virtual scalar cakePressure(label nParticles, scalar diameter) const = 0;

    //- Advance the liquid over deltaT: set the liquid velocity the
    //  particles feel and move the liquid surface
    virtual void evolve(magDEMCloud& cloud, scalar deltaT) = 0;

    //- One coupling step: the liquid (from the current cake), then the
    //  particles over deltaT; the wall times go to timing.dat
    void advance(magDEMCloud& cloud, scalar deltaT);

    //- The wall-time split of the run so far, one line to Info
    void reportCost() const;

    //- True when the run has nothing left to do (e.g. no liquid left)
    virtual bool finished() const { return false; }

    //- Superficial filtrate velocity of the last step [m/s] (a continued
    //  run: of the written state), the deposit's reference speed
    virtual scalar filtrateVelocity() const { return characteristicSpeed(); }

    //- The model's settings as used (flowModel, its props, defaults
    //  included), added to dict
    virtual void writeSettings(dictionary& dict) const;

    //- Write the model's state for the current time and put its tables
    //  onto the disk
    void write() const;

protected:

    //- The model's state for a restart, in <time>/uniform/<model>
    virtual void writeState() const {}
};

} // End namespace Foam

#endif
