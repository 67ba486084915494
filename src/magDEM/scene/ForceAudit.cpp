#include "magDEM/scene/ForceAudit.hpp"

#include "magDEM/forces/External.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace magDEM {

namespace {
// (C-L) of doc/models/contact.md: the one-body forces of the bed press it
// onto the medium (gravity) or the liquid surface (a magnetic lift).
double cakeLoad(const SceneSettings& s, double d, double massMagnetisation, Index particleCount)
{
    const GravityBuoyancy gravity{{s.solidDensity, s.liquidDensity, s.gravity}};
    const MagneticGradient gradient{{s.solidDensity, s.field.gradient * s.field.direction}};
    Vec3 oneBody = Vec3::Zero();
    if (s.models.gravity) oneBody += gravity.force(d);
    if (s.models.magneticGradient) oneBody += gradient.force(d, massMagnetisation);
    const Vec3 side = s.domain.hi - s.domain.lo;
    return (s.auditCakePressure + particleCount * oneBody.norm() / (side.x() * side.y())) * d * d;
}
// (FA4) of doc/theory/forceAudit.md: the contact force that stops a bead
// arriving at the liquid speed v on the filter medium within the allowed
// overlap delta* = f d of (S8): (1/2) m v^2 = (2/5) F delta* for the
// Hertzian F ~ overlap^{3/2}, so F = (5/4) m v^2 / delta*.
double impactForce(const SceneSettings& s, double d)
{
    const double mass = s.solidDensity * sphereVolume(d);
    const double allowedOverlap = s.contact.allowedOverlapFraction * d;
    return 1.25 * mass * s.auditLiquidSpeed * s.auditLiquidSpeed / allowedOverlap;
}

double massMagnetisationOf(const SceneSettings& s)
{
    return makeMagnetisationLaw(s.magnetisationLaw, s.magnetisation)->massMagnetisation(s.field.fluxDensity);
}

// |F| of the one-body models on a bead of diameter d (their own switches aside).
struct OneBodyForces {
    double gravity = 0.0, magneticGradient = 0.0, drag = 0.0;
};

OneBodyForces oneBodyForces(const SceneSettings& s, double d, double massMagnetisation)
{
    const GravityBuoyancy gravity{{s.solidDensity, s.liquidDensity, s.gravity}};
    const MagneticGradient gradient{{s.solidDensity, s.field.gradient * s.field.direction}};
    const StokesDrag stokes{{s.viscosity}};
    return {gravity.force(d).norm(), gradient.force(d, massMagnetisation).norm(),
            stokes.coefficient(d) * s.auditLiquidSpeed};
}

AuditScene auditScene(const SceneSettings& s, double d, double massMagnetisation)
{
    AuditScene scene;
    scene.diameter = d;
    scene.solidDensity = s.solidDensity;
    scene.dipoleMagnetisation = s.dipoleMagnetisationFraction * massMagnetisation;
    scene.fieldDirection = s.field.direction;
    return scene;
}
} // namespace

ForceAudit auditForces(const SceneSettings& s, double d, Index particleCount)
{
    ForceAudit audit;
    audit.diameter = d;
    audit.fluxDensity = s.field.fluxDensity;
    audit.massMagnetisation = massMagnetisationOf(s);
    audit.liquidSpeed = s.auditLiquidSpeed;
    const double rContact = d + s.pairLaw<VanDerWaals>().params.minimumGap; // the Born cut a_0
    const double rCut = s.neighbours.cutoffDiameters * d;
    audit.cutoff = rCut;
    const auto& m = s.models;

    const OneBodyForces oneBody = oneBodyForces(s, d, audit.massMagnetisation);
    audit.rows.push_back({"gravityBuoyancy", m.gravity, oneBody.gravity, 0.0});
    audit.rows.push_back({"magneticGradient", m.magneticGradient, oneBody.magneticGradient, 0.0});
    audit.dragAtLiquidSpeed = oneBody.drag;
    audit.rows.push_back({"drag", m.drag, audit.dragAtLiquidSpeed, 0.0});

    const AuditScene scene = auditScene(s, d, audit.massMagnetisation);
    forEachLawSetting(s.pairLaws, [&](const auto& setting) {
        using Law = typename std::decay_t<decltype(setting)>::Law;
        audit.rows.push_back({Law::auditLabel, setting.on, Law::auditForce(setting.params, scene, rContact),
                              Law::auditForce(setting.params, scene, rCut)});
    });
    audit.rows.push_back(
        {"cake load", m.contact, cakeLoad(s, d, audit.massMagnetisation, particleCount), 0.0});
    audit.rows.push_back({"impact", m.contact, impactForce(s, d), 0.0});
    return audit;
}

double ForceAudit::largestActiveForce() const
{
    double largest = 0.0;
    for (const auto& row : rows)
        if (row.active) largest = std::max(largest, row.atContact);
    return largest;
}

void ForceAudit::print(std::ostream& os) const
{
    const auto flags = os.flags();
    os << "Force audit: d = " << diameter << " m, B = " << fluxDensity << " T, M(B) = "
       << massMagnetisation << " A m^2/kg, pair cut-off " << cutoff << " m, liquid speed "
       << liquidSpeed << " m/s\n";
    os << "  " << std::left << std::setw(24) << "model" << std::setw(8) << "active" << std::right
       << std::setw(14) << "at contact/N" << std::setw(14) << "at cut-off/N" << std::setw(14)
       << "/ drag" << "\n";
    os << std::scientific << std::setprecision(3);
    for (const auto& row : rows) {
        os << "  " << std::left << std::setw(24) << row.model << std::setw(8) << (row.active ? "yes" : "no")
           << std::right << std::setw(14) << row.atContact << std::setw(14) << row.atCutoff;
        if (dragAtLiquidSpeed > 0.0)
            os << std::setw(14) << row.atContact / dragAtLiquidSpeed;
        else
            os << std::setw(14) << "-";
        os << "\n";
    }
    os.flags(flags);
}

double resolveForceScale(const SceneSettings& s, double diameter, Index particleCount)
{
    if (s.contact.forceScale > 0.0) return s.contact.forceScale;
    const double largest = auditForces(s, diameter, particleCount).largestActiveForce();
    if (largest > 0.0) return largest;
    const auto& m = s.models;
    if (!m.gravity && !m.drag && !m.magneticGradient && !m.contact && !s.anyPairLawOn())
        throw std::invalid_argument(
            "magDEM: every force model is off, so nothing sets the contact force scale (S8) or bounds the"
            " time step; switch a model on in forceModels, or set contactProps/forceScale [N] > 0 and"
            " integration/timeStep [s] > 0 for beads that move by their initial velocities alone");
    throw std::invalid_argument("magDEM: contact forceScale is 'auto' but the models that are on give no force"
                                " in this scene (no field, no flow, no gravity?); set contactProps/forceScale"
                                " [N] > 0");
}

namespace {
// Gaps sampled over the scene's gap range (FA1), log-spaced from the Born
// cut a_0 to the pair cut-off: the largest force of a law that is not
// monotone in the gap is found too.
constexpr int gapSamples = 64;

// max over g in [a_0, (c - 1) d] of |F(d, g)| (FA1), F(r) of a law's audit row.
template <class Force>
double largestOverGaps(const SceneSettings& s, double d, Force&& force)
{
    const double smallest = s.pairLaw<VanDerWaals>().params.minimumGap;
    const double widest = std::max(smallest, (s.neighbours.cutoffDiameters - 1.0) * d);
    double largest = 0.0;
    for (int k = 0; k < gapSamples; ++k) {
        const double gap = smallest * std::pow(widest / smallest, double(k) / (gapSamples - 1));
        largest = std::max(largest, force(d + gap));
    }
    return largest;
}

// rho of (FA3) for a force F against F_ref: infinite when only F_ref is 0.
double forceRatio(double force, double reference)
{
    if (reference > 0.0) return force / reference;
    return force > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

// Keeps, for a model, the diameter of the largest ratio.
void consider(ModelDecision& decision, double force, double reference, double d)
{
    const double ratio = forceRatio(force, reference);
    if (decision.diameter > 0.0 && !(ratio > decision.ratio)) return;
    decision.ratio = ratio;
    decision.largestForce = force;
    decision.referenceForce = reference;
    decision.diameter = d;
}
} // namespace

ForceModelChoice chooseForceModels(const SceneSettings& s, const std::vector<double>& diameters)
{
    ForceModelChoice choice;
    choice.threshold = s.models.autoThreshold;
    const auto& m = s.models;
    // (name, droppable, candidate, kept); the pair laws in the registry's order
    std::vector<ModelDecision> decisions = {{"gravity", false, m.gravity, m.gravity},
                                            {"drag", false, m.drag, m.drag},
                                            {"magneticGradient", true, m.magneticGradient, m.magneticGradient}};
    forEachLawSetting(s.pairLaws, [&](const auto& setting) {
        using Law = typename std::decay_t<decltype(setting)>::Law;
        decisions.push_back({Law::name, true, setting.on, setting.on});
    });
    if (diameters.empty()) throw std::invalid_argument("magDEM: forceModels auto needs at least one bead");
    const double M = massMagnetisationOf(s);
    for (const double d : diameters) {
        if (!(d > 0.0)) throw std::invalid_argument("magDEM: forceModels auto needs bead diameters > 0");
        const OneBodyForces oneBody = oneBodyForces(s, d, M);
        // F_ref of (FA2): the largest one-body force on the bead
        const double reference = std::max({oneBody.drag, oneBody.gravity, oneBody.magneticGradient});
        std::size_t k = 0;
        consider(decisions[k++], oneBody.gravity, reference, d);
        consider(decisions[k++], oneBody.drag, reference, d);
        consider(decisions[k++], oneBody.magneticGradient, reference, d);
        const AuditScene scene = auditScene(s, d, M);
        forEachLawSetting(s.pairLaws, [&](const auto& setting) {
            using Law = typename std::decay_t<decltype(setting)>::Law;
            const double largest =
                largestOverGaps(s, d, [&](double r) { return Law::auditForce(setting.params, scene, r); });
            consider(decisions[k++], largest, reference, d);
        });
    }
    for (auto& decision : decisions)
        if (decision.kept && decision.droppable) decision.kept = decision.ratio >= choice.threshold;
    decisions.push_back({"contact", false, m.contact, m.contact});
    choice.decisions = std::move(decisions);
    return choice;
}

void applyForceModelChoice(const ForceModelChoice& choice, SceneSettings& s)
{
    auto& m = s.models;
    for (const auto& decision : choice.decisions) {
        const std::string& name = decision.model;
        if (name == "gravity") m.gravity = decision.kept;
        else if (name == "drag") m.drag = decision.kept;
        else if (name == "magneticGradient") m.magneticGradient = decision.kept;
        else if (name == "contact") m.contact = decision.kept;
        forEachLawSetting(s.pairLaws, [&](auto& setting) {
            using Law = typename std::decay_t<decltype(setting)>::Law;
            if (name == Law::name) setting.on = decision.kept;
        });
    }
    m.automatic = false;
}

std::string ForceModelChoice::keptList() const
{
    std::string list;
    for (const auto& decision : decisions)
        if (decision.kept) list += (list.empty() ? "" : " ") + decision.model;
    return "(" + list + ")";
}

void ForceModelChoice::print(std::ostream& os) const
{
    const auto flags = os.flags();
    std::ostringstream theta; // as the user writes it, e.g. 0.01
    theta << threshold;
    os << "forceModels auto: a model is kept when its largest force over the gap range reaches "
       << theta.str() << " of the largest of drag, gravity-buoyancy and magnetic gradient on the bead"
       << " (doc/theory/forceAudit.md, FA3)\n";
    os << "  " << std::left << std::setw(18) << "model" << std::right << std::setw(12) << "d/m"
       << std::setw(12) << "largest/N" << std::setw(12) << "F_ref/N" << std::setw(12) << "ratio"
       << "  decision\n";
    os << std::scientific << std::setprecision(3);
    for (const auto& d : decisions) {
        os << "  " << std::left << std::setw(18) << d.model << std::right;
        if (d.model == "contact")
            os << std::setw(12) << "-" << std::setw(12) << "-" << std::setw(12) << "-" << std::setw(12) << "-";
        else
            os << std::setw(12) << d.diameter << std::setw(12) << d.largestForce << std::setw(12)
               << d.referenceForce << std::setw(12) << d.ratio;
        if (!d.candidate) os << "  off";
        else if (!d.droppable) os << "  kept (never dropped)";
        else if (d.kept) os << "  kept (ratio >= " << theta.str() << ")";
        else os << "  dropped (ratio < " << theta.str() << ")";
        os << "\n";
    }
    os << "forceModels auto resolved: " << keptList() << "\n";
    os.flags(flags);
}

} // namespace magDEM
