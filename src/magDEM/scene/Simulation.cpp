#include "magDEM/scene/Simulation.hpp"

#include "magDEM/forces/External.hpp"
#include "magDEM/neighbour/SpatialSort.hpp"
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/PairKernel.hpp"
#include "magDEM/scene/SimulationHalo.hpp"
#include "magDEM/scene/TimeStepBounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace magDEM {

namespace {
// What the constructor needs of all the processors' beads together.
struct SceneSizes {
    std::int64_t count = 0;
    double meanDiameter = 0.0, smallestDiameter = 0.0, largestDiameter = 0.0;
    bool uniform = false;          // one diameter and one mass
    double diameter = 0.0, mass = 0.0; // of every bead, when uniform
};

SceneSizes sceneSizes(const Particles& p, Communicator& comm)
{
    SceneSizes s;
    const double inf = std::numeric_limits<double>::infinity();
    double dMin = inf, dMax = -inf, mMin = inf, mMax = -inf;
    for (Index i = 0; i < p.size(); ++i) {
        dMin = std::min(dMin, p.diameter[i]);
        dMax = std::max(dMax, p.diameter[i]);
        mMin = std::min(mMin, p.mass[i]);
        mMax = std::max(mMax, p.mass[i]);
    }
    s.count = comm.sum(static_cast<std::int64_t>(p.size()));
    // One processor: Particles::meanDiameter's order-independent sum.
    s.meanDiameter = comm.size() == 1 ? p.meanDiameter()
                                      : comm.sum(p.meanDiameter() * p.size()) / std::max<std::int64_t>(s.count, 1);
    s.smallestDiameter = comm.min(dMin);
    s.largestDiameter = comm.max(dMax);
    const double massMin = comm.min(mMin), massMax = comm.max(mMax);
    s.uniform = s.count > 0 && s.smallestDiameter == s.largestDiameter && massMin == massMax;
    s.diameter = s.smallestDiameter;
    s.mass = massMin;
    return s;
}

// The settings with the contact force scale resolved ('auto' -> the audit).
SceneSettings resolvedSettings(const SceneSettings& settings, const SceneSizes& sizes, int processors)
{
    if (sizes.count == 0) throw std::invalid_argument("magDEM: the scene has no particles");
    if (settings.threads < 1 || (settings.threads > 1 && !Simulation::threadsSupported()))
        throw std::invalid_argument("magDEM: threads = " + std::to_string(settings.threads)
                                    + " is not possible; use 1, or more with a build with OpenMP");
    if (settings.rotation && !integratesRotation(settings.integration.integrator))
        throw std::invalid_argument("magDEM: rotation is not integrated by integrator '"
                                    + settings.integration.integrator
                                    + "'; use integrator exponentialVerlet, or rotation off");
    if (settings.contact.rollingResistance.model != RollingResistance::Model::none && !settings.rotation)
        throw std::invalid_argument("magDEM: rolling resistance acts on the spins, but rotation is off;"
                                    " switch rotation on, or the rolling resistance off");
    if (isOverdamped(settings.integration.integrator) && !settings.models.drag)
        throw std::invalid_argument(std::string("magDEM: integrator ") + overdampedImplicit
                                    + " moves beads by their drag, but the drag model is off;"
                                      " add drag to the force models, or use exponentialVerlet");
    if (isOverdamped(settings.integration.integrator) && !(settings.neighbours.skinDiameters > 0.0))
        throw std::invalid_argument(std::string("magDEM: integrator ") + overdampedImplicit
                                    + " bounds each step by the neighbour skin (O5), but"
                                      " neighbourSearch/skinDiameters is 0; set it > 0 (e.g. 0.3)");
    if (isOverdamped(settings.integration.integrator) && processors > 1)
        throw std::invalid_argument(std::string("magDEM: integrator ") + overdampedImplicit
                                    + " solves the whole contact network at once and runs on one"
                                      " processor; use exponentialVerlet or ABM3 on "
                                    + std::to_string(processors) + " processors");
    if (settings.inducedDipoles.moments == DipoleMoments::induced) {
        checkInducedDipoleSettings(settings.inducedDipoles);
        if (!settings.pairLaw<Dipole>().on)
            throw std::invalid_argument("magDEM: magnetisation/dipoles induced sets the moments of the dipole"
                                        " force, but dipole is not in forceModels; add it, or use dipoles fixed");
    }
    SceneSettings resolved = settings;
    resolved.magnetisation.langevin.solidDensity = settings.solidDensity;
    resolved.contact.forceScale = resolveForceScale(resolved, sizes.meanDiameter, sizes.count);
    return resolved;
}

// The contact constants shared by every pair when all particles have one
// diameter and one mass (computed as the pair loop would); else nullptr.
std::unique_ptr<UniformPair> uniformPairOf(const SceneSizes& sizes, const Contact& contact,
                                           const Contact& surface, double allowedOverlapFraction)
{
    if (!sizes.uniform) return nullptr;
    const double d = sizes.diameter, m = sizes.mass;
    const double a = 0.5 * d;
    auto u = std::make_unique<UniformPair>();
    u->contact = contact.coefficients(a, a, m * m / (m + m));
    u->radius = a;
    u->inverseAllowedOverlap = 1.0 / (allowedOverlapFraction * (4.0 * a * a / (a + a)));
    u->wall = contact.wallCoefficients(a, m);
    u->surface = surface.wallCoefficients(a, m);
    return u;
}

// The bounds of the step (T1)-(T4), set by the smallest bead of all processors.
TimeStepBounds sceneTimeStepBounds(const SceneSettings& settings, const Particles& owned,
                                   const SceneSizes& sizes, int processors)
{
    if (processors == 1) return timeStepBounds(settings, owned);
    Particles smallest;
    smallest.add(Vec3::Zero(), sizes.smallestDiameter, settings.solidDensity);
    return timeStepBounds(settings, smallest);
}
} // namespace

Simulation::Simulation(const SceneSettings& settings, Particles particles)
    : Simulation(settings, std::move(particles), std::make_shared<SerialCommunicator>(),
                 DomainDecomposition::equalSlabs(settings.domain, 1))
{
}

Simulation::Simulation(const SceneSettings& settings, Particles owned, std::shared_ptr<Communicator> communicator,
                       DomainDecomposition slabs, const SimulationState& continued)
    : Simulation(settings, std::move(owned), std::move(communicator), std::move(slabs), &continued)
{
}

Simulation::Simulation(const SceneSettings& settings, Particles owned,
                       std::shared_ptr<Communicator> communicator, DomainDecomposition slabs)
    : Simulation(settings, std::move(owned), std::move(communicator), std::move(slabs), nullptr)
{
}

Simulation::Simulation(const SceneSettings& settings, Particles owned, std::shared_ptr<Communicator> communicator,
                       DomainDecomposition slabs, const SimulationState* continued)
    : settings_(resolvedSettings(settings, sceneSizes(owned, *communicator), communicator->size())),
      particles_(std::move(owned)),
      communicator_(std::move(communicator)),
      slabs_(std::move(slabs)),
      owned_(particles_.size()),
      continuing_(continued != nullptr),
      integrator_(isOverdamped(settings.integration.integrator)
                      ? nullptr : makeIntegrator(settings.integration.integrator)),
      magnetisationLaw_(makeMagnetisationLaw(settings_.magnetisationLaw, settings_.magnetisation)),
      pairLaws_(std::apply([](const auto&... law) { return decltype(pairLaws_)(law.params...); },
                           settings_.pairLaws)),
      contact_(settings_.contact),
      walls_(settings_.walls, settings_.contact, settings_.rotation, particles_.size()),
      pairForces_(settings_.threads)
{
    const SceneSizes sizes = sceneSizes(particles_, *communicator_);
    uniformPair_ = uniformPairOf(sizes, contact_, walls_.surface(), settings_.contact.allowedOverlapFraction);
    const double dMax = sizes.largestDiameter;
    const auto& models = settings_.models;
    cutoffFactor_ = settings_.anyPairLawOn() ? settings_.neighbours.cutoffDiameters : 1.0;
    cutoffDistance_ = cutoffFactor_ * dMax;
    neighbours_ = std::make_unique<NeighbourList>(cutoffDistance_,
                                                  settings_.neighbours.skinDiameters * dMax);
    if (communicator_->size() > 1) startDistribution(continuing_);
    drag_.liquidVelocity.assign(particles_.size(), Vec3::Zero());
    if (models.drag) {
        const StokesDrag stokes{{settings_.viscosity}};
        drag_.coefficient.resize(particles_.size());
        for (Index i = 0; i < particles_.size(); ++i)
            drag_.coefficient[i] = stokes.coefficient(particles_.diameter[i]);
        if (settings_.rotation) {
            drag_.rotationalCoefficient.resize(particles_.size());
            for (Index i = 0; i < particles_.size(); ++i)
                drag_.rotationalCoefficient[i] = stokes.rotationalCoefficient(particles_.diameter[i]);
        }
    }
    updateMagnetisation();
    overdamped_ = !integrator_;
    const int processors = communicator_->size();
    if (overdamped_) {
        // (O5): no bound but the user's; the first step is the mobility rule's (T1)
        stepBound_ = settings_.integration.timeStep > 0.0 ? settings_.integration.timeStep
                                                          : std::numeric_limits<double>::infinity();
        proposedStep_ = std::min(stepBound_, sceneTimeStepBounds(settings_, particles_, sizes, processors).relaxation);
        timeStep_ = proposedStep_;
    } else {
        integrator_->setRotation(settings_.rotation);
        stepBound_ = settings_.integration.timeStep > 0.0
                         ? settings_.integration.timeStep
                         : sceneTimeStepBounds(settings_, particles_, sizes, processors).automatic();
        timeStep_ = stepBound_;
    }
    wrapPositions(); // the pair loop expects positions in the primary box
    refreshSlowCadence();
    computeForces();
    if (continued) setState(*continued);
    continuing_ = false;
}

Simulation::~Simulation() = default;

void Simulation::updateMagnetisation()
{
    magnetisation_ = magnetisationLaw_->massMagnetisation(settings_.field.fluxDensity);
    const Index n = particles_.size();
    externalForce_.assign(n, Vec3::Zero());
    moment_.assign(n, 0.0);
    const auto& models = settings_.models;
    const GravityBuoyancy gravity{{settings_.solidDensity, settings_.liquidDensity, settings_.gravity}};
    const MagneticGradient gradient{
        {settings_.solidDensity, settings_.field.gradient * settings_.field.direction}};
    const double dipoleMagnetisation = settings_.dipoleMagnetisationFraction * magnetisation_;
    for (Index i = 0; i < n; ++i) {
        const double d = particles_.diameter[i];
        if (models.gravity) externalForce_[i] += gravity.force(d);
        if (models.magneticGradient) externalForce_[i] += gradient.force(d, magnetisation_);
        moment_[i] = Dipole::moment(d, settings_.solidDensity, dipoleMagnetisation);
    }
    // Induced: the solve starts from the moments of the applied field.
    if (inducedDipoles()) {
        momentVector_.resize(n);
        for (Index i = 0; i < n; ++i) momentVector_[i] = moment_[i] * settings_.field.direction;
    }
}

void Simulation::solveInducedMoments()
{
    const InducedDipoleSolver solver(*magnetisationLaw_, settings_.solidDensity,
                                     settings_.dipoleMagnetisationFraction,
                                     settings_.field.fluxDensity * settings_.field.direction,
                                     settings_.inducedDipoles);
    const Domain box = pairDomain();
    inducedSolve_ = solver.solve({particles_, box, *neighbours_, owned_, cutoffFactor_}, momentVector_,
                                 *communicator_, [this](std::vector<Vec3>& m) { copyToGhosts(m); });
}

void Simulation::setField(const MagneticField& field)
{
    settings_.field = field;
    updateMagnetisation();
    if (inducedDipoles()) solveInducedMoments();
}

void Simulation::setLiquidVelocity(const Vec3& uniform)
{
    std::fill(drag_.liquidVelocity.begin(), drag_.liquidVelocity.end(), uniform);
}

void Simulation::setLiquidVelocity(const std::vector<Vec3>& perParticle)
{
    if (static_cast<Index>(perParticle.size()) != particles_.size())
        throw std::invalid_argument("magDEM: one liquid velocity per particle expected");
    drag_.liquidVelocity = perParticle;
}

void Simulation::setDragCoefficients(const std::vector<double>& beta)
{
    if (static_cast<Index>(beta.size()) != particles_.size())
        throw std::invalid_argument("magDEM: one drag coefficient per particle expected");
    drag_.coefficient = beta;
}

void Simulation::setLiquidSurface(double z, double velocity)
{
    settings_.domain.hi.z() = z;
    walls_.setSurfaceVelocity(velocity);
}

void Simulation::refreshSlowCadence()
{
    // Spatial sort keeps neighbours close in memory; history follows the ids.
    // Distributed: the owned beads only, the ghosts come after them.
    if (distributed() && !continuing_) { // a state to continue from brings its own list
        dropGhosts();
        migrate();
    }
    permuteStorage(spatialSortOrder(particles_, pairDomain(), neighbours_->listRadius()));
    buildList();
    if (inducedDipoles()) solveInducedMoments(); // the slow cadence (physics.md 3)
}

void Simulation::rebuildList()
{
    if (distributed()) {
        dropGhosts();
        migrate();
    }
    buildList();
}

void Simulation::buildList()
{
    if (distributed()) exchangeGhosts();
    if (distributed() && inducedDipoles()) copyToGhosts(momentVector_); // the new ghosts' moments
    neighbours_->build(particles_, pairDomain(), owned_);
    if (!arrivedSprings_.empty()) {
        neighbours_->setSprings(arrivedSprings_, true);
        arrivedSprings_.clear();
    }
}

bool Simulation::rebuildNeeded() const
{
    const bool here = neighbours_->needsRebuild(particles_);
    return distributed() ? communicator_->any(here) : here;
}

Domain Simulation::pairDomain() const
{
    if (!distributed()) return settings_.domain;
    // The slab with its ghosts, widened by the skin that beads may drift
    // between builds; the cells clamp any bead beyond it.
    const int r = communicator_->rank();
    const double reach = neighbours_->listRadius() + neighbours_->skin();
    Domain slab = settings_.domain;
    slab.periodicX = false;
    slab.lo.x() = slabs_.bounds[r] - reach;
    slab.hi.x() = slabs_.bounds[r + 1] + reach;
    return slab;
}

void Simulation::permuteStorage(const std::vector<Index>& order)
{
    particles_.permute(order);
    if (integrator_) integrator_->permute(order);
    permuteValues(externalForce_, order);
    permuteValues(moment_, order);
    if (inducedDipoles()) permuteValues(momentVector_, order);
    walls_.permute(order);
    permuteValues(drag_.liquidVelocity, order);
    if (drag_.active()) permuteValues(drag_.coefficient, order);
    if (drag_.rotationalActive()) permuteValues(drag_.rotationalCoefficient, order);
}

void Simulation::step()
{
    if (overdamped_) {
        overdampedStep(std::min(proposedStep_, stepBound_));
        return;
    }
    const double dt = timeStep_;
    integrator_->beginStep(particles_, drag_, dt);
    settings_.domain.hi.z() += walls_.surfaceVelocity() * dt;
    wrapPositions();
    ++steps_;
    if (distributed()) updateGhosts();
    keepNeighboursCurrent();
    computeForces();
    integrator_->endStep(particles_, drag_, dt);
    if (integrator_->movesPositionsAtEnd()) wrapPositions();
    time_ += dt;
    checkStability();
}

void Simulation::keepNeighboursCurrent()
{
    if (steps_ % settings_.integration.slowInterval == 0) {
        refreshSlowCadence();
        return;
    }
    if (rebuildNeeded()) rebuildList();
    if (inducedDipoles() && settings_.inducedDipoles.solve == InducedSolve::everyStep) solveInducedMoments();
}

void Simulation::wrapPositions()
{
    // Only a particle that left the primary box along a periodic axis moves.
    // Distributed, x is wrapped when a bead migrates (its slab's pair box is
    // not periodic).
    const Domain& box = settings_.domain;
    const bool px = box.periodicX && !distributed(), py = box.periodicY;
    const double xlo = box.lo.x(), xhi = box.hi.x(), ylo = box.lo.y(), yhi = box.hi.y();
    for (auto& x : particles_.position) {
        const bool outside = (px & ((x.x() < xlo) | (x.x() >= xhi)))
                             | (py & ((x.y() < ylo) | (x.y() >= yhi)));
        if (outside) x = box.wrap(x);
    }
}

void Simulation::advance(double duration)
{
    if (duration <= 0.0) return;
    if (overdamped_) { // steps of their own length (O5), the last one ending on the duration
        const double start = time_;
        for (double remaining = duration; remaining > 0.0;) remaining -= overdampedStep(remaining);
        time_ = start + duration;
        return;
    }
    // (T5): n equal steps of duration/n <= the step bound; the clock then
    // ends on start + duration, as the caller's.
    const long n = std::max(1L, static_cast<long>(std::ceil(duration / stepBound_ * (1.0 - 1e-12))));
    useTimeStep(duration / n);
    const double start = time_;
    for (long k = 0; k < n; ++k) step();
    time_ = start + duration;
}

void Simulation::useTimeStep(double dt)
{
    if (dt == timeStep_) return;
    // A multistep history holds derivatives at the old spacing: it starts
    // again unless the change is round-off.
    if (integrator_ && std::abs(dt - timeStep_) > 1e-12 * timeStep_) integrator_->reset();
    timeStep_ = dt;
}

void Simulation::computeForces()
{
    // The sum starts from the one-body forces (gravity-buoyancy, magnetic gradient).
    std::copy(externalForce_.begin(), externalForce_.end(), particles_.force.begin());
    if (settings_.rotation) std::fill(particles_.torque.begin(), particles_.torque.end(), Vec3::Zero());
    maxOverlapRatio_ = 0.0;
    addPairForces(settings_.models.contact);
    if (settings_.models.contact)
        maxOverlapRatio_ = std::max(maxOverlapRatio_, walls_.addForces(particles_, pairDomain(), *neighbours_,
                                                                       uniformPair_.get(), timeStep_));
    largestOverlapRatio_ = std::max(largestOverlapRatio_, maxOverlapRatio_);
}

void Simulation::addPairForces(bool withContact)
{
    // The evaluators of the laws that are on, bound to this evaluation's moments.
    const PairScene scene{&moment_, settings_.field.direction, uniformPair_ != nullptr,
                          uniformPair_ && !moment_.empty() // (a processor may hold no bead)
                              ? Dipole::pairPrefactor(moment_.front(), moment_.front()) : 0.0,
                          inducedDipoles() ? &momentVector_ : nullptr};
    const auto evaluators = std::apply(
        [&](const auto&... law) { return std::make_tuple(law.evaluator(scene)...); }, pairLaws_);
    const auto on = pairLawsOn(settings_.pairLaws);
    PairLoop loop;
    loop.uniform = uniformPair_.get();
    std::apply([&](const auto&... evaluator) {
        std::size_t k = 0;
        ((on[k++] ? loop.addStage(evaluator) : void()), ...);
    }, evaluators);
    loop.contact = withContact ? &contact_ : nullptr;
    loop.rotation = withContact && settings_.rotation;
    loop.cutoffFactor = cutoffFactor_;
    loop.allowedOverlapFraction = settings_.contact.allowedOverlapFraction;
    maxOverlapRatio_ = loop.empty() ? 0.0
                                    : pairForces_.addForces(particles_, pairDomain(), *neighbours_, loop, timeStep_);
}

Simulation::ForceBreakdown Simulation::forceBreakdown(Index i) const
{
    ForceBreakdown b{};
    const auto& p = particles_;
    const GravityBuoyancy gravity{{settings_.solidDensity, settings_.liquidDensity, settings_.gravity}};
    const MagneticGradient gradient{
        {settings_.solidDensity, settings_.field.gradient * settings_.field.direction}};
    const double d = p.diameter[i];
    b.gravity = settings_.models.gravity ? gravity.force(d) : Vec3::Zero();
    b.magneticGradient = settings_.models.magneticGradient ? gradient.force(d, magnetisation_) : Vec3::Zero();
    b.drag = drag_.active() ? Vec3(drag_.coefficient[i] * (drag_.liquidVelocity[i] - p.velocity[i]))
                            : Vec3::Zero();
    b.pairLaws.fill(Vec3::Zero());
    b.contact = Vec3::Zero();
    Vec3 spring = walls_.springs()[i];
    Vec3 wallTorque = Vec3::Zero();
    b.walls = settings_.models.contact
                  ? walls_.forceOn(p, i, pairDomain(), uniformPair_.get(), timeStep_, spring, wallTorque)
                  : Vec3::Zero();
    const PairScene scene{&moment_, settings_.field.direction, false, 0.0,
                          inducedDipoles() ? &momentVector_ : nullptr};
    const auto on = pairLawsOn(settings_.pairLaws);
    const double ai = 0.5 * d;
    const Domain box = pairDomain();
    for (Index j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const Vec3 rij = box.minimumImage(p.position[i] - p.position[j]);
        const double r = rij.norm();
        const double aj = 0.5 * p.diameter[j];
        if (r < cutoffFactor_ * (ai + aj)) {
            const PairGeometry pair{rij, r, 1.0 / r, ai, aj, i, j};
            std::apply([&](const auto&... law) {
                std::size_t k = 0;
                ((b.pairLaws[k] += on[k] ? pairForceOf(law.evaluator(scene), pair) : Vec3(Vec3::Zero()), ++k), ...);
            }, pairLaws_);
        }
        if (settings_.models.contact && r < ai + aj) {
            Vec3 history = Vec3::Zero(); // elastic and damping part; the spring is not replayed
            const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
            const double overlap = ai + aj - r;
            const Vec3 vContact = settings_.rotation
                                      ? Contact::contactPointVelocity(p.velocity[i], p.velocity[j],
                                                                      p.angularVelocity[i], p.angularVelocity[j],
                                                                      ai, aj, overlap, rij / r)
                                      : Vec3(p.velocity[i] - p.velocity[j]);
            b.contact += contact_.force(rij / r, overlap, vContact, meff, ai, aj, history, timeStep_);
        }
    }
    return b;
}

void Simulation::checkStability() const
{
    // A stable trajectory moves no particle by more than half its diameter
    // in one step and keeps overlaps near the allowed one. The common case
    // (every stride |v| dt / d at most 1/2, every position finite) is told by
    // the integrator (strideSuspect, noted during its last pass where it can);
    // only otherwise is the worst particle looked for.
    if (distributed()) {
        checkStabilityEverywhere();
        return;
    }
    if (!integrator_ || !integrator_->stridesLookStable(particles_, timeStep_)) stability::checkStrides(*this);
    stability::checkOverlaps(*this, maxOverlapRatio_);
}

} // namespace magDEM
