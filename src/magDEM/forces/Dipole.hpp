// magDEM: magnetic dipole-dipole interaction of point moments.
//
// Description
//     doc/theory/physics.md (S6). Moments m_i = |m_i| mhat_i, rij = x_i - x_j, r = |rij|,
//     n = rij/r, c_i = mhat_i.n, c_j = mhat_j.n, c_ij = mhat_i.mhat_j:
//
//         U     = (mu_0/(4 pi r^3)) |m_i||m_j| (c_ij - 3 c_i c_j)
//         F_i   = -grad_{x_i} U
//               = (3 mu_0 |m_i||m_j| / (4 pi r^4))
//                 [ c_i mhat_j + c_j mhat_i + (c_ij - 5 c_i c_j) n ]
//
//     All moments along one unit vector mhat (the field direction), c = mhat.n:
//
//         U     = (mu_0/(4 pi r^3)) |m_i||m_j| (1 - 3 c^2)
//         F_i   = (3 mu_0 |m_i||m_j| / (4 pi r^4)) [ 2 c mhat + (1 - 5 c^2) n ]
//
//     Head to tail (c = 1) the pair attracts with 6 mu_0 m^2/(4 pi r^4), side
//     by side (c = 0) it repels with half that.
//
//     Moments as vectors (induced dipoles, doc/models/inducedDipoles.md):
//     the general form with m_i, m_j for |m| mhat (forceBetween,
//     energyBetween), and the field of a moment m at r from it (I1),
//
//         B_dip(r, m) = (mu_0/(4 pi r^3)) [ 3 (m.n) n - m ],  n = r/|r|.
//
//     The moment of a bead is |m| = V rho_s M_eff, with M_eff = f M and the
//     scene's dipoleMagnetisationFraction f (0.39 in the source); the
//     external force (S3) uses M itself. No cut-off here: the pair loop
//     truncates.
//
// Usage
//     const double m = Dipole::moment(d, rhoS, 0.39 * M);
//     const Vec3 f = Dipole{}.forceAligned(xi - xj, m, m, Vec3::UnitZ());
//
// Documentation: doc/models/dipole.md
#pragma once

#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"
#include "magDEM/forces/PairLaw.hpp"

#include <cmath>

namespace magDEM {

struct Dipole {
    static constexpr const char* name = "dipole";
    static constexpr const char* auditLabel = "dipole (head to tail)";

    // No parameters: moments are passed per pair (mu_0 is a constant).
    struct Params {};
    template <class P, class Visit>
    static void visitParameters(P&, Visit&&) {}

    Dipole() = default;
    explicit Dipole(const Params&) {}

    // The pair law interface (PairLaw.hpp): the moments of the scene, all
    // along one direction; a monodisperse scene has one pair prefactor.
    struct Evaluator {
        const Dipole* law;
        const double* moment;
        Vec3 direction;
        bool monodisperse;
        double uniformPrefactor;

        const Vec3* momentVector; // induced dipoles, else nullptr

        Vec3 pairForce(const PairGeometry& g) const
        {
            if (momentVector) return law->forceBetween(g.rij, g.invR, momentVector[g.i], momentVector[g.j]);
            const double prefactor = monodisperse ? uniformPrefactor : pairPrefactor(moment[g.i], moment[g.j]);
            return law->forceAlignedFrom(g.rij, g.invR, prefactor, direction);
        }
    };
    Evaluator evaluator(const PairScene& scene) const
    {
        return {this, scene.moment->data(), scene.momentDirection, scene.monodisperse,
                scene.uniformDipolePrefactor, scene.momentVector ? scene.momentVector->data() : nullptr};
    }
    static double auditForce(const Params&, const AuditScene& scene, double r)
    {
        const double m = moment(scene.diameter, scene.solidDensity, scene.dipoleMagnetisation);
        const Vec3& up = scene.fieldDirection;
        return Dipole{}.forceAligned(r * up, m, m, up).norm();
    }

    // mu_0 / (4 pi), T m/A
    static constexpr double muOver4Pi = constants::mu0 / (4.0 * constants::pi);

    // |m| = V rho_s M of a sphere: diameter m, density kg/m^3, M A m^2/kg -> A m^2.
    static double moment(double diameter, double solidDensity, double massMagnetisation)
    {
        return sphereVolume(diameter) * solidDensity * massMagnetisation;
    }

    // Force on i, N. rij = x_i - x_j; mi, mj moment magnitudes, A m^2;
    // mhatI, mhatJ unit directions of the moments.
    Vec3 force(const Vec3& rij, double mi, double mj, const Vec3& mhatI, const Vec3& mhatJ) const
    {
        const double invR = 1.0 / rij.norm();
        const Vec3 n = rij * invR;
        const double ci = mhatI.dot(n);
        const double cj = mhatJ.dot(n);
        const double invR2 = invR * invR;
        const double scale = 3.0 * muOver4Pi * mi * mj * invR2 * invR2;
        return scale * (ci * mhatJ + cj * mhatI + (mhatI.dot(mhatJ) - 5.0 * ci * cj) * n);
    }

    // Pair energy, J; same arguments as force.
    double energy(const Vec3& rij, double mi, double mj, const Vec3& mhatI, const Vec3& mhatJ) const
    {
        const double r = rij.norm();
        const Vec3 n = rij / r;
        return muOver4Pi * mi * mj / (r * r * r) * (mhatI.dot(mhatJ) - 3.0 * mhatI.dot(n) * mhatJ.dot(n));
    }

    // Force on i, N, of the moment vectors mi, mj [A m^2]; invR = 1/|rij|.
    Vec3 forceBetween(const Vec3& rij, double invR, const Vec3& mi, const Vec3& mj) const
    {
        const Vec3 n = rij * invR;
        const double ci = mi.dot(n), cj = mj.dot(n);
        const double invR2 = invR * invR;
        return (3.0 * muOver4Pi * invR2 * invR2) * (ci * mj + cj * mi + (mi.dot(mj) - 5.0 * ci * cj) * n);
    }

    // Pair energy, J, of the moment vectors.
    double energyBetween(const Vec3& rij, const Vec3& mi, const Vec3& mj) const
    {
        const double r = rij.norm();
        const Vec3 n = rij / r;
        return muOver4Pi / (r * r * r) * (mi.dot(mj) - 3.0 * mi.dot(n) * mj.dot(n));
    }

    // B_dip [T] at displacement r from a moment m [A m^2] (header, I1).
    static Vec3 field(const Vec3& r, const Vec3& m)
    {
        const double d = r.norm();
        return fieldAlong(r / d, muOver4Pi / (d * d * d), m);
    }
    // The same for the unit vector n = r/|r| and scale = mu_0 / (4 pi |r|^3).
    static Vec3 fieldAlong(const Vec3& n, double scale, const Vec3& m)
    {
        return scale * (3.0 * m.dot(n) * n - m);
    }

    // Both moments along the unit vector mhat (the common case: the field).
    Vec3 forceAligned(const Vec3& rij, double mi, double mj, const Vec3& mhat) const
    {
        return forceAlignedFrom(rij, 1.0 / rij.norm(), pairPrefactor(mi, mj), mhat);
    }

    // 3 mu_0 |m_i||m_j| / (4 pi), N m^4: the pair's constant in forceAligned.
    static double pairPrefactor(double mi, double mj) { return 3.0 * muOver4Pi * mi * mj; }

    // forceAligned for a pair loop that has invR = 1/|rij| and the pair's
    // prefactor already (the same value to the last bit).
    Vec3 forceAlignedFrom(const Vec3& rij, double invR, double prefactor, const Vec3& mhat) const
    {
        const Vec3 n = rij * invR;
        const double c = mhat.dot(n);
        const double invR2 = invR * invR;
        const double scale = prefactor * invR2 * invR2;
        return scale * (2.0 * c * mhat + (1.0 - 5.0 * c * c) * n);
    }

    double energyAligned(const Vec3& rij, double mi, double mj, const Vec3& mhat) const
    {
        const double r = rij.norm();
        const double c = mhat.dot(rij) / r;
        return muOver4Pi * mi * mj / (r * r * r) * (1.0 - 3.0 * c * c);
    }
};

} // namespace magDEM
