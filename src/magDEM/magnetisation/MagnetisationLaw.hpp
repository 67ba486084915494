// magDEM: anhysteretic mass magnetisation M(B) of the beads, doc/theory/physics.md 4.
//
// Description
//     Interface of the magnetisation laws. M is mass-specific (A m^2/kg;
//     rho_s M is the volume magnetisation). A law is evaluated once per step
//     (or when B changes), never per particle pair, so a virtual call is fine
//     here; the result feeds MagneticGradient (S3) and, times the scene's
//     dipoleMagnetisationFraction, the dipole moments (S6).
//
//     Laws: Langevin (langevin), Tabulated (tabulated); selection by name in
//     MagnetisationFactory.hpp.
#pragma once

namespace magDEM {

class MagnetisationLaw {
public:
    virtual ~MagnetisationLaw() = default;

    // Mass magnetisation at flux density B (T), A m^2/kg.
    virtual double massMagnetisation(double B) const = 0;
    virtual const char* typeName() const = 0;
};

} // namespace magDEM
