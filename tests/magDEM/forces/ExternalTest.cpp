// Tests of the one-body laws (S1)-(S3) against hand evaluations.
#include "magDEM/forces/External.hpp"

#include <gtest/gtest.h>

#include <cmath>

using magDEM::GravityBuoyancy;
using magDEM::MagneticGradient;
using magDEM::StokesDrag;
using magDEM::Vec3;

namespace {
constexpr double pi = 3.14159265358979323846;
double volume(double d) { return pi * d * d * d / 6.0; }
} // namespace

TEST(GravityBuoyancy, WeightMinusBuoyancy)
{
    // (S1) V (rho_s - rho_l) g, relative 1e-14; along -z; zero when neutrally buoyant.
    const GravityBuoyancy law; // 1400 / 1000 kg/m^3, g = -9.81 z
    for (double d : {1e-6, 5e-6, 2e-5}) {
        const Vec3 expected(0.0, 0.0, -volume(d) * 400.0 * 9.81);
        EXPECT_NEAR((law.force(d) - expected).norm(), 0.0, 1e-14 * expected.norm());
    }
    const GravityBuoyancy neutral({1000.0, 1000.0, Vec3(0.0, 0.0, -9.81)});
    EXPECT_EQ(neutral.force(5e-6), Vec3::Zero());
}

TEST(StokesDrag, CoefficientAndForce)
{
    // (S2) 3 pi eta d (u_f - v), relative 1e-15.
    const StokesDrag law; // eta = 1e-3 Pa s
    const double d = 5e-6, c = 3.0 * pi * 1e-3 * d;
    EXPECT_NEAR(law.coefficient(d), c, 1e-15 * c);
    const Vec3 u(0.0, 0.0, -0.06), v(1e-4, -2e-4, 3e-4);
    EXPECT_NEAR((law.force(d, u, v) - c * (u - v)).norm(), 0.0, 1e-15 * c * (u - v).norm());
    // Stokes relaxation time of the reference bead, doc/theory/physics.md 7: ~1.9e-6 s (10%).
    const double tau = 1400.0 * volume(d) / law.coefficient(d);
    EXPECT_NEAR(tau, 1.9e-6, 0.19e-6);
}

TEST(MagneticGradient, VolumeMagnetisationTimesGradient)
{
    // (S3) V rho_s M grad|B|, relative 1e-14, points up the gradient.
    const MagneticGradient law({1400.0, Vec3(0.0, 0.0, 3.82)});
    const double d = 5e-6, M = 17.3;
    const Vec3 expected(0.0, 0.0, volume(d) * 1400.0 * M * 3.82);
    EXPECT_NEAR((law.force(d, M) - expected).norm(), 0.0, 1e-14 * expected.norm());
    EXPECT_EQ(law.force(d, 0.0), Vec3::Zero());
}
