/*---------------------------------------------------------------------------*\
Class
    Foam::magDEMCloud

Description
    The DEM side of magFiltFoam: builds the magDEM scene from
    constant/magDEMProperties and the mesh, prints the force audit, advances
    the particles over each solver time step in DEM substeps, and writes
    them at every write time: for ParaView as VTK/particles.vtp.series (and
    with vtkOutput/contactNetwork the contacts, VTK/particlesContacts.vtp.series;
    readVtkOutput.H) and,
    for restarts and post-processing, as <time>/uniform/magDEM/particles.dat
    with the rest of the DEM's state in engineState.dat beside it (contact
    and integrator history, clock, step count, neighbour list;
    magDEM/scene/SimulationState.hpp). A run that starts from a time with
    these files continues from them exactly: it is the uninterrupted run to
    the last bit. A time with particles.dat alone (an older version's)
    continues without the history, as the log says.

    The cloud is registered on the mesh as "magDEMCloud", so that function
    objects find the particles during the run.

    In a parallel run the DEM is distributed like the mesh
    (doc/theory/parallel.md): processor r owns the beads whose centre lies
    in the x-extent of its cells (meshSlabs.H) and sees those of its
    neighbours within one list radius as ghosts; particles() holds the
    owned beads, [0, ownedCount()), then the ghosts. Each processor writes
    its owned beads in processor<r>/<time>/uniform/magDEM; a run starts
    from the beads of every processor's state (or of a serial state that
    decomposePar copied to each), merged, each processor keeping its own.

    Errors of the DEM (bad settings, an unstable trajectory) stop the run
    with a FatalError carrying the diagnosis; time directories already
    written are kept.

SourceFiles
    magDEMCloud.C

\*---------------------------------------------------------------------------*/

#ifndef magDEMCloud_H
#define magDEMCloud_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "regIOobject.H"
#include "cakeState.H"

#include "magDEM/parallel/Communicator.hpp"
#include "magDEM/parallel/DomainDecomposition.hpp"
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/Simulation.hpp"
#include "magDEMVtk/VtkSeriesWriter.hpp"

#include <memory>
#include <string>

namespace Foam
{

class flowModel;

class magDEMCloud
:
    public regIOobject
{
    const fvMesh& mesh_;
    std::shared_ptr<magDEM::Communicator> communicator_;
    magDEM::DomainDecomposition slabs_;   // of the mesh's processors
    std::unique_ptr<magDEM::Simulation> simulation_;
    //- The whole scene gathered (distributed runs), and the DEM step it is of
    mutable magDEM::Particles whole_;
    mutable long wholeStep_ = -1;
    //- The VTK series of the whole case, written by the master processor
    //  (doc/theory/parallel.md, "Output and restart")
    std::unique_ptr<magDEM::VtkSeriesWriter> writer_;
    std::unique_ptr<meshVoxels> voxels_;
    magDEM::ForceAudit audit_;    // of the scene at the start, printed then
    scalar liquidSpeed_ = 0;
    scalar filtrateVelocity_ = 0;

    //- The beads this processor starts with: the owned ones of the start
    //  time's state, or of the initial particles; historyLoss, empty when
    //  the engine state written beside the state belongs to them, says
    //  why it does not otherwise
    magDEM::Particles startParticles
    (
        const dictionary& dict,
        const magDEM::SceneSettings& settings,
        std::string& historyLoss
    ) const;

    //- A continued run: the engine state of the start time, or without
    //  one (an older version's, or historyLoss not empty) the particles
    //  alone at the start time
    void continueFrom(const fileName& engineState, const std::string& historyLoss);

    //- Owned beads per processor, largest / mean, to the log
    void printImbalance() const;

    //- The resolved settings of the run to the log and to every table
    //  (caseTable provenance)
    void recordSettings(const dictionary& dict, const flowModel& flow) const;

public:

    TypeName("magDEMCloud");

    //- Build the scene; the flow model's characteristic speed weighs the
    //  drag in the force audit, its cake pressure the cake load
    magDEMCloud(const fvMesh& mesh, const dictionary& dict, const flowModel& flow);

    //- Path of the particle state of a time directory
    static fileName stateFile(const Time& runTime, const word& timeName);

    //- Path of the engine state beside it
    static fileName engineStateFile(const Time& runTime, const word& timeName);

    //- Advance the particles over deltaT in substeps of the DEM time step
    void evolve(scalar deltaT);

    //- Uniform liquid velocity felt by every particle [m/s]
    void setLiquidVelocity(const vector& u);

    //- Write the particles (VTK series and state) for the current time
    void writeParticles();

    //- The registry entry writes nothing itself
    bool writeData(Ostream&) const override { return true; }

    //- Report of the step: particles, substeps, neighbour pairs
    void report() const;

    //- The force audit of the scene at the start
    const magDEM::ForceAudit& audit() const { return audit_; }

    //- The mesh as the voxel grid of the cake analysis
    const meshVoxels& voxels() const { return *voxels_; }

    //- Magnitude of the liquid velocity last set [m/s]
    scalar liquidSpeed() const { return liquidSpeed_; }

    //- The drag magDEM applies to particle i, beta_i (u_i - v_i) [N]
    //  (zero without the drag model)
    vector dragOnParticle(label i) const;

    //- Its sum over the owned particles of all processors [N]: at rest,
    //  the load they pass on
    vector dragOnParticles() const;

    //- Is the DEM split over the processors?
    bool distributed() const;

    //- The beads this processor owns: particles() [0, ownedCount())
    label ownedCount() const;

    //- The beads of all processors
    label totalCount() const;

    //- The whole scene, ordered by id in a distributed run (gathered on
    //  every processor once per DEM step it is asked for: at the
    //  analysis cadence only), the particles themselves in a serial one
    const magDEM::Particles& wholeParticles() const;

    //- Per-particle values (one per particles() entry): the ghosts'
    //  entries set to their owners' values (nothing in a serial run)
    void copyToGhosts(List<scalar>& values) const;
    void copyToGhosts(List<vector>& values) const;

    //- Per-particle values, each processor's part of a sum over cells:
    //  every copy of a bead (its owner's and the ghosts) the sum of all
    //  copies' parts (nothing in a serial run)
    void sumOverCopies(List<scalar>& values) const;
    void sumOverCopies(List<vector>& values) const;
    //- Superficial filtrate velocity through the medium [m/s], the
    //  reference speed of the deposit (doc/theory/cakeAnalysis.md (C21))
    void setFiltrateVelocity(scalar v) { filtrateVelocity_ = v; }
    scalar filtrateVelocity() const { return filtrateVelocity_; }

    magDEM::Simulation& simulation() { return *simulation_; }
    const magDEM::Simulation& simulation() const { return *simulation_; }
};

} // End namespace Foam

#endif
