// Tests of DoubleLayer (S4): derived constants against independent
// evaluations, F = -dU/dr, symmetry, Born floor, validation.
#include "magDEM/forces/DoubleLayer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

using magDEM::DoubleLayer;

namespace {
constexpr double a0 = 1e-9;
const std::vector<std::pair<double, double>> radii = {
    {2.5e-6, 2.5e-6}, {2.5e-6, 1.0e-6}, {0.6e-6, 4.0e-6}};

double minusEnergyDerivative(const DoubleLayer& law, double r, double ai, double aj, double step)
{
    const double rp = r + step;
    const double rm = r - step;
    return -(law.energy(rp, ai, aj) - law.energy(rm, ai, aj)) / (rp - rm);
}
} // namespace

TEST(DoubleLayer, DebyeLengthOfTheReferenceScene)
{
    // Hand evaluation with CODATA 2018 constants typed here (not the
    // library's): lambda_D = sqrt(eps_r eps_0 k T / (e^2 N_A 1000 * 2 z^2 c)).
    const double epsilon0 = 8.8541878128e-12, kB = 1.380649e-23, e = 1.602176634e-19, NA = 6.02214076e23;
    const double kT = kB * 298.15;
    const double lambda = std::sqrt(78.5 * epsilon0 * kT / (e * e * NA * 1000.0 * 2.0 * 1e-7));
    const DoubleLayer dl; // reference scene: c = 1e-7 mol/l, z = 1, eps_r = 78.5, 25 C
    EXPECT_NEAR(dl.debyeLength(), lambda, 1e-12 * lambda);
    // 30-digit evaluation (mpmath) of the same formula: 9.61983003119903e-7 m.
    EXPECT_NEAR(dl.debyeLength(), 9.61983003119903e-7, 1e-10 * 9.62e-7);
    EXPECT_NEAR(dl.debyeLength(), 0.96e-6, 0.01e-6); // "about 0.96 um"
    // gamma = tanh(z e zeta/(4kT)) = -0.0486138297980508 (mpmath), n_inf = 1000 N_A c.
    EXPECT_NEAR(dl.gamma(), -0.0486138297980508, 1e-14);
    EXPECT_NEAR(dl.ionNumberDensity(), 6.02214076e19, 1e-15 * 6.02214076e19);
}

TEST(DoubleLayer, ContactForceOfTheReferenceScene)
{
    // At contact (gap = a_0 = 1 nm) between two reference beads (a = 2.5 um):
    // hand evaluation of (S4) with the constants typed here, and the 30-digit
    // value 3.37360579688243e-13 N (mpmath). Tolerance 1e-9 relative.
    const double epsilon0 = 8.8541878128e-12, kB = 1.380649e-23, e = 1.602176634e-19, NA = 6.02214076e23;
    const double pi = 3.14159265358979323846;
    const double kT = kB * 298.15;
    const double gamma = std::tanh(e * -5e-3 / (4.0 * kT));
    const double nInf = 1000.0 * NA * 1e-7;
    const double kappa = std::sqrt(e * e * 2.0 * nInf / (78.5 * epsilon0 * kT));
    const double a = 2.5e-6, r = 2.0 * a + a0;
    const double hand = 128.0 * pi * kT * nInf * gamma * gamma * a * a / (kappa * kappa)
                        * std::exp(-kappa * a0) * (1.0 / (r * r) + kappa / r);
    const DoubleLayer dl;
    EXPECT_NEAR(dl.radialForce(r, a, a), hand, 1e-9 * hand);
    EXPECT_NEAR(dl.radialForce(r, a, a), 3.37360579688243e-13, 1e-9 * 3.37e-13);
    // Energy at contact, mpmath: 2.72179251929487e-19 J.
    EXPECT_NEAR(dl.energy(r, a, a), 2.72179251929487e-19, 1e-9 * 2.72e-19);
}

TEST(DoubleLayer, ForceIsMinusEnergyDerivative)
{
    const DoubleLayer dl;
    for (const auto& [ai, aj] : radii) {
        const double dMax = 2.0 * std::max(ai, aj);
        for (double gap : {0.5 * a0, 0.9 * a0, 1.5 * a0, 1e-8, 1e-7, 1e-6, dMax, 3.0 * dMax}) {
            const double r = ai + aj + gap;
            const double step = 1e-6 * std::max(gap, a0); // as for vdW: tolerance 1e-6 relative
            const double f = dl.radialForce(r, ai, aj);
            EXPECT_NEAR(minusEnergyDerivative(dl, r, ai, aj, step), f, 1e-6 * std::abs(f))
                << "ai=" << ai << " aj=" << aj << " gap=" << gap;
            EXPECT_GT(f, 0.0); // like charges repel at every distance (corrected sign)
        }
    }
}

TEST(DoubleLayer, SymmetricInTheRadiiAndFlooredAtMinimumGap)
{
    const DoubleLayer dl;
    for (const auto& [ai, aj] : radii) {
        for (double gap : {0.5 * a0, 1e-7, 1e-5}) {
            const double r = ai + aj + gap;
            EXPECT_DOUBLE_EQ(dl.radialForce(r, ai, aj), dl.radialForce(r, aj, ai));
            EXPECT_DOUBLE_EQ(dl.energy(r, ai, aj), dl.energy(r, aj, ai));
        }
        const double rFloor = ai + aj + a0;
        const double fFloor = dl.radialForce(rFloor, ai, aj);
        for (double gap : {0.5 * a0, 0.0})
            EXPECT_EQ(dl.radialForce(ai + aj + gap, ai, aj), fFloor);
        const double r = ai + aj + 0.25 * a0;
        const double expected = dl.energy(rFloor, ai, aj) + fFloor * (rFloor - r);
        EXPECT_NEAR(dl.energy(r, ai, aj), expected, 1e-12 * expected);
    }
}

TEST(DoubleLayer, ScreenedOverOneDebyeLength)
{
    // Far from contact (h >> 1/kappa, r ~ const) F(h + lambda_D)/F(h) -> 1/e
    // times the slowly varying (1/r^2 + kappa/r)/r factor, computed here.
    const DoubleLayer dl;
    const double a = 2.5e-6, k = dl.kappa(), L = dl.debyeLength();
    const double r1 = 2.0 * a + 5.0 * L, r2 = r1 + L;
    const double geometry = (1.0 / (r2 * r2) + k / r2) / (1.0 / (r1 * r1) + k / r1);
    EXPECT_NEAR(dl.radialForce(r2, a, a) / dl.radialForce(r1, a, a), std::exp(-1.0) * geometry, 1e-13);
}

TEST(DoubleLayer, RejectsNonPhysicalParameters)
{
    DoubleLayer::Params p;
    p.ionConcentration = 0.0;
    EXPECT_THROW(DoubleLayer{p}, std::invalid_argument);
    p = {};
    p.temperature = -1.0;
    EXPECT_THROW(DoubleLayer{p}, std::invalid_argument);
    p = {};
    p.valence = 0;
    EXPECT_THROW(DoubleLayer{p}, std::invalid_argument);
}
