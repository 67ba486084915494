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
    // The owned beads (distributed: the ghosts follow them)
    const auto owned = [n = static_cast<std::size_t>(owned_)](auto values) {
        values.resize(std::min(values.size(), n));
        return values;
    };
    s.id = owned(particles_.id);
    s.force = owned(particles_.force);
    s.torque = owned(particles_.torque);
    s.wallSpring = owned(walls_.springs());
    s.listPosition = owned(neighbours_->buildPositions()); // built in the current order
    s.liquidVelocity = owned(drag_.liquidVelocity);
    s.dragCoefficient = owned(drag_.coefficient);
    s.pairSprings = neighbours_->springs();
    if (integrator_) {
        s.integrator = integrator_->history();
        for (auto& array : s.integrator.arrays) array = owned(std::move(array));
    }
    return s;
}

void Simulation::checkStateFits(const State& s) const
{
    const auto n = static_cast<std::size_t>(owned_);
    const bool sized = s.id.size() == n && s.force.size() == n && s.torque.size() == n
                       && s.wallSpring.size() == n && s.listPosition.size() == n
                       && s.liquidVelocity.size() == n
                       && s.dragCoefficient.size() == (drag_.active() ? n : 0);
    std::vector<ParticleId> mine(particles_.id.begin(), particles_.id.begin() + owned_), theirs = s.id;
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    if (!sized || mine != theirs)
        throw std::invalid_argument("magDEM: the engine state is not one of these "
                                    + std::to_string(n) + " particles (ids or sizes differ)");
}

void Simulation::setState(const State& s)
{
    checkStateFits(s);
    if (distributed()) dropGhosts();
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

    if (integrator_) integrator_->setHistory(s.integrator);

    // the list of the last build, not one at the current positions: the
    // same pairs in the same order and the same next rebuild (distributed:
    // with the ghosts of that build, sent from their owners' positions then)
    const std::vector<Vec3> current = particles_.position;
    particles_.position = s.listPosition;
    if (distributed()) exchangeGhosts();
    Domain listDomain = pairDomain();
    listDomain.hi.z() = s.listSurfaceHeight;
    neighbours_->restore(particles_, listDomain, s.listBuilds, s.pairSprings, owned_);
    std::copy(current.begin(), current.end(), particles_.position.begin());
    if (distributed()) updateGhosts();
    walls_.forgetCandidates(); // collected again at the next evaluation
}

} // namespace magDEM
