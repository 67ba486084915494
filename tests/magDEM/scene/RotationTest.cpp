// Rotation of the spheres (SceneSettings::rotation, doc/models/rotation.md):
// rolling on the filter medium against the analytic sliding-to-rolling
// transition, conservation of linear and angular momentum in an oblique
// frictional collision, the exact decay under rotational Stokes drag, and
// rotation off leaving trajectories as they were.
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace magDEM;

namespace {

constexpr double g = 9.81;

// Dry spheres (no liquid), Hertz-Mindlin contact with Coulomb friction mu.
SceneSettings drySpheres(double mu)
{
    SceneSettings s;
    s.liquidDensity = 0.0;
    s.solidDensity = 2500.0;
    s.models = ModelSelection{};
    s.models.drag = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.contact.stiffness = Contact::Stiffness::youngsModulus;
    s.contact.youngsModulus = 5e6;
    s.contact.poissonRatio = 0.3;
    s.contact.restitution = 0.5;
    s.contact.muStatic = s.contact.muDynamic = mu;
    s.walls.liquidSurface = false;
    s.integration.timeStep = 1e-6;
    s.rotation = true;
    return s;
}

Vec3 linearMomentum(const Particles& p)
{
    Vec3 sum = Vec3::Zero();
    for (Index i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i];
    return sum;
}

// sum of m x cross v + I omega about the origin
Vec3 angularMomentum(const Particles& p)
{
    Vec3 sum = Vec3::Zero();
    for (Index i = 0; i < p.size(); ++i)
        sum += p.mass[i] * p.position[i].cross(p.velocity[i])
               + sphereMomentOfInertia(p.mass[i], p.diameter[i]) * p.angularVelocity[i];
    return sum;
}

bool bitwiseEqual(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

} // namespace

TEST(Rotation, SlidingSphereRollsAtFiveSeventhsOfItsSpeedAfterTheAnalyticTime)
{
    // A sphere launched sliding at v0 (omega = 0) on the filter medium with
    // Coulomb friction mu: friction decelerates it by mu g and spins it up
    // until the contact point rests, at t = 2 v0/(7 mu g), v = 5/7 v0
    // (I = m d^2/10). Tolerance 1 %, for the overlap under the weight
    // (lever a - lambda, lambda/a ~ 6e-4) and the step.
    const double mu = 0.3, v0 = 0.1, d = 1e-3, a = 0.5 * d;
    SceneSettings s = drySpheres(mu);
    s.domain.hi = Vec3(0.02, 0.02, 0.01);
    s.walls.filterMediumSliding = true;
    // start at the static overlap of the Hertz wall contact (no bounce):
    // m g = 4/3 E/(2 (1 - nu^2)) sqrt(a) lambda^1.5
    const double mass = s.solidDensity * constants::pi * d * d * d / 6.0;
    const double kn = 4.0 / 3.0 * s.contact.youngsModulus / (2.0 * (1.0 - 0.09)) * std::sqrt(a);
    const double lambda = std::pow(mass * g / kn, 2.0 / 3.0);
    Particles p;
    p.add(Vec3(0.005, 0.01, a - lambda), d, s.solidDensity, Vec3(v0, 0.0, 0.0));
    Simulation sim(s, p);

    const double tRolling = 2.0 * v0 / (7.0 * mu * g);
    double tStick = -1.0;
    while (sim.time() < 2.0 * tRolling) {
        sim.step();
        const Particles& q = sim.particles();
        const double lever = q.position[0].z(); // contact point on the wall plane z = 0
        const double slip = q.velocity[0].x() - lever * q.angularVelocity[0].y();
        if (tStick < 0.0 && slip < 1e-3 * v0) tStick = sim.time();
    }
    const Particles& q = sim.particles();
    EXPECT_NEAR(tStick, tRolling, 0.01 * tRolling);
    EXPECT_NEAR(q.velocity[0].x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
    EXPECT_NEAR(q.angularVelocity[0].y() * a, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

class ObliqueCollision : public testing::TestWithParam<double> {};

TEST_P(ObliqueCollision, ConservesLinearAndAngularMomentum)
{
    // Two spinning spheres of 1 mm and GetParam() (1.5 mm: the lever arms
    // differ; 1 mm: the monodisperse path) hit off-centre in free space (no
    // walls, no gravity, bounded axes): friction exchanges spin and orbital
    // angular momentum. Sum of m v and of m x cross v + I omega are conserved
    // to round-off: relative 1e-11 over the 3000 steps (a lever arm off by
    // the overlap would miss by ~1e-3).
    SceneSettings s = drySpheres(0.5);
    s.models.gravity = false;
    s.walls.filterMedium = false;
    s.domain.periodicX = s.domain.periodicY = false;
    s.domain.hi = Vec3(0.02, 0.02, 0.02);
    Particles p;
    p.add(Vec3(0.0092, 0.0100, 0.0100), 1.0e-3, s.solidDensity, Vec3(0.2, 0.0, 0.01));
    p.add(Vec3(0.0105, 0.0104, 0.0101), GetParam(), s.solidDensity, Vec3(-0.1, 0.0, 0.0));
    p.angularVelocity[0] = Vec3(3.0, -20.0, 40.0);
    p.angularVelocity[1] = Vec3(-5.0, 10.0, 0.0);
    Simulation sim(s, p);
    const Particles& q = sim.particles();
    const Vec3 P0 = linearMomentum(q), L0 = angularMomentum(q);
    const Vec3 spinBefore = q.angularVelocity[0];
    for (int k = 0; k < 3000; ++k) sim.step(); // 3 ms: approach, contact, separation
    const double rSeparation = (q.position[0] - q.position[1]).norm();
    ASSERT_GT(rSeparation, 0.5 * (q.diameter[0] + q.diameter[1])) << "still in contact";
    ASSERT_GT((q.angularVelocity[0] - spinBefore).norm(), 1.0) << "friction did not act";

    double orbitalScale = 0.0;
    for (Index i = 0; i < q.size(); ++i)
        orbitalScale += q.mass[i] * q.position[i].norm() * q.velocity[i].norm();
    const double momentumScale = q.mass[0] * 0.2;
    EXPECT_LT((linearMomentum(q) - P0).norm(), 1e-11 * momentumScale);
    EXPECT_LT((angularMomentum(q) - L0).norm(), 1e-11 * orbitalScale);
}

INSTANTIATE_TEST_SUITE_P(Rotation, ObliqueCollision, testing::Values(1.5e-3, 1.0e-3));

TEST(Rotation, SpinDecaysExactlyUnderRotationalStokesDrag)
{
    // Torque -pi eta d^3 omega, I = m d^2/10: omega(t) = omega0 exp(-t/tau),
    // tau = rho_s d^2/(60 eta) = 5.8e-7 s, below the step: the exponential
    // integrator is exact (relative 1e-12) at any step.
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 4e-5);
    s.models = ModelSelection{};
    s.models.gravity = s.models.magneticGradient = s.models.contact = false;
    s.switchOffPairLaws();
    s.walls.filterMedium = s.walls.liquidSurface = false;
    s.integration.timeStep = 1e-6;
    s.rotation = true;
    const double d = 5e-6;
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 2e-5), d, s.solidDensity);
    const Vec3 omega0(1e3, -2e3, 5e2);
    p.angularVelocity[0] = omega0;
    Simulation sim(s, p);
    const double tau = s.solidDensity * d * d / (60.0 * s.viscosity);
    for (int k = 1; k <= 5; ++k) {
        sim.step();
        const Vec3 expected = omega0 * std::exp(-sim.time() / tau);
        EXPECT_LT((sim.particles().angularVelocity[0] - expected).norm(), 1e-12 * expected.norm())
            << "step " << k;
    }
    EXPECT_EQ(sim.particles().velocity[0], Vec3::Zero()); // spin alone does not move it
}

TEST(Rotation, IntegratorWithoutRotationIsRefused)
{
    SceneSettings s;
    s.rotation = true;
    s.integration.integrator = "ABM3";
    Particles p;
    p.add(Vec3(0.5, 0.5, 0.5), 5e-6, 1400.0);
    EXPECT_THROW(Simulation(s, p), std::invalid_argument);
}

namespace {

// A small frictional bed falling on the filter medium (contacts, walls, spin).
Particles fallingBed(SceneSettings s, const std::vector<Vec3>& spin, int steps)
{
    s.domain.hi = Vec3(6e-3, 6e-3, 0.01);
    s.integration.timeStep = 1e-5; // 30 ms in 3000 steps: the bed lands and collapses
    Particles p;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i)
                p.add(Vec3(1.2e-3 * (i + 0.5) + 1e-4 * (j % 2), 1.2e-3 * (j + 0.5),
                           1.2e-3 * (k + 0.5) + 5e-5 * (i % 3)),
                      1e-3 * (1.0 + 0.05 * ((i + j + k) % 3)), s.solidDensity,
                      Vec3(0.01 * (i - 2), 0.02 * (j % 2), -0.05));
    if (!spin.empty()) p.angularVelocity = spin;
    Simulation sim(s, p);
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.particles();
}

} // namespace

TEST(Rotation, OffLeavesSpinOutOfTheContactsAndUntouched)
{
    // Rotation off: spins are not integrated and do not enter the contacts,
    // so a bed with given spins moves exactly as one without (bitwise), and
    // spins of zero stay zero whatever the friction does.
    SceneSettings s = drySpheres(0.5);
    s.rotation = false;
    const Particles still = fallingBed(s, {}, 3000);
    std::vector<Vec3> spin(100);
    for (std::size_t i = 0; i < spin.size(); ++i) spin[i] = Vec3(10.0 * i, -5.0, 3.0);
    const Particles spinning = fallingBed(s, spin, 3000);
    EXPECT_TRUE(bitwiseEqual(still.position, spinning.position));
    EXPECT_TRUE(bitwiseEqual(still.velocity, spinning.velocity));
    for (const Vec3& w : still.angularVelocity) EXPECT_EQ(w, Vec3::Zero());
    // the given spins, reordered with the particles, are kept as they were
    for (Index i = 0; i < spinning.size(); ++i)
        EXPECT_EQ(spinning.angularVelocity[i], spin[spinning.id[i]]);
}

TEST(Rotation, FrictionlessBedMovesTheSameWithRotationOnAndOff)
{
    // Without friction no torque acts: rotation on must give the trajectory
    // of rotation off bit for bit (the switch changes only tangential terms).
    SceneSettings s = drySpheres(0.0);
    s.rotation = false;
    const Particles off = fallingBed(s, {}, 3000);
    s.rotation = true;
    const Particles on = fallingBed(s, {}, 3000);
    EXPECT_TRUE(bitwiseEqual(off.position, on.position));
    EXPECT_TRUE(bitwiseEqual(off.velocity, on.velocity));
    for (const Vec3& w : on.angularVelocity) EXPECT_EQ(w, Vec3::Zero());
}

TEST(Rotation, FrictionalBedSpinsWithRotationOn)
{
    // The counterpart of the two tests above: with friction and rotation on
    // the spheres do spin and the trajectory differs from rotation off.
    SceneSettings s = drySpheres(0.5);
    const Particles on = fallingBed(s, {}, 3000);
    s.rotation = false;
    const Particles off = fallingBed(s, {}, 3000);
    double largestSpin = 0.0;
    for (const Vec3& w : on.angularVelocity) largestSpin = std::max(largestSpin, w.norm());
    EXPECT_GT(largestSpin, 1.0); // rad/s
    EXPECT_FALSE(bitwiseEqual(off.velocity, on.velocity));
}
