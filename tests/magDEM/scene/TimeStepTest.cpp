// The DEM clock and the automatic time step (doc/theory/integrators.md,
// (T1)-(T5)): equal steps that end on the coupling time, bounds against
// their closed forms and against the largest stable step found by
// bisection, and the remedies of the instability diagnosis.
#include "magDEM/scene/Simulation.hpp"
#include "magDEM/scene/TimeStepBounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace magDEM;

namespace {

constexpr double d = 5e-6;

double beadMass(const SceneSettings& s) { return s.solidDensity * sphereVolume(d); }
double stokesCoefficient(const SceneSettings& s) { return 3.0 * constants::pi * s.viscosity * d; }
double netWeight(const SceneSettings& s)
{
    return (s.solidDensity - s.liquidDensity) * 9.81 * sphereVolume(d);
}

// One bead in a large periodic box; only gravity-buoyancy and drag.
SceneSettings driftingBead()
{
    SceneSettings s;
    s.domain.lo = Vec3(0.0, 0.0, 0.0);
    s.domain.hi = Vec3(4e-5, 4e-5, 1e-3);
    s.models = ModelSelection{};
    s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.models.contact = false;
    s.walls.filterMedium = s.walls.liquidSurface = false;
    return s;
}

// One bead resting on the filter medium under gravity, the contact scale
// its net weight: it rests at the overlap delta* (forceScale mode).
SceneSettings beadOnMedium(bool drag)
{
    SceneSettings s = driftingBead();
    s.models.contact = true;
    s.models.drag = drag;
    s.walls.filterMedium = true;
    s.contact.forceScale = netWeight(s);
    return s;
}

Particles beadAtOverlap(const SceneSettings& s, double overlap)
{
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 0.5 * d - overlap), d, s.solidDensity);
    return p;
}

// Whether the bead, released 5 % of delta* below its rest overlap, comes
// back towards rest within 2000 steps of dt (unstable: the deviation grows
// or the engine stops).
bool settlesBack(SceneSettings s, double dt)
{
    s.integration.timeStep = dt;
    const double delta = s.contact.allowedOverlapFraction * d;
    Simulation sim(s, beadAtOverlap(s, 1.05 * delta));
    try {
        for (int k = 0; k < 2000; ++k) sim.step();
    } catch (const InstabilityError&) {
        return false;
    }
    const double overlap = 0.5 * d - sim.particles().position[0].z();
    return std::abs(overlap - delta) < 0.05 * delta;
}

// The largest stable step between a stable lo and an unstable hi.
double largestStableStep(const SceneSettings& s, double lo, double hi)
{
    EXPECT_TRUE(settlesBack(s, lo));
    EXPECT_FALSE(settlesBack(s, hi));
    for (int k = 0; k < 40; ++k) {
        const double mid = std::sqrt(lo * hi);
        (settlesBack(s, mid) ? lo : hi) = mid;
    }
    return lo;
}

} // namespace

TEST(TimeStep, ClockEndsOnTheCouplingTimeAndDriftIsForceOverDrag)
{
    // Coupling intervals of 3.3 time steps: 4 equal steps each. After 3000
    // intervals the DEM clock equals the caller's sum of intervals to
    // round-off (1e-12 relative), and a bead released at rest under its net
    // weight F has moved (F/beta)(t - tau_p (1 - exp(-t/tau_p))), the exact
    // drift with Stokes drag (relative 1e-6).
    SceneSettings s = driftingBead();
    s.integration.timeStep = 1e-7;
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 9e-4), d, s.solidDensity);
    Simulation sim(s, p);
    const double interval = 3.3e-7;
    double callerTime = 0.0;
    for (int k = 0; k < 3000; ++k) {
        sim.advance(interval);
        callerTime += interval;
    }
    EXPECT_NEAR(sim.time(), callerTime, 1e-12 * callerTime);
    EXPECT_EQ(sim.stepCount(), 4 * 3000);
    EXPECT_NEAR(sim.timeStep(), interval / 4, 1e-15 * interval);

    const double beta = stokesCoefficient(s), tauP = beadMass(s) / beta;
    const double t = callerTime;
    const double drift = -netWeight(s) / beta * (t - tauP * -std::expm1(-t / tauP));
    EXPECT_NEAR(sim.particles().position[0].z() - 9e-4, drift, 1e-6 * std::abs(drift));
}

TEST(TimeStep, BoundsAreTheirClosedForms)
{
    // (T1) is the mobility rule (S15), K 3 pi eta d delta*/F_max; (T2) K
    // 2 t_osc (sqrt(1 + zeta^2) - zeta), t_osc = sqrt(m/(2 k)), k = 3/2
    // F_max/delta*, zeta = c_n sqrt(3)/2; (T3) 0.143 tau_p for ABM3 with drag.
    SceneSettings s = beadOnMedium(true);
    s.contact.forceScale = 2e-9;
    const Particles p = beadAtOverlap(s, 0.0);
    const double K = s.integration.timeStepFactor, delta = s.contact.allowedOverlapFraction * d;
    const TimeStepBounds b = timeStepBounds(s, p);
    const double relaxation = K * stokesCoefficient(s) * delta / 2e-9;
    EXPECT_NEAR(b.relaxation, relaxation, 1e-12 * relaxation);
    const double tOsc = std::sqrt(beadMass(s) / 2.0 / (1.5 * 2e-9 / delta));
    const double zeta = 0.3 * std::sqrt(3.0) / 2.0;
    const double oscillation = K * 2.0 * tOsc * (std::sqrt(1.0 + zeta * zeta) - zeta);
    EXPECT_NEAR(b.oscillation, oscillation, 1e-12 * oscillation);
    EXPECT_TRUE(std::isinf(b.integrator));
    const double exact = std::max(relaxation, oscillation); // drag exact: (T4)
    EXPECT_NEAR(b.automatic(), exact, 1e-12 * exact);

    s.integration.integrator = "ABM3";
    const double tauP = beadMass(s) / stokesCoefficient(s);
    const TimeStepBounds explicitDrag = timeStepBounds(s, p);
    EXPECT_NEAR(explicitDrag.integrator, 0.143 * tauP, 1e-12 * tauP);
    EXPECT_EQ(explicitDrag.automatic(),
              std::min({explicitDrag.relaxation, explicitDrag.oscillation, explicitDrag.integrator}));
    s.models.drag = false;
    EXPECT_TRUE(std::isinf(timeStepBounds(s, p).relaxation));
    EXPECT_TRUE(std::isinf(timeStepBounds(s, p).integrator));
}

TEST(TimeStep, UnscaledBoundIsWithinTwiceTheLargestStableStep)
{
    // A bead on the filter medium, overdamped by Stokes drag (bound (T1))
    // and without drag (bound (T2)): the bound divided by K lies within a
    // factor 2 of the largest stable step found by bisection, and the
    // automatic step (K = 0.2) is stable.
    for (const bool drag : {true, false}) {
        const SceneSettings s = beadOnMedium(drag);
        const TimeStepBounds b = timeStepBounds(s, beadAtOverlap(s, 0.0));
        const double unscaled = b.automatic() / s.integration.timeStepFactor;
        const double largest = largestStableStep(s, 0.1 * unscaled, 10.0 * unscaled);
        RecordProperty(drag ? "overdampedBoundOverLargestStable" : "undampedBoundOverLargestStable",
                       std::to_string(unscaled / largest));
        EXPECT_GT(unscaled, 0.5 * largest) << "drag " << drag;
        EXPECT_LT(unscaled, 2.0 * largest) << "drag " << drag;
        EXPECT_TRUE(settlesBack(s, b.automatic())) << "drag " << drag;
        EXPECT_EQ(b.limitingBound(), drag ? "relaxation" : "oscillation");
    }
}

TEST(TimeStep, AutomaticStepNeverExceedsTheCouplingInterval)
{
    // (T5): a bound far above the interval still takes one step of exactly
    // the interval.
    SceneSettings s = beadOnMedium(true);
    Simulation sim(s, beadAtOverlap(s, 0.0));
    ASSERT_GT(sim.stepBound(), 1e-4);
    sim.advance(2e-5);
    EXPECT_EQ(sim.stepCount(), 1);
    EXPECT_EQ(sim.timeStep(), 2e-5);
}

TEST(TimeStep, TooLargeStepNamesOnlyRemediesNotTaken)
{
    const auto diagnosis = [](SceneSettings s) {
        try {
            Simulation sim(s, beadAtOverlap(s, 1.05 * s.contact.allowedOverlapFraction * d));
            for (int k = 0; k < 2000; ++k) sim.step();
        } catch (const InstabilityError& e) {
            return std::string(e.what());
        }
        return std::string("stable");
    };
    SceneSettings s = beadOnMedium(false);
    const double automatic = timeStepBounds(s, beadAtOverlap(s, 0.0)).automatic();

    s.integration.timeStep = 20.0 * automatic; // exponentialVerlet, step by hand
    std::string message = diagnosis(s);
    EXPECT_NE(message.find("set it to 0 for the automatic step"), std::string::npos) << message;
    EXPECT_EQ(message.find("use integrator exponentialVerlet"), std::string::npos) << message;

    s.integration.timeStep = 0.0; // automatic, with a factor far too large
    s.integration.timeStepFactor = 4.0;
    message = diagnosis(s);
    EXPECT_NE(message.find("lower integration/timeStepFactor (now 4"), std::string::npos) << message;
    EXPECT_EQ(message.find("set it to 0"), std::string::npos) << message;

    s.integration.integrator = "ABM3"; // the source's scheme
    s.integration.timeStepFactor = 0.2;
    s.integration.timeStep = 20.0 * automatic;
    message = diagnosis(s);
    EXPECT_NE(message.find("use integrator exponentialVerlet"), std::string::npos) << message;
}
