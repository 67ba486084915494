// The instability diagnosis when the liquid surface has come down onto the
// bed (a coupling step longer than the liquid had left): the message names
// the surface and the coupling step, and only then.
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace magDEM;

namespace {

SceneSettings column()
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    return s;
}

Particles suspension(const SceneSettings& s)
{
    InsertionSettings insert;
    insert.solidFraction = 0.2;
    insert.seed = 5;
    return insertRandom(s.domain, insert);
}

// The message of the InstabilityError within `steps` steps ("" if none).
std::string instability(Simulation& sim, int steps)
{
    try {
        for (int k = 0; k < steps; ++k) sim.step();
    } catch (const InstabilityError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(SurfaceOnTheBedDiagnosis, TheSurfacePressingTheBedIsNamed)
{
    // the surface descends 0.3 allowed overlaps a step onto a c_v = 0.2
    // suspension: it presses the beads together past random close packing
    const SceneSettings s = column();
    Simulation sim(s, suspension(s));
    const double speed = 0.3 * s.contact.allowedOverlapFraction * 5e-6 / sim.timeStep();
    sim.setLiquidSurface(s.domain.hi.z(), -speed);
    const std::string message = instability(sim, 20000);
    ASSERT_NE(message, "") << "the surface pressed the bed without an instability";
    EXPECT_NE(message.find("the liquid surface (z = "), std::string::npos) << message;
    EXPECT_NE(message.find("above random close packing"), std::string::npos) << message;
    EXPECT_NE(message.find("Remedy: lower the coupling step (controlDict deltaT)"), std::string::npos) << message;
    // the step and the contacts are not the cause
    EXPECT_EQ(message.find("Remedies:"), std::string::npos) << message;
}

TEST(SurfaceOnTheBedDiagnosis, OtherInstabilitiesDoNotNameTheSurface)
{
    // a hand-set step 100 times the automatic one, the surface at rest
    SceneSettings s = column();
    s.integration.timeStep = 1e-5;
    Simulation sim(s, suspension(s));
    const std::string message = instability(sim, 2000);
    ASSERT_NE(message, "");
    EXPECT_EQ(message.find("liquid surface"), std::string::npos) << message;
}
