// Induced dipoles (doc/models/inducedDipoles.md): two beads head to tail
// and side by side against the closed form (I5)-(I6) of the 2x2 system; a
// chain against the direct solve of the finite chain and, long, against
// the lattice sum (I8); the cut-off's error on a chain; the saturation
// limit against the fixed moments; the fixed point's convergence (I9);
// a distributed scene against the serial one.
#include "magDEM/magnetisation/InducedDipoles.hpp"
#include "magDEM/magnetisation/Langevin.hpp"
#include "magDEM/magnetisation/Tabulated.hpp"
#include "magDEM/parallel/DomainDecomposition.hpp"
#include "magDEM/parallel/InProcessCommunicator.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>

using namespace magDEM;

namespace {

constexpr double rhoS = 1400.0;
constexpr double k = Dipole::muOver4Pi;
constexpr double zeta3 = 1.2020569031595942;

// M = B chi / (mu_0 rho_s): the linear law of volume susceptibility chi,
// far beyond any field of the tests.
Tabulated::Params linearCurve(double chi)
{
    const double bLast = 100.0;
    return {{{0.0, 0.0}, {bLast, bLast * chi / (constants::mu0 * rhoS)}}, false};
}

// alpha of m = alpha B for a bead of diameter d, fraction f.
double polarisability(double d, double chi, double f) { return f * sphereVolume(d) * chi / constants::mu0; }

Domain openBox(double size)
{
    Domain box;
    box.lo = Vec3::Constant(-size);
    box.hi = Vec3::Constant(size);
    box.periodicX = box.periodicY = false;
    return box;
}

struct Solved {
    std::vector<Vec3> moments;
    InducedSolveReport report;
};

// The solver alone on `p`, all pairs within cutoffFactor (a_i + a_j).
Solved solveAlone(const Particles& p, const MagnetisationLaw& law, double f, const Vec3& B0, double cutoffFactor,
                  InducedDipoleSettings settings = {})
{
    settings.moments = DipoleMoments::induced;
    double largestD = 0.0, extent = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        largestD = std::max(largestD, p.diameter[i]);
        extent = std::max(extent, p.position[i].cwiseAbs().maxCoeff());
    }
    NeighbourList list(cutoffFactor * largestD, 0.1 * largestD);
    const Domain box = openBox(extent + 2 * list.listRadius());
    list.build(p, box);
    const InducedDipoleSolver solver(law, rhoS, f, B0, settings);
    Solved s;
    for (Index i = 0; i < p.size(); ++i) s.moments.push_back(solver.moment(p.diameter[i], B0));
    SerialCommunicator serial;
    s.report = solver.solve({p, box, list, p.size(), cutoffFactor}, s.moments, serial, [](std::vector<Vec3>&) {});
    return s;
}

Particles chain(Index n, double d, double spacing)
{
    Particles p;
    for (Index i = 0; i < n; ++i) p.add(Vec3(0.0, 0.0, (i - 0.5 * (n - 1)) * spacing), d, rhoS);
    return p;
}

// (I7): the finite chain along the field, every pair, by a dense solve.
Eigen::VectorXd chainExact(Index n, double alpha, double spacing, double B0)
{
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
    for (Index i = 0; i < n; ++i)
        for (Index j = 0; j < n; ++j)
            if (i != j) A(i, j) = -alpha * 2.0 * k / std::pow(std::abs(i - j) * spacing, 3);
    return A.partialPivLu().solve(Eigen::VectorXd::Constant(n, alpha * B0));
}

double chainEnergy(const std::vector<Vec3>& m, double spacing, Index reach)
{
    double u = 0.0;
    for (std::size_t i = 0; i < m.size(); ++i)
        for (std::size_t j = i + 1; j < m.size() && j - i <= std::size_t(reach); ++j)
            u += Dipole{}.energyBetween(Vec3(0, 0, (double(j) - double(i)) * spacing), m[i], m[j]);
    return u;
}

const double d1 = 2e-6, d2 = 3e-6, chi = 3.0, f = 1.0, B0 = 0.05;

} // namespace

// (I5)-(I6). Coupling k alpha_2 / r^3 = 0.34 (chi = 3, f = 1): the moments
// differ from alpha B_0 by tens of per cent. Solved to 1e-13: asserted 1e-11.
TEST(InducedDipoles, TwoBeadsHeadToTailAndSideBySideEqualTheClosedForm)
{
    const Tabulated law(linearCurve(chi));
    const double r = 2.6e-6, a1 = polarisability(d1, chi, f), a2 = polarisability(d2, chi, f);
    const double c1 = k * a1 / (r * r * r), c2 = k * a2 / (r * r * r);
    InducedDipoleSettings tight;
    tight.tolerance = 1e-13;
    for (const bool headToTail : {true, false}) {
        Particles p;
        p.add(Vec3::Zero(), d1, rhoS);
        p.add(headToTail ? Vec3(0, 0, r) : Vec3(r, 0, 0), d2, rhoS);
        const Solved s = solveAlone(p, law, f, B0 * Vec3::UnitZ(), 10.0, tight);
        const double m1 = headToTail ? a1 * B0 * (1 + 2 * c2) / (1 - 4 * c1 * c2) // (I5)
                                     : a1 * B0 * (1 - c2) / (1 - c1 * c2);         // (I6)
        const double m2 = headToTail ? a2 * B0 * (1 + 2 * c1) / (1 - 4 * c1 * c2)
                                     : a2 * B0 * (1 - c1) / (1 - c1 * c2);
        EXPECT_NEAR(s.moments[0].z(), m1, 1e-11 * m1) << (headToTail ? "head to tail" : "side by side");
        EXPECT_NEAR(s.moments[1].z(), m2, 1e-11 * m2);
        EXPECT_NEAR(s.moments[0].x(), 0.0, 1e-11 * m1);
        EXPECT_GT(std::abs(m1 / (a1 * B0) - 1.0), 0.1); // the mutual induction matters here
    }
}

// The pair law with vector moments in a scene: the force of two induced
// dipoles head to tail, 6 k m^2 / r^4 e_z on the lower bead (S6): upwards, attractive.
TEST(InducedDipoles, SceneForceOfTwoBeadsHeadToTailUsesTheInducedMoments)
{
    SceneSettings s;
    s.domain = openBox(2e-5);
    s.models = ModelSelection{false, false, false, false};
    s.integration.timeStep = 1e-6;
    s.pairLaw<VanDerWaals>().on = s.pairLaw<DoubleLayer>().on = false;
    s.magnetisationLaw = "tabulated";
    s.magnetisation.tabulated = linearCurve(chi);
    s.dipoleMagnetisationFraction = f;
    s.field.fluxDensity = B0;
    s.inducedDipoles.moments = DipoleMoments::induced;
    s.inducedDipoles.tolerance = 1e-13;
    const double r = 2.4e-6, a = polarisability(d1, chi, f), c = k * a / (r * r * r);
    Particles p;
    p.add(Vec3::Zero(), d1, rhoS);
    p.add(Vec3(0, 0, r), d1, rhoS);
    const Simulation sim(s, p);
    const double m = a * B0 / (1 - 2 * c); // (I5), equal beads
    const Index lower = sim.particles().position[0].z() < sim.particles().position[1].z() ? 0 : 1;
    const double expected = 6 * k * m * m / std::pow(r, 4);
    EXPECT_NEAR(sim.particles().force[lower].z(), expected, 1e-10 * std::abs(expected));
    EXPECT_NEAR(sim.lastInducedSolve().residual, 0.0, 1e-13);
}

// (I7) every pair in reach: the solver equals the dense solve of the
// finite chain; (I8) a long chain's middle bead tends to the lattice sum,
// below it by at most the missing tail 4 c sum_{n>K} n^-3 < 2c/K^2 over 1 - 4 c zeta(3).
TEST(InducedDipoles, ChainEqualsTheFiniteDirectSumAndTendsToTheLatticeSum)
{
    const Tabulated law(linearCurve(chi));
    const double spacing = d1, alpha = polarisability(d1, chi, f), c = k * alpha / std::pow(spacing, 3);
    InducedDipoleSettings tight;
    tight.tolerance = 1e-13;
    tight.maxIterations = 400;
    {
        const Index n = 12;
        const Solved s = solveAlone(chain(n, d1, spacing), law, f, B0 * Vec3::UnitZ(), 2.0 * n, tight);
        const Eigen::VectorXd exact = chainExact(n, alpha, spacing, B0);
        for (Index i = 0; i < n; ++i) EXPECT_NEAR(s.moments[i].z(), exact[i], 1e-11 * exact[i]) << i;
    }
    const Index n = 201, K = n / 2;
    const Solved s = solveAlone(chain(n, d1, spacing), law, f, B0 * Vec3::UnitZ(), 2.0 * n, tight);
    const double lattice = alpha * B0 / (1 - 4 * c * zeta3); // (I8)
    const double middle = s.moments[K].z();
    const double bound = 2 * c / (K * K) / (1 - 4 * c * zeta3);
    std::cout << "chain of " << n << ": middle bead " << middle / lattice - 1 << " from the lattice sum (bound "
              << -bound << "), " << s.report.iterations << " iterations\n";
    EXPECT_LT(middle, lattice);
    EXPECT_GT(middle, lattice * (1 - 1.5 * bound)); // (neighbours nearer an end miss a little more)
}

// The cut-off against every pair, on the middle bead's moment and the
// chain's energy, for the tests' coupling and the reference scene's
// initial one (chi_0 = 1, f = 0.39). A touching chain's third neighbour
// sits at the default cut-off 3 d itself, so the cut-offs 2.5 d (the
// neighbours 1 and 2) and 3.5 d (1 to 3): the errors equal those of the
// truncated lattice sums (I10), within the finite chain's tail bound
// (moment) and its two ends (energy, 1/N: asserted 5 %).
TEST(InducedDipoles, CutOffErrorOnAChainAgainstTheDirectSum)
{
    const Index n = 201, K = n / 2;
    InducedDipoleSettings tight;
    tight.tolerance = 1e-13;
    tight.maxIterations = 400;
    for (const auto& [chiBead, fraction] : {std::pair{chi, f}, std::pair{1.0, 0.39}}) {
        const Tabulated law(linearCurve(chiBead));
        const double alpha = polarisability(d1, chiBead, fraction), c = k * alpha / std::pow(d1, 3);
        const Solved all = solveAlone(chain(n, d1, d1), law, fraction, B0 * Vec3::UnitZ(), 2.0 * n, tight);
        for (const auto& [cutoff, reach] : {std::pair{2.5, Index(2)}, std::pair{3.5, Index(3)}}) {
            const Solved cut = solveAlone(chain(n, d1, d1), law, fraction, B0 * Vec3::UnitZ(), cutoff, tight);
            const double momentError = cut.moments[K].z() / all.moments[K].z() - 1;
            const double energyError =
                chainEnergy(cut.moments, d1, reach) / chainEnergy(all.moments, d1, n) - 1;
            double truncated = 0.0; // sum_{n <= reach} n^-3
            for (Index m = 1; m <= reach; ++m) truncated += 1.0 / std::pow(m, 3);
            const double momentRatio = (1 - 4 * c * zeta3) / (1 - 4 * c * truncated); // (I10)
            const double energyRatio = momentRatio * momentRatio * truncated / zeta3;  // (I11)
            std::cout << "c = " << c << ", cut-off " << cutoff << " d: middle moment " << momentError
                      << " (I10: " << momentRatio - 1 << "), chain energy " << energyError << " (I11: "
                      << energyRatio - 1 << "), fixed moments " << truncated / zeta3 - 1 << "\n";
            const double tail = 1.5 * 2 * c / (K * K) / (1 - 4 * c * zeta3);
            EXPECT_NEAR(momentError, momentRatio - 1, tail);
            EXPECT_NEAR(energyError, energyRatio - 1, 0.05 * std::abs(energyRatio - 1));
        }
    }
}

// Saturated (tabulated, constant above 0.01 T; every local field is
// larger), the induced moments along a chain are those of the fixed
// model, M_eff = f M_S: the forces are equal to round-off.
TEST(InducedDipoles, SaturatedChainEqualsTheFixedMoments)
{
    SceneSettings s;
    s.domain = openBox(2e-5);
    s.models = ModelSelection{false, false, false, false};
    s.integration.timeStep = 1e-6;
    s.pairLaw<VanDerWaals>().on = s.pairLaw<DoubleLayer>().on = false;
    s.magnetisationLaw = "tabulated";
    s.magnetisation.tabulated = {{{0.0, 0.0}, {0.01, 22.6}}, true};
    s.field.fluxDensity = 0.5;
    Particles p = chain(6, d1, 1.1 * d1);
    p.position[3].x() += 0.3 * d1; // off the axis: forces with a transverse part
    const Simulation fixed(s, p);
    s.inducedDipoles.moments = DipoleMoments::induced;
    const Simulation induced(s, p);
    double largest = 0.0;
    for (const Vec3& force : fixed.particles().force) largest = std::max(largest, force.norm());
    // (one bead off the axis turns its neighbours' fields by ~ B_dip / B_0 ~ 1e-3)
    for (Index i = 0; i < p.size(); ++i)
        EXPECT_LT((induced.particles().force[i] - fixed.particles().force[i]).norm(), 1e-2 * largest) << i;
    s.inducedDipoles.moments = DipoleMoments::fixed;
    const Simulation fixedAxis(s, chain(6, d1, 1.1 * d1));
    s.inducedDipoles.moments = DipoleMoments::induced;
    const Simulation inducedAxis(s, chain(6, d1, 1.1 * d1));
    for (Index i = 0; i < 6; ++i)
        EXPECT_LT((inducedAxis.particles().force[i] - fixedAxis.particles().force[i]).norm(), 1e-12 * largest) << i;
}

// (I9): the residual contracts at most by the spectral radius 4 c zeta(3)
// of the linear chain per iteration; too few iterations stop with the entry
// named; bad settings name theirs.
TEST(InducedDipoles, FixedPointConvergesAtTheChainRateAndReportsFailure)
{
    const Tabulated law(linearCurve(chi));
    const double alpha = polarisability(d1, chi, f), c = k * alpha / std::pow(d1, 3);
    InducedDipoleSettings settings;
    settings.tolerance = 1e-10;
    const Solved s = solveAlone(chain(40, d1, d1), law, f, B0 * Vec3::UnitZ(), 100.0, settings);
    const double rate = 4 * c * zeta3;
    const int bound = static_cast<int>(std::ceil(std::log(settings.tolerance) / std::log(rate))) + 2;
    std::cout << "chain of 40, rate " << rate << ": " << s.report.iterations << " iterations (bound " << bound
              << "), residual " << s.report.residual << "\n";
    EXPECT_LE(s.report.residual, settings.tolerance);
    EXPECT_LE(s.report.iterations, bound);
    EXPECT_GE(s.report.iterations, 5);

    settings.maxIterations = 3;
    try {
        solveAlone(chain(40, d1, d1), law, f, B0 * Vec3::UnitZ(), 100.0, settings);
        ADD_FAILURE() << "no error after 3 iterations";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("magnetisation/maxIterations = 3"), std::string::npos) << e.what();
    }
    settings.maxIterations = 0;
    EXPECT_THROW(checkInducedDipoleSettings(settings), std::invalid_argument);
    settings.maxIterations = 10;
    settings.tolerance = 0.0;
    try {
        checkInducedDipoleSettings(settings);
        ADD_FAILURE() << "tolerance 0 accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("magnetisation/tolerance"), std::string::npos) << e.what();
    }
}

// Distributed over 2 and 3 processors: the owned beads' induced moments
// and forces equal the serial scene's (ghost moments from their owners),
// at the start and after 45 steps of a drift along x (beads migrate and
// carry their moments; the slow cadence every 10 steps solves again).
// Different summation orders: asserted 1e-12 at the start, 1e-9 after the steps.
TEST(InducedDipoles, DistributedSceneEqualsTheSerialOne)
{
    SceneSettings s;
    const double d = 2e-6;
    s.domain.hi = Vec3(24 * d, 8 * d, 10 * d);
    s.models = ModelSelection{false, true, false, true};
    s.pairLaw<VanDerWaals>().on = s.pairLaw<DoubleLayer>().on = false;
    s.field.fluxDensity = 0.05;
    s.contact.forceScale = 1e-8;
    s.integration.slowInterval = 10;
    s.inducedDipoles.moments = DipoleMoments::induced;
    s.inducedDipoles.tolerance = 1e-12;
    InsertionSettings in;
    in.count = 200;
    in.diameter = d;
    in.zMax = 9 * d;
    in.solidDensity = s.solidDensity;
    const Particles all = insertRandom(s.domain, in);
    const Vec3 drift(0.5, 0.0, 0.0); // m/s: 0.5 um per step of 1e-6 s
    for (const int steps : {0, 45}) {
        Simulation serial(s, all);
        serial.setLiquidVelocity(drift);
        for (int k = 0; k < steps; ++k) serial.step();
        std::map<ParticleId, std::pair<Vec3, Vec3>> reference; // moment, force
        double largestMoment = 0.0, largestForce = 0.0;
        for (Index i = 0; i < serial.particles().size(); ++i) {
            reference[serial.particles().id[i]] = {serial.momentVectors()[i], serial.particles().force[i]};
            largestMoment = std::max(largestMoment, serial.momentVectors()[i].norm());
            largestForce = std::max(largestForce, serial.particles().force[i].norm());
        }
        const double tolerance = steps == 0 ? 1e-12 : 1e-9;
        for (const int processors : {2, 3}) {
            std::mutex mutex;
            double worstMoment = 0.0, worstForce = 0.0;
            int iterations = 0;
            long migrations = 0;
            const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
            InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
                Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
                sim.setLiquidVelocity(drift);
                for (int k = 0; k < steps; ++k) sim.step();
                const std::lock_guard<std::mutex> lock(mutex);
                iterations = sim.lastInducedSolve().iterations;
                migrations += sim.migrations();
                const Particles& p = sim.particles();
                for (Index i = 0; i < p.size(); ++i) { // ghosts too: their owners' moments
                    const auto& [m, force] = reference.at(p.id[i]);
                    worstMoment = std::max(worstMoment, (sim.momentVectors()[i] - m).norm());
                    if (i < sim.ownedCount()) worstForce = std::max(worstForce, (p.force[i] - force).norm());
                }
            });
            EXPECT_EQ(iterations, serial.lastInducedSolve().iterations) << processors;
            EXPECT_LT(worstMoment, tolerance * largestMoment) << processors << " processors, " << steps << " steps";
            EXPECT_LT(worstForce, tolerance * largestForce) << processors << " processors, " << steps << " steps";
            if (steps > 0) EXPECT_GT(migrations, 0) << processors;
        }
    }
}
