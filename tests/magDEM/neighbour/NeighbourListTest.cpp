// Verlet half list: identical pairs to the brute-force search through many
// rebuilds (2, 3, many cells per periodic axis, a bounded axis with one cell,
// one cell in z, particles outside the z walls and crossing periodic faces),
// the skin criterion, the box check, and the contact history following the
// particle ids through rebuilds and spatial sorting.
#include "magDEM/neighbour/BruteForcePairs.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"
#include "magDEM/neighbour/SpatialSort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <ostream>
#include <random>
#include <string>
#include <utility>

using namespace magDEM;

namespace {

using IdPair = std::pair<ParticleId, ParticleId>;

constexpr double cutoff = 0.8;
constexpr double skin = 0.2;
constexpr double listRadius = cutoff + skin;

Domain makeBox(const Vec3& length, bool periodicX = true)
{
    Domain box;
    box.lo = Vec3(-1.3, 0.4, -0.2);
    box.hi = box.lo + length;
    box.periodicX = periodicX;
    return box;
}

// Uniform polydisperse particles; z spills 0.2 beyond both walls. A
// fraction `cake` of them is packed into the bottom unit layer instead, like
// a filter cake under a dilute suspension.
Particles randomParticles(const Domain& box, Index n, std::mt19937_64& rng, double cake = 0.0)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 L = box.length();
    Particles p;
    for (Index i = 0; i < n; ++i) {
        const double height = i < cake * n ? 1.0 : L.z() + 0.4;
        const Vec3 x(box.lo.x() + u(rng) * L.x(), box.lo.y() + u(rng) * L.y(),
                     box.lo.z() - 0.2 + u(rng) * height);
        p.add(x, 0.1 + 0.2 * u(rng), 1000.0);
    }
    return p;
}

IdPair idPair(const Particles& p, Index i, Index j)
{
    return std::minmax(p.id[i], p.id[j]);
}

double distance(const Particles& p, const Domain& box, Index i, Index j)
{
    return box.minimumImage(p.position[i] - p.position[j]).norm();
}

// Id pairs of the list whose current distance is below `within`.
std::vector<IdPair> listPairs(const NeighbourList& list, const Particles& p, const Domain& box,
                              double within)
{
    std::vector<IdPair> pairs;
    const auto& offsets = list.offsets();
    const auto& neighbours = list.neighbours();
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k)
            if (distance(p, box, i, neighbours[k]) < within)
                pairs.push_back(idPair(p, i, neighbours[k]));
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

std::vector<IdPair> referencePairs(const Particles& p, const Domain& box, double radius)
{
    std::vector<IdPair> pairs;
    for (const auto& [i, j] : bruteForcePairs(p, box, radius)) pairs.push_back(idPair(p, i, j));
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

// CSR of size N + 1, rows ascending, every j > i, no duplicate.
void expectHalfListStructure(const NeighbourList& list, const Particles& p)
{
    const auto& offsets = list.offsets();
    const auto& neighbours = list.neighbours();
    ASSERT_EQ(offsets.size(), static_cast<std::size_t>(p.size()) + 1);
    ASSERT_EQ(offsets.front(), 0);
    ASSERT_EQ(offsets.back(), list.pairCount());
    for (Index i = 0; i < p.size(); ++i) {
        ASSERT_LE(offsets[i], offsets[i + 1]);
        std::vector<Index> row(neighbours.begin() + offsets[i],
                               neighbours.begin() + offsets[i + 1]);
        std::sort(row.begin(), row.end());
        EXPECT_EQ(std::adjacent_find(row.begin(), row.end()), row.end()) << "row " << i;
        for (Index j : row) {
            EXPECT_GT(j, i);
            EXPECT_LT(j, p.size());
        }
    }
}

// Random displacement of every particle; now and then re-wrap all
// positions or move some by whole box lengths (neither is motion).
void randomStep(Particles& p, const Domain& box, std::mt19937_64& rng, int step, double amplitude)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Vec3& x : p.position) x += amplitude * Vec3(u(rng), u(rng), u(rng));
    const Vec3 L = box.length();
    if (step % 7 == 0)
        for (Vec3& x : p.position) x = box.wrap(x);
    if (step % 11 == 0)
        for (Index i = 0; i < p.size(); i += 3)
            p.position[i] += Vec3(box.periodicX ? L.x() : 0.0, -L.y(), 0.0);
}

// A spring as seen from the particle of the smaller id (the row's value is
// the row's displacement relative to the column's).
Vec3 fromSmallerId(const Particles& p, Index row, Index column, const Vec3& value)
{
    return p.id[row] < p.id[column] ? value : Vec3(-value);
}

std::map<IdPair, Vec3> nonzeroHistory(const NeighbourList& list, const Particles& p)
{
    std::map<IdPair, Vec3> values;
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k)
            if (list.history()[k] != Vec3::Zero())
                values[idPair(p, i, list.neighbours()[k])] =
                    fromSmallerId(p, i, list.neighbours()[k], list.history()[k]);
    return values;
}

// The entries of `expected` whose pair is still within the list radius.
std::map<IdPair, Vec3> survivors(const std::map<IdPair, Vec3>& expected, const Particles& p,
                                 const Domain& box)
{
    std::map<ParticleId, Index> indexOf;
    for (Index i = 0; i < p.size(); ++i) indexOf[p.id[i]] = i;
    std::map<IdPair, Vec3> kept;
    for (const auto& [pair, value] : expected) {
        const auto a = indexOf.find(pair.first), b = indexOf.find(pair.second);
        if (a == indexOf.end() || b == indexOf.end()) continue;
        if (distance(p, box, a->second, b->second) < listRadius) kept[pair] = value;
    }
    return kept;
}

struct ListCase {
    const char* name;
    Vec3 length;
    bool periodicX;
    Index n;
    double cake;
    std::array<Index, 3> cells;
};

void PrintTo(const ListCase& tc, std::ostream* os) { *os << tc.name; }

} // namespace

class NeighbourListBoxes : public ::testing::TestWithParam<ListCase> {};

TEST_P(NeighbourListBoxes, MatchesBruteForceThroughRebuilds)
{
    const ListCase& tc = GetParam();
    const Domain box = makeBox(tc.length, tc.periodicX);
    std::mt19937_64 rng(2024);
    Particles p = randomParticles(box, tc.n, rng, tc.cake);

    NeighbourList list(cutoff, skin);
    ASSERT_TRUE(list.update(p, box));
    ASSERT_EQ(list.cells().grid().count, tc.cells);

    int stepsWithoutRebuild = 0;
    for (int step = 1; step <= 40; ++step) {
        randomStep(p, box, rng, step, 0.03);
        if (list.update(p, box)) {
            expectHalfListStructure(list, p);
            ASSERT_EQ(listPairs(list, p, box, listRadius), referencePairs(p, box, listRadius))
                << "after the rebuild at step " << step;
        } else {
            ++stepsWithoutRebuild;
        }
        ASSERT_EQ(listPairs(list, p, box, cutoff), referencePairs(p, box, cutoff))
            << "at step " << step;
    }
    EXPECT_GE(list.rebuildCount(), 5);
    EXPECT_GE(stepsWithoutRebuild, 5);
}

// Cell counts at list radius 1: 2, 3 and many cells per periodic axis, a
// bounded x axis with one cell, one cell in z; sparse cells (a few particles
// each), crowded cells (tens each) and a dense cake under a dilute top.
INSTANTIATE_TEST_SUITE_P(
    CellsPerAxis, NeighbourListBoxes,
    ::testing::Values(
        ListCase{"x2_y2_z3", Vec3(2.3, 2.3, 3.0), true, 150, 0.0, {{2, 2, 3}}},
        ListCase{"x3_y2_z4", Vec3(3.5, 2.05, 4.0), true, 200, 0.0, {{3, 2, 4}}},
        ListCase{"x8_y6_z4", Vec3(8.2, 6.7, 4.0), true, 500, 0.0, {{8, 6, 4}}},
        ListCase{"boundedX1_y3_z5", Vec3(0.7, 3.5, 5.0), false, 100, 0.0, {{1, 3, 5}}},
        ListCase{"x4_y4_z1", Vec3(4.1, 4.1, 0.5), true, 150, 0.0, {{4, 4, 1}}},
        ListCase{"crowded_x2_y2_z2", Vec3(2.1, 2.1, 2.0), true, 300, 0.0, {{2, 2, 2}}},
        ListCase{"cake_x4_y4_z4", Vec3(4.1, 4.1, 4.0), true, 500, 0.8, {{4, 4, 4}}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(NeighbourList, SkinKeepsEveryCutoffPairBetweenRebuilds)
{
    const Domain box = makeBox(Vec3(6.2, 5.1, 4.0));
    std::mt19937_64 rng(11);
    Particles p = randomParticles(box, 400, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);

    NeighbourList list(cutoff, skin);
    list.update(p, box);
    const int steps = 150;
    for (int step = 1; step <= steps; ++step) {
        // Shear along x (layers approach and pass each other) plus noise.
        for (Vec3& x : p.position)
            x += Vec3(0.01 * (x.z() - 1.8), 0.0, 0.0) + 0.005 * Vec3(u(rng), u(rng), u(rng));
        list.update(p, box);
        const std::vector<IdPair> inList = listPairs(list, p, box, cutoff);
        for (const IdPair& pair : referencePairs(p, box, cutoff))
            ASSERT_TRUE(std::binary_search(inList.begin(), inList.end(), pair))
                << "pair (" << pair.first << ", " << pair.second << ") missing at step " << step;
    }
    EXPECT_GE(list.rebuildCount(), 5);
    EXPECT_LE(list.rebuildCount(), steps / 3);
}

TEST(NeighbourList, HeadOnApproachIsCaughtInTime)
{
    // Pairs start just outside the list radius and close in head on, the
    // worst case for the skin: each particle may move skin / 2 unseen.
    const Domain box = makeBox(Vec3(12.0, 12.0, 3.0));
    Particles p;
    std::vector<Vec3> velocity;
    for (int k = 0; k < 16; ++k) {
        const Vec3 centre = box.lo + Vec3(1.5 + 3.0 * (k % 4), 1.5 + 3.0 * (k / 4), 1.5);
        const Vec3 axis = Vec3(1.0, 0.1 * k, 0.05 * k).normalized();
        const double gap = listRadius * (1.0 + 0.001 * k);
        p.add(centre - 0.5 * gap * axis, 0.2, 1000.0);
        p.add(centre + 0.5 * gap * axis, 0.2, 1000.0);
        velocity.push_back(0.004 * skin * axis);
        velocity.push_back(-0.004 * skin * axis);
    }
    NeighbourList list(cutoff, skin);
    list.build(p, box);
    ASSERT_EQ(list.pairCount(), 0);
    for (int step = 1; step <= 300; ++step) {
        for (Index i = 0; i < p.size(); ++i) p.position[i] += velocity[i];
        list.update(p, box);
        ASSERT_EQ(listPairs(list, p, box, cutoff), referencePairs(p, box, cutoff))
            << "at step " << step;
    }
    EXPECT_EQ(listPairs(list, p, box, cutoff).size(), 16u); // all have met
}

TEST(NeighbourList, RebuildCriterion)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 3.0));
    std::mt19937_64 rng(5);
    Particles p = randomParticles(box, 100, rng);
    NeighbourList list(cutoff, skin);
    EXPECT_TRUE(list.needsRebuild(p));
    list.build(p, box);
    EXPECT_FALSE(list.needsRebuild(p));

    // Whole box lengths are no motion.
    const Vec3 L = box.length();
    for (Index i = 0; i < p.size(); ++i)
        p.position[i] += Vec3((i % 3 - 1) * L.x(), (i % 5 - 2) * L.y(), 0.0);
    EXPECT_FALSE(list.needsRebuild(p));

    p.position[17] += Vec3(0.0, 0.0, 0.49 * skin);
    EXPECT_FALSE(list.needsRebuild(p));
    p.position[17] += Vec3(0.0, 0.0, 0.02 * skin);
    EXPECT_TRUE(list.needsRebuild(p));
    EXPECT_TRUE(list.update(p, box));
    EXPECT_FALSE(list.update(p, box));
    EXPECT_TRUE(list.update(p, box, true));
    EXPECT_EQ(list.rebuildCount(), 3);

    std::swap(p.id[3], p.id[4]); // storage order changed
    EXPECT_TRUE(list.needsRebuild(p));
    std::swap(p.id[3], p.id[4]);
    p.add(Vec3(0.0, 1.0, 1.0), 0.2, 1000.0);
    EXPECT_TRUE(list.needsRebuild(p));
}

TEST(NeighbourList, EmptyAndSingleParticle)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 3.0));
    Particles p;
    NeighbourList list(cutoff, skin);
    list.build(p, box);
    EXPECT_EQ(list.offsets(), std::vector<Index>{0});
    EXPECT_EQ(list.pairCount(), 0);
    EXPECT_FALSE(list.needsRebuild(p));

    p.add(box.lo + Vec3(0.01, 0.01, 0.5), 0.2, 1000.0); // next to its own images
    EXPECT_TRUE(list.update(p, box));
    EXPECT_EQ(list.offsets(), (std::vector<Index>{0, 0}));
}

TEST(NeighbourList, RejectsBoxShorterThanTwiceListRadius)
{
    NeighbourList list(cutoff, skin);
    Particles p;
    p.add(Vec3(0.0, 0.0, 0.0), 0.2, 1000.0);

    const Domain narrowX = makeBox(Vec3(1.9, 3.0, 3.0));
    try {
        list.build(p, narrowX);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("along x is 1.9 m"), std::string::npos) << what;
        EXPECT_NE(what.find("2 * list radius"), std::string::npos) << what;
        EXPECT_NE(what.find("cutoff + skin"), std::string::npos) << what;
        EXPECT_NE(what.find(" 1 m = 2 m"), std::string::npos) << what;
    }
    EXPECT_THROW(list.build(p, makeBox(Vec3(3.0, 1.5, 3.0))), std::invalid_argument);
    EXPECT_NO_THROW(list.build(p, makeBox(Vec3(0.5, 2.0, 0.1), false))); // x bounded
    EXPECT_THROW(NeighbourList(0.0, skin), std::invalid_argument);
    EXPECT_THROW(NeighbourList(cutoff, -0.1), std::invalid_argument);
}

TEST(NeighbourHistory, FollowsIdsThroughRebuildAndSpatialSort)
{
    const Domain box = makeBox(Vec3(8.2, 6.7, 4.0));
    std::mt19937_64 rng(99);
    Particles p = randomParticles(box, 500, rng);
    NeighbourList list(cutoff, skin);
    list.build(p, box);

    // A distinct value on every third entry.
    std::map<IdPair, Vec3> expected;
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = list.offsets()[i]; k < list.offsets()[i + 1]; k += 3) {
            const IdPair pair = idPair(p, i, list.neighbours()[k]);
            list.history()[k] = Vec3(pair.first + 0.5, pair.second + 0.25, -1e-7 * k);
            expected[pair] = fromSmallerId(p, i, list.neighbours()[k], list.history()[k]);
        }
    ASSERT_GT(expected.size(), 500u);

    // Small moves, and ten particles sent half a box away from their partners.
    std::uniform_real_distribution<double> u(-0.04, 0.04);
    for (Vec3& x : p.position) x += Vec3(u(rng), u(rng), u(rng));
    const Vec3 halfBox(0.5 * box.length().x(), 0.5 * box.length().y(), 0.0);
    for (Index i = 0; i < 10; ++i) p.position[i] += halfBox;
    list.update(p, box, true);
    const std::map<IdPair, Vec3> kept = survivors(expected, p, box);
    EXPECT_LT(kept.size(), expected.size()); // the ten lost theirs
    EXPECT_GT(kept.size(), expected.size() * 9 / 10);
    EXPECT_EQ(nonzeroHistory(list, p), kept);

    const std::vector<Index> order = spatialSortOrder(p, box, list.listRadius());
    std::vector<Index> identity(order.size());
    std::iota(identity.begin(), identity.end(), Index(0));
    ASSERT_NE(order, identity);
    p.permute(order);
    ASSERT_TRUE(list.needsRebuild(p));
    list.update(p, box);
    expectHalfListStructure(list, p);
    EXPECT_EQ(nonzeroHistory(list, p), kept);
    EXPECT_EQ(listPairs(list, p, box, listRadius), referencePairs(p, box, listRadius));
}

// A spring is the row particle's tangential displacement relative to the
// column's (it accumulates (v_row - v_column) dt): when a re-sort puts the
// other particle first, its row sees the negated value, so the force on each
// particle stays the same.
TEST(NeighbourHistory, SpringIsNegatedWhenThePairSwapsOrder)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 4.0));
    Particles p;
    p.add(box.lo + Vec3(1.0, 1.0, 1.0), 0.3, 1000.0);
    p.add(box.lo + Vec3(1.5, 1.2, 1.1), 0.3, 1000.0);
    NeighbourList list(cutoff, skin);
    list.build(p, box);
    ASSERT_EQ(list.pairCount(), 1);
    const Vec3 spring(1e-7, -2e-7, 3e-7);
    list.history()[0] = spring;
    ASSERT_EQ(list.springs().front().first, p.id[0]);

    p.permute({1, 0});
    list.update(p, box);
    ASSERT_EQ(list.pairCount(), 1);
    EXPECT_EQ(list.history()[0], Vec3(-spring));
    // springs() names the row first: the same physical spring either way
    const PairSpring s = list.springs().front();
    EXPECT_EQ(s.first, p.id[0]);
    EXPECT_EQ(s.value, Vec3(-spring));

    // setSprings takes a spring of either orientation
    list.history()[0].setZero();
    list.setSprings({{p.id[1], p.id[0], spring}}, true);
    EXPECT_EQ(list.history()[0], Vec3(-spring));
    list.setSprings({{p.id[0], p.id[1], Vec3(2.0 * spring)}}, true); // only unset ones
    EXPECT_EQ(list.history()[0], Vec3(-spring));
}

TEST(NeighbourHistory, ResetEntryIsNotCarried)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 3.0));
    std::mt19937_64 rng(8);
    Particles p = randomParticles(box, 200, rng);
    NeighbourList list(cutoff, skin);
    list.build(p, box);
    ASSERT_GE(list.pairCount(), 2);
    list.history()[0] = Vec3(1.0, 2.0, 3.0);
    list.history()[1] = Vec3(4.0, 5.0, 6.0);
    const auto before = nonzeroHistory(list, p);
    list.resetHistory(0);
    list.update(p, box, true);
    const auto after = nonzeroHistory(list, p);
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(after.begin()->second, Vec3(4.0, 5.0, 6.0));
    EXPECT_EQ(before.count(after.begin()->first), 1u);
}

TEST(NeighbourHistory, RemovedParticleLosesItsPairs)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 3.0));
    std::mt19937_64 rng(21);
    Particles p = randomParticles(box, 200, rng);
    NeighbourList list(cutoff, skin);
    list.build(p, box);
    std::map<IdPair, Vec3> expected;
    for (Index k = 0; k < list.pairCount(); ++k) list.history()[k] = Vec3(1.0, 0.0, k);
    expected = nonzeroHistory(list, p);

    // Remove the particle at index 5 (a copy without it, order otherwise kept).
    std::vector<Index> keep;
    for (Index i = 0; i < p.size(); ++i)
        if (i != 5) keep.push_back(i);
    const ParticleId removed = p.id[5];
    p.permute(keep);

    list.update(p, box);
    std::map<IdPair, Vec3> kept;
    for (const auto& [pair, value] : expected)
        if (pair.first != removed && pair.second != removed) kept[pair] = value;
    EXPECT_LT(kept.size(), expected.size());
    EXPECT_EQ(nonzeroHistory(list, p), kept);
}

TEST(NeighbourList, BruteForceReferenceUsesPeriodicImagesOnlyLaterally)
{
    const Domain box = makeBox(Vec3(4.0, 4.0, 4.0));
    Particles p;
    p.add(box.lo + Vec3(0.1, 0.1, 0.1), 0.2, 1000.0);
    p.add(box.lo + Vec3(3.9, 3.9, 0.1), 0.2, 1000.0); // image across x and y: 0.28
    p.add(box.lo + Vec3(0.1, 0.1, 3.9), 0.2, 1000.0); // across z: no image
    const auto pairs = bruteForcePairs(p, box, 0.5);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0], (std::pair<Index, Index>(0, 1)));
}
