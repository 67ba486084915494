// Tests of the magnetisation laws (doc/theory/physics.md 4) and their selection by name.
#include "magDEM/magnetisation/Langevin.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"
#include "magDEM/magnetisation/Tabulated.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

using namespace magDEM;

namespace {
constexpr double mu0 = 1.25663706212e-6;

// Expect `call` to throw std::invalid_argument whose message contains `text`.
template <class Call>
void expectInvalid(Call call, const std::string& text)
{
    try {
        call();
        ADD_FAILURE() << "no exception; expected one mentioning '" << text << "'";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}
} // namespace

TEST(MagnetisationLangevin, FunctionAgainstHighPrecisionValues)
{
    // L(x) = coth x - 1/x, 30-digit values (mpmath), including both sides of
    // the continued-fraction/closed-form switch at x = 2. Relative 1e-15.
    const std::pair<double, double> reference[] = {
        {1e-4, 3.33333333111111111322759118012e-5}, {0.05, 1.66638895500992480921546204954e-2},
        {0.0999, 3.32778654152173349392151578851e-2}, {0.1001, 3.33443989598509452993722419745e-2},
        {0.5, 0.163953413738652848770004010218}, {1.999, 0.537140696409910925047007212532},
        {2.001, 0.537488652762313704380714479959}, {3.0, 0.671636489980355837759817909495},
        {30.0, 0.96666666666666666666666668418}};
    for (const auto& [x, L] : reference) {
        EXPECT_NEAR(Langevin::langevinFunction(x), L, 1e-15 * L) << "x=" << x;
        EXPECT_NEAR(Langevin::langevinFunction(-x), -L, 1e-15 * L) << "x=" << -x; // odd
    }
    EXPECT_EQ(Langevin::langevinFunction(0.0), 0.0);
}

TEST(MagnetisationLangevin, InitialSlopeIsVolumeSusceptibilityOverDensity)
{
    // dM/dB at 0 = chi_0 / (mu_0 rho_s) (volume -> mass, H = B/mu_0), by
    // central differences with dB = 1e-7 T (the cubic term of L gives a
    // relative x^2/15 < 1e-10 for chi_0 <= 5). Relative 1e-9.
    for (double chi0 : {1.0, 0.2, 5.0}) {
        const Langevin law({22.6, chi0, 1400.0});
        const double dB = 1e-7;
        const double slope = (law.massMagnetisation(dB) - law.massMagnetisation(-dB)) / (2.0 * dB);
        const double expected = chi0 / (mu0 * 1400.0);
        EXPECT_NEAR(slope, expected, 1e-9 * expected) << "chi0=" << chi0;
    }
}

TEST(MagnetisationLangevin, SaturatesToSaturationMagnetisation)
{
    // Far above saturation M = M_S (1 - 1/x) up to exp(-2x): relative 1e-13;
    // monotone and below M_S everywhere on a grid.
    const Langevin law; // M_S = 22.6, chi_0 = 1, rho_s = 1400
    const double xPerTesla = 3.0 / (mu0 * 1400.0 * 22.6);
    for (double B : {2.0, 10.0, 100.0}) {
        const double x = xPerTesla * B, expected = 22.6 * (1.0 - 1.0 / x);
        EXPECT_NEAR(law.massMagnetisation(B), expected, 1e-13 * expected) << "B=" << B;
    }
    double previous = 0.0;
    for (double B = 1e-4; B < 10.0; B *= 1.3) {
        const double M = law.massMagnetisation(B);
        EXPECT_GT(M, previous);
        EXPECT_LT(M, 22.6);
        previous = M;
    }
    // Reference field 0.1 T: x = 7.5509..., M = M_S L(x) (mpmath: 0.86757... M_S).
    const double x = xPerTesla * 0.1;
    EXPECT_NEAR(law.massMagnetisation(0.1), 22.6 * (1.0 / std::tanh(x) - 1.0 / x), 1e-14 * 22.6);
}

TEST(MagnetisationLangevin, RejectsNonPositiveParameters)
{
    expectInvalid([] { Langevin({0.0, 1.0, 1400.0}); }, "positive");
    expectInvalid([] { Langevin({22.6, -1.0, 1400.0}); }, "positive");
}

TEST(MagnetisationTabulated, ExactAtNodesLinearBetweenConstantBeyond)
{
    const Tabulated law({{{0.0, 0.0}, {0.01, 5.0}, {0.05, 15.0}, {0.1, 20.0}}});
    EXPECT_EQ(law.massMagnetisation(0.0), 0.0);
    EXPECT_EQ(law.massMagnetisation(0.01), 5.0);
    EXPECT_EQ(law.massMagnetisation(0.05), 15.0);
    EXPECT_EQ(law.massMagnetisation(0.1), 20.0);
    // Linear between nodes (relative 1e-14).
    EXPECT_NEAR(law.massMagnetisation(0.005), 2.5, 1e-14 * 2.5);
    EXPECT_NEAR(law.massMagnetisation(0.03), 10.0, 1e-14 * 10.0);
    EXPECT_NEAR(law.massMagnetisation(0.0625), 16.25, 1e-14 * 16.25);
    EXPECT_EQ(law.massMagnetisation(-1.0), 0.0);
    // Above the table: an error naming B and the last point, unless the
    // curve is declared saturated there.
    try {
        law.massMagnetisation(0.5);
        ADD_FAILURE() << "no error above the table";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("B = 0.5 T lies above the magnetisation table, whose last point is B = 0.1 T"),
                  std::string::npos) << e.what();
    }
    const Tabulated saturated({{{0.0, 0.0}, {0.01, 5.0}, {0.05, 15.0}, {0.1, 20.0}}, true});
    EXPECT_EQ(saturated.massMagnetisation(0.5), 20.0);
    EXPECT_NEAR(saturated.massMagnetisation(0.03), 10.0, 1e-14 * 10.0);
}

TEST(MagnetisationTabulated, RejectsBadTables)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectInvalid([] { Tabulated(Tabulated::Params{}); }, "at least two");
    expectInvalid([] { Tabulated({{{0.05, 22.6}}}); }, "at least two");
    expectInvalid([] { Tabulated({{{0.01, 5.0}, {0.1, 20.0}}}); }, "start it with the point (0 0)");
    expectInvalid([] { Tabulated({{{0.0, 1.0}, {0.1, 20.0}}}); }, "M(0) = 0");
    expectInvalid([] { Tabulated({{{0.0, 0.0}, {0.1, 1.0}, {0.1, 2.0}}}); }, "strictly increasing, but point 2");
    expectInvalid([] { Tabulated({{{0.0, 0.0}, {0.1, 1.0}, {0.05, 2.0}}}); }, "strictly increasing");
    expectInvalid([nan] { Tabulated({{{0.0, 0.0}, {nan, 1.0}}}); }, "point 1");
    expectInvalid([nan] { Tabulated({{{0.0, 0.0}, {0.1, nan}}}); }, "not finite");
}

TEST(MagnetisationFactory, SelectsByNameAndListsValidNames)
{
    MagnetisationSettings settings;
    settings.langevin = {22.6, 0.5, 1400.0};
    settings.tabulated.points = {{0.0, 0.0}, {0.1, 10.0}};
    const auto langevin = makeMagnetisationLaw("langevin", settings);
    EXPECT_STREQ(langevin->typeName(), "langevin");
    EXPECT_EQ(langevin->massMagnetisation(0.03), Langevin(settings.langevin).massMagnetisation(0.03));
    const auto tabulated = makeMagnetisationLaw("tabulated", settings);
    EXPECT_STREQ(tabulated->typeName(), "tabulated");
    EXPECT_EQ(tabulated->massMagnetisation(0.05), 5.0);
    const auto names = magnetisationLawNames();
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names[0], "langevin");
    EXPECT_EQ(names[1], "tabulated");
    expectInvalid([&] { makeMagnetisationLaw("froehlich", settings); }, "valid names: langevin, tabulated");
    // The selected law's own checks apply.
    settings.tabulated.points.clear();
    expectInvalid([&] { makeMagnetisationLaw("tabulated", settings); }, "at least two");
}
