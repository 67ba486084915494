// The instability diagnosis of an overlap far beyond the allowed one: it
// names the bead of the deepest contact (found in the neighbour list), pair
// or filter medium, the overlap against the one set up, and the remedy.
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace magDEM;

namespace {

constexpr double d = 5e-6;

// A column of well separated beads; only contact and walls, a step far too
// short to move anything, so the overlaps stay as placed.
SceneSettings contactOnly()
{
    SceneSettings s;
    s.domain.lo = Vec3(0.0, 0.0, 0.0);
    s.domain.hi = Vec3(4e-5, 4e-5, 2e-4);
    s.domain.periodicX = s.domain.periodicY = true;
    s.models.gravity = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.contact.forceScale = 1e-9;
    s.integration.timeStep = 1e-15;
    return s;
}

Particles separatedColumn()
{
    Particles p;
    for (int k = 0; k < 8; ++k) p.add(Vec3(2e-5, 2e-5, 2e-5 + k * 2.0 * d), d, 1400.0);
    return p;
}

std::string diagnosisOf(const SceneSettings& s, const Particles& p)
{
    Simulation sim(s, p);
    try {
        sim.step();
    } catch (const InstabilityError& e) {
        return e.what();
    }
    return "no diagnosis";
}

std::string idField(ParticleId id) { return "particle id " + std::to_string(id) + " "; }

} // namespace

TEST(StabilityMonitor, DeepestPairContactIsNamedWithItsOverlap)
{
    const SceneSettings s = contactOnly();
    Particles p = separatedColumn();
    const double allowed = s.contact.allowedOverlapFraction * d; // delta* of equal beads
    const double shallow = 21.0 * allowed, deep = 30.0 * allowed;
    p.position[3].z() = p.position[2].z() + d - shallow; // beads 2, 3 overlap by 21 delta*
    p.position[6].z() = p.position[5].z() + d - deep;    // beads 5, 6 by 30 delta*
    const std::string message = diagnosisOf(s, p);
    const bool namesDeepPair = message.find(idField(5)) != std::string::npos
                               || message.find(idField(6)) != std::string::npos;
    EXPECT_TRUE(namesDeepPair) << message;
    EXPECT_NE(message.find("times the allowed overlap"), std::string::npos) << message;
    // the overlap as set up, to the rounding of the positions (1e-6 relative)
    const std::size_t at = message.find("contact overlap ");
    ASSERT_NE(at, std::string::npos) << message;
    EXPECT_NEAR(std::stod(message.substr(at + 16)), deep, 1e-6 * deep) << message;
    EXPECT_NE(message.find("largest force model on it: contact"), std::string::npos) << message;
    EXPECT_NE(message.find("raise contact forceScale"), std::string::npos) << message;
}

TEST(StabilityMonitor, DeepestContactAtTheFilterMediumIsNamed)
{
    const SceneSettings s = contactOnly();
    Particles p = separatedColumn();
    const double allowed = s.contact.allowedOverlapFraction * d;
    p.position[3].z() = p.position[2].z() + d - 21.0 * allowed; // a pair at 21 delta*
    p.position[0].z() = 0.5 * d - 40.0 * allowed;               // bead 0 sunk 40 delta* into the medium
    const std::string message = diagnosisOf(s, p);
    EXPECT_NE(message.find(idField(0)), std::string::npos) << message;
    EXPECT_NE(message.find("largest force model on it: walls"), std::string::npos) << message;
}

TEST(StabilityMonitor, OverlapsBelowTwentyAllowedAreNoInstability)
{
    const SceneSettings s = contactOnly();
    Particles p = separatedColumn();
    const double allowed = s.contact.allowedOverlapFraction * d;
    p.position[3].z() = p.position[2].z() + d - 19.0 * allowed;
    EXPECT_EQ(diagnosisOf(s, p), "no diagnosis");
}
