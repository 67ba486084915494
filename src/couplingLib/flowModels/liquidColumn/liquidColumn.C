#include "liquidColumn.H"
#include "magDEMCloud.H"
#include "IOdictionary.H"

Foam::liquidColumn::liquidColumn
(
    const fvMesh& mesh,
    const word& stateName,
    bool descending
)
:
    time_(mesh.time()),
    stateName_(stateName),
    descending_(descending),
    filterArea_(0),
    surfaceHeight_(mesh.bounds().max().z()),
    filtrateVolume_(0)
{
    const boundBox& bb = mesh.bounds();
    filterArea_ = (bb.max().x() - bb.min().x())*(bb.max().y() - bb.min().y());

    IOobject stateIO
    (
        stateName_, time_.timeName(), "uniform", time_,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        startState_ = IOdictionary(stateIO);
        surfaceHeight_ = startState_.get<scalar>("liquidSurface");
        filtrateVolume_ = startState_.get<scalar>("filtrateVolume");
        Info<< stateName_ << ": continuing with the liquid surface at " << surfaceHeight_
            << " m and filtrate volume " << filtrateVolume_ << " m^3" << endl;
    }
}


void Foam::liquidColumn::drain(magDEMCloud& cloud, scalar velocity, scalar deltaT)
{
    if (descending_)
    {
        cloud.simulation().setLiquidSurface(surfaceHeight_, -velocity);
        surfaceHeight_ -= velocity*deltaT;
    }
    filtrateVolume_ += velocity*filterArea_*deltaT;
}


bool Foam::liquidColumn::reachesWithin
(
    const cakeState& cake,
    scalar velocity,
    scalar time
) const
{
    // (C23b): the beads on the medium, the deposit and those still moving
    return descending_ && surfaceHeight_ - max(velocity, scalar(0))*time <= cake.bedTop;
}


void Foam::liquidColumn::continueFiltration
(
    scalar& velocity,
    scalar& analysisTime,
    cakeState& cake
) const
{
    if (startState_.empty()) return;
    velocity = startState_.getOrDefault<scalar>("filtrateVelocity", velocity);
    if (!readAnalysisState(startState_, analysisTime, cake))
    {
        Info<< stateName_ << ": the start state has no cake analysis (written by an older"
            << " version): the cake is analysed again at the first step, so the run is not"
            << " the uninterrupted one to the last bit" << endl;
    }
}


void Foam::liquidColumn::write
(
    scalar velocity,
    scalar analysisTime,
    const cakeState& cake,
    const dictionary& modelEntries
) const
{
    IOdictionary state
    (
        IOobject
        (
            stateName_, time_.timeName(), "uniform", time_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    state.add("liquidSurface", surfaceHeight_);
    state.add("filtrateVolume", filtrateVolume_);
    state.add("filtrateVelocity", velocity);
    addAnalysisState(state, analysisTime, cake);
    state.merge(modelEntries);
    state.regIOobject::write();
}
