// The orders of magnitude of doc/theory/physics.md section 7 (reference scene, d = 5 um,
// rho_s = 1400 kg/m^3) reproduced by the force laws. Section 7 rounds to one
// or two digits: tolerance 10% where it gives two, and "rounds to" where it
// gives one.
#include "magDEM/forces/Dipole.hpp"
#include "magDEM/forces/DoubleLayer.hpp"
#include "magDEM/forces/External.hpp"
#include "magDEM/forces/VanDerWaals.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace magDEM;

namespace {
constexpr double d = 5e-6, a = 2.5e-6, rhoS = 1400.0, MS = 22.6, a0 = 1e-9;
} // namespace

TEST(ForceOrdersOfMagnitude, BeadVolumeMassAndRelaxationTime)
{
    const double V = sphereVolume(d), m = rhoS * V;
    EXPECT_NEAR(V, 6.5e-17, 0.65e-17);
    EXPECT_NEAR(m, 9.2e-14, 0.92e-14);
    EXPECT_NEAR(m / StokesDrag{}.coefficient(d), 1.9e-6, 0.19e-6);
}

TEST(ForceOrdersOfMagnitude, GravityMinusBuoyancy)
{
    EXPECT_NEAR(GravityBuoyancy{}.force(d).norm(), 2.6e-13, 0.26e-13);
}

TEST(ForceOrdersOfMagnitude, MagneticGradientAtSaturation)
{
    // M = M_S, grad B = 3.82 T/m: 7.9e-12 N, balancing Stokes drag at 1.6e-4 m/s.
    const double f = MagneticGradient({rhoS, Vec3(0.0, 0.0, 3.82)}).force(d, MS).norm();
    EXPECT_NEAR(f, 7.9e-12, 0.79e-12);
    EXPECT_NEAR(f / StokesDrag{}.coefficient(d), 1.6e-4, 0.16e-4);
}

TEST(ForceOrdersOfMagnitude, VanDerWaalsAtMinimumDistance)
{
    EXPECT_NEAR(std::abs(VanDerWaals{}.radialForce(d + a0, a, a)), 2e-9, 0.2e-9);
}

TEST(ForceOrdersOfMagnitude, DipoleHeadToTailInContactAtSaturation)
{
    // M_eff = 0.39 M_S, moments along z, centres one diameter apart along z.
    const double m = Dipole::moment(d, rhoS, 0.39 * MS);
    const Vec3 z = Vec3::UnitZ();
    EXPECT_NEAR(Dipole{}.forceAligned(d * z, m, m, z).norm(), 6e-10, 0.6e-10);
}

TEST(ForceOrdersOfMagnitude, DoubleLayerAtContact)
{
    // "3e-13 N (lambda_D ~ 1 um)": one significant digit, so the value must
    // round to 3e-13 ([2.5, 3.5) e-13) and lambda_D to 1 um (10%).
    const DoubleLayer dl;
    const double f = dl.radialForce(d + a0, a, a);
    EXPECT_GE(f, 2.5e-13);
    EXPECT_LT(f, 3.5e-13);
    EXPECT_NEAR(dl.debyeLength(), 1e-6, 0.1e-6);
}
