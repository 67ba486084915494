// magDEM: electrostatic double-layer repulsion between like spheres.
//
// Description
//     Linear superposition approximation, doc/theory/physics.md (S4), with the sign of
//     the source's bracket corrected (like charges repel at every distance):
//
//         U(r) = A a_i a_j exp(-kappa h) / r,       h = r - a_i - a_j
//         F(r) = -dU/dr = A a_i a_j exp(-kappa h) (1/r^2 + kappa/r)   (along n)
//         A    = 128 pi k T n_inf gamma^2 / kappa^2                   (J/m)
//
//     gamma = tanh(z e zeta / (4 k T)), n_inf = 1000 N_A c (ions of one
//     species per m^3), kappa^2 = e^2 N_A 1000 (2 z^2 c) / (eps_r eps_0 k T)
//     (both ion species of the z:z electrolyte). Like particles: one zeta for
//     all, so gamma_i gamma_j = gamma^2.
//
//     Born cut as for VanDerWaals: with r_c = max(r, a_i + a_j + a_0),
//     F(r) = F(r_c) and U(r) = U(r_c) + F(r_c) (r_c - r), so F = -dU/dr
//     everywhere.
//
// Usage
//     DoubleLayer dl;                      // reference scene of doc/theory/physics.md 6
//     const double f = dl.radialForce(r, ai, aj); // > 0: repulsive
//
// Documentation: doc/models/doubleLayer.md
// SourceFiles: DoubleLayer.cpp (constructor: validation, derived constants)
#pragma once

#include "magDEM/forces/PairLaw.hpp"

#include <algorithm>
#include <cmath>

namespace magDEM {

struct DoubleLayer {
    static constexpr const char* name = "doubleLayer";
    static constexpr const char* auditLabel = "doubleLayer";

    struct Params {
        double zetaPotential = -5e-3;       // zeta, V (the same for all particles)
        double ionConcentration = 1e-7;     // c, mol/l of the z:z electrolyte
        int valence = 1;                    // z
        double relativePermittivity = 78.5; // eps_r of the liquid
        double temperature = 298.15;        // T, K
        double minimumGap = 1e-9;           // a_0, m: Born cut, smallest gap used
    };

    // The user settings; minimumGap is van der Waals' (one Born cut a_0).
    template <class P, class Visit>
    static void visitParameters(P& p, Visit&& visit)
    {
        visit("zetaPotential", p.zetaPotential, -1.0, 1.0);
        visit("ionConcentration", p.ionConcentration, 1e-12, 10.0);
        visit("valence", p.valence, 1, 4);
        visit("relativePermittivity", p.relativePermittivity, 1.0, 1e3);
        visit("temperature", p.temperature, 1.0, 1e4);
    }

    DoubleLayer() : DoubleLayer(Params{}) {}
    // Throws std::invalid_argument on a non-positive concentration,
    // valence, permittivity or temperature, or a negative minimumGap.
    explicit DoubleLayer(const Params& params);

    // The pair law interface (PairLaw.hpp): central, no per-bead data.
    using Evaluator = DoubleLayer;
    const Evaluator& evaluator(const PairScene&) const { return *this; }
    static double auditForce(const Params& p, const AuditScene& scene, double r)
    {
        const double a = 0.5 * scene.diameter;
        return std::abs(DoubleLayer(p).radialForce(r, a, a));
    }

    const Params& params() const { return p_; }
    double debyeLength() const { return 1.0 / kappa_; } // lambda_D, m
    double kappa() const { return kappa_; }             // 1/m
    double gamma() const { return gamma_; }             // tanh(z e zeta/(4kT))
    double ionNumberDensity() const { return nInf_; }   // n_inf, 1/m^3
    double prefactor() const { return prefactor_; }     // A, J/m

    // Force on i along n = (x_i - x_j)/r, N; positive (repulsive).
    double radialForce(double r, double ai, double aj) const
    {
        return forceAt(std::max(r, ai + aj + p_.minimumGap), ai, aj);
    }

    // Pair energy, J; the linear continuation below the Born floor.
    double energy(double r, double ai, double aj) const
    {
        const double rc = std::max(r, ai + aj + p_.minimumGap);
        const double u = prefactor_ * (ai * aj) * std::exp(-kappa_ * (rc - (ai + aj))) / rc;
        return u + forceAt(rc, ai, aj) * (rc - r);
    }

private:
    double forceAt(double r, double ai, double aj) const
    {
        const double e = prefactor_ * (ai * aj) * std::exp(-kappa_ * (r - (ai + aj)));
        return e * (1.0 / r + kappa_) / r;
    }

    Params p_;
    double kappa_ = 0.0;
    double gamma_ = 0.0;
    double nInf_ = 0.0;
    double prefactor_ = 0.0;
};

} // namespace magDEM
