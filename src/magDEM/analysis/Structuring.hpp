// magDEM: how strongly the field structures a cake, and the scale-up
// filtration curve.
//
// Description
//     doc/theory/physics.md (S19), (S20); doc/theory/cakeAnalysis.md (C18)-(C20).
//
//     Structuring parameter, hydrodynamic over magnetic dipole energy (S19):
//
//         E_S = 432 eta v / (mu_0 rho_s^2 M^2 d)
//
//     eta liquid viscosity (Pa s), v filtrate velocity (m/s), rho_s solid
//     density (kg/m^3), M mass magnetisation M(B) (A m^2/kg), d particle
//     diameter (m). Classes (C18): E_S < 1 ordered, 1 <= E_S <= 10 partly
//     structured, E_S > 10 unstructured.
//
//     Magnetophoretic factor (S20), floored at 0 (C19):
//
//         phi_m = max(0, (|grad B_crit| M_crit - |grad B| M) / (|grad B_crit| M_crit))
//
//     Extended Ruth law, filtration curve t/V over filtrate volume V (S20) (C20):
//
//         t/V = eta kappa r_c phi_m V / (2 A^2 dp) + eta R_m / (A dp)
//
// Usage
//     const double es = structuringParameter(1e-3, 0.06, 1400.0, 22.6, 5e-6);
//     classifyStructure(es);                         // partlyStructured
//     ExtendedRuthLaw law{A, kappa, rc, Rm, dp, eta, phiM};
//     const double tOverV = law.timePerVolume(V);
//
// Documentation: doc/theory/cakeAnalysis.md
// SourceFiles: Structuring.cpp
#pragma once

namespace magDEM {

// (S19), dimensionless.
double structuringParameter(double viscosity, double velocity, double solidDensity,
                            double massMagnetisation, double diameter);

enum class StructureClass { ordered, partlyStructured, unstructured };

// (C18): E_S < 1 ordered, 1 <= E_S <= 10 partly structured, else (and NaN)
// unstructured.
StructureClass classifyStructure(double structuringParameter);
const char* structureClassName(StructureClass c); // "ordered", "partlyStructured", "unstructured"

// (S20) phi_m in [0, 1]; gradients in T/m, magnetisations in A m^2/kg.
// Throws std::invalid_argument if |grad B_crit| M_crit is not positive.
double magnetophoreticFactor(double fieldGradient, double massMagnetisation,
                             double criticalFieldGradient, double criticalMassMagnetisation);

// (S20) t/V(V) at constant pressure difference.
struct ExtendedRuthLaw {
    double area = 1.0;                  // A, m^2
    double cakeVolumeRatio = 0.0;       // kappa, m^3 cake per m^3 filtrate
    double specificResistance = 0.0;    // r_c, 1/m^2
    double mediumResistance = 0.0;      // R_m, 1/m
    double pressureDifference = 1.0;    // dp, Pa
    double viscosity = 1e-3;            // eta, Pa s
    double magnetophoreticFactor = 1.0; // phi_m

    // eta kappa r_c phi_m / (2 A^2 dp), s/m^6
    double slope() const;
    // eta R_m / (A dp), s/m^3
    double intercept() const;
    // t/V, s/m^3, at filtrate volume V (m^3)
    double timePerVolume(double filtrateVolume) const;
    // t, s
    double time(double filtrateVolume) const;
};

} // namespace magDEM
