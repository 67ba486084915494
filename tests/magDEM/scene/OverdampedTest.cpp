// The overdamped implicit integrator (doc/theory/integrators.md, O1-O6):
// trajectories of free and attracting beads against closed forms, rest
// states of the contact law at the large step, Coulomb sticking and
// sliding, and a small cake against the inertial exponentialVerlet.
#include "magDEM/forces/VanDerWaals.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace magDEM;

namespace {

constexpr double d = 5e-6;
constexpr double a = 0.5 * d;

double stokesCoefficient(const SceneSettings& s) { return 3.0 * constants::pi * s.viscosity * d; }
double netWeight(const SceneSettings& s)
{
    return (s.solidDensity - s.liquidDensity) * 9.81 * sphereVolume(d);
}

// Beads in a periodic column, gravity-buoyancy, drag and contact with the
// filter medium; the contact scale F_max given.
SceneSettings column(double forceScale)
{
    SceneSettings s;
    s.domain.lo = Vec3(0.0, 0.0, 0.0);
    s.domain.hi = Vec3(4e-5, 4e-5, 2e-4);
    s.models = ModelSelection{};
    s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.walls.filterMedium = true;
    s.walls.liquidSurface = false;
    s.contact.forceScale = forceScale;
    s.integration.integrator = overdampedImplicit;
    return s;
}

// Elastic normal force of a contact with overlap lambda: k_n lambda^1.5,
// k_n = F_max/delta*^1.5 for two equal beads and for a bead on the medium
// (forceScale mode), so the overlap under a load W is delta* (W/F_max)^(2/3).
double restOverlap(const SceneSettings& s, double load)
{
    return s.contact.allowedOverlapFraction * d * std::pow(load / s.contact.forceScale, 2.0 / 3.0);
}

double overlapWithMedium(const Simulation& sim, Index i) { return a - sim.particles().position[i].z(); }

} // namespace

TEST(Overdamped, SedimentationOntoTheMediumFollowsTheClosedForm)
{
    // Without inertia a free bead sinks at W/beta: z(t) = z0 - W t/beta
    // (1e-9 relative; the implicit step of a free bead is exact), then rests
    // on the medium at the overlap of its weight, delta* for F_max = W
    // (1e-6 relative), reached in steps far longer than the mobility rule's.
    SceneSettings s = column(0.0);
    s.contact.forceScale = netWeight(s);
    const double z0 = 1e-4, speed = netWeight(s) / stokesCoefficient(s);
    Particles p;
    p.add(Vec3(2e-5, 2e-5, z0), d, s.solidDensity);
    Simulation sim(s, p);
    const double t1 = 0.5 * (z0 - a - 1e-6) / speed; // halfway, still free
    sim.advance(t1);
    EXPECT_NEAR(sim.particles().position[0].z(), z0 - speed * t1, 1e-9 * z0);
    sim.advance(2.0 * (z0 - a) / speed);
    const double delta = s.contact.allowedOverlapFraction * d;
    EXPECT_NEAR(overlapWithMedium(sim, 0), delta, 1e-6 * delta);
    EXPECT_LT(sim.stepCount(), 2000);
}

namespace {
// Two beads attracting by van der Waals alone, started at the gap h0 and
// advanced for `duration` at the given gap step (O5); their gap then.
double gapAfter(double h0, double duration, double gapStepFraction)
{
    SceneSettings s = column(2e-9);
    s.models.gravity = false;
    s.pairLaw<VanDerWaals>().on = true;
    s.models.contact = false;
    s.walls.filterMedium = false;
    s.integration.gapStepFraction = gapStepFraction;
    Particles p;
    p.add(Vec3(2e-5 - a - 0.5 * h0, 2e-5, 1e-4), d, s.solidDensity);
    p.add(Vec3(2e-5 + a + 0.5 * h0, 2e-5, 1e-4), d, s.solidDensity);
    Simulation sim(s, p);
    sim.advance(duration);
    return (sim.particles().position[1] - sim.particles().position[0]).norm() - d;
}
} // namespace

TEST(Overdamped, TwoBeadsApproachUnderVanDerWaalsAsTheQuadrature)
{
    // The gap h of two beads attracting by van der Waals obeys
    // dh/dt = 2 F(h)/beta, so the time from h0 to h1 is the quadrature
    // t = int_h1^h0 beta/(2 |F|) dh (Simpson, 4000 panels, of the exact
    // sphere-sphere force). The explicit van der Waals part is first order
    // in the gap step: from h0 = 50 nm, the gap at t is h1 = 10 nm within
    // 0.2 % at 1e-5 allowed overlaps per step, and the error at 1e-4 is
    // 10 times that (order 1: ratio 8 to 12).
    const double h0 = 50e-9, h1 = 10e-9;
    const VanDerWaals vdw;
    const double beta = 3.0 * constants::pi * 1e-3 * d;
    const auto rate = [&](double h) { return beta / (2.0 * std::abs(vdw.radialForce(2.0 * a + h, a, a))); };
    const int panels = 4000;
    const double dh = (h0 - h1) / panels;
    double t = rate(h1) + rate(h0);
    for (int k = 1; k < panels; ++k) t += (k % 2 ? 4.0 : 2.0) * rate(h1 + k * dh);
    t *= dh / 3.0;
    const double fine = gapAfter(h0, t, 1e-5) - h1, coarse = gapAfter(h0, t, 1e-4) - h1;
    EXPECT_LT(std::abs(fine), 2e-3 * h1);
    EXPECT_NEAR(coarse / fine, 10.0, 2.0);
}

TEST(Overdamped, BeadUnderALoadRestsAtTheContactLawsOverlap)
{
    // A bead pressed onto the medium by a liquid flowing down at u: load
    // W + beta |u|, overlap delta* (load/F_max)^(2/3) to 1e-6.
    SceneSettings s = column(2e-9);
    Particles p;
    p.add(Vec3(2e-5, 2e-5, a), d, s.solidDensity);
    Simulation sim(s, p);
    const double u = 1e-3;
    sim.setLiquidVelocity(Vec3(0.0, 0.0, -u));
    sim.advance(0.1);
    const double expected = restOverlap(s, netWeight(s) + stokesCoefficient(s) * u);
    EXPECT_NEAR(overlapWithMedium(sim, 0), expected, 1e-6 * expected);
}

TEST(Overdamped, StackedBeadsHaveTheOverlapsOfTheAnalyticSeries)
{
    // A column of five beads on the medium, each pressed by the flow: the
    // k-th contact from the top carries k loads W + beta |u|, so its overlap
    // is delta* (k load/F_max)^(2/3) (1e-6 relative), the medium's included.
    SceneSettings s = column(2e-9);
    const int n = 5;
    Particles p;
    for (int k = 0; k < n; ++k) p.add(Vec3(2e-5, 2e-5, a + k * d), d, s.solidDensity);
    Simulation sim(s, p);
    const double u = 1e-3;
    sim.setLiquidVelocity(Vec3(0.0, 0.0, -u));
    sim.advance(0.1);
    const double load = netWeight(s) + stokesCoefficient(s) * u;
    std::vector<double> z(n);
    for (Index i = 0; i < n; ++i) z[sim.particles().id[i]] = sim.particles().position[i].z();
    for (int k = 1; k <= n; ++k) { // the contact below bead n - k carries k loads
        const int below = n - k - 1;
        const double overlap = below < 0 ? a - z[0] : d - (z[n - k] - z[below]);
        const double expected = restOverlap(s, k * load);
        EXPECT_NEAR(overlap, expected, 1e-6 * expected) << "contact " << k << " from the top";
    }
}

TEST(Overdamped, AdhesiveContactAtRestStaysAtRestAtTheLargeStep)
{
    // Two beads held in contact by van der Waals alone (no gravity): they
    // rest where k_n lambda^1.5 = |F_vdW(a_0)|, delta* for F_max = |F_vdW(a_0)|.
    // Started there, one second in steps of up to 0.05 s moves neither by
    // more than 1e-9 delta*: no drift, no oscillation.
    SceneSettings s = column(0.0);
    s.models.gravity = false;
    s.pairLaw<VanDerWaals>().on = true;
    s.walls.filterMedium = false;
    const VanDerWaals vdw(s.pairLaw<VanDerWaals>().params);
    s.contact.forceScale = std::abs(vdw.radialForce(d, a, a));
    const double delta = s.contact.allowedOverlapFraction * d;
    Particles p;
    p.add(Vec3(2e-5 - a + 0.5 * delta, 2e-5, 1e-4), d, s.solidDensity);
    p.add(Vec3(2e-5 + a - 0.5 * delta, 2e-5, 1e-4), d, s.solidDensity);
    const Vec3 x0 = p.position[0], x1 = p.position[1];
    Simulation sim(s, p);
    sim.advance(1.0);
    const auto& q = sim.particles();
    const Index first = q.id[0] == 0 ? 0 : 1;
    EXPECT_LT((q.position[first] - x0).norm(), 1e-9 * delta);
    EXPECT_LT((q.position[1 - first] - x1).norm(), 1e-9 * delta);
    EXPECT_LT(sim.stepCount(), 100);
}

namespace {
// A bead on the medium with Coulomb friction (filterMediumSliding) under
// gravity tilted by theta from the normal; its tangential displacement
// after `duration`.
struct Tilted {
    double displacement, speed, weight, beta;
};
Tilted onTiltedMedium(double tanTheta, double duration)
{
    SceneSettings s = column(2e-9);
    s.walls.filterMediumSliding = true;
    const double theta = std::atan(tanTheta);
    s.gravity = 9.81 * Vec3(std::sin(theta), 0.0, -std::cos(theta));
    Particles p;
    p.add(Vec3(2e-5, 2e-5, a - restOverlap(s, netWeight(s) * std::cos(theta))), d, s.solidDensity);
    const double x0 = p.position[0].x();
    Simulation sim(s, p);
    sim.advance(duration);
    const auto& q = sim.particles();
    return {q.position[0].x() - x0 + (q.position[0].x() < x0 - 1e-5 ? 4e-5 : 0.0),
            q.velocity[0].x(), netWeight(s), stokesCoefficient(s)};
}
} // namespace

TEST(Overdamped, BeadOnATiltedMediumSticksBelowMuStaticAndSlidesAbove)
{
    // tan theta = mu_stat/2: the spring holds the tangential weight W sin
    // theta, the bead moves W sin theta/k_t,stat and stops (1e-6 relative).
    // tan theta = 2 mu_stat: it slides with beta v = W (sin theta - mu_dyn cos
    // theta) (1e-6 relative), at steps far above the mobility rule's.
    const double muStatic = 0.075, muDynamic = 0.025;
    const double stick = 0.5 * muStatic;
    const Tilted held = onTiltedMedium(stick, 1.0);
    const double theta = std::atan(stick);
    const SceneSettings s = column(2e-9);
    const double ktStatic = muStatic * 2e-9 / (s.contact.allowedOverlapFraction * d);
    const double springStretch = held.weight * std::sin(theta) / ktStatic;
    EXPECT_NEAR(held.displacement, springStretch, 1e-6 * springStretch);
    EXPECT_NEAR(held.speed, 0.0, 1e-9 * held.weight / held.beta);

    const double slide = 2.0 * muStatic;
    const Tilted sliding = onTiltedMedium(slide, 0.05);
    const double phi = std::atan(slide);
    const double speed = sliding.weight * (std::sin(phi) - muDynamic * std::cos(phi)) / sliding.beta;
    EXPECT_NEAR(sliding.speed, speed, 1e-6 * speed);
}

namespace {
// 50 beads at random in a 40 x 40 x 100 um column carried onto the medium
// by a liquid flowing down at 2 mm/s, with van der Waals and contact; the
// bed's top and porosity eps = 1 - N V/(A h) after 0.06 s.
struct Bed {
    double height, porosity;
};
Bed smallCake(const std::string& integrator, unsigned seed)
{
    SceneSettings s = column(2e-9);
    s.pairLaw<VanDerWaals>().on = true;
    s.integration.integrator = integrator;
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Particles p;
    while (p.size() < 50) {
        const Vec3 x(4e-5 * unit(random), 4e-5 * unit(random), a + 1e-4 * unit(random));
        bool free = true;
        for (Index i = 0; i < p.size() && free; ++i)
            free = s.domain.minimumImage(x - p.position[i]).norm() > 1.05 * d;
        if (free) p.add(x, d, s.solidDensity);
    }
    Simulation sim(s, p);
    sim.setLiquidVelocity(Vec3(0.0, 0.0, -2e-3));
    sim.advance(0.06);
    double top = 0.0;
    for (const Vec3& x : sim.particles().position) top = std::max(top, x.z() + a);
    return {top, 1.0 - 50 * sphereVolume(d) / (4e-5 * 4e-5 * top)};
}
} // namespace

TEST(Overdamped, SmallCakeMatchesExponentialVerlet)
{
    // The same 50 beads built into a cake by both integrators: the bed top
    // within a quarter diameter and the porosity within 0.01 (measured: 0.011
    // d and 4e-4 for seed 1, less for seed 2; doc/integratorTrade.md compares
    // ensembles of full cakes).
    for (unsigned seed : {1u, 2u}) {
        const Bed inertial = smallCake("exponentialVerlet", seed);
        const Bed overdamped = smallCake(overdampedImplicit, seed);
        EXPECT_NEAR(overdamped.height, inertial.height, 0.25 * d) << "seed " << seed;
        EXPECT_NEAR(overdamped.porosity, inertial.porosity, 0.01) << "seed " << seed;
    }
}

TEST(Overdamped, RefusesASceneWithoutDragOrSkin)
{
    SceneSettings s = column(2e-9);
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 1e-4), d, s.solidDensity);
    s.models.drag = false;
    EXPECT_THROW(Simulation(s, p), std::invalid_argument);
    s.models.drag = true;
    s.neighbours.skinDiameters = 0.0;
    EXPECT_THROW(Simulation(s, p), std::invalid_argument);
}
