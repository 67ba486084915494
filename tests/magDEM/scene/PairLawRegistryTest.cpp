// The pair-law registry and the pair loop composed from it: the staged loop
// over the neighbour list against the brute-force sum over all pairs, law by
// law (Simulation::forceBreakdown), and the table's own consistency.
#include "magDEM/forces/PairLawRegistry.hpp"
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <type_traits>

using namespace magDEM;

namespace {

// A dense polydisperse suspension with every law on, at 0.1 T.
SceneSettings everyLaw()
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    s.field.fluxDensity = 0.1;
    s.field.gradient = 38.2 * 0.1;
    s.integration.timeStep = 1e-7;
    return s;
}

Particles suspension(const Domain& box, double spread)
{
    InsertionSettings insert;
    insert.solidFraction = 0.3;
    insert.seed = 11;
    insert.diameterSpread = spread;
    Particles p = insertRandom(box, insert);
    // close some pairs into contact: shift every fourth bead towards its successor
    for (Index i = 0; i + 1 < p.size(); i += 4) {
        const Vec3 towards = (p.position[i + 1] - p.position[i]).normalized();
        const double gap = (p.position[i + 1] - p.position[i]).norm() - 0.5 * (p.diameter[i] + p.diameter[i + 1]);
        if (gap < 0.5 * p.diameter[i]) p.position[i] += (gap + 0.005 * p.diameter[i]) * towards;
    }
    return p;
}

Vec3 sumOfBreakdown(const Simulation::ForceBreakdown& b)
{
    Vec3 f = b.gravity + b.magneticGradient + b.contact + b.walls;
    for (const Vec3& law : b.pairLaws) f += law;
    return f;
}

void expectPairLoopEqualsBruteForce(const SceneSettings& s, const Particles& start)
{
    const Simulation sim(s, start); // forces of the start evaluated, no spring set yet
    const Particles& p = sim.particles();
    double largest = 0.0;
    for (Index i = 0; i < p.size(); ++i) largest = std::max(largest, p.force[i].norm());
    for (Index i = 0; i < p.size(); ++i) {
        const Vec3 reference = sumOfBreakdown(sim.forceBreakdown(i));
        // summation order only: 1e-12 of the largest force
        EXPECT_LT((p.force[i] - reference).norm(), 1e-12 * largest) << "bead " << i;
    }
}

} // namespace

TEST(PairLawRegistry, NamesAreUniqueAndEveryDefaultIsInItsRange)
{
    std::set<std::string> names;
    forEachPairLaw([&](auto* law) {
        using Law = std::remove_pointer_t<decltype(law)>;
        EXPECT_TRUE(names.insert(Law::name).second) << Law::name;
        const typename Law::Params defaults;
        Law::visitParameters(defaults, [&](const char* entry, auto value, auto lo, auto hi) {
            EXPECT_LE(lo, value) << Law::name << "/" << entry;
            EXPECT_LE(value, hi) << Law::name << "/" << entry;
        });
    });
    EXPECT_EQ(names.size(), pairLawCount);
}

TEST(PairLawRegistry, PairLoopEqualsTheSumOverAllPairsLawByLaw)
{
    const SceneSettings s = everyLaw();
    expectPairLoopEqualsBruteForce(s, suspension(s.domain, 0.0)); // monodisperse: its stages
    expectPairLoopEqualsBruteForce(s, suspension(s.domain, 0.2)); // polydisperse
}

TEST(PairLawRegistry, EachLawAloneEqualsTheSumOverAllPairs)
{
    const SceneSettings all = everyLaw();
    const Particles start = suspension(all.domain, 0.2);
    for (std::size_t law = 0; law < pairLawCount; ++law) {
        SceneSettings s = all;
        s.switchOffPairLaws();
        std::size_t k = 0;
        forEachLawSetting(s.pairLaws, [&](auto& setting) { setting.on = (k++ == law); });
        s.models.contact = false; // the law alone, and with contact below
        expectPairLoopEqualsBruteForce(s, start);
        s.models.contact = true;
        expectPairLoopEqualsBruteForce(s, start);
    }
}

TEST(PairLawRegistry, ForceAuditHasOneRowPerLawInTableOrder)
{
    const SceneSettings s = everyLaw();
    const ForceAudit audit = auditForces(s, 5e-6);
    std::vector<std::string> labels;
    for (const AuditRow& row : audit.rows) labels.push_back(row.model);
    std::size_t previous = 0;
    forEachPairLaw([&](auto* law) {
        using Law = std::remove_pointer_t<decltype(law)>;
        const auto at = std::find(labels.begin(), labels.end(), Law::auditLabel);
        ASSERT_NE(at, labels.end()) << Law::auditLabel;
        const auto index = static_cast<std::size_t>(at - labels.begin());
        EXPECT_GE(index, previous);
        previous = index;
    });
}
