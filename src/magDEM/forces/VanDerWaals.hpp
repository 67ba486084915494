// magDEM: van der Waals attraction between two spheres (Hamaker, exact).
//
// Description
//     Exact sphere-sphere Hamaker interaction, doc/theory/physics.md (S5). With
//     r the centre distance, s = a_i + a_j, t = |a_i - a_j|,
//     P = r^2 - s^2, Q = r^2 - t^2:
//
//         U(r) = -(H_0/6) [ 2 a_i a_j / P + 2 a_i a_j / Q + ln(P/Q) ]
//         F(r) = -dU/dr = -(H_0/6) 64 a_i^3 a_j^3 r / (P^2 Q^2)   (along n)
//
//     Born cut: the gap h = r - s is never taken below minimumGap a_0.
//     With r_f = s + a_0 and r_c = max(r, r_f):
//
//         F(r) = F(r_c)                       (constant below the floor)
//         U(r) = U(r_c) + F(r_c) (r_c - r)    (linear continuation)
//
//     so that F = -dU/dr holds at every r > 0 and U is continuous.
//
//     Limits: Derjaguin (h << a) F -> -H_0 R_eff / (6 h^2), R_eff = a_i a_j/s;
//     London (r >> s) U -> -(16/9) H_0 a_i^3 a_j^3 / r^6.
//
//     P and Q are evaluated as (r - s)(r + s) and (r - t)(r + t), which keeps
//     full relative precision at nanometre gaps, and ln(P/Q) as
//     log1p(-4 a_i a_j / Q). The three energy terms still cancel to
//     ~(s/r)^4 of their size far away: U keeps ~1e-16 (r/s)^4 relative
//     accuracy (1e-14 at the 3-diameter cut-off); F has no cancellation.
//
// Usage
//     VanDerWaals vdw({1e-20, 1e-9});
//     const double f = vdw.radialForce(r, ai, aj); // < 0: attractive
//
// Documentation: doc/models/vanDerWaals.md
#pragma once

#include "magDEM/forces/PairLaw.hpp"

#include <algorithm>
#include <cmath>

namespace magDEM {

struct VanDerWaals {
    static constexpr const char* name = "vanDerWaals";
    static constexpr const char* auditLabel = "vanDerWaals";

    struct Params {
        double hamaker = 1e-20;   // H_0, J
        double minimumGap = 1e-9; // a_0, m: Born cut, smallest gap used
    };

    template <class P, class Visit>
    static void visitParameters(P& p, Visit&& visit)
    {
        visit("hamaker", p.hamaker, 0.0, 1e-17);
        visit("minimumGap", p.minimumGap, 1e-12, 1e-6);
    }

    VanDerWaals() = default;
    explicit VanDerWaals(const Params& params) : p_(params) {}

    // The pair law interface (PairLaw.hpp): central, no per-bead data.
    using Evaluator = VanDerWaals;
    const Evaluator& evaluator(const PairScene&) const { return *this; }
    static double auditForce(const Params& p, const AuditScene& scene, double r)
    {
        const double a = 0.5 * scene.diameter;
        return std::abs(VanDerWaals(p).radialForce(r, a, a));
    }

    const Params& params() const { return p_; }

    // Force on i along n = (x_i - x_j)/r, N; negative (attractive).
    double radialForce(double r, double ai, double aj) const
    {
        return forceAt(std::max(r, ai + aj + p_.minimumGap), ai, aj);
    }

    // Pair energy, J; the linear continuation below the Born floor.
    double energy(double r, double ai, double aj) const
    {
        const double rc = std::max(r, ai + aj + p_.minimumGap);
        const double s = ai + aj;
        const double t = std::abs(ai - aj);
        const double P = (rc - s) * (rc + s);
        const double Q = (rc - t) * (rc + t);
        const double twoAiAj = 2.0 * ai * aj;
        // ln(P/Q) = ln(1 + (P - Q)/Q), P - Q = -4 a_i a_j: no rounding of P/Q ~ 1.
        const double u = -(p_.hamaker / 6.0) * (twoAiAj / P + twoAiAj / Q + std::log1p(-2.0 * twoAiAj / Q));
        return u + forceAt(rc, ai, aj) * (rc - r);
    }

private:
    double forceAt(double r, double ai, double aj) const
    {
        const double s = ai + aj;
        const double t = std::abs(ai - aj);
        const double P = (r - s) * (r + s);
        const double Q = (r - t) * (r + t);
        const double aa = ai * aj;
        return -(p_.hamaker / 6.0) * 64.0 * (aa * aa * aa) * r / (P * P * Q * Q);
    }

    Params p_;
};

} // namespace magDEM
