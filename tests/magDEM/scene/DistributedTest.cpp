// A scene distributed over 2, 3 and 4 processors (threads standing in for
// MPI ranks) against the serial run of the same beads: beads drifting
// across processor and periodic faces keep their trajectories, contacts and
// springs; every bead is owned exactly once through thousands of
// migrations; pair forces across processors conserve momentum; a restart
// from the processors' states equals the uninterrupted run; an instability
// on one processor stops all with the diagnosis.
#include "magDEM/parallel/DomainDecomposition.hpp"
#include "magDEM/parallel/InProcessCommunicator.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"
#include "magDEM/scene/StabilityMonitor.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <random>

using namespace magDEM;

namespace {

// A frictional bed settling onto the medium while the liquid sweeps it
// along x (beads cross slab faces and the periodic x face), the slow
// cadence every 10 steps, van der Waals within 2 diameters. Wide enough in
// x for four slabs of two list radii (2 (2 + 0.3) d_max = 11 um, d_max = 2.4 um).
SceneSettings driftScene(const std::string& integrator, bool rotation)
{
    SceneSettings s;
    const double d = 2e-6; // the inserted beads' mean diameter
    s.domain.hi = Vec3(24 * d, 6 * d, 16 * d);
    s.models = ModelSelection{};
    s.models.magneticGradient = false;
    s.pairLaw<DoubleLayer>().on = s.pairLaw<Dipole>().on = false;
    s.neighbours.cutoffDiameters = 2.0;
    s.walls.filterMedium = true;
    s.contact.forceScale = 1e-8; // carries the drag of the sweep (2e-9 N)
    s.rotation = rotation;
    s.integration.integrator = integrator;
    s.integration.slowInterval = 10;
    return s;
}

Particles driftBeads(const SceneSettings& s, Index count, double spread, double zMax = 14e-6)
{
    InsertionSettings in;
    in.count = count;
    in.diameter = 2e-6;
    in.diameterSpread = spread;
    in.zMax = zMax;
    in.solidDensity = s.solidDensity;
    return insertRandom(s.domain, in);
}

const Vec3 sweep(0.2, 0.03, -0.1); // m/s: a bed forms on the medium while it drifts along x

struct Bead {
    Vec3 x, v, w;
};
using Beads = std::map<ParticleId, Bead>;
// Springs by (smaller id, larger id), as seen from the smaller id.
using Springs = std::map<std::pair<ParticleId, ParticleId>, Vec3>;

void collect(const Simulation& sim, Beads& beads, Springs& springs)
{
    const Particles& p = sim.particles();
    for (Index i = 0; i < sim.ownedCount(); ++i) {
        const bool fresh = beads.emplace(p.id[i], Bead{sim.domain().wrap(p.position[i]), p.velocity[i],
                                                        p.angularVelocity[i]}).second;
        EXPECT_TRUE(fresh) << "particle id " << p.id[i] << " owned twice";
    }
    for (const PairSpring& s : sim.neighbourList().springs()) {
        const auto key = std::minmax(s.first, s.second);
        springs[key] = s.first < s.second ? s.value : Vec3(-s.value);
    }
}

struct RunResult {
    Beads beads;
    Springs springs;
    long migrations = 0;
};

RunResult runSerial(const SceneSettings& s, const Particles& all, int steps)
{
    Simulation sim(s, all);
    sim.setLiquidVelocity(sweep);
    for (int k = 0; k < steps; ++k) sim.step();
    RunResult run;
    collect(sim, run.beads, run.springs);
    return run;
}

RunResult runDistributed(const SceneSettings& s, const Particles& all, int processors, int steps)
{
    RunResult run;
    std::mutex mutex;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        sim.setLiquidVelocity(sweep);
        for (int k = 0; k < steps; ++k) sim.step();
        const std::lock_guard<std::mutex> lock(mutex);
        collect(sim, run.beads, run.springs);
        run.migrations += sim.migrations();
    });
    return run;
}

double worstDistance(const Beads& a, const Beads& b, const Domain& box)
{
    double worst = 0.0;
    for (const auto& [id, bead] : a) worst = std::max(worst, box.minimumImage(bead.x - b.at(id).x).norm());
    return worst;
}

class Distributed : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

// Tolerance: the pair sums of a bead run in another order on each
// processor, so trajectories differ by round-off, which the contacts
// amplify. Over 2000 steps (a bed of 80-310 sliding contacts forming)
// measured: below 7e-14 d in position and 7e-13 of the largest spring;
// asserted: 1e-10 d and 1e-9.
TEST_P(Distributed, EqualsTheSerialRunOnTwoThreeAndFourProcessors)
{
    const auto [integrator, rotation] = GetParam();
    const SceneSettings s = driftScene(integrator, rotation);
    const Particles all = driftBeads(s, 300, 0.2, 10e-6); // c_v 0.24 over the medium
    const int steps = 2000;
    const RunResult serial = runSerial(s, all, steps);
    ASSERT_EQ(serial.beads.size(), 300u);
    ASSERT_GT(serial.springs.size(), 20u); // a bed with sliding contacts
    for (int processors : {2, 3, 4}) {
        const RunResult run = runDistributed(s, all, processors, steps);
        ASSERT_EQ(run.beads.size(), serial.beads.size()) << processors << " processors";
        EXPECT_GT(run.migrations, 20) << processors << " processors";
        EXPECT_LT(worstDistance(run.beads, serial.beads, s.domain), 1e-10 * 2e-6) << processors << " processors";
        // the same contacts with the same springs
        ASSERT_EQ(run.springs.size(), serial.springs.size()) << processors << " processors";
        double worstSpring = 0.0, largest = 0.0;
        for (const auto& [pair, value] : serial.springs) {
            ASSERT_TRUE(run.springs.count(pair)) << pair.first << "-" << pair.second;
            worstSpring = std::max(worstSpring, (run.springs.at(pair) - value).norm());
            largest = std::max(largest, value.norm());
        }
        EXPECT_LT(worstSpring, 1e-9 * largest) << processors << " processors";
        std::cout << integrator << ", " << processors << " processors: " << run.migrations
                  << " migrations, " << serial.springs.size() << " springs; worst distance to the serial run "
                  << worstDistance(run.beads, serial.beads, s.domain) / 2e-6 << " d, worst spring difference "
                  << worstSpring / largest << " of the largest\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Distributed,
                         ::testing::Values(std::make_tuple(std::string("exponentialVerlet"), true),
                                           std::make_tuple(std::string("ABM3"), false)));

// Beads swept fast along x through three slabs and the periodic face for
// thousands of steps: at every check each id is owned by one processor.
TEST(DistributedMigration, EveryBeadOwnedOnceThroughThousandsOfCrossings)
{
    SceneSettings s = driftScene("exponentialVerlet", false);
    s.models.gravity = false;
    const Particles all = driftBeads(s, 200, 0.0);
    const int processors = 3, checks = 20, stepsPerCheck = 250;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    std::mutex mutex;
    std::vector<std::vector<ParticleId>> owned(checks);
    long migrations = 0;
    InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        sim.setLiquidVelocity(Vec3(1.0, 0.05, 0.0)); // 5 slab widths per 1000 steps
        for (int c = 0; c < checks; ++c) {
            for (int k = 0; k < stepsPerCheck; ++k) sim.step();
            const std::lock_guard<std::mutex> lock(mutex);
            const auto& id = sim.particles().id;
            owned[c].insert(owned[c].end(), id.begin(), id.begin() + sim.ownedCount());
        }
        const std::lock_guard<std::mutex> lock(mutex);
        migrations += sim.migrations();
    });
    EXPECT_GT(migrations, 1000);
    std::vector<ParticleId> ids = all.id;
    std::sort(ids.begin(), ids.end());
    for (auto& check : owned) {
        std::sort(check.begin(), check.end());
        EXPECT_EQ(check, ids);
    }
}

// All beads start in the first quarter of the box (two of four processors
// hold none) and the sweep carries them on: the empty processors take part
// in every exchange, and the run still equals the serial one.
TEST(DistributedMigration, ProcessorsWithoutBeadsTakePartUntilBeadsArrive)
{
    SceneSettings s = driftScene("exponentialVerlet", true);
    const Particles inserted = driftBeads(s, 300, 0.2, 10e-6);
    std::vector<Index> firstQuarter;
    for (Index i = 0; i < inserted.size(); ++i)
        if (inserted.position[i].x() < 0.25 * s.domain.hi.x()) firstQuarter.push_back(i);
    Particles all = inserted;
    all.permute(firstQuarter);
    ASSERT_GT(all.size(), 50);
    const RunResult serial = runSerial(s, all, 2000);
    const RunResult run = runDistributed(s, all, 4, 2000);
    ASSERT_EQ(run.beads.size(), serial.beads.size());
    EXPECT_GT(run.migrations, 10);
    EXPECT_LT(worstDistance(run.beads, serial.beads, s.domain), 1e-10 * 2e-6);
}

// The coupling's exchanges: copyToGhosts gives every ghost its owner's
// value; addGhostsToOwners adds to an owned bead the values of its copies
// (one per processor that holds it as a ghost).
TEST(DistributedGhostValues, CopiedFromOwnersAndAddedBackToThem)
{
    const SceneSettings s = driftScene("exponentialVerlet", false);
    const Particles all = driftBeads(s, 300, 0.2);
    const int processors = 3;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    std::mutex mutex;
    std::int64_t ghosts = 0, copiesCounted = 0;
    InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        const Particles& p = sim.particles();
        const Index n = p.size(), owned = sim.ownedCount();
        std::vector<double> id(n, -1.0);
        std::vector<Vec3> where(n, Vec3::Zero());
        for (Index i = 0; i < owned; ++i) {
            id[i] = double(p.id[i]);
            where[i] = s.domain.wrap(p.position[i]);
        }
        sim.copyToGhosts(id);
        sim.copyToGhosts(where);
        for (Index i = owned; i < n; ++i) {
            EXPECT_EQ(id[i], double(p.id[i]));
            EXPECT_LT((s.domain.wrap(p.position[i]) - where[i]).norm(), 1e-18);
        }
        std::vector<double> copies(n, 0.0);
        std::fill(copies.begin() + owned, copies.end(), 1.0);
        sim.addGhostsToOwners(copies);
        double counted = 0.0;
        for (Index i = 0; i < owned; ++i) counted += copies[i];
        const std::lock_guard<std::mutex> lock(mutex);
        ghosts += n - owned;
        copiesCounted += static_cast<std::int64_t>(counted);
    });
    EXPECT_GT(ghosts, 20);
    EXPECT_EQ(copiesCounted, ghosts);
}

// No gravity, no drag, no medium: beads thrown at each other in a box
// periodic in x and y. The pair forces across processor faces are computed
// on both sides from mirrored inputs, so momentum is conserved to round-off.
TEST(DistributedMomentum, PairForcesAcrossProcessorsConserveMomentum)
{
    SceneSettings s = driftScene("exponentialVerlet", true);
    s.models.gravity = s.models.drag = false;
    s.walls.filterMedium = s.walls.liquidSurface = false;
    s.integration.timeStep = 2e-8;
    Particles all = driftBeads(s, 300, 0.2);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> speed(0.0, 0.05);
    for (Vec3& v : all.velocity) v = Vec3(speed(rng), speed(rng), speed(rng));
    for (Index i = 0; i < all.size(); ++i) all.position[i].z() = 2e-6 + (all.position[i].z() - 2e-6) * 0.8;
    const auto momentum = [](const std::vector<Index>&, const Particles& p, Index owned) {
        Vec3 m = Vec3::Zero();
        for (Index i = 0; i < owned; ++i) m += p.mass[i] * p.velocity[i];
        return m;
    };
    Vec3 start = Vec3::Zero(), scale = Vec3::Zero();
    for (Index i = 0; i < all.size(); ++i) {
        start += all.mass[i] * all.velocity[i];
        scale += all.mass[i] * all.velocity[i].cwiseAbs();
    }
    const int processors = 3;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    std::mutex mutex;
    Vec3 end = Vec3::Zero();
    long contactsSeen = 0;
    InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        long contacts = 0;
        for (int k = 0; k < 2000; ++k) {
            sim.step();
            if (k % 100 == 0) contacts += static_cast<long>(sim.neighbourList().springs().size());
        }
        const std::lock_guard<std::mutex> lock(mutex);
        end += momentum({}, sim.particles(), sim.ownedCount());
        contactsSeen += contacts;
    });
    ASSERT_GT(contactsSeen, 50); // collisions happened
    // 2000 steps of round-off on a sum of 300 momenta
    EXPECT_LT((end - start).norm(), 1e-10 * scale.norm());
}

// Processors' states taken midway, when some beads have left their slab
// since the last list build (they migrate at the next), and given to new
// Simulations (each with its own beads as written): the continued run equals
// the uninterrupted one bitwise.
TEST(DistributedRestart, ContinuedFromTheProcessorsStatesEqualsTheUninterruptedRun)
{
    const SceneSettings s = driftScene("ABM3", false);
    const Particles all = driftBeads(s, 300, 0.2);
    const int processors = 3;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    std::mutex mutex;
    std::map<ParticleId, Bead> uninterrupted, continued;
    std::int64_t strays = 0;
    InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation a(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        a.setLiquidVelocity(sweep);
        const auto outside = [&] {
            std::int64_t n = 0;
            for (Index i = 0; i < a.ownedCount(); ++i)
                n += slabs.ownerOf(s.domain.wrap(a.particles().position[i]).x()) != comm->rank();
            return comm->sum(n);
        };
        for (int k = 0; k < 205 || (outside() == 0 && k < 5000); ++k) a.step();
        const std::int64_t away = outside();
        // what a processor writes: its owned beads and their engine state
        Particles mine = a.particles();
        std::vector<Index> owned(a.ownedCount());
        for (Index i = 0; i < a.ownedCount(); ++i) owned[i] = i;
        mine.permute(owned);
        Simulation b(s, mine, comm, slabs, a.state());
        for (int k = 0; k < 300; ++k) {
            a.step();
            b.step();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        strays = away;
        for (Index i = 0; i < a.ownedCount(); ++i)
            uninterrupted[a.particles().id[i]] = {a.particles().position[i], a.particles().velocity[i], {}};
        for (Index i = 0; i < b.ownedCount(); ++i)
            continued[b.particles().id[i]] = {b.particles().position[i], b.particles().velocity[i], {}};
    });
    EXPECT_GT(strays, 0); // the case of a bead beyond its slab at the write
    ASSERT_EQ(continued.size(), all.id.size());
    for (const auto& [id, bead] : uninterrupted) {
        ASSERT_TRUE(continued.count(id));
        EXPECT_EQ(std::memcmp(bead.x.data(), continued[id].x.data(), sizeof(Vec3)), 0) << "id " << id;
        EXPECT_EQ(std::memcmp(bead.v.data(), continued[id].v.data(), sizeof(Vec3)), 0) << "id " << id;
    }
}

// One bead thrown at a neighbour at a speed no step can follow: the
// processor that owns it finds the instability, and every processor stops
// with its diagnosis.
TEST(DistributedStability, AnInstabilityOnOneProcessorStopsAllWithItsDiagnosis)
{
    SceneSettings s = driftScene("exponentialVerlet", false);
    s.integration.timeStep = 1e-7;
    Particles all = driftBeads(s, 100, 0.0);
    all.velocity[7] = Vec3(0.0, 0.0, -100.0); // 5 diameters per step
    const int processors = 2;
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, processors);
    std::mutex mutex;
    std::vector<std::string> messages;
    EXPECT_THROW(InProcessCommunicator::run(processors, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, slabs, comm->rank()), comm, slabs);
        try {
            sim.step();
        } catch (const InstabilityError& error) {
            const std::lock_guard<std::mutex> lock(mutex);
            messages.push_back(error.what());
            throw;
        }
    }), InstabilityError);
    ASSERT_EQ(messages.size(), 2u);
    for (const auto& m : messages)
        EXPECT_NE(m.find("particle id " + std::to_string(all.id[7])), std::string::npos) << m;
}

TEST(DistributedSettings, RejectsSlabsNarrowerThanTwoListRadiiAndBeadsOfAnotherSlab)
{
    const SceneSettings s = driftScene("exponentialVerlet", false);
    const Particles all = driftBeads(s, 100, 0.0);
    // 24 d over 6 slabs: 4 d each, less than two list radii (4.6 d)
    const DomainDecomposition thin = DomainDecomposition::equalSlabs(s.domain, 6);
    EXPECT_THROW(InProcessCommunicator::run(6, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, ownedBy(all, thin, comm->rank()), comm, thin);
    }), std::invalid_argument);
    const DomainDecomposition slabs = DomainDecomposition::equalSlabs(s.domain, 2);
    EXPECT_THROW(InProcessCommunicator::run(2, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(s, all, comm, slabs); // every bead on both
    }), std::invalid_argument);
    SceneSettings overdamped = s;
    overdamped.integration.integrator = "overdampedImplicit";
    overdamped.neighbours.skinDiameters = 0.3;
    EXPECT_THROW(InProcessCommunicator::run(2, [&](std::shared_ptr<Communicator> comm) {
        Simulation sim(overdamped, ownedBy(all, slabs, comm->rank()), comm, slabs);
    }), std::invalid_argument);
}

} // namespace
