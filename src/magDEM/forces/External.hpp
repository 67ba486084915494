// magDEM: one-body (external) forces on a particle of diameter d.
//
// Description
//     GravityBuoyancy  (S1)  F = V (rho_s - rho_l) g,         V = pi d^3/6
//     StokesDrag       (S2)  F = 3 pi eta d (u_f - v)
//     MagneticGradient (S3)  F = V rho_s M(B) grad|B|
//
//     M(B) is the mass magnetisation (A m^2/kg) of the magnetisation law,
//     evaluated once per step for the scene's B (magnetisation/); the
//     external force uses M itself, not the dipoles' M_eff.
//
// Usage
//     const Vec3 f = GravityBuoyancy{}.force(d) + StokesDrag{}.force(d, uf, v)
//                  + MagneticGradient{}.force(d, law.massMagnetisation(B));
//
// Documentation: doc/models/gravityBuoyancy.md, stokesDrag.md, magneticGradient.md
#pragma once

#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

namespace magDEM {

struct GravityBuoyancy {
    static constexpr const char* name = "gravityBuoyancy";

    struct Params {
        double solidDensity = 1400.0;     // rho_s, kg/m^3
        double liquidDensity = 1000.0;    // rho_l, kg/m^3
        Vec3 g{0.0, 0.0, -9.81};          // gravitational acceleration, m/s^2
    };

    GravityBuoyancy() = default;
    explicit GravityBuoyancy(const Params& params) : p_(params) {}
    const Params& params() const { return p_; }

    // Weight minus buoyancy, N.
    Vec3 force(double diameter) const
    {
        return (sphereVolume(diameter) * (p_.solidDensity - p_.liquidDensity)) * p_.g;
    }

private:
    Params p_;
};

struct StokesDrag {
    static constexpr const char* name = "stokesDrag";

    struct Params {
        double viscosity = 1e-3; // eta, Pa s
    };

    StokesDrag() = default;
    explicit StokesDrag(const Params& params) : p_(params) {}
    const Params& params() const { return p_; }

    // 3 pi eta d, kg/s (the drag is linear in v: integrators may treat it implicitly).
    double coefficient(double diameter) const { return 3.0 * constants::pi * p_.viscosity * diameter; }

    // pi eta d^3, N m s: the torque -pi eta d^3 omega on a sphere spinning at
    // omega in a quiescent liquid (doc/models/rotation.md, R5).
    double rotationalCoefficient(double diameter) const
    {
        return constants::pi * p_.viscosity * diameter * diameter * diameter;
    }

    // Drag on a particle moving at v in liquid of local velocity uFluid, N.
    Vec3 force(double diameter, const Vec3& uFluid, const Vec3& v) const
    {
        return coefficient(diameter) * (uFluid - v);
    }

private:
    Params p_;
};

struct MagneticGradient {
    static constexpr const char* name = "magneticGradient";

    struct Params {
        double solidDensity = 1400.0; // rho_s, kg/m^3
        Vec3 gradB{0.0, 0.0, 3.82};   // grad|B|, T/m (reference scene at B = 0.1 T)
    };

    MagneticGradient() = default;
    explicit MagneticGradient(const Params& params) : p_(params) {}
    const Params& params() const { return p_; }

    // massMagnetisation: M(B), A m^2/kg. Returns N.
    Vec3 force(double diameter, double massMagnetisation) const
    {
        return (sphereVolume(diameter) * p_.solidDensity * massMagnetisation) * p_.gradB;
    }

private:
    Params p_;
};

} // namespace magDEM
