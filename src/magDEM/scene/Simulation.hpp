// magDEM: a scene in motion. Owns the particles, the neighbour list with the
// contact history, the integrator, the walls and the active force laws;
// advances the trajectory step by step and stops with a diagnosis
// (StabilityMonitor.hpp) when it goes unstable.
//
// Distributed (doc/theory/parallel.md): constructed with a Communicator of
// several processors and a DomainDecomposition, a Simulation holds the
// beads its slab owns, then the ghosts: copies of the neighbouring slabs'
// beads within one list radius of its faces, whose state follows their
// owners every step. Beads that left the slab migrate, with their whole
// state, at every neighbour-list build. particles() holds both, the owned
// ones first; every per-particle input and output is in that order.
#pragma once

#include "magDEM/core/Particles.hpp"
#include "magDEM/forces/Contact.hpp"
#include "magDEM/forces/PairLawRegistry.hpp"
#include "magDEM/integrators/Integrator.hpp"
#include "magDEM/integrators/OverdampedSolver.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"
#include "magDEM/parallel/Communicator.hpp"
#include "magDEM/parallel/DomainDecomposition.hpp"
#include "magDEM/scene/PairForceDriver.hpp"
#include "magDEM/scene/SceneSettings.hpp"
#include "magDEM/scene/SimulationState.hpp"
#include "magDEM/scene/StabilityMonitor.hpp"
#include "magDEM/scene/Walls.hpp"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace magDEM {

struct UniformPair; // PairKernel.hpp

class Simulation {
public:
    Simulation(const SceneSettings& settings, Particles particles);
    // A scene over the processors of `communicator`: every processor
    // constructs it with the same settings and decomposition and the beads
    // it owns (ownedBy). One processor: the serial scene.
    Simulation(const SceneSettings& settings, Particles owned,
               std::shared_ptr<Communicator> communicator, DomainDecomposition slabs);
    // The same continued from this processor's state() of an earlier run
    // (its beads as it wrote them): beads that had left the slab since its
    // last list build stay this processor's until the next, as in the
    // uninterrupted run, which this one then equals to the last bit.
    Simulation(const SceneSettings& settings, Particles owned, std::shared_ptr<Communicator> communicator,
               DomainDecomposition slabs, const SimulationState& continued);
    ~Simulation();

    bool distributed() const { return halo_ != nullptr; }
    Index ownedCount() const { return owned_; } // particles() [0, ownedCount()); ghosts after
    Communicator& communicator() const { return *communicator_; }
    long migrations() const { return migrations_; } // beads this processor passed on so far
    // Per-particle values (one per particles() entry): the ghosts' entries
    // set to their owners' values; the owned entries increased by the
    // values their ghost copies hold on the other processors.
    void copyToGhosts(std::vector<double>& values) const;
    void copyToGhosts(std::vector<Vec3>& values) const;
    void addGhostsToOwners(std::vector<double>& values) const;
    void addGhostsToOwners(std::vector<Vec3>& values) const;

    // One step of timeStep() (overdampedImplicit: one accepted step of at
    // most the length its step control proposes, O5).
    void step();
    // Advance by `duration` in n equal steps, the fewest no longer than
    // stepBound(); time() then ends on the start plus `duration`.
    void advance(double duration);

    // Liquid velocity felt by particle i through the drag (default: at rest).
    void setLiquidVelocity(const Vec3& uniform);
    void setLiquidVelocity(const std::vector<Vec3>& perParticle);
    // Drag coefficients beta_i [kg/s] (default: Stokes, 3 pi eta d_i).
    void setDragCoefficients(const std::vector<double>& beta);
    // Put the liquid surface wall at height z [m], moving with the given
    // velocity [m/s] (negative: descending) during the following steps.
    void setLiquidSurface(double z, double velocity = 0.0);
    // Change the external field; magnetisation and moments follow.
    void setField(const MagneticField& field);
    // Set the clock (a run continued from a particle state alone starts at its time).
    void setTime(double t) { time_ = t; }

    // Everything but the particle state that determines the next steps
    // (distributed: of this processor's owned beads)
    // (SimulationState.hpp). setState continues from a state() of a
    // Simulation of the same settings and particles (in any order: they
    // are put back in the state's order); throws std::invalid_argument if
    // it does not fit them.
    using State = SimulationState;
    State state() const;
    void setState(const State& state);

    const Particles& particles() const { return particles_; }
    const SceneSettings& settings() const { return settings_; }
    const Domain& domain() const { return settings_.domain; }
    // The box of the neighbour list and the pair loop: the scene's box, or
    // distributed the slab with its ghosts (x not periodic there).
    Domain pairDomain() const;
    const NeighbourList& neighbourList() const { return *neighbours_; }
    double time() const { return time_; }
    long stepCount() const { return steps_; }
    double timeStep() const { return timeStep_; }   // the step in use (overdampedImplicit: the last) [s]
    double stepBound() const { return stepBound_; } // timeStep, or the automatic (T4) [s]
    // overdampedImplicit: steps taken again shorter (O5), and the solver's
    // iterations over every accepted step
    long rejectedSteps() const { return rejectedSteps_; }
    long solverIterations() const { return solverIterations_; }
    // Largest overlap / allowed overlap of any contact (pairs and the filter
    // medium) over every step so far.
    double largestOverlapRatio() const { return largestOverlapRatio_; }
    double massMagnetisation() const { return magnetisation_; } // M(B) [A m^2/kg]
    // magnetisation/dipoles induced: whether on, the moment vectors of the
    // last solve (per particle, A m^2) and its iterations and residual (I3).
    bool inducedDipoles() const { return settings_.inducedDipoles.moments == DipoleMoments::induced; }
    const std::vector<Vec3>& momentVectors() const { return momentVector_; }
    const InducedSolveReport& lastInducedSolve() const { return inducedSolve_; }
    double pairCutoff() const { return cutoffDistance_; }        // [m], largest pair
    const LinearDrag& drag() const { return drag_; }
    // Whether SceneSettings::threads > 1 is possible (magDEM built with OpenMP).
    static bool threadsSupported() { return PairForceDriver::threadsSupported(); }

    // Total force model by model on particle i at the current state
    // (diagnosis and audits; not used in the time loop). pairLaws: one per
    // row of the registry (PairLawRegistry.hpp), in its order.
    struct ForceBreakdown {
        Vec3 gravity, magneticGradient, drag;
        std::array<Vec3, pairLawCount> pairLaws;
        Vec3 contact, walls;
    };
    ForceBreakdown forceBreakdown(Index i) const;

private:
    Simulation(const SceneSettings& settings, Particles owned, std::shared_ptr<Communicator> communicator,
               DomainDecomposition slabs, const SimulationState* continued);
    void computeForces();
    void addPairForces(bool withContact); // the active pair laws, contact if withContact
    void wrapPositions();
    // After a step: the slow cadence (spatial sort and rebuild) every
    // slowInterval steps, else a rebuild when the list may miss a pair.
    void keepNeighboursCurrent();
    void refreshSlowCadence();
    void permuteStorage(const std::vector<Index>& order); // every per-particle array
    void checkStateFits(const State& state) const;
    void updateMagnetisation();
    void solveInducedMoments(); // (I1)-(I3) at the current positions
    void checkStability() const;
    void checkStabilityEverywhere() const; // distributed: every processor stops with the diagnosis
    void useTimeStep(double dt);
    bool rebuildNeeded() const; // by any processor
    void rebuildList();         // distributed: after migration
    void buildList();           // distributed: after the ghost exchange

    // Distributed (SimulationDistributed.cpp).
    struct Halo;
    void startDistribution(bool continuing); // checks the decomposition and the owned beads
    template <class Visit> void forEachParticleArray(IntegratorHistory& history, Visit&& visit);
    // Sends toSide[0] to the left neighbour and toSide[1] to the right;
    // returns what came from each (the same indices).
    std::array<std::vector<double>, 2> exchangeWithNeighbours(const std::array<std::vector<double>, 2>& toSide) const;
    void dropGhosts();
    void migrate();          // owned beads outside the slab to their new owners
    void exchangeGhosts();   // the ghosts of the owned beads at their positions
    void updateGhosts();     // the ghosts' positions, velocities and spins from their owners
    template <class T> void copyToGhostsOf(std::vector<T>& values) const;
    template <class T> void addGhostsToOwnersOf(std::vector<T>& values) const;
    // overdampedImplicit (OverdampedStep.cpp): one accepted step of at most
    // `longest`; returns its length.
    double overdampedStep(double longest);
    void computeExplicitForces();   // every force but contact, into Particles::force
    void collectContactNetwork();   // contacts and near pairs at the start of the step
    double stepControlRatio(double dt) const; // (O5): <= 1 accepts the trial displacements
    void acceptOverdampedStep(double dt);

    SceneSettings settings_;
    Particles particles_;
    std::shared_ptr<Communicator> communicator_;
    DomainDecomposition slabs_;
    std::unique_ptr<Halo> halo_;  // nullptr: serial
    Index owned_ = 0;
    long migrations_ = 0;
    bool continuing_ = false; // constructed to continue from a state: no migration before it is set
    std::vector<PairSpring> arrivedSprings_; // of migrated beads, set at the next build
    std::unique_ptr<NeighbourList> neighbours_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<MagnetisationLaw> magnetisationLaw_;

    // The pair laws acting across a gap: an instance of every row of the
    // registry (used when on in settings_.pairLaws).
    PairLawInstances pairLaws_;
    Contact contact_;
    Walls walls_;
    // Monodisperse scene: the contact constants of every pair and of the
    // walls, computed once (nullptr when diameters or masses differ).
    std::unique_ptr<UniformPair> uniformPair_;
    PairForceDriver pairForces_;

    LinearDrag drag_;
    std::vector<Vec3> externalForce_;   // gravity + magnetic gradient, per particle
    std::vector<double> moment_;        // dipole moment magnitude [A m^2]
    std::vector<Vec3> momentVector_;    // induced dipoles: the moments [A m^2]
    InducedSolveReport inducedSolve_;

    double magnetisation_ = 0.0;
    double cutoffFactor_ = 0.0;   // pair cut-off / (a_i + a_j)
    double cutoffDistance_ = 0.0;
    double timeStep_ = 0.0;
    double stepBound_ = 0.0;
    double time_ = 0.0;
    long steps_ = 0;
    double maxOverlapRatio_ = 0.0; // largest overlap / allowed overlap of the last evaluation
    double largestOverlapRatio_ = 0.0; // ... of every evaluation so far

    // overdampedImplicit
    struct NearPair {
        Index i, j;  // j = NetworkContact::wall: the filter medium (i.e. -1) or the surface (-2)
        Vec3 rij;    // x_i - x_j at the start, minimum image (walls: unused)
        double gap;  // surface gap at the start, m
    };
    bool overdamped_ = false;
    OverdampedSolver overdampedSolver_;
    std::vector<NetworkContact> network_;
    std::vector<NearPair> nearPairs_;
    std::vector<Vec3> rightHandSide_, displacement_;
    double proposedStep_ = 0.0;
    long rejectedSteps_ = 0;
    long solverIterations_ = 0;
};

} // namespace magDEM
