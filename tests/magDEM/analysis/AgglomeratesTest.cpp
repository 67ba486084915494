// Agglomerates (C14)-(C17): constructed chains and clusters (one across a
// periodic corner, polydisperse pairs either side of the gap threshold)
// give their known size distribution and mean sizes, exactly; linked cells
// and the neighbour list agree with an all-pairs search of the test's own.
#include "magDEM/analysis/Agglomerates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace magDEM;

namespace {

constexpr double um = 1e-6;
constexpr double d = 5 * um;

Domain box()
{
    Domain b;
    b.lo = Vec3::Zero();
    b.hi = Vec3(40 * um, 40 * um, 100 * um);
    return b;
}

// Chains, clusters and lone particles; sizes 5, 3, 1, 4, 2, 1, 1, 1, 1.
Particles constructedScene()
{
    const double L = 40 * um;
    Particles p;
    // A: chain of 5 along z, overlapping by 0.5 % of d (contact).
    for (int k = 0; k < 5; ++k) p.add(Vec3(10 * um, 10 * um, 10 * um + k * 0.995 * d), d, 1400.0);
    // B: chain of 3 along x with gaps of 0.5 % of d (bonded) ...
    for (int k = 0; k < 3; ++k) p.add(Vec3(15 * um + k * 1.005 * d, 15 * um, 40 * um), d, 1400.0);
    // ... and D beyond a gap of 2 % of d (alone).
    p.add(Vec3(15 * um + 2 * 1.005 * d + 1.02 * d, 15 * um, 40 * um), d, 1400.0);
    // C: four in contact (overlap 0.01 um) through the periodic faces around the
    // corner x = y = 0.
    p.add(Vec3(0.3 * um, 0.3 * um, 50 * um), d, 1400.0);
    p.add(Vec3(L - 4.69 * um, 0.3 * um, 50 * um), d, 1400.0);
    p.add(Vec3(0.3 * um, L - 4.69 * um, 50 * um), d, 1400.0);
    p.add(Vec3(L - 4.69 * um, L - 4.69 * um, 50 * um), d, 1400.0);
    // E: 2 um and 6 um beads, gap 0.9 % of the mean diameter 4 um (bonded).
    p.add(Vec3(10 * um, 10 * um, 65 * um), 2 * um, 1400.0);
    p.add(Vec3(10 * um + 4 * um * 1.009, 10 * um, 65 * um), 6 * um, 1400.0);
    // F: the same with a gap of 1.1 % (two lone particles).
    p.add(Vec3(10 * um, 10 * um, 80 * um), 2 * um, 1400.0);
    p.add(Vec3(10 * um + 4 * um * 1.011, 10 * um, 80 * um), 6 * um, 1400.0);
    // G: lone particles.
    p.add(Vec3(30 * um, 30 * um, 70 * um), d, 1400.0);
    p.add(Vec3(30 * um, 30 * um, 90 * um), d, 1400.0);
    return p;
}

void expectConstructedAnswer(const Agglomerates& a)
{
    const std::vector<Index> sizes = {5, 3, 1, 4, 2, 1, 1, 1, 1};
    EXPECT_EQ(a.size, sizes);
    EXPECT_EQ(a.count, 9);
    EXPECT_EQ(a.largest, 5);
    const std::vector<Index> histogram = {0, 5, 1, 1, 1, 1};
    EXPECT_EQ(a.histogram, histogram);
    EXPECT_DOUBLE_EQ(a.numberMeanSize, 19.0 / 9.0);
    EXPECT_DOUBLE_EQ(a.particleMeanSize, 59.0 / 19.0); // (25 + 9 + 16 + 4 + 5 * 1) / 19
    const std::vector<Index> label = {0, 0, 0, 0, 0, 1, 1, 1, 2, 3, 3, 3, 3, 4, 4, 5, 6, 7, 8};
    EXPECT_EQ(a.label, label);
}

// All pairs, the test's own minimum image and gap test, components by
// depth-first search in index order (labels numbered as the library does).
std::vector<Index> bruteForceLabels(const Particles& p, const Domain& b, double f)
{
    const Index n = p.size();
    const Vec3 L = b.length();
    std::vector<std::vector<Index>> adjacent(n);
    for (Index i = 0; i < n; ++i)
        for (Index j = i + 1; j < n; ++j) {
            Vec3 r = p.position[i] - p.position[j];
            for (int a = 0; a < 2; ++a) r[a] -= L[a] * std::round(r[a] / L[a]);
            const double mean = 0.5 * (p.diameter[i] + p.diameter[j]);
            if (r.norm() - mean <= f * mean) {
                adjacent[i].push_back(j);
                adjacent[j].push_back(i);
            }
        }
    std::vector<Index> label(n, -1);
    Index next = 0;
    for (Index i = 0; i < n; ++i) {
        if (label[i] >= 0) continue;
        std::vector<Index> stack = {i};
        label[i] = next;
        while (!stack.empty()) {
            const Index k = stack.back();
            stack.pop_back();
            for (Index j : adjacent[k])
                if (label[j] < 0) {
                    label[j] = next;
                    stack.push_back(j);
                }
        }
        ++next;
    }
    return label;
}

} // namespace

TEST(Agglomerates, ConstructedChainsAndClusters)
{
    const Particles p = constructedScene();
    expectConstructedAnswer(findAgglomerates(p, box()));
}

TEST(Agglomerates, NeighbourListGivesTheSame)
{
    const Particles p = constructedScene();
    NeighbourList list(7 * um, 1 * um, false);
    list.build(p, box());
    expectConstructedAnswer(findAgglomerates(p, box(), list));

    NeighbourList tooShort(6 * um, 1 * um, false); // below 1.01 * 6 um
    tooShort.build(p, box());
    EXPECT_THROW(findAgglomerates(p, box(), tooShort), std::invalid_argument);

    Particles moved = p; // one particle moved by more than skin / 2: stale list
    moved.position[0].x() += 0.6 * um;
    EXPECT_THROW(findAgglomerates(moved, box(), list), std::invalid_argument);
}

TEST(Agglomerates, ThresholdIsConfigurable)
{
    const Particles p = constructedScene();
    AgglomerateSettings contactOnly;
    contactOnly.gapFraction = 0.0; // B, E split; D, F stay alone
    const Agglomerates a = findAgglomerates(p, box(), contactOnly);
    const std::vector<Index> histogram = {0, 10, 0, 0, 1, 1};
    EXPECT_EQ(a.histogram, histogram);
    EXPECT_TRUE(bonded(p, box(), 9, 10));  // C across the x face
    EXPECT_TRUE(bonded(p, box(), 9, 11));  // C across the y face
    EXPECT_FALSE(bonded(p, box(), 9, 12)); // C's diagonal
}

TEST(Agglomerates, MatchAllPairsOnRandomPolydisperseBeds)
{
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Domain b;
    b.lo = Vec3(-3 * um, 2 * um, 0.0);
    b.hi = b.lo + Vec3(30 * um, 25 * um, 40 * um);
    for (double f : {0.0, 0.01, 0.2}) {
        Particles p;
        for (int i = 0; i < 600; ++i)
            p.add(Vec3(b.lo.x() + (1.4 * u(rng) - 0.2) * 30 * um, b.lo.y() + u(rng) * 25 * um,
                       u(rng) * 40 * um),
                  (2.0 + 2.0 * u(rng)) * um, 1400.0);
        AgglomerateSettings s;
        s.gapFraction = f;
        const Agglomerates a = findAgglomerates(p, b, s);
        EXPECT_EQ(a.label, bruteForceLabels(p, b, f)) << "gap fraction " << f;
        Index total = 0;
        for (std::size_t k = 0; k < a.histogram.size(); ++k) total += Index(k) * a.histogram[k];
        EXPECT_EQ(total, p.size());
    }
}

TEST(Agglomerates, EmptyAndSingle)
{
    Particles p;
    Agglomerates a = findAgglomerates(p, box());
    EXPECT_EQ(a.count, 0);
    EXPECT_EQ(a.numberMeanSize, 0.0);
    p.add(Vec3(1 * um, 1 * um, 1 * um), d, 1400.0);
    a = findAgglomerates(p, box());
    EXPECT_EQ(a.count, 1);
    EXPECT_EQ(a.histogram, (std::vector<Index>{0, 1}));
    EXPECT_EQ(a.particleMeanSize, 1.0);
}
