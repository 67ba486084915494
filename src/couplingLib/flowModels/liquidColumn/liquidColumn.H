/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::liquidColumn

Description
    The liquid column of a batch (Nutsche) filter, shared by the flow models
    ruth1D and cfd3D (doc/theory/filtration.md):

    - (F5) the filtrate volume V(t) = A int v dt, A the filter area (the
      lateral extent of the mesh), v the superficial filtrate velocity;
    - (F4) the liquid surface z_s, from the top of the mesh, descending with
      the filtrate, dz_s/dt = -v (or fixed: a full column fed with clear
      liquid); it is the particles' top wall, moving through the DEM
      substeps;
    - the end of a batch: no liquid left for another step once z_s would
      pass the top of the deposit (doc/theory/cakeAnalysis.md (C23)), or the
      medium without one, within the next step: the surface stops less than
      one step's descent above the deposit and never pushes on it. Within
      two steps of it the flow models analyse the cake every step.

    Restart: the surface, the filtrate volume, the filtrate velocity of
    the step and the model's last cake analysis (with its time) are written
    to <time>/uniform/<model> with all digits at every write time, and read
    from <startTime>/uniform/<model> when present: the continued run takes
    the same steps as the uninterrupted one.

SourceFiles
    liquidColumn.C

\*---------------------------------------------------------------------------*/

#ifndef liquidColumn_H
#define liquidColumn_H

#include "fvMesh.H"
#include "cakeState.H"

namespace Foam
{

class magDEMCloud;

class liquidColumn
{
    const Time& time_;
    const word stateName_;       // uniform/<stateName_>
    const bool descending_;
    scalar filterArea_;          // m^2
    scalar surfaceHeight_;       // m
    scalar filtrateVolume_;      // m^3
    dictionary startState_;      // uniform/<stateName_> of the start time (empty: none)

public:

    //- The column of the mesh, continued from uniform/<stateName> of the
    //  start time if present
    liquidColumn(const fvMesh& mesh, const word& stateName, bool descending);

    scalar filterArea() const { return filterArea_; }
    scalar surfaceHeight() const { return surfaceHeight_; }
    scalar filtrateVolume() const { return filtrateVolume_; }
    bool descending() const { return descending_; }

    //- Filtrate at the superficial velocity over deltaT; a descending
    //  surface moves steadily through the DEM substeps of the step
    void drain(magDEMCloud& cloud, scalar velocity, scalar deltaT);

    //- True when a descending surface would reach the top of the beads on
    //  the medium (the deposit and the beads still moving on it, (C23b) of
    //  doc/theory/cakeAnalysis.md) within the time at the velocity
    bool reachesWithin(const cakeState& cake, scalar velocity, scalar time) const;

    //- No liquid left for another step of deltaT: reachesWithin that step
    bool drainedTo(const cakeState& cake, scalar velocity, scalar deltaT) const
    {
        return reachesWithin(cake, velocity, deltaT);
    }

    //- The state of the current time in uniform/<stateName>: the column,
    //  the filtrate velocity and the last cake analysis at analysisTime,
    //  with the model's own entries (e.g. the settings that produced it);
    //  as many digits as IOstream::defaultPrecision (flowModel::write: 17)
    void write
    (
        scalar velocity,
        scalar analysisTime,
        const cakeState& cake,
        const dictionary& modelEntries = dictionary::null
    ) const;

    //- uniform/<stateName> of the start time (empty for a new run)
    const dictionary& startState() const { return startState_; }

    //- A continued run: the filtrate velocity and the last analysis of the
    //  start state (one of an older version without the analysis: the cake
    //  is analysed again at the first step, as the log says)
    void continueFiltration(scalar& velocity, scalar& analysisTime, cakeState& cake) const;
};

} // End namespace Foam

#endif
