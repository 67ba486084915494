// Whole-scene checks of the DEM engine: conservation laws, periodic
// invariance, collision physics against fine-step references, determinism.
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

using namespace magDEM;

namespace {

// The reference scene (doc/theory/physics.md section 6) in a small periodic box.
SceneSettings referenceScene(double B)
{
    SceneSettings s;
    s.domain.lo = Vec3(0.0, 0.0, 0.0);
    s.domain.hi = Vec3(4e-5, 4e-5, 6e-5);
    s.field.fluxDensity = B;
    s.field.gradient = 38.2 * B;
    s.integration.timeStep = 1e-7;
    return s;
}

// Only pair forces, no walls, no one-body forces: a closed periodic box.
SceneSettings pairForcesOnly(double B)
{
    SceneSettings s = referenceScene(B);
    s.models.gravity = s.models.drag = s.models.magneticGradient = false;
    s.walls.filterMedium = s.walls.liquidSurface = false;
    return s;
}

Vec3 totalMomentum(const Particles& p)
{
    Vec3 sum = Vec3::Zero();
    for (Index i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i];
    return sum;
}

Particles randomSuspension(const Domain& box, double fraction, std::uint64_t seed)
{
    InsertionSettings insert;
    insert.solidFraction = fraction;
    insert.seed = seed;
    insert.diameterSpread = 0.1; // polydisperse
    return insertRandom(box, insert);
}

} // namespace

TEST(Simulation, MomentumConservedToRoundOffWithPairForcesOnly)
{
    // vdW, double layer, dipoles and contacts all act; the box is periodic in
    // x,y and the particles stay away from z-faces for the short run.
    const SceneSettings s = pairForcesOnly(0.1);
    Particles p = randomSuspension(s.domain, 0.2, 7);
    Simulation sim(s, p);
    // momentum scale: the momentum one particle gains from F_max over the run
    const double scale = s.contact.forceScale * 200 * s.integration.timeStep;
    for (int k = 0; k < 200; ++k) sim.step();
    const Vec3 P = totalMomentum(sim.particles());
    // round-off: N pair additions of magnitude ~scale at double precision
    EXPECT_LT(P.norm(), 1e-12 * scale * sim.particles().size()) << P.transpose();
    double moving = 0.0;
    for (const auto& v : sim.particles().velocity) moving = std::max(moving, v.norm());
    EXPECT_GT(moving, 0.0); // the forces did act
}

TEST(Simulation, PairAcrossPeriodicFaceFeelsTheSameForceAsInside)
{
    SceneSettings s = pairForcesOnly(0.05);
    const double d = 5e-6;
    const Vec3 separation(0.6 * d, 0.2 * d, 0.9 * d); // in contact range and dipole-tilted
    auto forceOnFirst = [&](const Vec3& x0) {
        Particles p;
        p.add(x0, d, s.solidDensity);
        p.add(s.domain.wrap(x0 + separation), d, s.solidDensity);
        Simulation sim(s, p);
        // index may change by sorting: find id 0
        const auto& q = sim.particles();
        for (Index i = 0; i < q.size(); ++i)
            if (q.id[i] == 0) return Vec3(q.force[i]);
        return Vec3(Vec3::Zero());
    };
    const Vec3 inside = forceOnFirst(Vec3(2e-5, 2e-5, 3e-5));
    const Vec3 acrossX = forceOnFirst(Vec3(4e-5 - 0.3 * d, 2e-5, 3e-5));
    const Vec3 acrossXY = forceOnFirst(Vec3(4e-5 - 0.3 * d, 4e-5 - 0.1 * d, 3e-5));
    ASSERT_GT(inside.norm(), 0.0);
    EXPECT_LT((acrossX - inside).norm(), 1e-9 * inside.norm());
    EXPECT_LT((acrossXY - inside).norm(), 1e-9 * inside.norm());
}

namespace {

// Head-on collision of two beads in vacuum (contact only): restitution.
double restitution(const std::string& integrator, double impactSpeed, double dampingCoefficient,
                   double dtOverContactTime)
{
    SceneSettings s = pairForcesOnly(0.0);
    s.switchOffPairLaws();
    s.contact.dampingCoefficient = dampingCoefficient;
    s.contact.muStatic = s.contact.muDynamic = 0.0;
    s.integration.integrator = integrator;
    const double d = 5e-6;
    const double m = s.solidDensity * sphereVolume(d);
    // Hertz contact time scale: (m_eff^2 / (k_n^2 v))^(1/5)
    const double kn = s.contact.forceScale / std::pow(s.contact.allowedOverlapFraction * d, 1.5);
    const double tContact = 3.2 * std::pow(0.25 * m * m / (kn * kn * impactSpeed), 0.2);
    s.integration.timeStep = dtOverContactTime * tContact;
    Particles p;
    const double gap = 0.01 * d;
    p.add(Vec3(2e-5 - 0.5 * (d + gap), 2e-5, 3e-5), d, s.solidDensity, Vec3(0.5 * impactSpeed, 0, 0));
    p.add(Vec3(2e-5 + 0.5 * (d + gap), 2e-5, 3e-5), d, s.solidDensity, Vec3(-0.5 * impactSpeed, 0, 0));
    Simulation sim(s, p);
    const double duration = 3.0 * tContact + gap / impactSpeed;
    sim.advance(duration);
    const auto& q = sim.particles();
    const double vRel = (q.velocity[0] - q.velocity[1]).dot(
        s.domain.minimumImage(q.position[0] - q.position[1]).normalized());
    return vRel / impactSpeed;
}

} // namespace

TEST(Simulation, RestitutionIndependentOfImpactSpeedAndMatchesFineStepReference)
{
    // (S9) damping scales with overlap^(1/4): e depends on c_n only.
    const double reference = restitution("exponentialVerlet", 1e-3, 0.3, 1e-4);
    EXPECT_GT(reference, 0.3);
    EXPECT_LT(reference, 0.9);
    for (double v : {1e-4, 1e-3, 1e-2}) {
        for (const char* scheme : {"exponentialVerlet", "ABM3"}) {
            // the time step resolves the contact in ~50 steps
            EXPECT_NEAR(restitution(scheme, v, 0.3, 0.02), reference, 0.01) << scheme << " v = " << v;
        }
    }
}

TEST(Simulation, ElasticCollisionRestoresImpactSpeed)
{
    for (const char* scheme : {"exponentialVerlet", "ABM3"})
        EXPECT_NEAR(restitution(scheme, 1e-3, 0.0, 0.01), 1.0, 1e-4) << scheme;
}

namespace {
// A bead pressed on the filter medium by a strong body force oscillates in
// Hertz contact without leaving it (smooth force); no damping, no drag.
// Returns the largest deviation of the total energy over two periods.
double wallOscillationEnergyError(const std::string& scheme, double stepsPerPeriod)
{
    SceneSettings s;
    s.domain.hi = Vec3(4e-5, 4e-5, 4e-5);
    s.models = ModelSelection{};
    s.models.drag = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.walls.liquidSurface = false;
    s.contact.dampingCoefficient = 0.0;
    s.gravity = Vec3(0.0, 0.0, -1e5); // body force ~ F_max / 20
    s.liquidDensity = 0.0;
    const double d = 5e-6;
    const double m = s.solidDensity * sphereVolume(d);
    const Contact law(s.contact);
    const double kn = law.wallNormalStiffness(0.5 * d);
    const double weight = m * 1e5;
    const double overlapEq = std::pow(weight / kn, 2.0 / 3.0);
    const double omega = std::sqrt(1.5 * kn * std::sqrt(overlapEq) / m);
    const double period = 2.0 * constants::pi / omega;
    s.integration.integrator = scheme;
    s.integration.timeStep = period / stepsPerPeriod;
    Particles p;
    // start at equilibrium with a velocity giving a 30 % amplitude
    p.add(Vec3(2e-5, 2e-5, 0.5 * d - overlapEq), d, s.solidDensity, Vec3(0, 0, 0.3 * overlapEq * omega));
    Simulation sim(s, p);
    auto energy = [&] {
        const auto& q = sim.particles();
        const double overlap = std::max(0.0, 0.5 * d - q.position[0].z());
        return 0.5 * m * q.velocity[0].squaredNorm() + law.wallNormalEnergy(overlap, 0.5 * d)
               + weight * q.position[0].z();
    };
    const double e0 = energy();
    double worst = 0.0;
    for (long k = 0; k < 2 * static_cast<long>(stepsPerPeriod); ++k) {
        sim.step();
        worst = std::max(worst, std::abs(energy() - e0));
    }
    return worst / (0.5 * m * std::pow(0.3 * overlapEq * omega, 2)); // relative to the oscillation energy
}
} // namespace

TEST(Simulation, ElasticOscillationConservesEnergyConvergingAtIntegratorOrder)
{
    // energy error ~ dt^order: velocity Verlet 2, ABM3 3
    for (const auto& [scheme, order] : {std::pair<const char*, double>{"exponentialVerlet", 2.0},
                                        std::pair<const char*, double>{"ABM3", 3.0}}) {
        const double coarse = wallOscillationEnergyError(scheme, 100);
        const double fine = wallOscillationEnergyError(scheme, 200);
        EXPECT_NEAR(std::log2(coarse / fine), order, 0.3) << scheme;
        EXPECT_LT(fine, 1e-2) << scheme;
    }
}

TEST(Simulation, StokesSettlingReachesTerminalVelocity)
{
    SceneSettings s = referenceScene(0.0);
    s.models.magneticGradient = false;
    s.integration.timeStep = 2e-6; // about one tau_p
    const double d = 5e-6;
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 5e-5), d, s.solidDensity);
    Simulation sim(s, p);
    sim.advance(5e-5);
    const double terminal = -(s.solidDensity - s.liquidDensity) * 9.81 * sphereVolume(d)
                            / (3.0 * constants::pi * s.viscosity * d);
    EXPECT_NEAR(sim.particles().velocity[0].z(), terminal, 1e-9 * std::abs(terminal));
}

TEST(Simulation, SameInputsAndSeedGiveBitwiseIdenticalTrajectory)
{
    auto run = [] {
        const SceneSettings s = referenceScene(0.05);
        Simulation sim(s, randomSuspension(s.domain, 0.1, 42));
        for (int k = 0; k < 300; ++k) sim.step();
        return sim.particles();
    };
    const Particles a = run();
    const Particles b = run();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(a.id, b.id);
}

TEST(Simulation, UnstableStepStopsWithDiagnosis)
{
    // ABM3 with explicit drag beyond its stability limit (0.29 tau_p)
    SceneSettings s = referenceScene(0.0);
    s.models.magneticGradient = false;
    s.integration.integrator = "ABM3";
    s.integration.timeStep = 2e-6; // about one tau_p
    Particles p;
    p.add(Vec3(2e-5, 2e-5, 3e-5), 5e-6, s.solidDensity);
    Simulation sim(s, p);
    try {
        for (int k = 0; k < 5000; ++k) sim.step();
        FAIL() << "no instability reported";
    } catch (const InstabilityError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("particle id 0"), std::string::npos) << what;
        EXPECT_NE(what.find("at step"), std::string::npos) << what;
        EXPECT_NE(what.find("drag"), std::string::npos) << what;
    }
}

TEST(Insertion, ReachesTargetFractionWithoutOverlapAndIsReproducible)
{
    Domain box;
    box.hi = Vec3(4e-5, 4e-5, 3e-4);
    InsertionSettings in; // reference: c_v = 0.095, d = 5 um
    const Particles a = insertRandom(box, in);
    EXPECT_NEAR(a.size(), 0.095 * 4e-5 * 4e-5 * 3e-4 / sphereVolume(5e-6), 0.5);
    for (Index i = 0; i < a.size(); ++i)
        for (Index j = i + 1; j < a.size(); ++j)
            ASSERT_GE(box.minimumImage(a.position[i] - a.position[j]).norm(), 5e-6);
    const Particles b = insertRandom(box, in);
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(Insertion, ReadsPositionsFromFileAndNamesBadLines)
{
    const std::string path = testing::TempDir() + "/positions.dat";
    std::ofstream(path) << "# x y z d\n1e-5 2e-5 3e-5 5e-6\n\n2e-5 2e-5 3e-5 4e-6  # second\n";
    const Particles p = readPositions(path, 1400.0);
    ASSERT_EQ(p.size(), 2);
    EXPECT_DOUBLE_EQ(p.position[1].x(), 2e-5);
    EXPECT_DOUBLE_EQ(p.diameter[1], 4e-6);
    EXPECT_DOUBLE_EQ(p.mass[0], 1400.0 * sphereVolume(5e-6));
    std::ofstream(path) << "1e-5 2e-5 3e-5 5e-6\n1e-5 2e-5\n";
    try {
        readPositions(path, 1400.0);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("positions.dat:2"), std::string::npos) << e.what();
    }
}

TEST(Insertion, RefusesEveryMalformedRowNamingItsLine)
{
    // A row is four finite numbers with d > 0: NaN, inf or text in any
    // column, a fifth column, a missing one or d <= 0 stop at that line.
    const std::string path = testing::TempDir() + "/malformed.dat";
    for (const std::string row : {"nan 2e-5 3e-5 5e-6", "1e-5 inf 3e-5 5e-6", "x 2e-5 3e-5 5e-6",
                                  "1e-5 2e-5 3e-5 5e-6 1", "1e-5 2e-5 3e-5", "1e-5 2e-5 3e-5 0",
                                  "1e-5 2e-5 3e-5 -5e-6", "1e-5 2e-5 3e-5 5e-6x"}) {
        std::ofstream(path) << "# x y z d\n1e-5 2e-5 1e-5 5e-6\n" << row << "\n";
        try {
            readPositions(path, 1400.0);
            ADD_FAILURE() << "accepted '" << row << "'";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("malformed.dat:3: '" + row + "'"), std::string::npos)
                << e.what();
        }
    }
    std::vector<long> lines;
    std::ofstream(path) << "\n# header\n1e-5 2e-5 1e-5 5e-6  # a bead\n   \n2e-5 2e-5 1e-5 5e-6\n";
    EXPECT_EQ(readPositions(path, 1400.0, &lines).size(), 2);
    EXPECT_EQ(lines, (std::vector<long>{3, 5}));
}

TEST(Insertion, InitialStateOutsideTheBoxOrOverlappingIsRefused)
{
    // The box of referenceScene, beads of 5 um; allowed overlap 1.5 % of d.
    SceneSettings s = referenceScene(0.0);
    const auto describe = [](Index i) { return "bead " + std::to_string(i); };
    const auto refusal = [&](const Particles& p) {
        try {
            checkInitialParticles(p, s, describe);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    const double d = 5e-6, allowed = 0.015 * d;
    Particles p;
    p.add(Vec3(1e-5, 1e-5, 0.5 * d - 0.9 * allowed), d, 1400.0); // on the medium, within delta*
    p.add(Vec3(1e-5 + d - 0.9 * allowed, 1e-5, 0.5 * d), d, 1400.0); // touching it, within delta*
    EXPECT_EQ(refusal(p), "accepted");

    Particles sunk = p;
    sunk.position[0].z() = 0.5 * d - 1.1 * allowed;
    EXPECT_NE(refusal(sunk).find("bead 0: centre"), std::string::npos);
    EXPECT_NE(refusal(sunk).find("sinks into the filter medium"), std::string::npos);
    s.walls.filterMedium = false; // no medium: only the box counts
    EXPECT_EQ(refusal(sunk), "accepted");
    s.walls.filterMedium = true;

    Particles outside = p;
    outside.position[1].x() = 4.1e-5;
    EXPECT_NE(refusal(outside).find("bead 1: centre"), std::string::npos);
    EXPECT_NE(refusal(outside).find("lies outside the box"), std::string::npos);

    Particles overlapping = p;
    overlapping.position[1].x() = 1e-5 + d - 1.1 * allowed;
    EXPECT_NE(refusal(overlapping).find("bead 0: overlaps bead 1 by"), std::string::npos)
        << refusal(overlapping);
    s.models.contact = false; // no contact law: overlaps are allowed
    EXPECT_EQ(refusal(overlapping), "accepted");
}
