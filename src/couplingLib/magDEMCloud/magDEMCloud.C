#include "magDEMCloud.H"
#include "flowModel.H"
#include "readMagDEMSettings.H"
#include "readVtkOutput.H"
#include "resolvedSettings.H"
#include "revision.H"
#include "caseTable.H"
#include "magDEMAdapter.H"
#include "Time.H"
#include "Switch.H"

#include "magDEM/io/EngineState.hpp"
#include "magDEM/io/ParticleState.hpp"
#include "magDEM/scene/ForceAudit.hpp"

#include <sstream>

namespace Foam
{
    defineTypeNameAndDebug(magDEMCloud, 0);
}


Foam::fileName Foam::magDEMCloud::stateFile(const Time& runTime, const word& timeName)
{
    return runTime.path()/timeName/"uniform"/"magDEM"/"particles.dat";
}


Foam::fileName Foam::magDEMCloud::engineStateFile(const Time& runTime, const word& timeName)
{
    return stateFile(runTime, timeName).path()/"engineState.dat";
}


void Foam::magDEMCloud::continueFrom(const fileName& engineState)
{
    if (isFile(engineState))
    {
        magDEMAdapter::guarded("reading the engine state", [&]
        {
            simulation_->setState(magDEM::readEngineState(engineState));
        });
        Info<< "magDEM: continuing exactly from " << engineState << " (step "
            << simulation_->stepCount() << ", t = " << simulation_->time() << " s)" << endl;
        return;
    }
    Info<< "magDEM: " << engineState << " is missing (a state written by an older version):"
        << " the run continues from the particles without their contact history, integrator"
        << " history and step count; it is not the uninterrupted run" << endl;
    simulation_->setTime(mesh_.time().value()); // the DEM clock goes on
}


Foam::magDEMCloud::magDEMCloud
(
    const fvMesh& mesh,
    const dictionary& dict,
    const flowModel& flow
)
:
    regIOobject
    (
        IOobject("magDEMCloud", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE)
    ),
    mesh_(mesh),
    filtrateVelocity_(flow.filtrateVelocity())
{
    if (Pstream::master())
    {
        writer_ = std::make_unique<magDEM::VtkSeriesWriter>
        (
            mesh.time().globalPath()/"VTK", "particles",
            magDEMInput::readVtkOutputSettings(dict, mesh.time())
        );
    }
    magDEM::SceneSettings settings = magDEMInput::readSceneSettings(dict, mesh);
    settings.auditLiquidSpeed = flow.characteristicSpeed();

    const fileName restart(stateFile(mesh.time(), mesh.time().timeName()));
    magDEM::Particles particles;
    const bool continuing = isFile(restart);
    if (continuing)
    {
        Info<< "magDEM: continuing from " << restart << endl;
        magDEMAdapter::guarded("reading the particle state", [&]
        {
            particles = magDEM::readParticleState(restart, settings.solidDensity);
        });
        if (writer_) writer_->resume(mesh.time().value());
    }
    else
    {
        particles = magDEMInput::readInitialParticles(dict, settings, mesh.time().globalPath());
    }
    // particles/frozen: every particle held fixed (a prescribed bed)
    if (dict.subOrEmptyDict("particles").getOrDefault<Switch>("frozen", false))
    {
        for (magDEM::Index i = 0; i < particles.size(); ++i)
        {
            particles.frozen[i] = 1;
            particles.velocity[i].setZero();
        }
    }

    settings.auditCakePressure = flow.cakePressure(particles.size(), particles.meanDiameter());
    magDEMInput::resolveAutomaticForceModels(settings, particles);
    magDEMAdapter::guarded("building the scene", [&]
    {
        simulation_ = std::make_unique<magDEM::Simulation>(settings, std::move(particles));
    });

    if (continuing) continueFrom(engineStateFile(mesh.time(), mesh.time().timeName()));
    magDEMAdapter::guarded("resolving the settings", [&] { recordSettings(dict, flow); });
    voxels_ = std::make_unique<meshVoxels>(mesh, simulation_->domain());

    const auto& sim = *simulation_;

    audit_ = magDEMAdapter::guarded("auditing the forces", [&]
    {
        return magDEM::auditForces
        (
            sim.settings(), sim.particles().meanDiameter(), sim.particles().size()
        );
    });
    std::ostringstream audit;
    audit_.print(audit);
    using magDEMAdapter::toVector;
    Info<< "magDEM: " << sim.particles().size() << " particles in box "
        << toVector(sim.domain().lo) << " - " << toVector(sim.domain().hi)
        << " m (periodic x " << sim.domain().periodicX << ", y "
        << sim.domain().periodicY << ")" << nl
        << "magDEM: integrator " << sim.settings().integration.integrator
        << ", time step " << sim.timeStep() << " s, contact force scale "
        << sim.settings().contact.forceScale << " N" << nl
        << audit.str().c_str() << endl;
}


void Foam::magDEMCloud::recordSettings(const dictionary& dict, const flowModel& flow) const
{
    const dictionary settings(magDEMInput::resolvedSettings(dict, *simulation_, flow));
    const word revision(magFiltFoamRevision());
    Info<< "magDEM settings (resolved, defaults included), revision " << revision << ":" << nl
        << magDEMInput::settingsText(settings).c_str() << endl;
    caseTable::setProvenance(revision, magDEMInput::oneLine(settings));
}


void Foam::magDEMCloud::evolve(scalar deltaT)
{
    magDEMAdapter::guarded("advancing the particles", [&] { simulation_->advance(deltaT); });
}


void Foam::magDEMCloud::writeParticles()
{
    const fileName state(stateFile(mesh_.time(), mesh_.time().timeName()));
    mkDir(state.path());
    magDEMAdapter::guarded("writing the particles", [&]
    {
        if (writer_)
        {
            writer_->write(*simulation_, mesh_.time().value());
        }
        magDEM::writeParticleState(state, simulation_->particles());
        magDEM::writeEngineState
        (
            engineStateFile(mesh_.time(), mesh_.time().timeName()), simulation_->state()
        );
    });
}


void Foam::magDEMCloud::report() const
{
    const auto& sim = *simulation_;
    Info<< "magDEM: t = " << sim.time() << " s, steps " << sim.stepCount()
        << ", pairs " << sim.neighbourList().pairCount()
        << ", rebuilds " << sim.neighbourList().rebuildCount() << nl;
    if (magDEM::isOverdamped(sim.settings().integration.integrator))
    {
        Info<< "magDEM: last step " << sim.timeStep() << " s, steps taken again shorter "
            << sim.rejectedSteps() << ", solver iterations per step "
            << double(sim.solverIterations())/max(sim.stepCount(), 1L) << nl;
    }
    Info<< "magDEM: largest overlap so far " << sim.largestOverlapRatio()
        << " allowed overlaps ("
        << 100*sim.largestOverlapRatio()*sim.settings().contact.allowedOverlapFraction
        << " % of d for equal beads)" << endl;
}


void Foam::magDEMCloud::setLiquidVelocity(const vector& u)
{
    simulation_->setLiquidVelocity(magDEMAdapter::toVec3(u));
    liquidSpeed_ = mag(u);
}


Foam::vector Foam::magDEMCloud::dragOnParticle(label i) const
{
    const magDEM::LinearDrag& drag = simulation_->drag();
    if (!drag.active())
    {
        return Zero;
    }
    return magDEMAdapter::toVector
    (
        drag.coefficient[i]*(drag.liquidVelocity[i] - simulation_->particles().velocity[i])
    );
}


Foam::vector Foam::magDEMCloud::dragOnParticles() const
{
    vector sum = Zero;
    for (label i = 0; i < simulation_->particles().size(); ++i)
    {
        sum += dragOnParticle(i);
    }
    return sum;
}
