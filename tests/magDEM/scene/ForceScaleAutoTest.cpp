// forceScale auto (S8) when nothing gives a scale: the message names the
// cause (every model off, or the models on give no force) and the remedy.
#include "magDEM/scene/ForceAudit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

using namespace magDEM;

namespace {

std::string messageOf(const SceneSettings& s)
{
    try {
        resolveForceScale(s, 5e-6);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

SceneSettings automaticScale()
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 1.2e-4);
    s.contact.forceScale = 0.0; // auto
    return s;
}

} // namespace

TEST(ForceScaleAuto, EveryModelOffNamesTheCauseAndBothRemedies)
{
    SceneSettings s = automaticScale();
    s.models = ModelSelection{false, false, false, false};
    s.switchOffPairLaws();
    const std::string message = messageOf(s);
    EXPECT_NE(message.find("every force model is off"), std::string::npos) << message;
    EXPECT_NE(message.find("switch a model on in forceModels"), std::string::npos) << message;
    EXPECT_NE(message.find("contactProps/forceScale [N] > 0 and integration/timeStep [s] > 0"),
              std::string::npos)
        << message;
}

TEST(ForceScaleAuto, ModelsWithoutForceAskForTheScale)
{
    // gravity and contact on, but no gravity, no flow, no field
    SceneSettings s = automaticScale();
    s.models = ModelSelection{true, false, false, true};
    s.switchOffPairLaws();
    s.gravity = Vec3::Zero();
    const std::string message = messageOf(s);
    EXPECT_NE(message.find("the models that are on give no force"), std::string::npos) << message;
    EXPECT_NE(message.find("set contactProps/forceScale [N] > 0"), std::string::npos) << message;
}

TEST(ForceScaleAuto, TheLargestActiveForceOtherwise)
{
    SceneSettings s = automaticScale();
    s.models = ModelSelection{true, false, false, false};
    s.switchOffPairLaws();
    // the submerged weight (rho_s - rho_l) g pi d^3 / 6
    const double weight = 400.0 * 9.81 * 3.14159265358979 * 1.25e-16 / 6.0;
    EXPECT_NEAR(resolveForceScale(s, 5e-6), weight, 1e-12 * weight);
}

TEST(ForceScaleAuto, ImpactAtTheLiquidSpeedAtHighPressure)
{
    // (FA4): a bead arriving at v on the medium stops within delta* = f d
    // when the Hertzian contact's energy (2/5) F_max delta* takes its
    // (1/2) m v^2: F_max = (5/4) m v^2 / delta*, 5.5e-5 N at 6 m/s
    SceneSettings s = automaticScale();
    s.auditLiquidSpeed = 6.0;
    const double d = 5e-6, pi = 3.14159265358979;
    const double mass = s.solidDensity * pi * d * d * d / 6.0;
    const double impact = 1.25 * mass * 36.0 / (s.contact.allowedOverlapFraction * d);
    EXPECT_NEAR(resolveForceScale(s, d), impact, 1e-12 * impact);
    // at 0.06 m/s it is 1e-4 of that, below van der Waals at contact
    s.auditLiquidSpeed = 0.06;
    EXPECT_LT(impact * 1e-4, resolveForceScale(s, d));
    const ForceAudit audit = auditForces(s, d);
    const auto row = std::find_if(audit.rows.begin(), audit.rows.end(),
                                  [](const AuditRow& r) { return r.model == "impact"; });
    ASSERT_NE(row, audit.rows.end());
    EXPECT_NEAR(row->atContact, impact * 1e-4, 1e-12 * impact);
    EXPECT_TRUE(row->active);
}
