// An exact restart: a run of 2M coupling intervals equals M intervals, the
// particle and engine state written to files and read into a new
// Simulation, and M more, to the last bit (positions, velocities, spins,
// forces, springs, integrator history, clock), for every integrator.
#include "magDEM/io/EngineState.hpp"
#include "magDEM/io/ParticleState.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>

using namespace magDEM;

namespace {

// A polydisperse bed pressed onto the filter medium by the flow, under a
// descending liquid surface, with friction and van der Waals; the slow
// cadence (sort and rebuild) every 7 steps.
SceneSettings bedScene(const std::string& integrator)
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    s.models = ModelSelection{};
    s.models.magneticGradient = false;
    s.pairLaw<DoubleLayer>().on = s.pairLaw<Dipole>().on = false;
    s.walls.filterMedium = s.walls.liquidSurface = true;
    s.contact.forceScale = 2e-9;
    s.integration.integrator = integrator;
    s.integration.slowInterval = 7;
    return s;
}

Particles bedParticles(const SceneSettings& s)
{
    InsertionSettings in;
    in.diameterSpread = 0.2;
    in.count = 80;
    in.zMax = 3e-5;
    in.solidDensity = s.solidDensity;
    return insertRandom(s.domain, in);
}

// One coupling interval as the solver takes it: the flow, then the DEM.
void couplingStep(Simulation& sim, double interval)
{
    sim.setLiquidVelocity(Vec3(0.0, 0.0, -2e-2));
    sim.advance(interval);
}

bool bitwise(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

void expectSameState(const Simulation& a, const Simulation& b)
{
    const Particles& p = a.particles();
    const Particles& q = b.particles();
    EXPECT_EQ(p.id, q.id);
    EXPECT_TRUE(bitwise(p.position, q.position));
    EXPECT_TRUE(bitwise(p.velocity, q.velocity));
    EXPECT_TRUE(bitwise(p.angularVelocity, q.angularVelocity));
    const Simulation::State s = a.state(), t = b.state();
    EXPECT_TRUE(bitwise(s.force, t.force));
    EXPECT_TRUE(bitwise(s.wallSpring, t.wallSpring));
    ASSERT_EQ(s.pairSprings.size(), t.pairSprings.size());
    for (std::size_t k = 0; k < s.pairSprings.size(); ++k) {
        EXPECT_EQ(s.pairSprings[k].first, t.pairSprings[k].first);
        EXPECT_EQ(s.pairSprings[k].second, t.pairSprings[k].second);
        EXPECT_TRUE(bitwise({s.pairSprings[k].value}, {t.pairSprings[k].value}));
    }
    ASSERT_EQ(s.integrator.arrays.size(), t.integrator.arrays.size());
    for (std::size_t k = 0; k < s.integrator.arrays.size(); ++k)
        EXPECT_TRUE(bitwise(s.integrator.arrays[k], t.integrator.arrays[k]));
    EXPECT_EQ(std::memcmp(&s.time, &t.time, sizeof s.time), 0);
    EXPECT_EQ(s.steps, t.steps);
    EXPECT_EQ(s.listBuilds, t.listBuilds);
    EXPECT_EQ(a.rejectedSteps(), b.rejectedSteps());
    EXPECT_EQ(a.solverIterations(), b.solverIterations());
}

class Restart : public testing::TestWithParam<std::string> {};

} // namespace

TEST_P(Restart, ContinuesBitwiseFromTheWrittenState)
{
    const SceneSettings s = bedScene(GetParam());
    Simulation whole(s, bedParticles(s));
    whole.setLiquidSurface(5.5e-5, -1e-3);
    const double interval = 100.0 * whole.timeStep();
    const int halves = 20;
    for (int k = 0; k < halves; ++k) couplingStep(whole, interval);

    const std::string dir = testing::TempDir();
    writeParticleState(dir + "/particles.dat", whole.particles());
    writeEngineState(dir + "/engineState.dat", whole.state());
    const Simulation::State written = whole.state();
    EXPECT_FALSE(written.pairSprings.empty()) << "a scene with contact history";
    EXPECT_NE(written.steps % s.integration.slowInterval, 0) << "written within a slow cycle";

    Simulation continued(s, readParticleState(dir + "/particles.dat", s.solidDensity));
    continued.setState(readEngineState(dir + "/engineState.dat"));
    expectSameState(whole, continued);
    for (int k = 0; k < halves; ++k) {
        couplingStep(whole, interval);
        couplingStep(continued, interval);
    }
    expectSameState(whole, continued);
    std::remove((dir + "/particles.dat").c_str());
    std::remove((dir + "/engineState.dat").c_str());
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, Restart,
                         testing::Values("exponentialVerlet", "ABM3", overdampedImplicit));

TEST(RestartState, OfOtherParticlesIsRefused)
{
    const SceneSettings s = bedScene("exponentialVerlet");
    Particles p = bedParticles(s);
    const Simulation::State state = Simulation(s, p).state();
    p.id.back() += 1000;
    Simulation other(s, p);
    EXPECT_THROW(other.setState(state), std::invalid_argument);
}

TEST(RestartState, MalformedFileNamesTheLine)
{
    const std::string path = testing::TempDir() + "/badEngineState.dat";
    std::ofstream(path) << "# magDEM engine state\nversion 1\ntime 0.5\nsteps x\n";
    try {
        readEngineState(path);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("badEngineState.dat:4"), std::string::npos) << what;
    }
    std::remove(path.c_str());
}
