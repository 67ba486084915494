// Rolling resistance, the constant directional torque model
// (doc/models/rollingResistance.md): the law's bounds and power, a sphere
// rolling on the filter medium stopping at the distance of the torque
// balance (RR5), a sphere on a held sphere holding below the limit angle
// (RR6) and rolling above it as the equation of motion (RR7) says, spin
// that only ever loses energy, and the refused settings.
#include "magDEM/core/Random.hpp"
#include "magDEM/forces/RollingResistance.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace magDEM;

namespace {

constexpr double g = 9.81;
constexpr double d = 1e-3, a = 0.5 * d;

RollingResistance::Params constantTorque(double coefficient)
{
    return {RollingResistance::Model::constantTorque, coefficient};
}

// Dry spheres (no liquid, no drag), Hertz-Mindlin contact with friction mu,
// rotation on, the rolling resistance mu_r.
SceneSettings drySpheres(double mu, double muR)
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
    s.contact.rollingResistance = constantTorque(muR);
    s.walls.liquidSurface = false;
    s.integration.timeStep = 1e-6;
    s.rotation = true;
    s.domain.periodicX = s.domain.periodicY = false;
    s.domain.hi = Vec3(0.02, 0.02, 0.02);
    return s;
}

double beadMass(const SceneSettings& s) { return s.solidDensity * constants::pi * d * d * d / 6.0; }

// The static Hertz overlap under the normal load fn for the reduced radius R:
// fn = 4/3 E/(2 (1 - nu^2)) sqrt(R) lambda^1.5.
double staticOverlap(const SceneSettings& s, double fn, double R)
{
    const double nu = s.contact.poissonRatio;
    const double kn = 4.0 / 3.0 * s.contact.youngsModulus / (2.0 * (1.0 - nu * nu)) * std::sqrt(R);
    return std::pow(fn / kn, 2.0 / 3.0);
}

Index indexOf(const Particles& p, ParticleId id)
{
    for (Index i = 0; i < p.size(); ++i)
        if (p.id[i] == id) return i;
    return -1;
}

// A bead resting on a held bead of the same size, its centre tilted by phi
// from the vertical (x-z plane) at the static overlap of its weight's normal part.
Particles beadOnHeldBead(const SceneSettings& s, double phi)
{
    const double lambda = staticOverlap(s, beadMass(s) * g * std::cos(phi), 0.5 * a);
    const Vec3 below(0.01, 0.01, 0.005);
    Particles p;
    p.add(below, d, s.solidDensity);
    p.frozen[0] = 1;
    p.add(below + (d - lambda) * Vec3(std::sin(phi), 0.0, std::cos(phi)), d, s.solidDensity);
    return p;
}

// The tilt of the upper bead's centre from the vertical through the held one.
double tilt(const Particles& p)
{
    const Vec3 r = p.position[indexOf(p, 1)] - p.position[indexOf(p, 0)];
    return std::atan2(r.x(), r.z());
}

double rotationalEnergy(const Particles& p)
{
    double e = 0.0;
    for (Index i = 0; i < p.size(); ++i)
        e += 0.5 * sphereMomentOfInertia(p.mass[i], p.diameter[i]) * p.angularVelocity[i].squaredNorm();
    return e;
}

} // namespace

TEST(RollingResistance, TorqueOpposesRollingWithinItsBoundsAndIgnoresTwisting)
{
    // (RR1)-(RR3) on random contacts: M_r is tangential, |M_r| <= mu_r R_r
    // |F_n| and <= I_r |omega_r|/dt, equal to the first bound when the
    // second is larger, and M_r . (omega_i - omega_j) <= 0 (RR4).
    const RollingResistance law(constantTorque(0.3));
    Random random(7);
    const auto vector = [&] { return Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)); };
    for (int k = 0; k < 1000; ++k) {
        const Vec3 n = vector().normalized();
        const Vec3 spin = 100.0 * vector();
        const double fn = random.uniform(0.0, 1e-3), R = random.uniform(1e-6, 1e-3);
        const double inertia = random.uniform(1e-16, 1e-12), dt = 1e-6;
        const Vec3 m = law.torque(n, spin, fn, R, inertia, dt);
        const Vec3 rolling = spin - spin.dot(n) * n;
        const double limit = 0.3 * R * fn, stopping = inertia * rolling.norm() / dt;
        EXPECT_LE(std::abs(m.dot(n)), 1e-12 * m.norm() + 1e-300);
        EXPECT_LE(m.dot(spin), 0.0);
        EXPECT_NEAR(m.norm(), std::min(limit, stopping), 1e-12 * std::min(limit, stopping));
        EXPECT_NEAR((m + m.norm() * rolling.normalized()).norm(), 0.0, 1e-12 * m.norm());
    }
    const Vec3 n = Vec3::UnitZ();
    EXPECT_EQ(law.torque(n, Vec3(0.0, 0.0, 50.0), 1e-3, 1e-4, 1e-12, 1e-6), Vec3::Zero()); // twisting
    EXPECT_EQ(law.torque(n, Vec3::Zero(), 1e-3, 1e-4, 1e-12, 1e-6), Vec3::Zero());          // at rest
}

TEST(RollingResistance, RollingSphereStopsAtTheDistanceOfTheTorqueBalance)
{
    // A sphere rolling without slip on the filter medium (no sliding) at v0,
    // gravity on, drag off: the torque mu_r a F_n about the contact point
    // (inertia 7/5 m a^2) stops it after s = 7 m v0^2/(10 mu_r F_n), F_n = m g
    // (RR5). Tolerance 1 %: the lever a - lambda of the rolling constraint
    // and the tangential spring's deflection (lambda/a ~ 1e-3).
    const double muR = 0.1, v0 = 0.02;
    SceneSettings s = drySpheres(0.5, muR);
    const double m = beadMass(s), lambda = staticOverlap(s, m * g, a);
    Particles p;
    p.add(Vec3(0.005, 0.01, a - lambda), d, s.solidDensity, Vec3(v0, 0.0, 0.0));
    p.angularVelocity[0] = Vec3(0.0, v0 / (a - lambda), 0.0); // rolling: contact point at rest (R7)
    Simulation sim(s, p);
    const double distance = 7.0 * m * v0 * v0 / (10.0 * muR * m * g);
    const double stopTime = 7.0 * v0 / (5.0 * muR * g);
    while (sim.time() < 1.5 * stopTime) sim.step();
    const Particles& q = sim.particles();
    EXPECT_NEAR(q.position[0].x() - 0.005, distance, 0.01 * distance);
    EXPECT_LT(std::abs(q.velocity[0].x()), 1e-3 * v0);
    EXPECT_LT(std::abs(q.angularVelocity[0].y()) * a, 1e-3 * v0);
}

TEST(RollingResistance, SphereOnAHeldSphereHoldsBelowTheLimitAngle)
{
    // The upper bead's weight has the moment m g sin(phi) (a - lambda/2) about
    // its centre through the tangential force; the rolling torque holds it up
    // to tan(phi) = mu_r R_r/(a - lambda/2), R_r = a/2 (RR6). At 0.8 of that
    // tilt it stays: over 20 ms its centre moves less than 1e-3 a (the
    // tangential spring's deflection and the creep of (RR3), omega_r <= M dt/I_r,
    // are ~1e-4 a); without rolling resistance it rolls off (checked).
    const double muR = 0.2, tanLimit = muR / 2.0;
    const double phi = std::atan(0.8 * tanLimit);
    SceneSettings s = drySpheres(0.5, muR);
    s.walls.filterMedium = false;
    const Particles start = beadOnHeldBead(s, phi);
    const Vec3 x0 = start.position[1];
    const auto movedAfter20ms = [&](const SceneSettings& settings) {
        Simulation sim(settings, start);
        while (sim.time() < 0.02) sim.step();
        return (sim.particles().position[indexOf(sim.particles(), 1)] - x0).norm();
    };
    EXPECT_LT(movedAfter20ms(s), 1e-3 * a);
    SceneSettings free = s;
    free.contact.rollingResistance = {};
    EXPECT_GT(movedAfter20ms(free), 0.1 * a);
}

namespace {
// (RR7): the tilt of a bead rolling without slip on a held bead of its size
// under gravity against the rolling torque mu_r (a/2) F_n, F_n = m (g cos phi -
// 2 a phidot^2): phi'' = 5/(28 a) (2 g sin phi - mu_r (g cos phi - 2 a phi'^2)),
// by classical Runge-Kutta (step 1e-6 s, error far below the test's).
double rollingTilt(double phi0, double muR, double time)
{
    const auto acceleration = [&](double phi, double rate) {
        return 5.0 / (28.0 * a) * (2.0 * g * std::sin(phi) - muR * (g * std::cos(phi) - 2.0 * a * rate * rate));
    };
    const int steps = 10000;
    const double h = time / steps;
    double phi = phi0, rate = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double k1p = rate, k1r = acceleration(phi, rate);
        const double k2p = rate + 0.5 * h * k1r, k2r = acceleration(phi + 0.5 * h * k1p, k2p);
        const double k3p = rate + 0.5 * h * k2r, k3r = acceleration(phi + 0.5 * h * k2p, k3p);
        const double k4p = rate + h * k3r, k4r = acceleration(phi + h * k3p, k4p);
        phi += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
        rate += h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    }
    return phi;
}
} // namespace

TEST(RollingResistance, SphereOnAHeldSphereRollsAboveTheLimitAngleAsItsEquationOfMotion)
{
    // At twice the limit tilt of (RR6) the bead rolls; its tilt after 10 ms
    // against (RR7): the change of tilt within 3 % (the contact's elastic
    // start and the lever a - lambda/2).
    const double muR = 0.2, phi0 = std::atan(2.0 * muR / 2.0), time = 0.01;
    SceneSettings s = drySpheres(0.5, muR);
    s.walls.filterMedium = false;
    Simulation sim(s, beadOnHeldBead(s, phi0));
    while (sim.time() < time - 0.5e-6) sim.step();
    const double expected = rollingTilt(phi0, muR, sim.time()) - phi0;
    EXPECT_NEAR(tilt(sim.particles()) - phi0, expected, 0.03 * expected);
}

class SpinDown : public testing::TestWithParam<bool> {};

TEST_P(SpinDown, RotationalEnergyNeverIncreasesAndSpinStopsAtTheTorqueBalance)
{
    // A bead spinning about x on a frictionless contact (no tangential
    // force): only the rolling torque acts on its spin. On the filter medium
    // (R_r = a) or on top of a held bead (R_r = a/2): the rotational energy
    // does not increase at any step (RR4), and the spin stops at
    // t = I omega0/(mu_r R_r m g), 1 %.
    const bool onHeldBead = GetParam();
    const double muR = 0.1, omega0 = 200.0;
    SceneSettings s = drySpheres(0.0, muR);
    const double m = beadMass(s);
    Particles p;
    double rollingRadius = a;
    if (onHeldBead) {
        s.walls.filterMedium = false;
        p = beadOnHeldBead(s, 0.0);
        rollingRadius = 0.5 * a;
    } else {
        p.add(Vec3(0.01, 0.01, a - staticOverlap(s, m * g, a)), d, s.solidDensity);
    }
    p.angularVelocity.back() = Vec3(omega0, 0.0, 0.0);
    Simulation sim(s, p);
    const Index spinning = indexOf(sim.particles(), p.id.back());
    const double stopTime = sphereMomentOfInertia(m, d) * omega0 / (muR * rollingRadius * m * g);
    double energy = rotationalEnergy(sim.particles()), stoppedAt = -1.0;
    while (sim.time() < 1.2 * stopTime) {
        sim.step();
        const double next = rotationalEnergy(sim.particles());
        ASSERT_LE(next, energy) << "at t = " << sim.time() << " s";
        energy = next;
        if (stoppedAt < 0.0 && sim.particles().angularVelocity[spinning].norm() < 1e-3 * omega0)
            stoppedAt = sim.time();
    }
    EXPECT_NEAR(stoppedAt, stopTime, 0.01 * stopTime);
}

INSTANTIATE_TEST_SUITE_P(RollingResistance, SpinDown, testing::Values(false, true));

TEST(RollingResistance, ObliqueCollisionConservesAngularMomentum)
{
    // The rolling torque is a couple (M_r on i, -M_r on j): two spinning
    // spheres of 1 and 1.5 mm hitting off-centre in free space keep
    // sum (m x cross v + I omega) to 1e-11 relative, as without it
    // (RotationTest), while the rolling torque changes the spins (checked
    // against the same collision without it).
    SceneSettings s = drySpheres(0.5, 0.3);
    s.models.gravity = false;
    s.walls.filterMedium = false;
    Particles p;
    p.add(Vec3(0.0092, 0.0100, 0.0100), 1.0e-3, s.solidDensity, Vec3(0.2, 0.0, 0.01));
    p.add(Vec3(0.0105, 0.0104, 0.0101), 1.5e-3, s.solidDensity, Vec3(-0.1, 0.0, 0.0));
    p.angularVelocity[0] = Vec3(3.0, -20.0, 40.0);
    p.angularVelocity[1] = Vec3(-5.0, 10.0, 0.0);
    const auto angularMomentum = [](const Particles& q) {
        Vec3 sum = Vec3::Zero();
        for (Index i = 0; i < q.size(); ++i)
            sum += q.mass[i] * q.position[i].cross(q.velocity[i])
                   + sphereMomentOfInertia(q.mass[i], q.diameter[i]) * q.angularVelocity[i];
        return sum;
    };
    const auto collide = [&](const SceneSettings& settings) {
        Simulation sim(settings, p);
        for (int k = 0; k < 3000; ++k) sim.step(); // approach, contact, separation
        return sim.particles();
    };
    const Particles q = collide(s);
    SceneSettings free = s;
    free.contact.rollingResistance = {};
    const Particles unresisted = collide(free);
    ASSERT_GT((q.position[indexOf(q, 0)] - q.position[indexOf(q, 1)]).norm(), 1.25e-3) << "still in contact";
    double orbitalScale = 0.0;
    for (Index i = 0; i < q.size(); ++i) orbitalScale += q.mass[i] * q.position[i].norm() * q.velocity[i].norm();
    EXPECT_LT((angularMomentum(q) - angularMomentum(p)).norm(), 1e-11 * orbitalScale);
    EXPECT_GT((q.angularVelocity[indexOf(q, 0)] - unresisted.angularVelocity[indexOf(unresisted, 0)]).norm(), 1.0);
}

TEST(RollingResistance, WithoutRotationIsRefused)
{
    SceneSettings s = drySpheres(0.5, 0.1);
    s.rotation = false;
    Particles p;
    p.add(Vec3(0.01, 0.01, 0.01), d, s.solidDensity);
    try {
        Simulation sim(s, p);
        FAIL() << "accepted rolling resistance without rotation";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("rotation is off"), std::string::npos) << e.what();
    }
}

TEST(RollingResistance, CoefficientOutsideItsRangeIsRefused)
{
    EXPECT_THROW(RollingResistance(constantTorque(-0.1)), std::invalid_argument);
    EXPECT_THROW(RollingResistance(constantTorque(1.5)), std::invalid_argument);
    EXPECT_THROW(RollingResistance(constantTorque(0.0)), std::invalid_argument);
    EXPECT_NO_THROW(RollingResistance(RollingResistance::Params{}));
}
