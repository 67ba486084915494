// The pair loop on several threads (SceneSettings::threads): reproducible
// for a fixed thread count, and the same trajectory as the serial loop up to
// the round-off of the reordered force sums.
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cstring>

using namespace magDEM;

namespace {

// Reference scene (all forces) in a small periodic box, polydisperse beads.
Particles runReferenceScene(int threads, int steps, bool rotation = false)
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    s.field.fluxDensity = 0.05;
    s.field.gradient = 38.2 * 0.05;
    s.integration.timeStep = 1e-7;
    s.threads = threads;
    s.rotation = rotation;
    InsertionSettings insert;
    insert.solidFraction = 0.15;
    insert.diameterSpread = 0.1;
    insert.seed = 3;
    Simulation sim(s, insertRandom(s.domain, insert));
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.particles();
}

} // namespace

TEST(PairThreads, FixedThreadCountGivesBitwiseIdenticalTrajectory)
{
    if (!Simulation::threadsSupported()) GTEST_SKIP() << "magDEM built without OpenMP";
    const Particles a = runReferenceScene(2, 300);
    const Particles b = runReferenceScene(2, 300);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(PairThreads, ThreadsChangeTheTrajectoryOnlyByRoundOff)
{
    // Few steps: round-off differences have not yet been amplified by the
    // chaotic many-body motion. With rotation, the spins too, after 100
    // steps (the first contacts form after about 50).
    if (!Simulation::threadsSupported()) GTEST_SKIP() << "magDEM built without OpenMP";
    for (const bool rotation : {false, true}) {
        const int steps = rotation ? 100 : 20;
        const Particles serial = runReferenceScene(1, steps, rotation);
        const Particles parallel = runReferenceScene(2, steps, rotation);
        ASSERT_EQ(serial.size(), parallel.size());
        ASSERT_EQ(serial.id, parallel.id);
        double scale = 0.0, largest = 0.0, spinScale = 0.0, spinLargest = 0.0;
        for (Index i = 0; i < serial.size(); ++i) {
            scale = std::max(scale, serial.velocity[i].norm());
            largest = std::max(largest, (serial.velocity[i] - parallel.velocity[i]).norm());
            spinScale = std::max(spinScale, serial.angularVelocity[i].norm());
            spinLargest = std::max(spinLargest,
                                   (serial.angularVelocity[i] - parallel.angularVelocity[i]).norm());
        }
        ASSERT_GT(scale, 0.0);
        EXPECT_LT(largest, 1e-9 * scale) << "rotation " << rotation;
        if (!rotation) continue;
        ASSERT_GT(spinScale, 0.0);
        EXPECT_LT(spinLargest, 1e-9 * spinScale);
    }
}

TEST(PairThreads, InvalidThreadCountIsRefused)
{
    SceneSettings s;
    s.threads = 0;
    Particles p;
    p.add(Vec3(0.5, 0.5, 0.5), 5e-6, 1400.0);
    EXPECT_THROW(Simulation(s, p), std::invalid_argument);
    if (Simulation::threadsSupported()) return;
    s.threads = 2;
    EXPECT_THROW(Simulation(s, p), std::invalid_argument);
}
