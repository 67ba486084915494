// magDEM: soft-sphere contact, particle-particle and particle-wall.
//
// Description
//     doc/theory/physics.md (S7)-(S11). Overlap lambda = a_i + a_j - r > 0, n from j to
//     i, v = v_i - v_j, v_n = v.n, v_t = v - v_n n, R* = a_i a_j/(a_i + a_j),
//     m_eff = m_i m_j/(m_i + m_j).
//
//     Normal (S7), (S9), clamped so that it never attracts:
//         F_n   = max(0, k_n lambda^1.5 - eta_n v_n) n
//         eta_n = c_n sqrt(9/2 m_eff sqrt(lambda) k_n)
//         U_n   = 2/5 k_n lambda^2.5                 (elastic part, F = -dU/dr)
//
//     Tangential (S10) on the accumulated displacement xi (per-contact history):
//         xi    <- |xi| (xi - (xi.n) n)/|xi - (xi.n) n|   (rotated into the
//                  current tangent plane, length kept, as LIGGGHTS does)
//         xi    <- xi + v_t dt
//         F_t   = -k_t,stat xi - eta_t v_t
//     Coulomb (S11): if |F_t| > mu_stat |F_n| the contact slides:
//         F_t   <- mu_dyn |F_n| F_t/|F_t|,   xi <- -F_t / k_t,dyn
//     |F_n| is the clamped elastic-plus-damping normal force.
//
//     Stiffness, mode forceScale (S8), (S10) (the source's):
//         delta* = allowedOverlapFraction d_ij, d_ij = 2 d_i d_j/(d_i + d_j) = 4 R*
//         k_n = F_max / delta*^1.5,  k_t = mu F_max / delta*  (mu = mu_stat for
//         the spring, mu_dyn for the damper and the reset)
//         eta_t = 2 sqrt(2/7 m_eff k_t,dyn),  c_n = dampingCoefficient
//     Stiffness, mode youngsModulus (Hertz-Mindlin, coefficients identical to
//     LIGGGHTS's hertz + tangential_history for one material):
//         E* = E/(2(1 - nu^2)), G* = E/(4(2 - nu)(1 + nu))
//         k_n = 4/3 E* sqrt(R*),  k_t,stat = k_t,dyn = 8 G* sqrt(R* lambda)
//         c_n = sqrt(10/9) |ln e| / sqrt(ln^2 e + pi^2)   (restitution e)
//         eta_t = c_n sqrt(3 m_eff k_t)
//     so that eta_n = 2 sqrt(5/6) |beta| sqrt(S_n m_eff) and
//     eta_t = 2 sqrt(5/6) |beta| sqrt(S_t m_eff), beta = ln e/sqrt(ln^2 e + pi^2).
//
//     Walls: infinite mass, m_eff = m. forceScale mode: the k_n, k_t and
//     delta* of a pair of two beads like this one (d_ij = d, R* = a/2), so
//     that the filter medium has the pair's k_n (doc/theory/physics.md S8
//     "the same k_n") and reaches F_max at the same overlap delta* = f d.
//     youngsModulus mode: sphere-plane Hertz, R* = a. noSlip (the filter medium): no Coulomb
//     limit, a pure spring-dashpot with k_t,stat. A law with
//     muStatic = muDynamic = 0 is frictionless: no tangential force at all
//     and the history is kept at zero, whatever noSlip says (the liquid
//     surface: noSlip = false with a frictionless Contact).
//
// Usage
//     Contact law;                                        // reference scene
//     const auto c = law.coefficients(ai, aj, mEff);      // once per pair
//     f = law.force(c, n, overlap, vi - vj, history, dt); // every step
//     parts = law.forceParts(c, n, overlap, vc, history, dt); // normal and tangential
//                      (rotation: vc the velocity at the contact point, rotation.md R2)
//
// Documentation: doc/models/contact.md
// SourceFiles: Contact.cpp (constructor: validation, derived constants)
#pragma once

#include "magDEM/core/Types.hpp"
#include "magDEM/forces/RollingResistance.hpp"

#include <algorithm>
#include <cmath>

namespace magDEM {

struct Contact {
    static constexpr const char* name = "contact";

    enum class Stiffness { forceScale, youngsModulus };

    struct Params {
        Stiffness stiffness = Stiffness::forceScale;
        // mode forceScale, (S8)-(S10)
        double forceScale = 2e-9;              // F_max, N (vdW at a_0, the largest force
                                               // of doc/theory/physics.md 7)
        double allowedOverlapFraction = 0.015; // delta*/d_ij, dimensionless
        double dampingCoefficient = 0.3;       // c_n (S9), dimensionless
        // mode youngsModulus (defaults: the LIGGGHTS peer scene, not the source)
        double youngsModulus = 5e6; // E, Pa
        double poissonRatio = 0.3;  // nu, dimensionless
        double restitution = 0.3;   // e, sets c_n in this mode
        // friction, both modes (S11); muStatic = muDynamic = 0: frictionless
        double muStatic = 0.075;
        double muDynamic = 0.025;
        // rolling resistance, with rotation only (doc/models/rollingResistance.md); off
        RollingResistance::Params rollingResistance;
    };

    // Coefficients of one pair (or one particle and a wall). Constant in
    // time for fixed radii and masses: compute once per pair.
    struct PairCoefficients {
        double kn;        // k_n, N/m^1.5
        double etaN;      // eta_n / lambda^(1/4), N s/m^(5/4)
        double ktStatic;  // k_t,stat, N/m (youngsModulus: / sqrt(lambda), N/m^1.5)
        double ktDynamic; // k_t,dyn, as ktStatic
        double etaT;      // eta_t, N s/m (youngsModulus: / lambda^(1/4))
    };

    Contact() : Contact(Params{}) {}
    // Throws std::invalid_argument on parameters outside their ranges.
    explicit Contact(const Params& params);

    const Params& params() const { return p_; }
    double dampingCoefficient() const { return cn_; } // c_n in use (mode youngsModulus: from e)
    bool frictionless() const { return frictionless_; }
    const RollingResistance& rollingResistance() const { return rolling_; }

    // c_n of (S9) equal to LIGGGHTS's hertz damping for restitution e in (0, 1].
    static double dampingCoefficientFromRestitution(double e);

    static double reducedRadius(double ai, double aj) { return ai * aj / (ai + aj); }

    // Velocity of sphere i relative to sphere j at their contact point, n
    // from j to i, with spins wi, wj: (R1), (R2) of doc/models/rotation.md,
    // lever arms a - overlap/2.
    static Vec3 contactPointVelocity(const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj,
                                     double ai, double aj, double overlap, const Vec3& n)
    {
        Vec3 v = vi - vj;
        v -= ((ai - 0.5 * overlap) * wi + (aj - 0.5 * overlap) * wj).cross(n);
        return v;
    }

    // delta* = allowedOverlapFraction d_ij of (S8), m.
    static double allowedOverlap(const Params& p, double ai, double aj)
    {
        return p.allowedOverlapFraction * 4.0 * reducedRadius(ai, aj);
    }
    double allowedOverlap(double ai, double aj) const { return allowedOverlap(p_, ai, aj); }

    double normalStiffness(double ai, double aj) const { return knFromReduced(reducedRadius(ai, aj)); }
    double wallNormalStiffness(double a) const { return knFromReduced(wallReducedRadius(a)); }
    // delta* of the wall contact (forceScale mode), m.
    double wallAllowedOverlap(double a) const { return allowedOverlap(a, a); }

    PairCoefficients coefficients(double ai, double aj, double effectiveMass) const
    {
        return fromReduced(reducedRadius(ai, aj), effectiveMass);
    }
    PairCoefficients wallCoefficients(double a, double mass) const
    {
        return fromReduced(wallReducedRadius(a), mass);
    }

    // Total contact force on i, N. n: unit, from j to i; overlap > 0, m;
    // vRel = v_i - v_j; tangentialDisplacement: this contact's history xi,
    // updated (zero at first touch; the caller drops it when the contact ends).
    [[gnu::always_inline]] Vec3 force(const PairCoefficients& c, const Vec3& n, double overlap,
                                      const Vec3& vRel, Vec3& tangentialDisplacement,
                                      double dt) const
    {
        return evaluate(c, n, overlap, vRel, tangentialDisplacement, dt, true);
    }
    Vec3 force(const Vec3& n, double overlap, const Vec3& vRel, double effectiveMass, double ai,
               double aj, Vec3& tangentialDisplacement, double dt) const
    {
        return evaluate(coefficients(ai, aj, effectiveMass), n, overlap, vRel,
                        tangentialDisplacement, dt, true);
    }

    // The same force split into its normal part F_n n and tangential part
    // F_t (which alone exerts a torque, doc/models/rotation.md R3).
    struct Parts {
        Vec3 normal;
        Vec3 tangential;
    };
    [[gnu::always_inline]] Parts forceParts(const PairCoefficients& c, const Vec3& n,
                                            double overlap, const Vec3& vRel,
                                            Vec3& tangentialDisplacement, double dt,
                                            bool coulomb = true) const
    {
        return evaluateParts(c, n, overlap, vRel, tangentialDisplacement, dt, coulomb);
    }

    // Force on a particle of radius a and the given mass touching a wall.
    // nWall: unit normal into the domain; vRel: particle velocity minus the
    // wall's; noSlip: no Coulomb sliding (the filter medium).
    Vec3 wallForce(const PairCoefficients& c, const Vec3& nWall, double overlap, const Vec3& vRel,
                   Vec3& tangentialDisplacement, double dt, bool noSlip) const
    {
        return evaluate(c, nWall, overlap, vRel, tangentialDisplacement, dt, !noSlip);
    }
    Vec3 wallForce(const Vec3& nWall, double overlap, const Vec3& vRel, double mass, double a,
                   Vec3& tangentialDisplacement, double dt, bool noSlip) const
    {
        return evaluate(wallCoefficients(a, mass), nWall, overlap, vRel, tangentialDisplacement,
                        dt, !noSlip);
    }

    // The contact at rest, linearised for an implicit step of the overdamped
    // integrator (doc/theory/integrators.md, O2): the elastic force (normal
    // k_n lambda^1.5 n and the spring -k_t xi, Coulomb-limited) and the
    // tangent stiffnesses and dampers that resist a further relative
    // displacement. xi is rotated into the tangent plane of n (length kept)
    // and, when the spring exceeds mu_stat F_n, mapped back onto mu_dyn F_n:
    // the contact then slides and has no tangential stiffness or damper.
    struct Linearised {
        Vec3 force;                 // on i, N
        double normalStiffness;     // dF_n/dlambda = 3/2 k_n lambda^0.5, N/m
        double normalDamping;       // eta_n, N s/m
        double tangentialStiffness; // k_t (sliding or frictionless: 0), N/m
        double tangentialDamping;   // eta_t (sliding or frictionless: 0), N s/m
    };
    Linearised linearised(const PairCoefficients& c, const Vec3& n, double overlap, Vec3& xi,
                          bool coulomb) const
    {
        const double sqrtL = std::sqrt(overlap);
        const double quartL = std::sqrt(sqrtL);
        const double fn = c.kn * overlap * sqrtL;
        Linearised l{fn * n, 1.5 * c.kn * sqrtL, c.etaN * quartL, 0.0, 0.0};
        if (frictionless_) {
            xi.setZero();
            return l;
        }
        const double xi2 = xi.squaredNorm();
        xi -= xi.dot(n) * n;
        const double projected2 = xi.squaredNorm();
        if (projected2 > 0.0) xi *= std::sqrt(xi2 / projected2);
        const double sK = hertzTangential_ ? sqrtL : 1.0;
        Vec3 ft = -(c.ktStatic * sK) * xi;
        const double limit = p_.muStatic * fn;
        if (coulomb && ft.squaredNorm() > limit * limit) {
            ft *= p_.muDynamic * fn / ft.norm();
            xi = ft / (-c.ktDynamic * sK);
        } else {
            l.tangentialStiffness = c.ktStatic * sK;
            l.tangentialDamping = c.etaT * (hertzTangential_ ? quartL : 1.0);
        }
        l.force += ft;
        return l;
    }

    // Elastic normal energy 2/5 k_n lambda^2.5, J.
    double normalEnergy(double overlap, double ai, double aj) const
    {
        return 0.4 * normalStiffness(ai, aj) * overlap * overlap * std::sqrt(overlap);
    }
    double wallNormalEnergy(double overlap, double a) const
    {
        return 0.4 * wallNormalStiffness(a) * overlap * overlap * std::sqrt(overlap);
    }

private:
    // R* of a sphere of radius a on a wall (see Walls above).
    double wallReducedRadius(double a) const
    {
        return p_.stiffness == Stiffness::forceScale ? reducedRadius(a, a) : a;
    }

    double knFromReduced(double R) const
    {
        if (p_.stiffness == Stiffness::forceScale) {
            const double delta = p_.allowedOverlapFraction * 4.0 * R;
            return p_.forceScale / (delta * std::sqrt(delta));
        }
        return 4.0 / 3.0 * eStar_ * std::sqrt(R);
    }

    PairCoefficients fromReduced(double R, double m) const
    {
        PairCoefficients c;
        c.kn = knFromReduced(R);
        c.etaN = cn_ * std::sqrt(4.5 * m * c.kn);
        if (p_.stiffness == Stiffness::forceScale) {
            const double delta = p_.allowedOverlapFraction * 4.0 * R;
            c.ktStatic = p_.muStatic * p_.forceScale / delta;
            c.ktDynamic = p_.muDynamic * p_.forceScale / delta;
            c.etaT = 2.0 * std::sqrt(2.0 / 7.0 * m * c.ktDynamic);
        } else {
            c.ktStatic = 8.0 * gStar_ * std::sqrt(R);
            c.ktDynamic = c.ktStatic;
            c.etaT = cn_ * std::sqrt(3.0 * m * c.ktStatic);
        }
        return c;
    }

    [[gnu::always_inline]] Vec3 evaluate(const PairCoefficients& c, const Vec3& n, double overlap,
                                         const Vec3& vRel, Vec3& xi, double dt, bool coulomb) const
    {
        if (frictionless_) return normalForce(c, n, overlap, vRel.dot(n), xi);
        const Parts f = evaluateParts(c, n, overlap, vRel, xi, dt, coulomb);
        return f.normal + f.tangential;
    }

    // Frictionless: the normal force only, the history kept at zero.
    [[gnu::always_inline]] Vec3 normalForce(const PairCoefficients& c, const Vec3& n,
                                            double overlap, double vn, Vec3& xi) const
    {
        const double sqrtL = std::sqrt(overlap);
        const double fn = std::max(0.0, c.kn * overlap * sqrtL - c.etaN * std::sqrt(sqrtL) * vn);
        xi.setZero();
        return fn * n;
    }

    [[gnu::always_inline]] Parts evaluateParts(const PairCoefficients& c, const Vec3& n,
                                               double overlap, const Vec3& vRel, Vec3& xi,
                                               double dt, bool coulomb) const
    {
        const double vn = vRel.dot(n);
        if (frictionless_) return {normalForce(c, n, overlap, vn, xi), Vec3::Zero()};
        const double sqrtL = std::sqrt(overlap);
        const double quartL = std::sqrt(sqrtL);
        const double fn = std::max(0.0, c.kn * overlap * sqrtL - c.etaN * quartL * vn);

        const double xi2 = xi.squaredNorm();
        xi -= xi.dot(n) * n;
        const double projected2 = xi.squaredNorm();
        if (projected2 > 0.0) xi *= std::sqrt(xi2 / projected2);

        const Vec3 vt = vRel - vn * n;
        xi += vt * dt;
        // youngsModulus: k_t grows with sqrt(lambda), eta_t with lambda^(1/4).
        const double sK = hertzTangential_ ? sqrtL : 1.0;
        const double sEta = hertzTangential_ ? quartL : 1.0;
        Vec3 ft = -(c.ktStatic * sK) * xi - (c.etaT * sEta) * vt;
        if (coulomb) {
            const double ft2 = ft.squaredNorm();
            const double limit = p_.muStatic * fn;
            if (ft2 > limit * limit) {
                ft *= p_.muDynamic * fn / std::sqrt(ft2);
                xi = ft / (-c.ktDynamic * sK);
            }
        }
        return {fn * n, ft};
    }

    Params p_;
    double cn_ = 0.0;    // c_n in use
    double eStar_ = 0.0; // E*, Pa (youngsModulus)
    double gStar_ = 0.0; // G*, Pa (youngsModulus)
    bool hertzTangential_ = false;
    bool frictionless_ = false;
    RollingResistance rolling_;
};

} // namespace magDEM
