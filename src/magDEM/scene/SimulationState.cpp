// magDEM: the state of a Simulation for an exact restart; see SimulationState.hpp.
#include "magDEM/scene/Simulation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace magDEM {

Simulation::State Simulation::state() const
{
    State s;
    s.time = time_;
    s.steps = steps_;
    s.timeStep = timeStep_;
    s.proposedStep = proposedStep_;
    s.rejectedSteps = rejectedSteps_;
    s.solverIterations = solverIterations_;
    s.largestOverlapRatio = largestOverlapRatio_;
    s.surfaceHeight = settings_.domain.hi.z();
    s.surfaceVelocity = walls_.surfaceVelocity();
    s.listSurfaceHeight = neighbours_->buildDomain().hi.z();
    s.listBuilds = neighbours_->rebuildCount();
    s.id = particles_.id;
    s.force = particles_.force;
    s.torque = particles_.torque;
    s.wallSpring = walls_.springs();
    s.listPosition = neighbours_->buildPositions(); // built in the current order
    s.liquidVelocity = drag_.liquidVelocity;
    s.dragCoefficient = drag_.coefficient;
    s.pairSprings = neighbours_->springs();
    if (integrator_) s.integrator = integrator_->history();
    return s;
}

void Simulation::checkStateFits(const State& s) const
{
    const std::size_t n = particles_.id.size();
    const bool sized = s.id.size() == n && s.force.size() == n && s.torque.size() == n
                       && s.wallSpring.size() == n && s.listPosition.size() == n
                       && s.liquidVelocity.size() == n
                       && s.dragCoefficient.size() == drag_.coefficient.size();
    std::vector<ParticleId> mine = particles_.id, theirs = s.id;
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    if (!sized || mine != theirs)
        throw std::invalid_argument("magDEM: the engine state is not one of these "
                                    + std::to_string(n) + " particles (ids or sizes differ)");
}

void Simulation::setState(const State& s)
{
    checkStateFits(s);
    std::unordered_map<ParticleId, Index> indexOf;
    for (Index i = 0; i < particles_.size(); ++i) indexOf.emplace(particles_.id[i], i);
    std::vector<Index> order(s.id.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = indexOf.at(s.id[k]);
    permuteStorage(order); // the state's storage order: the pair sums' order

    particles_.force = s.force;
    particles_.torque = s.torque;
    walls_.springs() = s.wallSpring;
    drag_.liquidVelocity = s.liquidVelocity;
    drag_.coefficient = s.dragCoefficient;
    time_ = s.time;
    steps_ = s.steps;
    timeStep_ = s.timeStep;
    proposedStep_ = s.proposedStep;
    rejectedSteps_ = s.rejectedSteps;
    solverIterations_ = s.solverIterations;
    largestOverlapRatio_ = s.largestOverlapRatio;
    settings_.domain.hi.z() = s.surfaceHeight;
    walls_.setSurfaceVelocity(s.surfaceVelocity);

    // the list of the last build, not one at the current positions: the
    // same pairs in the same order and the same next rebuild
    Particles atBuild = particles_;
    atBuild.position = s.listPosition;
    Domain listDomain = settings_.domain;
    listDomain.hi.z() = s.listSurfaceHeight;
    neighbours_->restore(atBuild, listDomain, s.listBuilds, s.pairSprings);
    walls_.forgetCandidates(); // collected again at the next evaluation
    if (integrator_) integrator_->setHistory(s.integrator);
}

} // namespace magDEM
