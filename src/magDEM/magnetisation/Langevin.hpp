// magDEM: Langevin magnetisation curve of superparamagnetic beads.
//
// Description
//     M(B) = M_S L(x),  x = 3 chi_0 H / (rho_s M_S),  H = B / mu_0,
//     L(x) = coth(x) - 1/x  (odd; a continued fraction for |x| < 2, no cancellation).
//
//     M_S is the mass saturation magnetisation (A m^2/kg), chi_0 the initial
//     volume susceptibility (dimensionless), rho_s the solid density: the
//     initial slope is dM/dB = chi_0 / (mu_0 rho_s). The source gives M_S
//     only; chi_0 = 1 is an assumption of this project (see
//     doc/models/langevin.md), to be replaced by a measured value or a
//     Tabulated curve.
#pragma once

#include "magDEM/magnetisation/MagnetisationLaw.hpp"

namespace magDEM {

class Langevin final : public MagnetisationLaw {
public:
    static constexpr const char* name = "langevin";

    struct Params {
        double saturation = 22.6;          // M_S, A m^2/kg
        double initialSusceptibility = 1.0; // chi_0, volume, dimensionless (assumed)
        double solidDensity = 1400.0;       // rho_s, kg/m^3
    };

    Langevin() : Langevin(Params{}) {}
    // Throws std::invalid_argument unless all three parameters are positive.
    explicit Langevin(const Params& params);

    const Params& params() const { return p_; }
    double massMagnetisation(double B) const override;
    const char* typeName() const override { return name; }

    // L(x) = coth(x) - 1/x, accurate to a few ulp near 0.
    static double langevinFunction(double x);

private:
    Params p_;
    double xPerTesla_ = 0.0; // x / B = 3 chi_0 / (mu_0 rho_s M_S), 1/T
};

} // namespace magDEM
