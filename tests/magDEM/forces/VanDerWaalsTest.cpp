// Tests of VanDerWaals (S5): consistency (F = -dU/dr, symmetry, Born floor)
// and the two analytic limits of the exact Hamaker sphere-sphere law.
#include "magDEM/forces/VanDerWaals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using magDEM::VanDerWaals;

namespace {
constexpr double H0 = 1e-20;
constexpr double a0 = 1e-9;

// Radius pairs: monodisperse reference bead (d = 5 um) and polydisperse pairs.
const std::vector<std::pair<double, double>> radii = {
    {2.5e-6, 2.5e-6}, {2.5e-6, 1.0e-6}, {0.6e-6, 4.0e-6}};

// -dU/dr by central differences, dividing by the step actually taken.
template <class Law>
double minusEnergyDerivative(const Law& law, double r, double ai, double aj, double step)
{
    const double rp = r + step;
    const double rm = r - step;
    return -(law.energy(rp, ai, aj) - law.energy(rm, ai, aj)) / (rp - rm);
}
} // namespace

TEST(VanDerWaals, ForceIsMinusEnergyDerivative)
{
    const VanDerWaals vdw({H0, a0});
    for (const auto& [ai, aj] : radii) {
        const double dMax = 2.0 * std::max(ai, aj);
        // From inside the Born floor (0.5 a_0) to 3 diameters.
        for (double gap : {0.5 * a0, 0.9 * a0, 1.5 * a0, 1e-8, 1e-7, 1e-6, dMax, 3.0 * dMax}) {
            const double r = ai + aj + gap;
            // Step 1e-6 of the gap (the length on which F varies): truncation
            // ~1e-12, round-off ~1e-10 relative. Tolerance 1e-6 relative.
            const double step = 1e-6 * std::max(gap, a0);
            const double f = vdw.radialForce(r, ai, aj);
            EXPECT_NEAR(minusEnergyDerivative(vdw, r, ai, aj, step), f, 1e-6 * std::abs(f))
                << "ai=" << ai << " aj=" << aj << " gap=" << gap;
            EXPECT_LT(f, 0.0); // attractive at every distance
        }
    }
}

TEST(VanDerWaals, SymmetricInTheRadii)
{
    // Newton's third law: the force on j is the same scalar along -n.
    const VanDerWaals vdw({H0, a0});
    for (const auto& [ai, aj] : radii)
        for (double gap : {0.5 * a0, 1e-7, 1e-5}) {
            const double r = ai + aj + gap;
            EXPECT_DOUBLE_EQ(vdw.radialForce(r, ai, aj), vdw.radialForce(r, aj, ai));
            EXPECT_DOUBLE_EQ(vdw.energy(r, ai, aj), vdw.energy(r, aj, ai));
        }
}

TEST(VanDerWaals, DerjaguinNearField)
{
    // h << a: F -> -H_0 R_eff/(6 h^2), R_eff = ai aj/(ai + aj); the relative
    // corrections are O(h/a), so within 1% at h = 1e-3 a. No Born floor here.
    const VanDerWaals vdw({H0, 0.0});
    for (const auto& [ai, aj] : radii) {
        const double h = 1e-3 * std::min(ai, aj);
        const double rEff = ai * aj / (ai + aj);
        const double derjaguin = -H0 * rEff / (6.0 * h * h);
        EXPECT_NEAR(vdw.radialForce(ai + aj + h, ai, aj) / derjaguin, 1.0, 1e-2)
            << "ai=" << ai << " aj=" << aj;
    }
}

TEST(VanDerWaals, LondonFarField)
{
    // Series of the exact energy in 1/r^2 (s = ai + aj, t = |ai - aj|,
    // s^2 - t^2 = 4 ai aj, s^2 + t^2 = 2(ai^2 + aj^2)): the r^-2 and r^-4
    // terms cancel, and
    //   U = -(H_0/6)(32/3) ai^3 aj^3 / r^6 [1 + 3 (ai^2 + aj^2)/r^2 + O(r^-4)]
    //     = -(16/9) H_0 ai^3 aj^3 / r^6 [...]            (London, r^-6)
    //   F = -dU/dr = -(32/3) H_0 ai^3 aj^3 / r^7 [1 + 4 (ai^2 + aj^2)/r^2 + O(r^-4)]
    // Checked: the first correction to within 10 (s/r)^4 (the next order).
    const VanDerWaals vdw({H0, a0});
    for (const auto& [ai, aj] : radii) {
        const double s = ai + aj;
        const double a3 = ai * ai * ai * aj * aj * aj;
        for (double r : {10.0 * s, 30.0 * s, 100.0 * s, 1000.0 * s}) {
            const double c = (ai * ai + aj * aj) / (r * r);
            const double tolerance = 10.0 * std::pow(s / r, 4);
            const double london = -(32.0 / 3.0) * H0 * a3 / std::pow(r, 7);
            EXPECT_NEAR(vdw.radialForce(r, ai, aj) / london - 1.0, 4.0 * c, tolerance) << "r/s=" << r / s;
            // The energy's terms cancel to ~(s/r)^4/3 of their size: checked
            // where that leaves > 9 digits (r <= 30 s).
            if (r <= 30.0 * s) {
                const double londonU = -(16.0 / 9.0) * H0 * a3 / std::pow(r, 6);
                EXPECT_NEAR(vdw.energy(r, ai, aj) / londonU - 1.0, 3.0 * c, tolerance) << "r/s=" << r / s;
            }
        }
    }
}

TEST(VanDerWaals, BornFloorKeepsForceConstant)
{
    const VanDerWaals vdw({H0, a0});
    for (const auto& [ai, aj] : radii) {
        const double rFloor = ai + aj + a0;
        const double fFloor = vdw.radialForce(rFloor, ai, aj);
        for (double gap : {0.99 * a0, 0.5 * a0, 0.0, -0.1 * ai})
            EXPECT_EQ(vdw.radialForce(ai + aj + gap, ai, aj), fFloor) << "gap=" << gap;
        // Below the floor U is the linear continuation U(r_f) + F(r_f)(r_f - r)
        // (relative 1e-12: one rounding of a sum).
        const double uFloor = vdw.energy(rFloor, ai, aj);
        const double r = ai + aj + 0.25 * a0;
        const double expected = uFloor + fFloor * (rFloor - r);
        EXPECT_NEAR(vdw.energy(r, ai, aj), expected, 1e-12 * std::abs(expected));
        // Above the floor the force grows towards it (the floor cuts a singularity).
        EXPECT_GT(std::abs(fFloor), std::abs(vdw.radialForce(rFloor + 0.5 * a0, ai, aj)));
    }
}
