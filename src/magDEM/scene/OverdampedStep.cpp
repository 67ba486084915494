// magDEM: the implicit step of overdamped beads (integrator overdampedImplicit).
//
// doc/theory/integrators.md (O1)-(O6). Each step: every force but contact
// explicit at the start (O1); the contact network linearised there
// (Contact::linearised) and the displacements solved from (O2)
// (OverdampedSolver); the trial accepted if no bead moved more than a
// quarter of the neighbour skin and no near gap changed by more than
// gapStepFraction allowed overlaps (O5), else taken again shorter; the
// tangential springs then advance by the relative tangential displacement
// (O4) and the velocities are the displacements over the step.
#include "magDEM/scene/PairKernel.hpp"
#include "magDEM/scene/Simulation.hpp"
#include "magDEM/scene/TimeStepBounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace magDEM {

namespace {
constexpr Index filterMediumGap = -1, liquidSurfaceGap = -2; // NearPair::j of the walls

double smallestDiameter(const Particles& p)
{
    return *std::min_element(p.diameter.begin(), p.diameter.end());
}

Vec3 tangentialPart(const Vec3& v, const Vec3& n) { return v - v.dot(n) * n; }
} // namespace

void Simulation::computeExplicitForces()
{
    std::copy(externalForce_.begin(), externalForce_.end(), particles_.force.begin());
    if (settings_.anyPairLawOn()) addPairForces(false);
}

void Simulation::collectContactNetwork()
{
    network_.clear();
    nearPairs_.clear();
    maxOverlapRatio_ = 0.0;
    const bool contact = settings_.models.contact;
    const double nearGap = 0.5 * neighbours_->skin();
    const Domain& box = settings_.domain;
    const Vec3 L = box.length();
    const double inf = std::numeric_limits<double>::infinity();
    const double halfLx = box.periodicX ? 0.5 * L.x() : inf, halfLy = box.periodicY ? 0.5 * L.y() : inf;
    const UniformPair* uniform = uniformPair_.get();
    const auto& p = particles_;
    const auto& offsets = neighbours_->offsets();
    const auto& neighbours = neighbours_->neighbours();
    auto& history = neighbours_->history();
    for (Index i = 0; i < p.size(); ++i) {
        const double ai = 0.5 * p.diameter[i];
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const Vec3 d = p.position[i] - p.position[j];
            const Vec3 rij(periodicImage(d.x(), L.x(), halfLx), periodicImage(d.y(), L.y(), halfLy), d.z());
            const double aj = 0.5 * p.diameter[j];
            const double r = rij.norm();
            const double gap = r - (ai + aj);
            if (gap < nearGap) nearPairs_.push_back({i, j, rij, gap});
            if (!contact) continue;
            if (gap >= 0.0) {
                if (springSet(history[k])) history[k].setZero(); // contact opened
                continue;
            }
            const Vec3 n = rij / r;
            const auto c = uniform ? uniform->contact
                                   : contact_.coefficients(ai, aj, p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]));
            Vec3 xi = history[k];
            const Contact::Linearised l = contact_.linearised(c, n, -gap, xi, true);
            particles_.force[i] += l.force;
            particles_.force[j] -= l.force;
            network_.push_back({i, j, n, l.normalStiffness, l.normalDamping, l.tangentialStiffness,
                                l.tangentialDamping, Vec3::Zero(), xi, &history[k], -gap});
            maxOverlapRatio_ = std::max(maxOverlapRatio_, -gap / contact_.allowedOverlap(ai, aj));
        }
    }
    const bool filter = settings_.walls.filterMedium, surface = settings_.walls.liquidSurface;
    for (Index i = 0; i < p.size(); ++i) {
        const double a = 0.5 * p.diameter[i];
        const double z = p.position[i].z();
        if (filter) {
            const double gap = z - box.lo.z() - a;
            if (gap < nearGap) nearPairs_.push_back({i, filterMediumGap, Vec3::Zero(), gap});
            if (contact && gap < 0.0) {
                const auto c = uniform ? uniform->wall : contact_.wallCoefficients(a, p.mass[i]);
                Vec3 xi = walls_.springs()[i];
                const Contact::Linearised l = contact_.linearised(c, Vec3::UnitZ(), -gap, xi,
                                                                  settings_.walls.filterMediumSliding);
                particles_.force[i] += l.force;
                network_.push_back({i, NetworkContact::wall, Vec3::UnitZ(), l.normalStiffness,
                                    l.normalDamping, l.tangentialStiffness, l.tangentialDamping,
                                    Vec3::Zero(), xi, &walls_.springs()[i], -gap});
                maxOverlapRatio_ = std::max(maxOverlapRatio_, -gap / contact_.wallAllowedOverlap(a));
            } else if (springSet(walls_.springs()[i])) {
                walls_.springs()[i].setZero();
            }
        }
        if (surface) {
            const double gap = box.hi.z() - z - a;
            if (gap < nearGap) nearPairs_.push_back({i, liquidSurfaceGap, Vec3::Zero(), gap});
            if (contact && gap < 0.0) {
                const auto c = uniform ? uniform->surface : walls_.surface().wallCoefficients(a, p.mass[i]);
                Vec3 none = Vec3::Zero(); // frictionless
                const Contact::Linearised l = walls_.surface().linearised(c, -Vec3::UnitZ(), -gap, none, false);
                particles_.force[i] += l.force;
                network_.push_back({i, NetworkContact::wall, -Vec3::UnitZ(), l.normalStiffness,
                                    l.normalDamping, 0.0, 0.0, walls_.surfaceVelocity() * Vec3::UnitZ(),
                                    Vec3::Zero(), nullptr, -gap});
            }
        }
    }
}

double Simulation::stepControlRatio(double dt) const
{
    // (O5): the largest of |dx_i| / (skin/4) and |change of a near gap| / limit
    const double strideLimit = 0.25 * neighbours_->skin();
    const double gapLimit = settings_.integration.gapStepFraction * settings_.contact.allowedOverlapFraction
                            * smallestDiameter(particles_);
    double ratio = 0.0;
    for (const Vec3& dx : displacement_) ratio = std::max(ratio, dx.norm() / strideLimit);
    for (const NearPair& near : nearPairs_) {
        const Vec3& dxi = displacement_[near.i];
        double change;
        if (near.j == filterMediumGap)
            change = dxi.z();
        else if (near.j == liquidSurfaceGap)
            change = walls_.surfaceVelocity() * dt - dxi.z();
        else
            change = (near.rij + dxi - displacement_[near.j]).norm() - near.rij.norm();
        ratio = std::max(ratio, std::abs(change) / gapLimit);
    }
    return std::isfinite(ratio) ? ratio : std::numeric_limits<double>::infinity();
}

double Simulation::overdampedStep(double longest)
{
    computeExplicitForces();
    collectContactNetwork();
    largestOverlapRatio_ = std::max(largestOverlapRatio_, maxOverlapRatio_);
    const Index n = particles_.size();
    rightHandSide_.resize(n);
    for (Index i = 0; i < n; ++i)
        rightHandSide_[i] = drag_.coefficient[i] * drag_.liquidVelocity[i] + particles_.force[i];
    // the fewest equal steps of at most the proposal that end on `longest`
    double dt = longest / std::ceil(longest / std::min(proposedStep_, stepBound_) * (1.0 - 1e-12));
    for (;;) {
        displacement_.resize(n);
        for (Index i = 0; i < n; ++i) displacement_[i] = dt * particles_.velocity[i]; // first guess
        const bool solved = overdampedSolver_.solve(drag_.coefficient, particles_.frozen, rightHandSide_,
                                                    network_, dt, displacement_);
        const double ratio = solved ? stepControlRatio(dt) : std::numeric_limits<double>::infinity();
        if (ratio <= 1.0) {
            solverIterations_ += overdampedSolver_.iterations();
            proposedStep_ = std::min(2.0 * std::max(dt, proposedStep_), 0.9 * dt / ratio);
            acceptOverdampedStep(dt);
            return dt;
        }
        ++rejectedSteps_;
        dt *= std::isfinite(ratio) ? std::max(0.1, 0.9 / ratio) : 0.5;
        proposedStep_ = dt;
        const double shortest = 1e-6 * timeStepBounds(settings_, particles_).relaxation;
        if (dt < shortest) {
            Index worst = 0;
            for (Index i = 1; i < n; ++i)
                if (!(displacement_[i].norm() <= displacement_[worst].norm())) worst = i;
            std::ostringstream what;
            what << "the implicit step fell below " << shortest << " s ("
                 << (solved ? "a near gap or a stride changed too much" : "the linear solver did not converge")
                 << ")";
            stability::report(*this, worst, what.str());
        }
    }
}

void Simulation::acceptOverdampedStep(double dt)
{
    // (O4) each spring advances by the contact's relative tangential displacement
    for (const NetworkContact& c : network_) {
        if (!c.history) continue;
        const Vec3 other = c.j == NetworkContact::wall ? Vec3(dt * c.wallVelocity) : displacement_[c.j];
        *c.history = c.spring + tangentialPart(displacement_[c.i] - other, c.normal);
    }
    for (Index i = 0; i < particles_.size(); ++i) {
        particles_.position[i] += displacement_[i];
        particles_.velocity[i] = displacement_[i] / dt;
    }
    settings_.domain.hi.z() += walls_.surfaceVelocity() * dt;
    wrapPositions();
    timeStep_ = dt;
    time_ += dt;
    ++steps_;
    keepNeighboursCurrent();
    checkStability();
}

} // namespace magDEM
