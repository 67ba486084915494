// The extremes suite, engine part (doc/extremes.md): scenes at the edges of
// the settings. Each either runs with every value finite, its overlaps
// bounded and its speeds bounded, or stops with a diagnosis that names the
// cause and the remedy.
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>

using namespace magDEM;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double d = 5e-6;

// The reference scene (doc/theory/physics.md section 6) in a 40 x 40 x 60 um
// column, periodic in x and y.
SceneSettings column(double B = 0.0)
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    s.field.fluxDensity = B;
    s.field.gradient = 38.2 * B;
    return s;
}

Particles suspension(const SceneSettings& s, double fraction, double spread = 0.0, std::uint64_t seed = 3)
{
    InsertionSettings insert;
    insert.solidFraction = fraction;
    insert.diameterSpread = spread;
    insert.solidDensity = s.solidDensity;
    insert.seed = seed;
    return insertRandom(s.domain, insert);
}

// What a run reached: the largest speed, the largest overlap (in allowed
// overlaps) and whether every position and velocity stayed finite.
struct Outcome {
    double largestSpeed = 0.0;
    double largestOverlapRatio = 0.0;
    bool finite = true;
};

Outcome run(Simulation& sim, int steps)
{
    Outcome o;
    for (int k = 0; k < steps; ++k) {
        sim.step();
        const Particles& p = sim.particles();
        for (Index i = 0; i < p.size(); ++i) {
            o.finite = o.finite && p.position[i].allFinite() && p.velocity[i].allFinite();
            o.largestSpeed = std::max(o.largestSpeed, p.velocity[i].norm());
        }
    }
    o.largestOverlapRatio = sim.largestOverlapRatio();
    return o;
}

// The speed bound of a dragged bead: the contact law carries F_max (S8) at
// one allowed overlap and 5^{3/2} F_max at five (Hertzian, F ~ overlap^{3/2});
// with the other forces (a few F_max) a bead moves at most at
// (5^{3/2} + 4) F_max / (3 pi eta d_min) once the drag has taken over.
double dragSpeedBound(const Simulation& sim)
{
    double dMin = sim.particles().diameter.front();
    for (const double di : sim.particles().diameter) dMin = std::min(dMin, di);
    return (std::pow(5.0, 1.5) + 4.0) * sim.settings().contact.forceScale
         / (3.0 * pi * sim.settings().viscosity * dMin);
}

// Bounded: finite, overlaps below 5 allowed overlaps (the contact law
// carries F_max at one, (S8)), speeds below the drag bound.
void expectBounded(const Simulation& sim, const Outcome& o, const std::string& what)
{
    EXPECT_TRUE(o.finite) << what;
    EXPECT_LT(o.largestOverlapRatio, 5.0) << what;
    if (sim.settings().models.drag) {
        EXPECT_LT(o.largestSpeed, dragSpeedBound(sim)) << what;
    }
}

// The message of the std::exception `call` throws ("" if none).
std::string messageOf(const std::function<void()>& call)
{
    try {
        call();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Extremes, SaturationWithTheSteepestGradient)
{
    // 0.5 T (M = 0.97 M_S with the default Langevin curve) and
    // grad B = 3820 1/m * B = 1910 T/m (100 times the apparatus' 38.2 1/m):
    // the gradient force, 3.85e-9 N, is 15 000 times the submerged weight
    // and lifts the beads towards the liquid surface
    SceneSettings s = column(0.5);
    s.field.gradient = 1910.0;
    Simulation sim(s, suspension(s, 0.1));
    const Outcome o = run(sim, 3000);
    expectBounded(sim, o, "B = 0.5 T, grad B = 1910 T/m");
    // the beads rise: their mean height grows
    double meanZ = 0.0;
    for (const Vec3& x : sim.particles().position) meanZ += x.z() / sim.particles().size();
    EXPECT_GT(meanZ, 0.5 * s.domain.hi.z());
}

TEST(Extremes, StepOfFiveRelaxationTimesExponentialVerlet)
{
    // tau_p = m / (3 pi eta d) = 1.94e-6 s; the drag is integrated exactly,
    // the contacts are not: a step of 5 tau_p is far beyond (T2), and the
    // monitor stops the run naming the hand-set step and the automatic one
    SceneSettings s = column();
    const double tauP = 1400.0 * pi * d * d * d / 6.0 / (3.0 * pi * 1e-3 * d);
    s.integration.timeStep = 5.0 * tauP;
    s.integration.integrator = "exponentialVerlet";
    const std::string message = messageOf([&] {
        Simulation sim(s, suspension(s, 0.2));
        run(sim, 2000);
    });
    EXPECT_NE(message.find("integration/timeStep"), std::string::npos) << message;
    EXPECT_NE(message.find("set it to 0 for the automatic step"), std::string::npos) << message;
}

TEST(Extremes, StepOfFiveRelaxationTimesABM3)
{
    // ABM3 treats the drag explicitly: stable to 0.286 tau_p only (T3)
    SceneSettings s = column();
    const double tauP = 1400.0 * pi * d * d * d / 6.0 / (3.0 * pi * 1e-3 * d);
    s.integration.timeStep = 5.0 * tauP;
    s.integration.integrator = "ABM3";
    const std::string message = messageOf([&] {
        Simulation sim(s, suspension(s, 0.2));
        run(sim, 2000);
    });
    EXPECT_NE(message.find("integration/timeStep"), std::string::npos) << message;
    EXPECT_NE(message.find("use integrator exponentialVerlet"), std::string::npos) << message;
}

TEST(Extremes, StepOfFiveRelaxationTimesOverdamped)
{
    // overdampedImplicit has no inertia: the step is bounded by the motion
    // of the gaps (O5), not by tau_p; 5 tau_p is an allowed longest step
    SceneSettings s = column();
    const double tauP = 1400.0 * pi * d * d * d / 6.0 / (3.0 * pi * 1e-3 * d);
    s.integration.timeStep = 5.0 * tauP;
    s.integration.integrator = "overdampedImplicit";
    Simulation sim(s, suspension(s, 0.2));
    const Outcome o = run(sim, 300);
    expectBounded(sim, o, "overdampedImplicit at 5 tau_p");
    EXPECT_LE(sim.timeStep(), s.integration.timeStep);
}

TEST(Extremes, PackingAtHalfSolidFractionFromAFile)
{
    // random insertion stops near c_v = 0.38; a simple cubic lattice of
    // spacing d (pi / 3)^(1/3) is at c_v = 0.5, every bead 1.55 % of d from
    // its neighbours, written to a file and read back as the solver does
    const double spacing = d * std::cbrt(pi / 3.0);
    const int layers = 8;
    SceneSettings s = column();
    s.domain.hi = Vec3::Constant(layers * spacing);
    const std::string path = ::testing::TempDir() + "extremesPacking.dat";
    {
        std::ofstream file(path);
        file.precision(17);
        for (int i = 0; i < layers; ++i)
            for (int j = 0; j < layers; ++j)
                for (int k = 0; k < layers; ++k)
                    file << (i + 0.5) * spacing << ' ' << (j + 0.5) * spacing << ' ' << (k + 0.5) * spacing
                         << ' ' << d << '\n';
    }
    Particles p = readPositions(path, s.solidDensity);
    double solid = 0.0;
    for (const double di : p.diameter) solid += pi * di * di * di / 6.0;
    EXPECT_NEAR(solid / std::pow(layers * spacing, 3), 0.5, 1e-12);
    checkInitialParticles(p, s, [](Index i) { return std::to_string(i); });
    Simulation sim(s, p);
    expectBounded(sim, run(sim, 2000), "c_v = 0.5 lattice");
}

TEST(Extremes, OneBeadSettlesAtTheStokesVelocity)
{
    // N = 1: v_t = (rho_s - rho_l) g d^2 / (18 eta) = 5.45e-6 m/s, reached
    // by exponentialVerlet (constant force, exact drag) to e^-200 after 200 tau_p
    SceneSettings s = column();
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 4e-5), d, s.solidDensity);
    Simulation sim(s, p);
    sim.advance(200.0 * 1.94e-6);
    const double terminal = 400.0 * 9.81 * d * d / (18.0 * 1e-3);
    EXPECT_NEAR(sim.particles().velocity[0].z(), -terminal, 1e-6 * terminal);
}

TEST(Extremes, TwoBeadsStickAtBoundedOverlap)
{
    // N = 2 touching-range pair: van der Waals pulls them into contact,
    // the contact holds them at a bounded overlap, momentum is conserved
    SceneSettings s = column();
    s.models.gravity = false;
    s.walls.filterMedium = s.walls.liquidSurface = false;
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 3e-5), d, s.solidDensity);
    p.add(Vec3(2e-5 + d + 20e-9, 2e-5, 3e-5), d, s.solidDensity);
    Simulation sim(s, p);
    const Outcome o = run(sim, 5000);
    expectBounded(sim, o, "N = 2");
    const Vec3 gap = sim.particles().position[1] - sim.particles().position[0];
    EXPECT_LT(gap.norm(), d); // in contact
    const Vec3 momentum = sim.particles().mass[0] * sim.particles().velocity[0]
                        + sim.particles().mass[1] * sim.particles().velocity[1];
    EXPECT_LT(momentum.norm(), 1e-12 * sim.particles().mass[0] * o.largestSpeed);
}

TEST(Extremes, AllForcesOffStopsWithTheRemedyOrMovesBallistically)
{
    SceneSettings s = column();
    s.models = ModelSelection{false, false, false, false};
    s.switchOffPairLaws();
    Particles p = suspension(s, 0.05);
    // forceScale auto: nothing sets it, the message says so and what to set
    s.contact.forceScale = 0.0;
    std::string message = messageOf([&] { Simulation sim(s, p); });
    EXPECT_NE(message.find("every force model is off"), std::string::npos) << message;
    EXPECT_NE(message.find("integration/timeStep [s] > 0"), std::string::npos) << message;
    // a force scale given: the time step is still unbounded
    s.contact.forceScale = 2e-9;
    message = messageOf([&] { Simulation sim(s, p); });
    EXPECT_NE(message.find("set integration/timeStep"), std::string::npos) << message;
    // with a step: nothing acts, every bead keeps its velocity
    s.integration.timeStep = 1e-6;
    p.velocity[0] = Vec3(1e-3, 0.0, 0.0);
    const ParticleId moving = p.id[0];
    Simulation sim(s, p);
    const Outcome o = run(sim, 100);
    EXPECT_TRUE(o.finite);
    for (Index i = 0; i < sim.particles().size(); ++i)
        EXPECT_EQ(sim.particles().velocity[i].x(), sim.particles().id[i] == moving ? 1e-3 : 0.0);
}

TEST(Extremes, EveryModelAlone)
{
    // each model alone at 0.1 T: it runs bounded with the automatic step,
    // or the scene asks for the step it lacks (no drag, no contact)
    const std::vector<std::string> models{"gravity",     "drag",        "magneticGradient", "contact",
                                          "vanDerWaals", "doubleLayer", "dipole"};
    for (const std::string& model : models) {
        SceneSettings s = column(0.1);
        s.models = ModelSelection{model == "gravity", model == "drag", model == "magneticGradient",
                                  model == "contact"};
        forEachLawSetting(s.pairLaws, [&](auto& setting) {
            using Law = typename std::decay_t<decltype(setting)>::Law;
            setting.on = model == Law::name;
        });
        const Particles p = suspension(s, 0.1);
        const std::string message = messageOf([&] {
            Simulation sim(s, p);
            expectBounded(sim, run(sim, 500), model + " alone");
        });
        if (s.models.drag || s.models.contact)
            EXPECT_EQ(message, "") << model;
        else
            EXPECT_NE(message.find("set integration/timeStep"), std::string::npos) << model << ": " << message;
    }
}

TEST(Extremes, PolydisperseOneToFive)
{
    // diameters uniform in d (1 +- 2/3): 1.67 um to 8.33 um, a ratio of 5;
    // the box holds twice the list radius of the largest pair (80 um)
    SceneSettings s = column(0.1);
    s.domain.hi = Vec3(8e-5, 8e-5, 6e-5);
    const Particles p = suspension(s, 0.15, 2.0 / 3.0);
    const auto [smallest, largest] = std::minmax_element(p.diameter.begin(), p.diameter.end());
    EXPECT_GT(*largest / *smallest, 4.0);
    Simulation sim(s, p);
    expectBounded(sim, run(sim, 2000), "1:5 diameters");
}

TEST(Extremes, BeadOnAPeriodicFaceAndOnTheMedium)
{
    // a bead centred exactly on the face x = hi (wrapped to x = lo) resting
    // on the filter medium (z = d/2), its neighbour across the face
    SceneSettings s = column();
    Particles p;
    p.add(Vec3(s.domain.hi.x(), 2e-5, 0.5 * d), d, s.solidDensity);
    p.add(Vec3(s.domain.lo.x() + 0.5 * d + 0.5 * d + 1e-8, 2e-5, 0.5 * d), d, s.solidDensity);
    checkInitialParticles(p, s, [](Index i) { return std::to_string(i); });
    Simulation sim(s, p);
    expectBounded(sim, run(sim, 3000), "bead on the periodic face");
    for (const Vec3& x : sim.particles().position) {
        EXPECT_GE(x.x(), s.domain.lo.x());
        EXPECT_LT(x.x(), s.domain.hi.x());
        EXPECT_GT(x.z(), 0.5 * d * (1.0 - 2.0 * s.contact.allowedOverlapFraction));
    }
}

TEST(Extremes, ZeroGravity)
{
    SceneSettings s = column();
    s.gravity = Vec3::Zero();
    Simulation sim(s, suspension(s, 0.2));
    expectBounded(sim, run(sim, 2000), "zero gravity");
}
