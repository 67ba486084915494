#include "magDEM/scene/StabilityMonitor.hpp"

#include "magDEM/forces/PairLawRegistry.hpp"
#include "magDEM/scene/Simulation.hpp"
#include "magDEM/scene/TimeStepBounds.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace magDEM {

namespace {

// Overlaps this many times the allowed one are taken as a blown-up step.
constexpr double unstableOverlapRatio = 20.0;

// Random close packing: a column below the liquid surface that holds more
// solid than this has had the surface come down onto its beads.
constexpr double randomClosePacking = 0.64;

// The solid fraction of the column between the filter medium and the
// liquid surface (beads with their centre below the surface); distributed,
// of the processor's slab with its ghosts.
double solidFractionBelowSurface(const Simulation& sim)
{
    const Domain box = sim.pairDomain();
    const Particles& p = sim.particles();
    double solid = 0.0;
    for (Index i = 0; i < p.size(); ++i)
        if (p.position[i].z() < box.hi.z()) solid += sphereVolume(p.diameter[i]);
    const Vec3 side = box.hi - box.lo;
    return side.z() > 0.0 ? solid / (side.x() * side.y() * side.z()) : std::numeric_limits<double>::infinity();
}

// The cause when the liquid surface has come down onto the bed: the liquid
// drained in a coupling step longer than the time it had left.
std::string surfaceOnTheBed(const Simulation& sim)
{
    if (!sim.settings().walls.liquidSurface) return "";
    const double fraction = solidFractionBelowSurface(sim);
    if (!(fraction > randomClosePacking)) return "";
    std::ostringstream cause;
    cause << " Cause: the liquid surface (z = " << sim.pairDomain().hi.z() << " m) has come down onto the beads:"
          << " the column below it holds a solid fraction of " << fraction << ", above random close packing ("
          << randomClosePacking << "); the liquid drained onto the bed within one coupling step. Remedy:"
          << " lower the coupling step (controlDict deltaT) so that the flow model ends the run when the"
          << " surface reaches the bed.";
    return cause.str();
}

std::string remedies(const Simulation& sim, const std::string& largestModel)
{
    // Only remedies the case has not taken (doc/theory/integrators.md).
    const SceneSettings& settings = sim.settings();
    const auto& integration = settings.integration;
    std::ostringstream r;
    r << " Remedies: ";
    if (isOverdamped(integration.integrator)) {
        r << "lower integration/gapStepFraction (now " << integration.gapStepFraction
          << ", last step " << sim.timeStep() << " s), or use integrator exponentialVerlet (inertial)";
    } else if (integration.timeStep > 0.0) {
        const TimeStepBounds bounds = timeStepBounds(settings, sim.particles());
        r << "integration/timeStep " << integration.timeStep << " s is set by hand; set it to 0"
          << " for the automatic step (" << bounds.automatic() << " s here, limited by "
          << bounds.limitingBound() << ") or below it";
    } else {
        r << "lower integration/timeStepFactor (now " << integration.timeStepFactor << ", step "
          << sim.timeStep() << " s)";
    }
    if (integration.integrator == "ABM3") r << "; use integrator exponentialVerlet (drag integrated exactly)";
    if (largestModel == "contact" || largestModel == "walls") {
        const auto& c = settings.contact;
        r << "; the contacts are too soft for the load: raise contact ";
        if (c.stiffness == Contact::Stiffness::forceScale)
            r << "forceScale (now " << c.forceScale << " N)";
        else
            r << "youngsModulus (now " << c.youngsModulus << " Pa)";
    }
    r << ".";
    return r.str();
}

} // namespace

namespace stability {

void checkStrides(const Simulation& sim)
{
    const Particles& p = sim.particles();
    const Index owned = sim.ownedCount(); // ghosts are their owners' to check
    for (Index i = 0; i < owned; ++i)
        if (!p.position[i].allFinite()) report(sim, i, "non-finite position");
    double worstStride = 0.0;
    Index worst = 0;
    for (Index i = 0; i < owned; ++i) {
        const double stride = p.velocity[i].norm() * sim.timeStep() / p.diameter[i];
        if (!(stride <= worstStride)) { worstStride = stride; worst = i; } // catches NaN
    }
    if (!std::isfinite(worstStride)) report(sim, worst, "non-finite velocity");
    if (worstStride > 0.5) {
        std::ostringstream what;
        what << "moved " << worstStride << " diameters in one step";
        report(sim, worst, what.str());
    }
}

void checkOverlaps(const Simulation& sim, double largestRatio)
{
    if (largestRatio < unstableOverlapRatio) return;
    const Particles& p = sim.particles();
    const NeighbourList& list = sim.neighbourList();
    const Domain box = sim.pairDomain();
    const Contact contact(sim.settings().contact);
    Index worst = 0;
    double worstOverlap = 0.0, worstRatio = -1.0;
    const auto consider = [&](Index i, double overlap, double allowed) {
        if (overlap / allowed > worstRatio) {
            worstRatio = overlap / allowed;
            worstOverlap = overlap;
            worst = i;
        }
    };
    // Every touching pair is in the list (it is rebuilt before a pair can
    // close unseen), and only beads near the medium touch it.
    const auto& offsets = list.offsets();
    const auto& neighbours = list.neighbours();
    for (Index i = 0; i < sim.ownedCount(); ++i) {
        const double ai = 0.5 * p.diameter[i];
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const double aj = 0.5 * p.diameter[j];
            const double overlap = ai + aj - box.minimumImage(p.position[i] - p.position[j]).norm();
            consider(i, overlap, contact.allowedOverlap(ai, aj));
        }
        if (sim.settings().walls.filterMedium)
            consider(i, ai - (p.position[i].z() - box.lo.z()), contact.wallAllowedOverlap(ai));
    }
    std::ostringstream what;
    what << "contact overlap " << worstOverlap << " m, " << worstRatio << " times the allowed overlap";
    report(sim, worst, what.str());
}

void report(const Simulation& sim, Index i, const std::string& what)
{
    const Simulation::ForceBreakdown b = sim.forceBreakdown(i);
    std::vector<std::pair<std::string, Vec3>> parts = {
        {"gravity", b.gravity}, {"magneticGradient", b.magneticGradient}, {"drag", b.drag}};
    const auto names = pairLawNames();
    for (std::size_t law = 0; law < pairLawCount; ++law) parts.emplace_back(names[law], b.pairLaws[law]);
    parts.emplace_back("contact", b.contact);
    parts.emplace_back("walls", b.walls);
    std::string largest = "none";
    double largestNorm = -1.0;
    for (const auto& [name, f] : parts) {
        const double norm = f.allFinite() ? f.norm() : std::numeric_limits<double>::infinity();
        if (norm > largestNorm) { largestNorm = norm; largest = name; }
    }
    const Particles& p = sim.particles();
    // the surface on the bed is the cause whatever the step and the contacts
    const std::string surface = surfaceOnTheBed(sim);
    std::ostringstream msg;
    msg << "magDEM: unstable at step " << sim.stepCount() << " (t = " << sim.time() << " s): particle id "
        << p.id[i] << " at (" << p.position[i].transpose() << "): " << what
        << "; largest force model on it: " << largest << " (" << largestNorm << " N)."
        << (surface.empty() ? remedies(sim, largest) : surface);
    throw InstabilityError(msg.str());
}

} // namespace stability

} // namespace magDEM
