// forceModels auto (doc/theory/forceAudit.md, FA1-FA3): the decision against
// closed-form forces — van der Waals in the Derjaguin limit H d / (24 a_0^2)
// for two equal beads at the Born cut, Stokes drag 3 pi eta d v, the
// submerged weight (rho_s - rho_l) g pi d^3 / 6.
#include "magDEM/core/Types.hpp"
#include "magDEM/scene/ForceAudit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

using namespace magDEM;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double d = 5e-6;

// The reference scene without a field, every model a candidate.
SceneSettings automaticScene()
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 1.2e-4);
    s.models.automatic = true;
    return s;
}

// Derjaguin limit of (S5) for equal beads at the gap a_0 (relative error ~ a_0/d).
double vanDerWaalsAtContact(const SceneSettings& s, double diameter)
{
    const auto& p = s.pairLaw<VanDerWaals>().params;
    return p.hamaker * diameter / (24.0 * p.minimumGap * p.minimumGap);
}

double stokesDrag(const SceneSettings& s, double diameter, double speed)
{
    return 3.0 * pi * s.viscosity * diameter * speed;
}

double submergedWeight(const SceneSettings& s, double diameter)
{
    return (s.solidDensity - s.liquidDensity) * 9.81 * pi * diameter * diameter * diameter / 6.0;
}

const ModelDecision& decisionOf(const ForceModelChoice& choice, const std::string& model)
{
    for (const auto& decision : choice.decisions)
        if (decision.model == model) return decision;
    throw std::runtime_error("no decision for " + model);
}

// The liquid speed at which van der Waals at contact is `ratio` of the drag.
double speedForVanDerWaalsRatio(const SceneSettings& s, double ratio)
{
    return vanDerWaalsAtContact(s, d) / (ratio * stokesDrag(s, d, 1.0));
}

} // namespace

TEST(ForceModelChoice, DropsVanDerWaalsFarBelowTheDrag)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = speedForVanDerWaalsRatio(s, 0.5 * s.models.autoThreshold);
    const ForceModelChoice choice = chooseForceModels(s, {d});
    const ModelDecision& vdw = decisionOf(choice, "vanDerWaals");
    EXPECT_FALSE(vdw.kept);
    EXPECT_NEAR(vdw.ratio, 0.5 * s.models.autoThreshold, 1e-2 * 0.5 * s.models.autoThreshold);
    EXPECT_NEAR(vdw.referenceForce, stokesDrag(s, d, s.auditLiquidSpeed), 1e-12 * vdw.referenceForce);
    // the drag is the reference, far above gravity: gravity is still kept
    const ModelDecision& gravity = decisionOf(choice, "gravity");
    EXPECT_LT(gravity.ratio, s.models.autoThreshold);
    EXPECT_TRUE(gravity.kept);
    EXPECT_TRUE(decisionOf(choice, "drag").kept);
    EXPECT_TRUE(decisionOf(choice, "contact").kept);
}

TEST(ForceModelChoice, KeepsVanDerWaalsWhereItMatters)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = speedForVanDerWaalsRatio(s, 2.0 * s.models.autoThreshold);
    const ForceModelChoice choice = chooseForceModels(s, {d});
    const ModelDecision& vdw = decisionOf(choice, "vanDerWaals");
    EXPECT_TRUE(vdw.kept);
    EXPECT_NEAR(vdw.ratio, 2.0 * s.models.autoThreshold, 1e-2 * 2.0 * s.models.autoThreshold);
    EXPECT_NEAR(vdw.largestForce, vanDerWaalsAtContact(s, d), 1e-2 * vdw.largestForce);
}

TEST(ForceModelChoice, ThresholdIsTheSetting)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = speedForVanDerWaalsRatio(s, 0.02);
    s.models.autoThreshold = 0.01;
    EXPECT_TRUE(decisionOf(chooseForceModels(s, {d}), "vanDerWaals").kept);
    s.models.autoThreshold = 0.04;
    EXPECT_FALSE(decisionOf(chooseForceModels(s, {d}), "vanDerWaals").kept);
}

TEST(ForceModelChoice, WithoutFieldTheMagneticModelsAreDropped)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = 0.06;
    const ForceModelChoice choice = chooseForceModels(s, {d});
    EXPECT_EQ(decisionOf(choice, "magneticGradient").largestForce, 0.0);
    EXPECT_FALSE(decisionOf(choice, "magneticGradient").kept);
    EXPECT_FALSE(decisionOf(choice, "dipole").kept);
    EXPECT_EQ(choice.keptList(), "(gravity drag vanDerWaals contact)");
}

TEST(ForceModelChoice, SmallestBeadDecidesAgainstTheWeight)
{
    // no flow, no field: the reference is the weight ~ d^3, van der Waals ~ d,
    // so the ratio ~ 1/d^2 is largest for the smallest bead
    SceneSettings s = automaticScene();
    const double smallest = 2e-6, largest = 1e-5;
    const ForceModelChoice choice = chooseForceModels(s, {smallest, 5e-6, largest});
    const ModelDecision& vdw = decisionOf(choice, "vanDerWaals");
    EXPECT_EQ(vdw.diameter, smallest);
    const double expected = vanDerWaalsAtContact(s, smallest) / submergedWeight(s, smallest);
    EXPECT_NEAR(vdw.ratio, expected, 1e-2 * expected);
}

TEST(ForceModelChoice, WithoutAnyOneBodyForceEveryNonZeroModelIsKept)
{
    SceneSettings s = automaticScene();
    s.gravity = Vec3::Zero();
    const ForceModelChoice choice = chooseForceModels(s, {d});
    EXPECT_EQ(decisionOf(choice, "vanDerWaals").ratio, std::numeric_limits<double>::infinity());
    EXPECT_TRUE(decisionOf(choice, "vanDerWaals").kept);
    EXPECT_TRUE(decisionOf(choice, "doubleLayer").kept);
    EXPECT_FALSE(decisionOf(choice, "dipole").kept); // zero without a field
}

TEST(ForceModelChoice, ModelsOffAreNotCandidates)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = 0.06;
    s.pairLaw<VanDerWaals>().on = false;
    const ForceModelChoice choice = chooseForceModels(s, {d});
    EXPECT_FALSE(decisionOf(choice, "vanDerWaals").candidate);
    EXPECT_FALSE(decisionOf(choice, "vanDerWaals").kept);
}

TEST(ForceModelChoice, ApplySwitchesOffTheDroppedAndTheForceScaleFollows)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = speedForVanDerWaalsRatio(s, 0.5 * s.models.autoThreshold);
    s.contact.forceScale = 0.0; // auto
    // contact off (not a candidate): no cake load or impact row in the scale
    s.models.contact = false;
    applyForceModelChoice(chooseForceModels(s, {d}), s);
    EXPECT_FALSE(s.models.automatic);
    EXPECT_FALSE(s.pairLaw<VanDerWaals>().on);
    EXPECT_FALSE(s.pairLaw<Dipole>().on);
    EXPECT_FALSE(s.models.magneticGradient);
    EXPECT_TRUE(s.models.gravity && s.models.drag);
    EXPECT_FALSE(s.models.contact);
    // forceScale auto: the largest active force, now the drag (S8)
    EXPECT_NEAR(resolveForceScale(s, d), stokesDrag(s, d, s.auditLiquidSpeed),
                1e-12 * stokesDrag(s, d, s.auditLiquidSpeed));
}

TEST(ForceModelChoice, LogNamesTheRatioThatDecided)
{
    SceneSettings s = automaticScene();
    s.auditLiquidSpeed = 0.06;
    std::ostringstream log;
    chooseForceModels(s, {d}).print(log);
    EXPECT_NE(log.str().find("dropped (ratio < 0.01)"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("kept (never dropped)"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("forceModels auto resolved: (gravity drag vanDerWaals contact)"), std::string::npos)
        << log.str();
}

TEST(ForceModelChoice, NeedsBeads)
{
    const SceneSettings s = automaticScene();
    EXPECT_THROW(chooseForceModels(s, {}), std::invalid_argument);
    EXPECT_THROW(chooseForceModels(s, {0.0}), std::invalid_argument);
}
