// magDEM: what a Simulation carries from one step to the next beyond the
// particle state (ParticleState.hpp: ids, positions, velocities, spins in
// storage order), so that a run continued from a written state is the
// uninterrupted run to the last bit (doc/userGuide/magDEMProperties.md,
// "Restart"). Simulation::state() gives it, Simulation::setState() takes it
// back; EngineState.hpp writes and reads it.
//
// Per particle (storage order, with the id as a check): the forces and
// torques of the last evaluation (the next step's first kick uses them; a
// new evaluation would advance the tangential springs once more), the
// spring at the filter medium, the position at the neighbour list's last
// build, and the drag set by the flow (liquid velocity, coefficient).
// Besides: the pair springs by ids, the integrator's multistep history,
// the clock, the step count (the phase of the slow cadence: spatial sort
// and rebuild every slowInterval steps), the step in use and the
// overdampedImplicit step control, the liquid surface, the box top at the
// list's last build and its build count. No random stream runs in a step.
#pragma once

#include "magDEM/core/Types.hpp"
#include "magDEM/integrators/Integrator.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"

#include <cstdint>
#include <vector>

namespace magDEM {

struct SimulationState {
    double time = 0.0;      // s
    long steps = 0;
    double timeStep = 0.0;  // the step in use (overdampedImplicit: the last), s
    double proposedStep = 0.0; // overdampedImplicit: the next step's proposal (O5), s
    long rejectedSteps = 0;
    long solverIterations = 0;
    double largestOverlapRatio = 0.0;
    double surfaceHeight = 0.0;   // the liquid surface (the box top), m
    double surfaceVelocity = 0.0; // m/s
    double listSurfaceHeight = 0.0; // the box top at the list's last build, m
    std::int64_t listBuilds = 0;

    std::vector<ParticleId> id;
    std::vector<Vec3> force, torque, wallSpring, listPosition, liquidVelocity;
    std::vector<double> dragCoefficient; // empty without the drag model

    std::vector<PairSpring> pairSprings;
    IntegratorHistory integrator;
};

} // namespace magDEM
