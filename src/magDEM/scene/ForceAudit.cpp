#include "magDEM/scene/ForceAudit.hpp"

#include "magDEM/forces/External.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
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
} // namespace

ForceAudit auditForces(const SceneSettings& s, double d, Index particleCount)
{
    ForceAudit audit;
    audit.diameter = d;
    audit.fluxDensity = s.field.fluxDensity;
    audit.massMagnetisation = makeMagnetisationLaw(s.magnetisationLaw, s.magnetisation)->massMagnetisation(s.field.fluxDensity);
    audit.liquidSpeed = s.auditLiquidSpeed;
    const double rContact = d + s.pairLaw<VanDerWaals>().params.minimumGap; // the Born cut a_0
    const double rCut = s.neighbours.cutoffDiameters * d;
    audit.cutoff = rCut;
    const auto& m = s.models;

    const GravityBuoyancy gravity{{s.solidDensity, s.liquidDensity, s.gravity}};
    audit.rows.push_back({"gravityBuoyancy", m.gravity, gravity.force(d).norm(), 0.0});
    const MagneticGradient gradient{{s.solidDensity, s.field.gradient * s.field.direction}};
    audit.rows.push_back({"magneticGradient", m.magneticGradient,
                          gradient.force(d, audit.massMagnetisation).norm(), 0.0});
    const StokesDrag stokes{{s.viscosity}};
    audit.dragAtLiquidSpeed = stokes.coefficient(d) * s.auditLiquidSpeed;
    audit.rows.push_back({"drag", m.drag, audit.dragAtLiquidSpeed, 0.0});

    AuditScene scene;
    scene.diameter = d;
    scene.solidDensity = s.solidDensity;
    scene.dipoleMagnetisation = s.dipoleMagnetisationFraction * audit.massMagnetisation;
    scene.fieldDirection = s.field.direction;
    forEachLawSetting(s.pairLaws, [&](const auto& setting) {
        using Law = typename std::decay_t<decltype(setting)>::Law;
        audit.rows.push_back({Law::auditLabel, setting.on, Law::auditForce(setting.params, scene, rContact),
                              Law::auditForce(setting.params, scene, rCut)});
    });
    audit.rows.push_back(
        {"cake load", m.contact, cakeLoad(s, d, audit.massMagnetisation, particleCount), 0.0});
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
    if (!(largest > 0.0))
        throw std::invalid_argument("magDEM: contact forceScale is 'auto' but no active force gives a scale;"
                                    " set contact forceScale [N] > 0");
    return largest;
}

} // namespace magDEM
