// Tests of Dipole (S6): the textbook configurations, F = -grad U in all three
// components for general orientations, the aligned fast path, Newton's third law.
#include "magDEM/forces/Dipole.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using magDEM::Dipole;
using magDEM::Vec3;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double mu0 = 1.25663706212e-6;
constexpr double r0 = 5e-6;     // one reference diameter
constexpr double mi = 8.1e-13;  // A m^2, about the reference bead at M_eff
constexpr double mj = 3.3e-13;

// 3 mu_0 m_i m_j / (4 pi r^4): the force scale of a pair.
double forceScale(double r, double a, double b) { return 3.0 * mu0 * a * b / (4.0 * pi * std::pow(r, 4)); }

Vec3 unitFromAngles(double theta, double phi)
{
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Separations at several polar angles to the field (z), including the magic
// angle where the aligned radial force changes sign, at several distances.
std::vector<Vec3> separations()
{
    std::vector<Vec3> out;
    const double magic = std::acos(1.0 / std::sqrt(3.0));
    for (double theta : {0.0, 0.5, magic, 1.2, pi / 2, 2.3, pi})
        for (double r : {r0, 1.7 * r0, 3.0 * r0}) out.push_back(r * unitFromAngles(theta, 0.3 + theta));
    return out;
}
} // namespace

TEST(Dipole, HeadToTailAttractsSideBySideRepelsWithHalf)
{
    const Dipole dip;
    const double m = 8.1e-13, r = r0;
    const double attraction = 6.0 * mu0 * m * m / (4.0 * pi * std::pow(r, 4));
    const Vec3 z = Vec3::UnitZ();
    // Head to tail along z: force on i (above j) points to j, -z.
    const Vec3 headTail = dip.force(r * z, m, m, z, z);
    EXPECT_NEAR((headTail + attraction * z).norm(), 0.0, 1e-14 * attraction);
    // Side by side along x: repulsion of half the magnitude, +x.
    const Vec3 sideBySide = dip.force(r * Vec3::UnitX(), m, m, z, z);
    EXPECT_NEAR((sideBySide - 0.5 * attraction * Vec3::UnitX()).norm(), 0.0, 1e-14 * attraction);
    // Energies: -2 mu_0 m^2/(4 pi r^3) and +mu_0 m^2/(4 pi r^3).
    const double u = mu0 * m * m / (4.0 * pi * r * r * r);
    EXPECT_NEAR(dip.energy(r * z, m, m, z, z), -2.0 * u, 1e-14 * u);
    EXPECT_NEAR(dip.energy(r * Vec3::UnitX(), m, m, z, z), u, 1e-14 * u);
}

TEST(Dipole, ForceIsMinusGradientOfEnergy)
{
    // Non-parallel moments from a fixed seed; central differences in each
    // component of rij with step 1e-6 r (truncation ~1e-12, round-off ~1e-10).
    // Tolerance 1e-8 of the pair's force scale on the vector difference.
    const Dipole dip;
    std::mt19937 rng(20240611);
    std::normal_distribution<double> gauss;
    const auto randomUnit = [&] { return Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized(); };
    for (const Vec3& rij : separations()) {
        for (int k = 0; k < 3; ++k) {
            const Vec3 mhatI = k == 0 ? Vec3::UnitZ() : randomUnit();
            const Vec3 mhatJ = k == 0 ? Vec3::UnitZ() : randomUnit();
            const double step = 1e-6 * rij.norm();
            Vec3 minusGrad;
            for (int c = 0; c < 3; ++c) {
                Vec3 rp = rij, rm = rij;
                rp[c] += step;
                rm[c] -= step;
                minusGrad[c] = -(dip.energy(rp, mi, mj, mhatI, mhatJ) - dip.energy(rm, mi, mj, mhatI, mhatJ))
                               / (rp[c] - rm[c]);
            }
            const Vec3 f = dip.force(rij, mi, mj, mhatI, mhatJ);
            EXPECT_NEAR((f - minusGrad).norm(), 0.0, 1e-8 * forceScale(rij.norm(), mi, mj))
                << "rij=" << rij.transpose() << " mhatI=" << mhatI.transpose() << " mhatJ=" << mhatJ.transpose();
        }
        // The aligned fast path against its own energy, moments along z.
        const Vec3 z = Vec3::UnitZ();
        const double step = 1e-6 * rij.norm();
        Vec3 minusGrad;
        for (int c = 0; c < 3; ++c) {
            Vec3 rp = rij, rm = rij;
            rp[c] += step;
            rm[c] -= step;
            minusGrad[c] = -(dip.energyAligned(rp, mi, mj, z) - dip.energyAligned(rm, mi, mj, z)) / (rp[c] - rm[c]);
        }
        EXPECT_NEAR((dip.forceAligned(rij, mi, mj, z) - minusGrad).norm(), 0.0, 1e-8 * forceScale(rij.norm(), mi, mj))
            << "rij=" << rij.transpose();
    }
}

TEST(Dipole, AlignedFastPathEqualsGeneralForm)
{
    const Dipole dip;
    for (const Vec3& mhat : {Vec3(Vec3::UnitZ()), Vec3(Vec3(0.3, -0.2, 1.0).normalized())})
        for (const Vec3& rij : separations()) {
            const double scale = forceScale(rij.norm(), mi, mj);
            EXPECT_NEAR((dip.forceAligned(rij, mi, mj, mhat) - dip.force(rij, mi, mj, mhat, mhat)).norm(), 0.0,
                        1e-14 * scale);
            const double u = scale * rij.norm();
            EXPECT_NEAR(dip.energyAligned(rij, mi, mj, mhat), dip.energy(rij, mi, mj, mhat, mhat), 1e-14 * u);
        }
}

TEST(Dipole, NewtonsThirdLaw)
{
    // Force on j: rji = -rij and the roles of the moments swapped. 1e-14 of
    // the scale (a few ulp of the terms).
    const Dipole dip;
    const Vec3 mhatI = Vec3(0.2, 0.1, 1.0).normalized(), mhatJ = Vec3(-0.4, 0.3, 0.8).normalized();
    for (const Vec3& rij : separations()) {
        const double scale = forceScale(rij.norm(), mi, mj);
        EXPECT_NEAR((dip.force(rij, mi, mj, mhatI, mhatJ) + dip.force(-rij, mj, mi, mhatJ, mhatI)).norm(), 0.0,
                    1e-14 * scale);
        EXPECT_NEAR((dip.forceAligned(rij, mi, mj, mhatI) + dip.forceAligned(-rij, mj, mi, mhatI)).norm(), 0.0,
                    1e-14 * scale);
    }
}

TEST(Dipole, MomentOfASphere)
{
    // |m| = (pi/6) d^3 rho_s M; reference bead at M_eff = 0.39 * 22.6 A m^2/kg.
    const double d = 5e-6, rho = 1400.0, M = 0.39 * 22.6;
    const double expected = pi / 6.0 * d * d * d * rho * M;
    EXPECT_NEAR(Dipole::moment(d, rho, M), expected, 1e-14 * expected);
    // The source's prefactor 3 pi mu_0 rho^2 d_i^3 d_j^3 M_i M_j / (144 r^4) equals
    // 3 mu_0 |m_i||m_j| / (4 pi r^4).
    const double m = Dipole::moment(d, rho, M), r = 1.3 * d;
    const double source = 3.0 * pi * mu0 * rho * rho * std::pow(d, 6) * M * M / (144.0 * std::pow(r, 4));
    EXPECT_NEAR(forceScale(r, m, m), source, 1e-13 * source);
}
