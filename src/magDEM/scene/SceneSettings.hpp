// magDEM: every setting of a scene, in SI units, with the reference scene of
// doc/theory/physics.md section 6 as defaults. The OpenFOAM side fills it from
// constant/magDEMProperties; tests and benchmarks fill it directly.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/forces/Contact.hpp"
#include "magDEM/forces/PairLawRegistry.hpp"
#include "magDEM/magnetisation/InducedDipoles.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"

#include <string>
#include <tuple>
#include <vector>

namespace magDEM {

// Which one-body and contact models a scene uses (the pair laws acting
// across a gap: SceneSettings::pairLaws). A model that is off costs nothing.
struct ModelSelection {
    bool gravity = true;          // (S1) gravity and buoyancy
    bool drag = true;             // (S2) linear drag against the liquid
    bool magneticGradient = true; // (S3) external gradient force
    bool contact = true;          // (S7)-(S11) particle-particle and walls
    // forceModels auto: the models that are on are candidates, and the
    // audit keeps those whose force reaches autoThreshold of the bead's
    // largest one-body force (ForceAudit.hpp, chooseForceModels)
    bool automatic = false;
    double autoThreshold = 0.01;
};

struct MagneticField {
    double fluxDensity = 0.0;           // |B| [T]
    double gradient = 0.0;              // d|B|/dz [T/m], along `direction`
    Vec3 direction = Vec3::UnitZ();     // field (and moment) direction
};

struct WallSettings {
    bool filterMedium = true;   // contact wall at domain.lo.z, no sliding
    bool liquidSurface = true;  // frictionless wall at domain.hi.z (moves with the filtrate)
    bool filterMediumSliding = false; // the filter medium with the Coulomb limit (S11)
};

struct IntegrationSettings {
    std::string integrator = "exponentialVerlet"; // or "ABM3" (the source's)
    double timeStep = 0.0;       // [s]; 0: from the mobility rule (S15)
    double timeStepFactor = 0.2; // K of (S15)
    int slowInterval = 100;      // steps between neighbour rebuilds / moment updates
    // overdampedImplicit: the largest change of a near gap (a contact's
    // overlap, or a gap below half the skin) in one step, in allowed
    // overlaps of the smallest bead (doc/theory/integrators.md, O5)
    double gapStepFraction = 0.25;
};

struct NeighbourSettings {
    double cutoffDiameters = 3.0; // pair cut-off, centre to centre, in mean diameters of the pair
    double skinDiameters = 0.3;   // Verlet skin, in the largest diameter
};

struct SceneSettings {
    Domain domain;
    double solidDensity = 1400.0;  // rho_s [kg/m^3]
    double liquidDensity = 1000.0; // rho_l [kg/m^3]
    double viscosity = 1e-3;       // eta [Pa s]
    Vec3 gravity{0.0, 0.0, -9.81}; // [m/s^2]

    ModelSelection models;
    MagneticField field;
    std::string magnetisationLaw = "langevin"; // see magnetisationLawNames()
    MagnetisationSettings magnetisation;       // parameters of each law
    double dipoleMagnetisationFraction = 0.39; // M_eff / M for (S6)
    // The dipole moments: of the applied field (fixed) or induced by the
    // local field, solved self-consistently (doc/models/inducedDipoles.md).
    InducedDipoleSettings inducedDipoles;
    // The pair laws acting across a gap, one entry per row of the registry
    // (PairLawRegistry.hpp): on or off, and their parameters. A law that is
    // off runs no stage of the pair loop.
    PairLawSettings pairLaws;
    Contact::Params contact;
    // Rotation of the spheres (doc/models/rotation.md): angular velocities
    // integrated from the contact torques, the contact velocity includes
    // them, and with drag the rotational Stokes torque acts. Off: as the
    // source, tangential forces act on translation only.
    bool rotation = false;
    WallSettings walls;
    IntegrationSettings integration;
    NeighbourSettings neighbours;
    // Liquid velocity used by the force audit to weigh drag [m/s].
    double auditLiquidSpeed = 0.0;
    // The largest pressure the flow puts across the cake [Pa] (set by the
    // flow model): with the bed's weight, the load a bead at the filter
    // medium carries (ForceAudit.hpp), which forceScale 'auto' includes.
    double auditCakePressure = 0.0;
    // Threads of the pair loop (OpenMP builds; 1: serial). Results depend on
    // the count only through the order of the force sums (round-off), and
    // are reproducible for a fixed count.
    int threads = 1;

    template <class Law>
    LawSetting<Law>& pairLaw() { return std::get<LawSetting<Law>>(pairLaws); }
    template <class Law>
    const LawSetting<Law>& pairLaw() const { return std::get<LawSetting<Law>>(pairLaws); }
    // Whether any pair law acting across a gap is on (the pair cut-off then
    // reaches beyond contact).
    bool anyPairLawOn() const
    {
        return std::apply([](const auto&... law) { return (law.on || ...); }, pairLaws);
    }
    void switchOffPairLaws()
    {
        std::apply([](auto&... law) { ((law.on = false), ...); }, pairLaws);
    }
};

} // namespace magDEM
