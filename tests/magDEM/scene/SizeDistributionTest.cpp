// Polydisperse insertion (doc/models/polydispersity.md): the diameters of a
// random insertion against the requested CDF by a Kolmogorov-Smirnov test
// for every type, the mean bead volume (P5) against closed forms, the
// measured statistics, determinism with the seed, and the refused entries.
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/SizeDistribution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

using namespace magDEM;

namespace {

using Type = SizeDistributionSettings::Type;
constexpr double pi = constants::pi;

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// The CDF of the standard normal truncated to [-k, k], written here from
// its definition (independent of SizeDistribution).
double truncatedPhi(double z, double k)
{
    if (z <= -k) return 0.0;
    if (z >= k) return 1.0;
    return (Phi(z) - Phi(-k)) / (Phi(k) - Phi(-k));
}

InsertionSettings dilute(long count)
{
    InsertionSettings in;
    in.count = count;
    in.seed = 11;
    return in;
}

Domain wideBox()
{
    Domain box;
    box.hi = Vec3(4e-4, 4e-4, 4e-4); // c_v ~ 2e-3 for 2000 beads of 5 um: no rejection bias
    return box;
}

// The Kolmogorov-Smirnov statistic D = sup |F_n - F| of the diameters.
double ksStatistic(std::vector<double> d, const std::function<double(double)>& cdf)
{
    std::sort(d.begin(), d.end());
    const double n = double(d.size());
    double D = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double F = cdf(d[k]);
        D = std::max({D, (k + 1) / n - F, F - k / n});
    }
    return D;
}

// alpha = 0.01: D_crit = 1.63/sqrt(n) (asymptotic, n = 2000)
constexpr long sampleSize = 2000;
const double ksCritical = 1.63 / std::sqrt(double(sampleSize));

struct Case {
    const char* name;
    InsertionSettings settings;
    std::function<double(double)> cdf; // the requested CDF, from its definition
};

std::vector<Case> cases()
{
    std::vector<Case> all;
    {
        InsertionSettings in = dilute(sampleSize);
        in.diameter = 5e-6;
        in.diameterSpread = 0.2;
        all.push_back({"uniform", in, [](double d) { return std::clamp((d - 4e-6) / 2e-6, 0.0, 1.0); }});
    }
    {
        InsertionSettings in = dilute(sampleSize);
        in.distribution.type = Type::lognormal;
        in.distribution.median = 5e-6;
        in.distribution.geometricSd = 1.3;
        all.push_back({"lognormal", in,
                       [](double d) { return truncatedPhi(std::log(d / 5e-6) / std::log(1.3), 3.0); }});
    }
    {
        InsertionSettings in = dilute(sampleSize);
        in.distribution.type = Type::normal;
        in.distribution.mean = 5e-6;
        in.distribution.sd = 1e-6;
        in.distribution.truncation = 2.0;
        all.push_back({"normal", in, [](double d) { return truncatedPhi((d - 5e-6) / 1e-6, 2.0); }});
    }
    {
        InsertionSettings in = dilute(sampleSize);
        in.distribution.type = Type::tabulated;
        in.distribution.table = {{{3e-6, 0.0}}, {{4e-6, 0.1}}, {{5e-6, 0.1}}, {{6e-6, 0.8}}, {{8e-6, 1.0}}};
        all.push_back({"tabulated", in, [](double d) {
                           if (d <= 3e-6) return 0.0;
                           if (d <= 4e-6) return 0.1 * (d - 3e-6) / 1e-6;
                           if (d <= 5e-6) return 0.1;
                           if (d <= 6e-6) return 0.1 + 0.7 * (d - 5e-6) / 1e-6;
                           if (d <= 8e-6) return 0.8 + 0.2 * (d - 6e-6) / 2e-6;
                           return 1.0;
                       }});
    }
    return all;
}

} // namespace

TEST(SizeDistribution, InsertedDiametersPassTheKolmogorovSmirnovTestAgainstTheRequestedCdf)
{
    // 2000 inserted beads per type (seed 11): D below the alpha = 0.01
    // critical value 1.63/sqrt(n) = 0.0364. The same sample against a CDF
    // off by 5 % in scale is rejected (the test can fail).
    for (const Case& c : cases()) {
        const Particles p = insertRandom(wideBox(), c.settings);
        ASSERT_EQ(p.size(), sampleSize) << c.name;
        EXPECT_LT(ksStatistic(p.diameter, c.cdf), ksCritical) << c.name;
        EXPECT_GT(ksStatistic(p.diameter, [&](double d) { return c.cdf(d / 1.05); }), ksCritical) << c.name;
    }
}

TEST(SizeDistribution, SameSeedSameDiametersAnotherSeedOthers)
{
    for (const Case& c : cases()) {
        const Particles a = insertRandom(wideBox(), c.settings), b = insertRandom(wideBox(), c.settings);
        InsertionSettings other = c.settings;
        other.seed = 12;
        EXPECT_EQ(a.diameter, b.diameter) << c.name;
        EXPECT_EQ(a.position, b.position) << c.name;
        EXPECT_NE(a.diameter, insertRandom(wideBox(), other).diameter) << c.name;
    }
}

TEST(SizeDistribution, MeanVolumeAgainstClosedForms)
{
    // (P5) by quadrature against the truncated lognormal's pi/6 d50^3
    // exp(9 sigma^2/2) [Phi(k - 3 sigma) - Phi(-k - 3 sigma)] / [Phi(k) -
    // Phi(-k)], sigma = ln sigma_g, 1e-6 relative; the tabulated one against
    // the integral of d^3 over its linear pieces (d uniform on each piece
    // with the piece's weight: (d_a + d_b)(d_a^2 + d_b^2)/4).
    SizeDistributionSettings l;
    l.type = Type::lognormal;
    l.median = 5e-6;
    l.geometricSd = 1.5;
    const double sigma = std::log(1.5), k = l.truncation;
    const double lognormal = pi / 6.0 * std::pow(5e-6, 3) * std::exp(4.5 * sigma * sigma)
                             * (Phi(k - 3.0 * sigma) - Phi(-k - 3.0 * sigma)) / (Phi(k) - Phi(-k));
    EXPECT_NEAR(SizeDistribution(l).meanVolume(), lognormal, 1e-6 * lognormal);

    SizeDistributionSettings t;
    t.type = Type::tabulated;
    t.table = {{{3e-6, 0.0}}, {{4e-6, 0.25}}, {{8e-6, 1.0}}};
    const auto piece = [](double da, double db) { return (da + db) * (da * da + db * db) / 4.0; };
    const double tabulated = pi / 6.0 * (0.25 * piece(3e-6, 4e-6) + 0.75 * piece(4e-6, 8e-6));
    EXPECT_NEAR(SizeDistribution(t).meanVolume(), tabulated, 1e-6 * tabulated);
}

TEST(SizeDistribution, SolidFractionCountsTheMeanBeadVolume)
{
    // count = round(c_v V / <V>): the inserted solid fraction of a wide
    // lognormal (sigma_g = 1.5, <d^3> = 2.3 d50^3) is within 3 % of the target.
    InsertionSettings in;
    in.distribution.type = Type::lognormal;
    in.distribution.median = 5e-6;
    in.distribution.geometricSd = 1.5;
    in.solidFraction = 0.05;
    const Domain box = wideBox();
    const Particles p = insertRandom(box, in);
    double volume = 0.0;
    for (double d : p.diameter) volume += sphereVolume(d);
    EXPECT_NEAR(volume / std::pow(4e-4, 3), 0.05, 0.03 * 0.05);
}

TEST(SizeDistribution, StatisticsOfKnownDiameters)
{
    // 1, 2, ..., 11 um: quantiles linear between the order statistics,
    // mean 6 um, d_32 = sum d^3 / sum d^2 = 4356/506 um.
    Particles p;
    for (int k = 1; k <= 11; ++k) p.add(Vec3::Zero(), k * 1e-6, 1000.0);
    const SizeStatistics s = sizeStatistics(p);
    EXPECT_EQ(s.count, 11);
    EXPECT_NEAR(s.smallest, 1e-6, 1e-18);
    EXPECT_NEAR(s.d10, 2e-6, 1e-18);
    EXPECT_NEAR(s.d50, 6e-6, 1e-18);
    EXPECT_NEAR(s.d90, 10e-6, 1e-18);
    EXPECT_NEAR(s.largest, 11e-6, 1e-18);
    EXPECT_NEAR(s.mean, 6e-6, 1e-18);
    EXPECT_NEAR(s.sauter, 4356.0 / 506.0 * 1e-6, 1e-18);
}

namespace {
void expectRefused(const SizeDistributionSettings& s, const std::string& words)
{
    try {
        SizeDistribution{s};
        ADD_FAILURE() << "accepted; expected an error with '" << words << "'";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}
} // namespace

TEST(SizeDistribution, BadEntriesAreRefusedNamingTheEntryAndTheRange)
{
    SizeDistributionSettings l;
    l.type = Type::lognormal;
    l.median = 5e-6;
    l.geometricSd = 1.0;
    expectRefused(l, "entry 'geometricSd' is 1; expected a value in (1, 10)");

    SizeDistributionSettings n;
    n.type = Type::normal;
    n.mean = 5e-6;
    n.sd = 2e-6; // mean - 3 sd < 0
    expectRefused(n, "entry 'sd' is 2e-06; expected below mean/truncation");
    n.sd = 1e-6;
    n.truncation = 10.0;
    expectRefused(n, "entry 'truncation'");

    SizeDistributionSettings t;
    t.type = Type::tabulated;
    t.table = {{{3e-6, 0.0}}, {{4e-6, 0.6}}, {{5e-6, 0.5}}, {{6e-6, 1.0}}};
    expectRefused(t, "entry 'table (F of point 3)' is 0.5; expected at least the previous point's");
    t.table = {{{3e-6, 0.0}}, {{3e-6, 0.6}}, {{6e-6, 1.0}}};
    expectRefused(t, "'table (d of point 2)' is 3e-06; expected more than the previous point's");
    t.table = {{{3e-6, 0.1}}, {{6e-6, 1.0}}};
    expectRefused(t, "'table (first F)' is 0.1");
    t.table = {{{3e-6, 0.0}}, {{6e-6, 0.9}}};
    expectRefused(t, "'table (last F)' is 0.9");
}

TEST(SizeDistribution, TableFileRowsAreReadAndABadRowIsNamed)
{
    const std::string path = testing::TempDir() + "sizeTable.dat";
    {
        std::ofstream out(path);
        out << "# d [m]  F\n3e-6 0\n\n4e-6 0.5  # half\n6e-6 1\n";
    }
    const auto table = readSizeTable(path);
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table[1][0], 4e-6);
    EXPECT_EQ(table[1][1], 0.5);
    {
        std::ofstream out(path);
        out << "3e-6 0\n4e-6\n";
    }
    try {
        readSizeTable(path);
        ADD_FAILURE() << "accepted a row of one number";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path + ":2: '4e-6'"), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
}
