// magDEM: the force audit of a scene — the characteristic magnitude of each
// force model for two particles of the scene's mean diameter: at contact
// (gap = minimum distance a_0), at the pair cut-off, and against the Stokes
// drag at the scene's liquid speed. Printed at start-up so that a user sees
// which models matter and which can be switched off.
//
// The row "cake load" is what a bead at the filter medium carries when all
// beads lie in the cake (doc/models/contact.md, (C-L)): the pressure across
// the cake p_c (SceneSettings::auditCakePressure) plus the bed's one-body
// forces per area, N |F_g + F_m| / A (submerged weight and magnetic
// gradient force: a lift presses the bed onto the liquid surface), on the
// area d^2 of one bead of the bottom layer:
//     F_load = (p_c + N |F_g + F_m| / A) d^2
// It is active with contact: the contacts must hold it. The row "impact"
// (doc/theory/forceAudit.md, (FA4)) is the contact force that stops a bead
// arriving at the liquid speed on the medium within the allowed overlap:
//     F_impact = (5/4) m v^2 / delta*,  delta* = allowedOverlapFraction d
// also active with contact (at high pressure it exceeds the cake load).
//
// forceModels auto (doc/theory/forceAudit.md, (FA1)-(FA3)): the audit keeps
// a droppable model (magneticGradient and the pair laws) when its largest
// force over the scene's diameters and gap range reaches a fraction of the
// largest of drag, gravity-buoyancy and the magnetic gradient force on a
// bead; gravity, drag and contact are always kept.
#pragma once

#include "magDEM/scene/SceneSettings.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace magDEM {

struct AuditRow {
    std::string model;
    bool active = false;
    double atContact = 0.0; // |F| [N] (one-body forces: their value)
    double atCutoff = 0.0;  // |F| [N] at the pair cut-off (0 for one-body forces)
};

struct ForceAudit {
    double diameter = 0.0;         // [m]
    double fluxDensity = 0.0;      // [T]
    double massMagnetisation = 0.0;// M(B) [A m^2/kg]
    double liquidSpeed = 0.0;      // [m/s]
    double dragAtLiquidSpeed = 0.0;// 3 pi eta d v [N]
    double cutoff = 0.0;           // [m], centre to centre
    std::vector<AuditRow> rows;

    // Largest active force at contact: the default contact force scale F_max (S8).
    double largestActiveForce() const;
    void print(std::ostream& os) const;
};

// particleCount: the N of the bed's weight (0: the weight is left out).
ForceAudit auditForces(const SceneSettings& settings, double diameter, Index particleCount = 0);

// The contact force scale of (S8): the given one, or when it is <= 0 the
// largest active force of the audit (the cake load included).
double resolveForceScale(const SceneSettings& settings, double diameter, Index particleCount = 0);

// One model's decision under forceModels auto (FA3).
struct ModelDecision {
    std::string model;           // its name in forceModels
    bool droppable = true;       // false: gravity, drag, contact (always kept)
    bool candidate = true;       // on in the settings
    bool kept = true;
    double largestForce = 0.0;   // max_g |F_k(d, g)| at the deciding diameter [N] (FA1)
    double referenceForce = 0.0; // F_ref(d) there [N] (FA2)
    double ratio = 0.0;          // rho_k of (FA3); infinite when F_ref = 0 < F_k
    double diameter = 0.0;       // the bead diameter that gave the largest ratio [m]
};

struct ForceModelChoice {
    double threshold = 0.0; // theta of (FA3)
    std::vector<ModelDecision> decisions; // in the order of forceModels' names
    // "(gravity drag ...)": the models kept, as an explicit forceModels list
    std::string keptList() const;
    void print(std::ostream& os) const;
};

// forceModels auto: the decision (FA1)-(FA3) on the models of `settings`
// that are on, for pairs of equal beads of each of `diameters` (the
// scene's smallest, mean and largest), at settings.models.autoThreshold.
ForceModelChoice chooseForceModels(const SceneSettings& settings, const std::vector<double>& diameters);

// Switches off the dropped models; the settings are resolved (no longer auto).
void applyForceModelChoice(const ForceModelChoice& choice, SceneSettings& settings);

} // namespace magDEM
