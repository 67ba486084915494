#include "magDEM/scene/Simulation.hpp"

#include "magDEM/forces/External.hpp"
#include "magDEM/neighbour/SpatialSort.hpp"
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/PairKernel.hpp"
#include "magDEM/scene/TimeStepBounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace magDEM {

namespace {

using PairKernel = double (*)(const Particles&, Vec3*, Vec3*, Index, Index, const Domain&,
                              NeighbourList&, const PairLaws&, double);

// Bit 16 (rotation) counts only with contact (bit 8): rotation without
// contact has no pair torque and shares the kernel without rotation.
template <unsigned Mask>
constexpr PairKernel kernelFor()
{
    constexpr bool contact = (Mask & 8u) != 0;
    return &accumulatePairForces<(Mask & 1u) != 0, (Mask & 2u) != 0, (Mask & 4u) != 0, contact,
                                 contact && (Mask & 16u) != 0>;
}

template <unsigned... Masks>
constexpr std::array<PairKernel, sizeof...(Masks)> kernelTable(std::integer_sequence<unsigned, Masks...>)
{
    return {kernelFor<Masks>()...};
}

// All combinations of (vdW, double layer, dipole, contact, rotation).
constexpr auto pairKernels = kernelTable(std::make_integer_sequence<unsigned, 32>{});

double largestDiameter(const Particles& p)
{
    double d = 0.0;
    for (double di : p.diameter) d = std::max(d, di);
    return d;
}

bool anyPairForce(const ModelSelection& m)
{
    return m.vanDerWaals || m.doubleLayer || m.dipole || m.contact;
}

} // namespace

namespace {
// The settings with the contact force scale resolved ('auto' -> the audit).
SceneSettings resolvedSettings(const SceneSettings& settings, const Particles& particles)
{
    if (particles.size() == 0) throw std::invalid_argument("magDEM: the scene has no particles");
    if (settings.threads < 1 || (settings.threads > 1 && !Simulation::threadsSupported()))
        throw std::invalid_argument("magDEM: threads = " + std::to_string(settings.threads)
                                    + " is not possible; use 1, or more with a build with OpenMP");
    if (settings.rotation && !integratesRotation(settings.integration.integrator))
        throw std::invalid_argument("magDEM: rotation is not integrated by integrator '"
                                    + settings.integration.integrator
                                    + "'; use integrator exponentialVerlet, or rotation off");
    if (isOverdamped(settings.integration.integrator) && !settings.models.drag)
        throw std::invalid_argument(std::string("magDEM: integrator ") + overdampedImplicit
                                    + " moves beads by their drag, but the drag model is off;"
                                      " add drag to the force models, or use exponentialVerlet");
    if (isOverdamped(settings.integration.integrator) && !(settings.neighbours.skinDiameters > 0.0))
        throw std::invalid_argument(std::string("magDEM: integrator ") + overdampedImplicit
                                    + " bounds each step by the neighbour skin (O5), but"
                                      " neighbourSearch/skinDiameters is 0; set it > 0 (e.g. 0.3)");
    SceneSettings resolved = settings;
    resolved.magnetisation.langevin.solidDensity = settings.solidDensity;
    resolved.contact.forceScale = resolveForceScale(resolved, particles.meanDiameter(), particles.size());
    return resolved;
}

Contact::Params frictionlessContact(Contact::Params params)
{
    params.muStatic = params.muDynamic = 0.0;
    return params;
}

// The contact constants shared by every pair when all particles have one
// diameter and one mass (computed as the pair loop would); else nullptr.
std::unique_ptr<UniformPair> uniformPairOf(const Particles& p, const Contact& contact,
                                           const Contact& surface, double allowedOverlapFraction)
{
    const double d = p.diameter.front(), m = p.mass.front();
    for (Index i = 1; i < p.size(); ++i)
        if (p.diameter[i] != d || p.mass[i] != m) return nullptr;
    const double a = 0.5 * d;
    auto u = std::make_unique<UniformPair>();
    u->contact = contact.coefficients(a, a, m * m / (m + m));
    u->radius = a;
    u->inverseAllowedOverlap = 1.0 / (allowedOverlapFraction * (4.0 * a * a / (a + a)));
    u->wall = contact.wallCoefficients(a, m);
    u->surface = surface.wallCoefficients(a, m);
    return u;
}
} // namespace

Simulation::Simulation(const SceneSettings& settings, Particles particles)
    : settings_(resolvedSettings(settings, particles)),
      particles_(std::move(particles)),
      integrator_(isOverdamped(settings.integration.integrator)
                      ? nullptr : makeIntegrator(settings.integration.integrator)),
      magnetisationLaw_(makeMagnetisationLaw(settings_.magnetisationLaw, settings_.magnetisation)),
      vanDerWaals_(settings_.vanDerWaals),
      doubleLayer_(settings_.doubleLayer),
      contact_(settings_.contact),
      surfaceContact_(frictionlessContact(settings_.contact)),
      uniformPair_(uniformPairOf(particles_, contact_, surfaceContact_,
                                 settings_.contact.allowedOverlapFraction))
{
    const double dMax = largestDiameter(particles_);
    const auto& models = settings_.models;
    const bool longRange = models.vanDerWaals || models.doubleLayer || models.dipole;
    cutoffFactor_ = longRange ? settings_.neighbours.cutoffDiameters : 1.0;
    cutoffDistance_ = cutoffFactor_ * dMax;
    neighbours_ = std::make_unique<NeighbourList>(cutoffDistance_,
                                                  settings_.neighbours.skinDiameters * dMax);
    wallHistory_.assign(particles_.size(), Vec3::Zero());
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
    if (overdamped_) {
        // (O5): no bound but the user's; the first step is the mobility rule's (T1)
        stepBound_ = settings_.integration.timeStep > 0.0 ? settings_.integration.timeStep
                                                          : std::numeric_limits<double>::infinity();
        proposedStep_ = std::min(stepBound_, timeStepBounds(settings_, particles_).relaxation);
        timeStep_ = proposedStep_;
    } else {
        integrator_->setRotation(settings_.rotation);
        stepBound_ = settings_.integration.timeStep > 0.0
                         ? settings_.integration.timeStep
                         : timeStepBounds(settings_, particles_).automatic();
        timeStep_ = stepBound_;
    }
    wrapPositions(); // the pair loop expects positions in the primary box
    refreshSlowCadence();
    computeForces();
}

Simulation::~Simulation() = default;

bool Simulation::threadsSupported()
{
#ifdef _OPENMP
    return true;
#else
    return false;
#endif
}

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
}

void Simulation::setField(const MagneticField& field)
{
    settings_.field = field;
    updateMagnetisation();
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
    surfaceVelocity_ = velocity;
}

void Simulation::refreshSlowCadence()
{
    // Spatial sort keeps neighbours close in memory; history follows the ids.
    permuteStorage(spatialSortOrder(particles_, settings_.domain, neighbours_->listRadius()));
    neighbours_->build(particles_, settings_.domain);
}

void Simulation::permuteStorage(const std::vector<Index>& order)
{
    particles_.permute(order);
    if (integrator_) integrator_->permute(order);
    permuteValues(externalForce_, order);
    permuteValues(moment_, order);
    permuteValues(wallHistory_, order);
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
    settings_.domain.hi.z() += surfaceVelocity_ * dt;
    wrapPositions();
    ++steps_;
    keepNeighboursCurrent();
    computeForces();
    integrator_->endStep(particles_, drag_, dt);
    if (integrator_->movesPositionsAtEnd()) wrapPositions();
    time_ += dt;
    checkStability();
}

void Simulation::keepNeighboursCurrent()
{
    if (steps_ % settings_.integration.slowInterval == 0)
        refreshSlowCadence();
    else if (neighbours_->needsRebuild(particles_))
        neighbours_->build(particles_, settings_.domain);
}

void Simulation::wrapPositions()
{
    // Only a particle that left the primary box along a periodic axis moves.
    const Domain& box = settings_.domain;
    const bool px = box.periodicX, py = box.periodicY;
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
    if (anyPairForce(settings_.models)) addPairForces(settings_.models.contact);
    if (settings_.models.contact) addWallForces();
    largestOverlapRatio_ = std::max(largestOverlapRatio_, maxOverlapRatio_);
}

void Simulation::addPairForces(bool withContact)
{
    const auto& m = settings_.models;
    const unsigned mask = (m.vanDerWaals ? 1u : 0u) | (m.doubleLayer ? 2u : 0u)
                          | (m.dipole ? 4u : 0u) | (withContact ? 8u : 0u)
                          | (settings_.rotation ? 16u : 0u);
    const double uniformDipolePrefactor =
        uniformPair_ ? Dipole::pairPrefactor(moment_.front(), moment_.front()) : 0.0;
    const PairLaws laws{&vanDerWaals_, &doubleLayer_, &dipole_, &contact_, &moment_,
                        uniformDipolePrefactor, settings_.field.direction, cutoffFactor_,
                        settings_.contact.allowedOverlapFraction, uniformPair_.get()};
    const PairKernel kernel = pairKernels[mask];
    const Index n = particles_.size();
    const int threads = std::max(1, std::min<int>(settings_.threads, n));
    if (threads == 1) {
        maxOverlapRatio_ = kernel(particles_, particles_.force.data(), particles_.torque.data(), 0,
                                  n, settings_.domain, *neighbours_, laws, timeStep_);
        return;
    }
#ifdef _OPENMP
    // Thread t takes a contiguous range of rows holding about 1/threads of
    // the list entries and writes its forces (and torques) to its own arrays
    // (thread 0: the particles' own); the arrays are then summed in thread
    // order, so the result is the same on every run with this thread count.
    // In the half list j > i, so thread t only writes entries >= rows[t]; its
    // arrays are cleared as they are summed, ready for the next step.
    const auto& offsets = neighbours_->offsets();
    std::vector<Index> rows(threads + 1, n);
    rows[0] = 0;
    for (int t = 1; t < threads; ++t) {
        const Index entries = static_cast<Index>(std::int64_t(offsets[n]) * t / threads);
        rows[t] = static_cast<Index>(std::lower_bound(offsets.begin(), offsets.end(), entries)
                                     - offsets.begin());
    }
    const bool rotation = settings_.rotation;
    threadForce_.resize(std::size_t(threads - 1) * n, Vec3::Zero());
    if (rotation) threadTorque_.resize(threadForce_.size(), Vec3::Zero());
    const auto threadArray = [&](int t) { return threadForce_.data() + std::size_t(t - 1) * n; };
    const auto threadTorqueArray = [&](int t) {
        return rotation ? threadTorque_.data() + std::size_t(t - 1) * n : nullptr;
    };
    Vec3* const force = particles_.force.data();
    Vec3* const torque = particles_.torque.data();
    double worst = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : worst)
    {
        const int t = omp_get_thread_num();
        worst = kernel(particles_, t == 0 ? force : threadArray(t),
                       t == 0 ? torque : threadTorqueArray(t), rows[t], rows[t + 1],
                       settings_.domain, *neighbours_, laws, timeStep_);
#pragma omp barrier
#pragma omp for schedule(static) nowait
        for (Index i = rows[1]; i < n; ++i)
            for (int s = 1; s < threads && rows[s] <= i; ++s) {
                force[i] += threadArray(s)[i];
                threadArray(s)[i].setZero();
                if (rotation) {
                    torque[i] += threadTorqueArray(s)[i];
                    threadTorqueArray(s)[i].setZero();
                }
            }
    }
    maxOverlapRatio_ = worst;
#endif
}

Vec3 Simulation::wallForceOn(Index i, Vec3& filterHistory, Vec3& torque) const
{
    const Domain& box = settings_.domain;
    const UniformPair* uniform = uniformPair_.get();
    const double a = 0.5 * particles_.diameter[i];
    const Vec3& x = particles_.position[i];
    const Vec3& v = particles_.velocity[i];
    Vec3 f = Vec3::Zero();
    if (settings_.walls.filterMedium) {
        const double overlap = a - (x.z() - box.lo.z());
        if (overlap > 0.0) {
            const auto c = uniform ? uniform->wall : contact_.wallCoefficients(a, particles_.mass[i]);
            const bool noSlip = !settings_.walls.filterMediumSliding;
            if (settings_.rotation) {
                // The contact point lies on the wall plane (rotation.md, R7).
                const double lever = a - overlap;
                const Vec3 vContact = v - lever * particles_.angularVelocity[i].cross(Vec3::UnitZ());
                const Contact::Parts parts = contact_.forceParts(c, Vec3::UnitZ(), overlap, vContact,
                                                                 filterHistory, timeStep_, !noSlip);
                torque += lever * parts.tangential.cross(Vec3::UnitZ());
                f += parts.normal + parts.tangential;
            } else {
                f += contact_.wallForce(c, Vec3::UnitZ(), overlap, v, filterHistory, timeStep_, noSlip);
            }
        } else {
            filterHistory.setZero();
        }
    }
    if (settings_.walls.liquidSurface) {
        const double overlap = a - (box.hi.z() - x.z());
        if (overlap > 0.0) {
            const auto c = uniform ? uniform->surface : surfaceContact_.wallCoefficients(a, particles_.mass[i]);
            Vec3 noHistory = Vec3::Zero(); // frictionless: no tangential spring, no torque
            const Vec3 vRel = v - surfaceVelocity_ * Vec3::UnitZ(); // the surface moves
            f += surfaceContact_.wallForce(c, -Vec3::UnitZ(), overlap, vRel, noHistory, timeStep_, false);
        }
    }
    return f;
}

void Simulation::addWallForces()
{
    // Only the candidates can touch a wall: two height tests each, and the
    // spring of a filter-medium contact that just opened is released
    // (written only if set).
    if (neighbours_->rebuildCount() != wallCandidatesBuild_
        || std::abs(settings_.domain.hi.z() - wallCandidatesSurface_) > 0.25 * neighbours_->skin())
        collectWallCandidates();
    const Domain& box = settings_.domain;
    const bool filter = settings_.walls.filterMedium, surface = settings_.walls.liquidSurface;
    const double zlo = box.lo.z(), zhi = box.hi.z();
    for (const Index i : wallCandidates_) {
        const double a = 0.5 * particles_.diameter[i];
        const double z = particles_.position[i].z();
        if ((filter && z - zlo < a) || (surface && zhi - z < a)) {
            particles_.force[i] += wallForceOn(i, wallHistory_[i], particles_.torque[i]);
            if (filter && z - zlo < a)
                maxOverlapRatio_ = std::max(maxOverlapRatio_, (a - (z - zlo)) / contact_.wallAllowedOverlap(a));
        }
        else if (springSet(wallHistory_[i]))
            wallHistory_[i].setZero();
    }
}

void Simulation::collectWallCandidates()
{
    // Until the neighbour list's next build no particle moves more than
    // skin / 2 (its rebuild criterion), and the candidates are collected
    // again once the liquid surface has moved skin / 4: a particle farther
    // than a + skin from both walls now touches neither before then. A
    // particle whose wall spring is still set stays a candidate until it is
    // released. (Skin 0: the list is rebuilt whenever a particle moves.)
    const Domain& box = settings_.domain;
    const bool filter = settings_.walls.filterMedium, surface = settings_.walls.liquidSurface;
    const double zlo = box.lo.z(), zhi = box.hi.z();
    const double margin = neighbours_->skin();
    wallCandidates_.clear();
    for (Index i = 0; i < particles_.size(); ++i) {
        const double reach = 0.5 * particles_.diameter[i] + margin;
        const double z = particles_.position[i].z();
        if ((filter && z - zlo < reach) || (surface && zhi - z < reach) || springSet(wallHistory_[i]))
            wallCandidates_.push_back(i);
    }
    wallCandidatesBuild_ = neighbours_->rebuildCount();
    wallCandidatesSurface_ = zhi;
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
    b.vanDerWaals = b.doubleLayer = b.dipole = b.contact = Vec3::Zero();
    Vec3 history = wallHistory_[i];
    Vec3 wallTorque = Vec3::Zero();
    b.walls = settings_.models.contact ? wallForceOn(i, history, wallTorque) : Vec3::Zero();
    const double ai = 0.5 * d;
    for (Index j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const Vec3 rij = settings_.domain.minimumImage(p.position[i] - p.position[j]);
        const double r = rij.norm();
        const double aj = 0.5 * p.diameter[j];
        if (r < cutoffFactor_ * (ai + aj)) {
            if (settings_.models.vanDerWaals) b.vanDerWaals += vanDerWaals_.radialForce(r, ai, aj) / r * rij;
            if (settings_.models.doubleLayer) b.doubleLayer += doubleLayer_.radialForce(r, ai, aj) / r * rij;
            if (settings_.models.dipole)
                b.dipole += dipole_.forceAligned(rij, moment_[i], moment_[j], settings_.field.direction);
        }
        if (settings_.models.contact && r < ai + aj) {
            Vec3 history = Vec3::Zero(); // elastic and damping part; the spring is not replayed
            const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
            const double overlap = ai + aj - r;
            Vec3 vContact = p.velocity[i] - p.velocity[j];
            if (settings_.rotation) // (R1), (R2) of doc/models/rotation.md
                vContact -= ((ai - 0.5 * overlap) * p.angularVelocity[i]
                             + (aj - 0.5 * overlap) * p.angularVelocity[j]).cross(rij / r);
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
    if (!integrator_ || !integrator_->stridesLookStable(particles_, timeStep_)) checkStrides();
    if (maxOverlapRatio_ < 20.0) return;
    const Index n = particles_.size();
    Index worst = 0;
    double worstOverlap = -1.0;
    for (Index i = 0; i < n; ++i)
        for (Index j = i + 1; j < n; ++j) {
            const double overlap = 0.5 * (particles_.diameter[i] + particles_.diameter[j])
                                   - settings_.domain.minimumImage(particles_.position[i] - particles_.position[j]).norm();
            if (overlap > worstOverlap) { worstOverlap = overlap; worst = i; }
        }
    std::ostringstream what;
    what << "contact overlap " << worstOverlap << " m, " << maxOverlapRatio_
         << " times the allowed overlap";
    reportInstability(worst, what.str());
}

void Simulation::checkStrides() const
{
    for (Index i = 0; i < particles_.size(); ++i)
        if (!particles_.position[i].allFinite()) reportInstability(i, "non-finite position");
    double worstStride = 0.0;
    Index worst = 0;
    for (Index i = 0; i < particles_.size(); ++i) {
        const double stride = particles_.velocity[i].norm() * timeStep_ / particles_.diameter[i];
        if (!(stride <= worstStride)) { worstStride = stride; worst = i; } // catches NaN
    }
    if (!std::isfinite(worstStride)) reportInstability(worst, "non-finite velocity");
    if (worstStride > 0.5) {
        std::ostringstream what;
        what << "moved " << worstStride << " diameters in one step";
        reportInstability(worst, what.str());
    }
}

void Simulation::reportInstability(Index i, const std::string& what) const
{
    const ForceBreakdown b = forceBreakdown(i);
    const std::pair<const char*, Vec3> parts[] = {
        {"gravity", b.gravity}, {"magneticGradient", b.magneticGradient}, {"drag", b.drag},
        {"vanDerWaals", b.vanDerWaals}, {"doubleLayer", b.doubleLayer}, {"dipole", b.dipole},
        {"contact", b.contact}, {"walls", b.walls}};
    const char* largest = "none";
    double largestNorm = -1.0;
    for (const auto& [name, f] : parts) {
        const double norm = f.allFinite() ? f.norm() : std::numeric_limits<double>::infinity();
        if (norm > largestNorm) { largestNorm = norm; largest = name; }
    }
    std::ostringstream msg;
    msg << "magDEM: unstable at step " << steps_ << " (t = " << time_ << " s): particle id "
        << particles_.id[i] << " at (" << particles_.position[i].transpose() << "): " << what
        << "; largest force model on it: " << largest << " (" << largestNorm << " N)."
        << instabilityRemedies(largest);
    throw InstabilityError(msg.str());
}

std::string Simulation::instabilityRemedies(const std::string& largestModel) const
{
    // Only remedies the case has not taken (doc/theory/integrators.md).
    const auto& integration = settings_.integration;
    std::ostringstream r;
    r << " Remedies: ";
    if (overdamped_) {
        r << "lower integration/gapStepFraction (now " << integration.gapStepFraction
          << ", last step " << timeStep_ << " s), or use integrator exponentialVerlet (inertial)";
    } else if (integration.timeStep > 0.0) {
        const TimeStepBounds bounds = timeStepBounds(settings_, particles_);
        r << "integration/timeStep " << integration.timeStep << " s is set by hand; set it to 0"
          << " for the automatic step (" << bounds.automatic() << " s here, limited by "
          << bounds.limitingBound() << ") or below it";
    } else {
        r << "lower integration/timeStepFactor (now " << integration.timeStepFactor
          << ", step " << timeStep_ << " s)";
    }
    if (integration.integrator == "ABM3")
        r << "; use integrator exponentialVerlet (drag integrated exactly)";
    if (largestModel == "contact" || largestModel == "walls") {
        const auto& c = settings_.contact;
        r << "; the contacts are too soft for the load: raise contact ";
        if (c.stiffness == Contact::Stiffness::forceScale)
            r << "forceScale (now " << c.forceScale << " N)";
        else
            r << "youngsModulus (now " << c.youngsModulus << " Pa)";
    }
    r << ".";
    return r.str();
}

} // namespace magDEM
