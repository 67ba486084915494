// Integrators against analytic solutions of the linear drag equation
//   m dv/dt = F + beta (u - v),   tau_p = m / beta,
// and the ABM3 stability limit against a linear stability analysis of the
// PEC scheme (an independent computation of the same limit).
#include "magDEM/integrators/Integrator.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace magDEM;

namespace {

struct SettlingBead {
    double mass = 9.2e-14;     // kg, the reference bead
    double beta = 4.71e-8;     // 3 pi eta d, kg/s
    double force = -2.6e-13;   // gravity - buoyancy, N
    double tau() const { return mass / beta; }
    double terminal() const { return force / beta; }
    // analytic z(t), v(t) from rest at z = 0
    double velocity(double t) const { return terminal() * (1.0 - std::exp(-t / tau())); }
    double position(double t) const
    {
        return terminal() * (t - tau() * (1.0 - std::exp(-t / tau())));
    }
};

// Integrate the bead for `steps` steps of dt; returns (z, v).
std::pair<double, double> settle(const std::string& scheme, const SettlingBead& bead, double dt, long steps)
{
    Particles p;
    p.add(Vec3::Zero(), 1.0, 1.0);
    p.mass[0] = bead.mass;
    LinearDrag drag;
    drag.coefficient = {bead.beta};
    drag.liquidVelocity = {Vec3::Zero()};
    auto integrator = makeIntegrator(scheme);
    const Vec3 f(0.0, 0.0, bead.force);
    p.force[0] = f;
    for (long k = 0; k < steps; ++k) {
        integrator->beginStep(p, drag, dt);
        p.force[0] = f;
        integrator->endStep(p, drag, dt);
        if (!p.velocity[0].allFinite() || std::abs(p.velocity[0].z()) > 1e3 * std::abs(bead.terminal()))
            return {NAN, NAN};
    }
    return {p.position[0].z(), p.velocity[0].z()};
}

} // namespace

TEST(ExponentialVerlet, StokesSettlingStableAndExactTerminalVelocityForLargeSteps)
{
    const SettlingBead bead;
    for (double ratio : {0.5, 1.0, 2.0, 5.0}) {
        const double dt = ratio * bead.tau();
        const auto [z, v] = settle("exponentialVerlet", bead, dt, 200);
        ASSERT_TRUE(std::isfinite(v)) << "dt/tau_p = " << ratio;
        // constant force: the drag kick is exact, v relaxes to F/beta to round-off
        EXPECT_NEAR(v, bead.terminal(), 1e-12 * std::abs(bead.terminal())) << "dt/tau_p = " << ratio;
        // position error bounded by the transient: |dz| < |v_t| tau_p
        EXPECT_NEAR(z, bead.position(200 * dt), std::abs(bead.terminal()) * bead.tau()) << ratio;
    }
}

TEST(ExponentialVerlet, StokesSettlingPositionConvergesAtSecondOrder)
{
    const SettlingBead bead;
    const double T = 10.0 * bead.tau();
    double previousError = 0.0;
    for (int refine = 0; refine < 4; ++refine) {
        const long steps = 10L << refine;
        const double z = settle("exponentialVerlet", bead, T / steps, steps).first;
        const double error = std::abs(z - bead.position(T));
        if (refine > 0) {
            EXPECT_NEAR(std::log2(previousError / error), 2.0, 0.15) << steps;
        }
        previousError = error;
    }
}

TEST(AdamsBashforthMoulton3, StokesSettlingConvergesAtThirdOrder)
{
    const SettlingBead bead;
    const double T = 10.0 * bead.tau();
    double previousError = 0.0;
    for (int refine = 0; refine < 4; ++refine) {
        const long steps = 40L << refine;
        const auto [z, v] = settle("ABM3", bead, T / steps, steps);
        const double error = std::abs(v - bead.velocity(T)) + std::abs(z - bead.position(T)) / bead.tau();
        // the start-up steps are second order locally: global order 3 still holds
        if (refine > 0) {
            EXPECT_NEAR(std::log2(previousError / error), 3.0, 0.35) << steps;
        }
        previousError = error;
    }
}

namespace {
// Spectral radius of one ABM3 PEC step for v' = lambda v, z = lambda h.
// State (v_n, f_n, f_{n-1}, f_{n-2}), f the stored derivatives.
double abm3AmplificationRadius(double z)
{
    // v* = v + (23 f0 - 16 f1 + 5 f2)/12 (in units of h); f_new = (z/h) v*
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    const Eigen::RowVector4d vStar(1.0, 23.0 / 12.0, -16.0 / 12.0, 5.0 / 12.0); // times h for f terms
    // derivatives are stored as h*f so that the map depends on z only
    const Eigen::RowVector4d fNew = z * vStar;
    Eigen::RowVector4d vNew(1.0, 8.0 / 12.0, -1.0 / 12.0, 0.0);
    vNew += (5.0 / 12.0) * fNew;
    A.row(0) = vNew;
    A.row(1) = fNew;
    A(2, 1) = 1.0;
    A(3, 2) = 1.0;
    return A.eigenvalues().cwiseAbs().maxCoeff();
}

double bisect(double stableRatio, double unstableRatio, const std::function<bool(double)>& stable)
{
    for (int k = 0; k < 50; ++k) {
        const double mid = 0.5 * (stableRatio + unstableRatio);
        (stable(mid) ? stableRatio : unstableRatio) = mid;
    }
    return 0.5 * (stableRatio + unstableRatio);
}
} // namespace

TEST(AdamsBashforthMoulton3, MeasuredStabilityLimitMatchesLinearAnalysis)
{
    const SettlingBead bead;
    const double analytic = bisect(0.1, 3.0, [](double r) { return abm3AmplificationRadius(-r) <= 1.0; });
    const double measured = bisect(0.1, 3.0, [&](double r) {
        const double v = settle("ABM3", bead, r * bead.tau(), 4000).second;
        return std::isfinite(v) && std::abs(v - bead.terminal()) < 1e-3 * std::abs(bead.terminal());
    });
    // documented in doc/theory/integrators.md: dt_max = 0.286 tau_p (explicit Euler: 2 tau_p)
    EXPECT_NEAR(measured, analytic, 0.02 * analytic);
    EXPECT_LT(measured, 2.0);
    RecordProperty("abm3StabilityLimitOverTauP", std::to_string(measured));
    std::printf("ABM3 stability limit: dt/tau_p = %.4f measured, %.4f linear analysis\n", measured, analytic);
}

TEST(Integrators, UnknownNameListsTheValidOnes)
{
    try {
        makeIntegrator("leapfrog");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("ABM3"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("exponentialVerlet"), std::string::npos);
    }
}
