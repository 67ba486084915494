#include "magDEMCloud.H"
#include "flowModel.H"
#include "readMagDEMSettings.H"
#include "readVtkOutput.H"
#include "resolvedSettings.H"
#include "revision.H"
#include "caseTable.H"
#include "magDEMAdapter.H"
#include "meshSlabs.H"
#include "particleExchange.H"
#include "PstreamCommunicator.H"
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


namespace
{

std::vector<magDEM::Vec3> toVec3s(const Foam::List<Foam::vector>& values)
{
    std::vector<magDEM::Vec3> v(values.size());
    forAll(values, i)
    {
        v[i] = Foam::magDEMAdapter::toVec3(values[i]);
    }
    return v;
}


void assign(const std::vector<magDEM::Vec3>& v, Foam::List<Foam::vector>& values)
{
    forAll(values, i)
    {
        values[i] = Foam::magDEMAdapter::toVector(v[i]);
    }
}


// A parallel restart: the beads of all processors' states, each once (a
// decomposed run's, each processor its own, or a serial state copied to
// every processor). Each processor keeps its own file's beads when they are
// all in its slab and no bead is in two files; otherwise the merged beads
// are split by the slabs and historyLoss says why (beads migrate at list
// builds only: one may lie beyond its slab at a write time)
magDEM::Particles splitRestart
(
    const magDEM::Particles& read,
    const magDEM::DomainDecomposition& slabs,
    const magDEM::Domain& domain,
    std::string& historyLoss
)
{
    using namespace Foam;
    magDEM::Particles whole = allGatherParticles(read);
    const label readTotal = returnReduce(label(read.size()), sumOp<label>());
    label strangers = 0;
    for (magDEM::Index i = 0; i < read.size(); ++i)
    {
        strangers += slabs.ownerOf(domain.wrap(read.position[i]).x()) != Pstream::myProcNo();
    }
    reduce(strangers, sumOp<label>());
    if (readTotal == whole.size() && strangers == 0)
    {
        return read;  // each processor its own beads, as written
    }
    historyLoss = readTotal != whole.size()
      ? "the particle state of the start time is not the processors' own (a state"
        " decomposed afresh, e.g. a serial one that decomposePar copied to every processor)"
      : Foam::name(strangers) + " beads of the processors' states lie outside their"
        " processor's slab (they would migrate at the next list build)";
    for (magDEM::Vec3& x : whole.position)
    {
        x = domain.wrap(x);
    }
    return magDEM::ownedBy(whole, slabs, Pstream::myProcNo());
}

} // End anonymous namespace


Foam::fileName Foam::magDEMCloud::stateFile(const Time& runTime, const word& timeName)
{
    return runTime.path()/timeName/"uniform"/"magDEM"/"particles.dat";
}


Foam::fileName Foam::magDEMCloud::engineStateFile(const Time& runTime, const word& timeName)
{
    return stateFile(runTime, timeName).path()/"engineState.dat";
}


void Foam::magDEMCloud::continueFrom
(
    const fileName& engineState,
    const std::string& historyLoss
)
{
    if (!historyLoss.empty())
    {
        Info<< "magDEM: " << historyLoss.c_str() << ": the beads are split among the"
            << " processors by their slabs, and the run continues from them without their"
            << " contact history, integrator history and step count; it is not the"
            << " uninterrupted run" << endl;
        simulation_->setTime(mesh_.time().value());
        return;
    }
    if (returnReduce(isFile(engineState), andOp<bool>()))
    {
        magDEMAdapter::guarded("reading the engine state", [&]
        {
            simulation_->setState(magDEM::readEngineState(engineState));
        });
        Info<< "magDEM: continuing exactly from " << engineState << " (step "
            << simulation_->stepCount() << ", t = " << simulation_->time() << " s)" << endl;
        return;
    }
    Info<< "magDEM: " << engineState << " is missing (a state written by an older version,"
        << " or merged from a parallel run's processors by reconstructParticles):"
        << " the run continues from the particles without their contact history, integrator"
        << " history and step count; it is not the uninterrupted run" << endl;
    simulation_->setTime(mesh_.time().value()); // the DEM clock goes on
}


magDEM::Particles Foam::magDEMCloud::startParticles
(
    const dictionary& dict,
    const magDEM::SceneSettings& settings,
    std::string& historyLoss
) const
{
    const fileName restart(stateFile(mesh_.time(), mesh_.time().timeName()));
    const bool continuing = returnReduce(isFile(restart), orOp<bool>());
    if (continuing && !isFile(restart))
    {
        FatalErrorInFunction
            << "The particle state " << restart << " is missing on this processor, but"
            << " other processors have theirs at time " << mesh_.time().timeName()
            << exit(FatalError);
    }
    magDEM::Particles read;
    if (continuing)
    {
        Info<< "magDEM: continuing from " << restart << endl;
        read = magDEMAdapter::guarded("reading the particle state", [&]
        {
            return magDEM::readParticleState(restart, settings.solidDensity);
        });
    }
    else
    {
        read = magDEMInput::readInitialParticles(dict, settings, mesh_.time().globalPath());
    }
    historyLoss.clear();
    if (!Pstream::parRun())
    {
        return read;
    }
    if (!continuing)
    {
        // the same initial beads on every processor (the same seed)
        return magDEM::ownedBy(read, slabs_, Pstream::myProcNo());
    }
    return splitRestart(read, slabs_, settings.domain, historyLoss);
}


void Foam::magDEMCloud::printImbalance() const
{
    const label owned = ownedCount();
    const scalar mean = scalar(totalCount())/Pstream::nProcs();
    const label largest = returnReduce(owned, maxOp<label>());
    Info<< "magDEM: owned particles per processor: largest " << largest << ", mean " << mean
        << ", imbalance (largest/mean) " << largest/max(mean, SMALL) << endl;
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
    communicator_
    (
        Pstream::parRun()
      ? std::shared_ptr<magDEM::Communicator>(std::make_shared<PstreamCommunicator>())
      : std::make_shared<magDEM::SerialCommunicator>()
    ),
    slabs_(meshSlabs(mesh)),
    filtrateVelocity_(flow.filtrateVelocity())
{
    const magDEM::VtkOutputSettings vtk = magDEMInput::readVtkOutputSettings(dict, mesh.time());
    if (vtk.contactNetwork && Pstream::parRun())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'vtkOutput/contactNetwork on' of dictionary " << dict.name()
            << " is not available in a parallel run (the contacts are the processors'"
            << " own; doc/theory/parallel.md, \"Output and restart\"): set it off, or run"
            << " serially" << exit(FatalIOError);
    }
    if (Pstream::master())
    {
        writer_ = std::make_unique<magDEM::VtkSeriesWriter>
        (
            mesh.time().globalPath()/"VTK", "particles", vtk
        );
    }
    magDEM::SceneSettings settings = magDEMInput::readSceneSettings(dict, mesh);
    settings.auditLiquidSpeed = flow.characteristicSpeed();

    const bool continuing = isFile(stateFile(mesh.time(), mesh.time().timeName()));
    std::string historyLoss;
    magDEM::Particles particles = startParticles(dict, settings, historyLoss);
    if (continuing && writer_) writer_->resume(mesh.time().value());
    // particles/frozen: every particle held fixed (a prescribed bed)
    if (dict.subOrEmptyDict("particles").getOrDefault<Switch>("frozen", false))
    {
        for (magDEM::Index i = 0; i < particles.size(); ++i)
        {
            particles.frozen[i] = 1;
            particles.velocity[i].setZero();
        }
    }

    // the whole scene's count and mean diameter
    const label total = returnReduce(label(particles.size()), sumOp<label>());
    const scalar diameterSum = returnReduce
    (
        particles.meanDiameter()*particles.size(), sumOp<scalar>()
    );
    const scalar meanDiameter = total > 0 ? diameterSum/total : 0;
    settings.auditCakePressure = flow.cakePressure(total, meanDiameter);
    magDEMAdapter::guarded("building the scene", [&]
    {
        simulation_ = Pstream::parRun()
          ? std::make_unique<magDEM::Simulation>
            (
                settings, std::move(particles), communicator_, slabs_
            )
          : std::make_unique<magDEM::Simulation>(settings, std::move(particles));
    });

    if (continuing)
    {
        continueFrom(engineStateFile(mesh.time(), mesh.time().timeName()), historyLoss);
    }
    magDEMAdapter::guarded("resolving the settings", [&] { recordSettings(dict, flow); });
    voxels_ = std::make_unique<meshVoxels>(mesh, simulation_->domain());

    const auto& sim = *simulation_;

    audit_ = magDEMAdapter::guarded("auditing the forces", [&]
    {
        return magDEM::auditForces
        (
            sim.settings(), meanDiameter, total
        );
    });
    std::ostringstream audit;
    audit_.print(audit);
    using magDEMAdapter::toVector;
    Info<< "magDEM: " << total << " particles in box "
        << toVector(sim.domain().lo) << " - " << toVector(sim.domain().hi)
        << " m (periodic x " << sim.domain().periodicX << ", y "
        << sim.domain().periodicY << ")" << nl
        << "magDEM: integrator " << sim.settings().integration.integrator
        << ", time step " << sim.timeStep() << " s, contact force scale "
        << sim.settings().contact.forceScale << " N" << nl
        << audit.str().c_str() << endl;
    if (Pstream::parRun())
    {
        Info<< "magDEM: distributed over " << Pstream::nProcs() << " processors, slabs along"
            << " x from the mesh's (doc/theory/parallel.md), bounds "
            << scalarList(slabs_.bounds.begin(), slabs_.bounds.end()) << " m" << endl;
        printImbalance();
    }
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
        if (distributed())
        {
            // the whole scene, gathered, in one file per time
            const magDEM::Particles& whole = wholeParticles();
            if (writer_)
            {
                writer_->write
                (
                    whole, simulation_->domain(), simulation_->settings().rotation,
                    mesh_.time().value()
                );
            }
        }
        else if (writer_)
        {
            writer_->write(*simulation_, mesh_.time().value());
        }
        if (distributed())
        {
            magDEM::writeParticleState(state, firstParticles(simulation_->particles(), ownedCount()));
        }
        else
        {
            magDEM::writeParticleState(state, simulation_->particles());
        }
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
    if (Pstream::parRun())
    {
        printImbalance();
    }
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
    for (label i = 0; i < ownedCount(); ++i)
    {
        sum += dragOnParticle(i);
    }
    if (distributed())
    {
        reduce(sum, sumOp<vector>());
    }
    return sum;
}


bool Foam::magDEMCloud::distributed() const
{
    return simulation_->distributed();
}


Foam::label Foam::magDEMCloud::ownedCount() const
{
    return simulation_->ownedCount();
}


Foam::label Foam::magDEMCloud::totalCount() const
{
    return distributed() ? returnReduce(ownedCount(), sumOp<label>()) : ownedCount();
}


const magDEM::Particles& Foam::magDEMCloud::wholeParticles() const
{
    if (!distributed())
    {
        return simulation_->particles();
    }
    if (wholeStep_ != simulation_->stepCount())
    {
        whole_ = allGatherParticles(firstParticles(simulation_->particles(), ownedCount()));
        wholeStep_ = simulation_->stepCount();
    }
    return whole_;
}


void Foam::magDEMCloud::copyToGhosts(List<scalar>& values) const
{
    if (!distributed()) return;
    std::vector<double> v(values.begin(), values.end());
    simulation_->copyToGhosts(v);
    std::copy(v.begin(), v.end(), values.begin());
}


void Foam::magDEMCloud::copyToGhosts(List<vector>& values) const
{
    if (!distributed()) return;
    std::vector<magDEM::Vec3> v(toVec3s(values));
    simulation_->copyToGhosts(v);
    assign(v, values);
}


void Foam::magDEMCloud::sumOverCopies(List<scalar>& values) const
{
    if (!distributed()) return;
    std::vector<double> v(values.begin(), values.end());
    simulation_->addGhostsToOwners(v);
    simulation_->copyToGhosts(v);
    std::copy(v.begin(), v.end(), values.begin());
}


void Foam::magDEMCloud::sumOverCopies(List<vector>& values) const
{
    if (!distributed()) return;
    std::vector<magDEM::Vec3> v(toVec3s(values));
    simulation_->addGhostsToOwners(v);
    simulation_->copyToGhosts(v);
    assign(v, values);
}
