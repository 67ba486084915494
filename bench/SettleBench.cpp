// magDEM benchmark: the dense-bed scene of LIGGGHTS's in.settle
// (bench/peers/liggghts/in.settle and bench/peers/runLiggghtsSettle).
//
// N monodisperse spheres, d = 1 mm, rho = 2500 kg/m^3, Hertz-Mindlin contact
// with tangential history (E = 5 MPa, nu = 0.3, e = 0.3, mu = 0.5), gravity
// 9.81 m/s^2 along -z, periodic x and y, a wall at z = 0, no liquid, dt = 1e-5 s.
// Start: simple-cubic lattice of spacing 1.2 d, nx * nx per layer (nx =
// round(sqrt(N/16))), 16 layers, jittered by up to +-0.1 d per axis, random
// velocities up to +-0.1 m/s per component; box nx 1.2 d x nx 1.2 d x 20 1.2 d.
// Neighbour skin 0.2 d, as LIGGGHTS's 'neighbor 0.0002 bin'.
// Rotation (--rotation 1, the default) as LIGGGHTS's 'fix nve/sphere': the
// spheres spin (doc/models/rotation.md) and the wall has the Coulomb limit
// (LIGGGHTS's wall slides at mu); --rotation 0: no rotation and the
// no-slip filter medium (LIGGGHTS: bench/peers/liggghts/in.settle with -var integrate nve).
//
// Parts (--parts, any of "A", "S", "B"):
//   A  --steps steps right after insertion, --reps times  -> RESULT rows "fall"
//   S  settle --steps + --settle steps, then the bulk solid fraction and the
//      coordination (the method of bench/peers/tools/bedProfile.py); the settled bed
//      is written to --dump (a LIGGGHTS dump)              -> "PHI" lines
//   B  --dense-steps steps on a settled bed, --reps times   -> "dense"
//      The bed is --bed DUMP (e.g. the peer's settled_N10000_s0.dump, for an
//      identical configuration) tiled --tile k x k, else the bed of part S.
//      As in peers' in.dense, contact history starts from zero.
//
//   magDEMBenchSettle --n 10000 [--parts ASB] [--steps 2000] [--settle 18000]
//       [--dense-steps 2000] [--reps 3] [--bed DUMP] [--tile 1] [--dump FILE]
//       [--seed 1] [--slow-interval 1000] [--threads 1] [--rotation 1] [--rolling 0]
// --rolling mu_r > 0: the constant-torque rolling resistance
// (doc/models/rollingResistance.md; needs rotation).
//
// Under mpirun -np P (a build with MPI), parts A and B run distributed over
// P slabs along x (doc/theory/parallel.md): the RESULT row's "ranks" is P,
// its time the slowest rank's; MEMORY rows give each rank's resident memory,
// owned beads and ghosts, the bytes it sends per step, its loop time, the
// part of it spent in the communicator (sending and waiting) and the CPU
// time of its own work (outside the communicator; on one processor, the
// loop's CPU time): on a loaded machine the wall time of a rank includes
// the waits for the others, its work does not.
#include "BenchSupport.hpp"
#ifdef MAGDEM_BENCH_MPI
#include "MpiCommunicator.hpp"
#endif

#include "magDEM/core/Random.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

using namespace magDEM;

namespace {

constexpr double diameter = 1e-3;
constexpr double density = 2500.0;
constexpr double spacing = 1.2 * diameter;
constexpr int layers = 16;

SceneSettings settleScene(const Domain& box, int slowInterval, int threads, bool rotation, double rolling)
{
    SceneSettings s;
    s.domain = box;
    s.solidDensity = density;
    s.liquidDensity = 0.0;
    s.gravity = Vec3(0.0, 0.0, -9.81);
    s.models = ModelSelection{};
    s.models.drag = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.field = MagneticField{};
    s.contact.stiffness = Contact::Stiffness::youngsModulus;
    s.contact.youngsModulus = 5e6;
    s.contact.poissonRatio = 0.3;
    s.contact.restitution = 0.3;
    s.contact.muStatic = s.contact.muDynamic = 0.5;
    s.walls.filterMedium = true;
    s.walls.liquidSurface = false;
    s.walls.filterMediumSliding = rotation;
    s.rotation = rotation;
    if (rolling > 0.0) s.contact.rollingResistance = {RollingResistance::Model::constantTorque, rolling};
    s.integration.integrator = "exponentialVerlet"; // velocity Verlet without drag
    s.integration.timeStep = 1e-5;
    s.integration.slowInterval = slowInterval;
    s.neighbours.skinDiameters = 0.2;
    s.threads = threads;
    return s;
}

Domain boxFor(int nx)
{
    Domain box;
    box.lo = Vec3::Zero();
    box.hi = Vec3(nx * spacing, nx * spacing, (layers + 4) * spacing);
    return box;
}

Particles jitteredLattice(int nx, std::uint64_t seed)
{
    Random random(seed);
    Particles p;
    p.reserve(layers * nx * nx);
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < nx; ++j)
            for (int i = 0; i < nx; ++i) {
                Vec3 x = spacing * Vec3(i + 0.5, j + 0.5, k + 0.5);
                for (int a = 0; a < 3; ++a) x[a] += 0.1 * diameter * random.uniform(-1.0, 1.0);
                Vec3 v;
                for (int a = 0; a < 3; ++a) v[a] = 0.1 * random.uniform(-1.0, 1.0);
                p.add(x, diameter, density, v);
            }
    return p;
}

void printProfile(const Simulation& sim, const char* label)
{
    const bench::BedProfile b = bench::bedProfile(sim);
    std::printf("PHI\t%s\tN=%d\tphi_bulk=%.4f\tphi_2d_5d=%.4f\tH/d=%.3f\tcoordination_bulk=%.3f"
                "\tbulk_centres=%ld\n",
                label, sim.particles().size(), b.bulkFraction, b.referenceFraction, b.heightOverD,
                b.bulkCoordination, b.bulkCentres);
}

double kineticEnergy(const Particles& p)
{
    double e = 0.0;
    for (Index i = 0; i < p.size(); ++i) e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    return e;
}

// The processors of the run: MPI ranks under mpirun, else one.
struct Processors {
    std::shared_ptr<Communicator> comm;
    std::function<std::int64_t()> bytesSent; // by this rank so far
    std::function<double()> secondsInside;   // in the communicator so far
    std::function<double()> cpuSecondsInside; // their CPU time
    bool master() const { return comm->rank() == 0; }
    int count() const { return comm->size(); }
};

Processors startProcessors(int& argc, char**& argv)
{
#ifdef MAGDEM_BENCH_MPI
    auto mpi = std::make_shared<bench::MpiCommunicator>(argc, argv);
    return {mpi, [mpi] { return mpi->bytesSent(); }, [mpi] { return mpi->secondsInside(); },
            [mpi] { return mpi->cpuSecondsInside(); }};
#else
    (void)argc, (void)argv;
    return {std::make_shared<SerialCommunicator>(), [] { return std::int64_t(0); }, [] { return 0.0; },
            [] { return 0.0; }};
#endif
}

DomainDecomposition slabsOf(const Domain& box, const Processors& procs)
{
    return DomainDecomposition::equalSlabs(box, procs.count());
}

// This rank's beads of a scene (all of them on one processor).
Particles ownedHere(const Particles& all, const Domain& box, const Processors& procs)
{
    return procs.count() == 1 ? all : ownedBy(all, slabsOf(box, procs), procs.comm->rank());
}

std::unique_ptr<Simulation> makeSimulation(const SceneSettings& s, Particles owned, const Processors& procs)
{
    if (procs.count() == 1) return std::make_unique<Simulation>(s, std::move(owned));
    return std::make_unique<Simulation>(s, std::move(owned), procs.comm, slabsOf(s.domain, procs));
}

// What a rank did in the timed steps besides stepping.
struct Traffic {
    double bytesPerStep = 0.0; // sent
    double inside = 0.0;       // seconds in the communicator (sending and waiting)
    double loop = 0.0;         // this rank's seconds
    double work = 0.0;         // its CPU seconds outside the communicator
};

// Steps on every processor; the slowest one's wall time.
double timeEverywhere(Simulation& sim, long steps, const Processors& procs, Traffic& traffic)
{
    procs.comm->sum(0.0); // start together
    const std::int64_t bytes = procs.bytesSent();
    const double inside = procs.secondsInside(), cpuInside = procs.cpuSecondsInside();
    const double cpu = bench::processCpuSeconds();
    traffic.loop = bench::timeSteps(sim, steps);
    traffic.bytesPerStep = double(procs.bytesSent() - bytes) / double(steps);
    traffic.inside = procs.secondsInside() - inside;
    traffic.work = (bench::processCpuSeconds() - cpu) - (procs.cpuSecondsInside() - cpuInside);
    return procs.comm->max(traffic.loop);
}

void printMemoryAndTraffic(const std::string& part, long n, const Simulation& sim, const Processors& procs,
                           const Traffic& traffic)
{
    bench::releaseFreeMemory();
    const double mb = double(bench::residentBytes()) / 1048576.0;
    const auto rows = procs.comm->gather({mb, double(sim.ownedCount()), double(sim.particles().size()),
                                          traffic.bytesPerStep, traffic.loop, traffic.inside, traffic.work});
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto& m = rows[r];
        std::printf("MEMORY\t%s\t%ld\tprocessors=%d\trank=%zu\tresident_MB=%.1f\towned=%.0f\tghosts=%.0f"
                    "\tsent_bytes_per_step=%.0f\tloop_s=%.4g\tcommunicator_s=%.4g\twork_cpu_s=%.4g\n",
                    part.c_str(), n, procs.count(), r, m[0], m[1], m[2] - m[1], m[3], m[4], m[5], m[6]);
    }
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    const Processors procs = startProcessors(argc, argv);
    if (!procs.master() && !std::freopen("/dev/null", "w", stdout)) return 1; // the master reports
    const bench::Options opt(argc, argv);
    const long nRequested = opt.integer("n", 10000);
    const std::string parts = opt.get("parts", "ASB");
    const long steps = opt.integer("steps", 2000);
    const long settle = opt.integer("settle", 18000);
    const long denseSteps = opt.integer("dense-steps", steps);
    const int reps = static_cast<int>(opt.integer("reps", 3));
    const std::string bedPath = opt.get("bed", "");
    const int k = static_cast<int>(opt.integer("tile", 1));
    const std::string dumpPath = opt.get("dump", "");
    const std::uint64_t seed = static_cast<std::uint64_t>(opt.integer("seed", 1));
    const int slowInterval = static_cast<int>(opt.integer("slow-interval", 1000));
    const int threads = static_cast<int>(opt.integer("threads", 1));
    const bool rotation = opt.integer("rotation", 1) != 0;
    const double rolling = opt.number("rolling", 0.0);
    const auto scene = [&](const Domain& b) { return settleScene(b, slowInterval, threads, rotation, rolling); };

    const int nx = std::max(1, static_cast<int>(std::lround(std::sqrt(nRequested / 16.0))));
    const long n = long(layers) * nx * nx;
    const Domain box = boxFor(nx);
    std::cout << "# magDEM settle benchmark: N requested " << nRequested << " -> " << n << " (nx = "
              << nx << "), threads " << threads << ", slowInterval " << slowInterval << ", rotation "
              << (rotation ? "on" : "off") << ", rolling resistance " << rolling << "\n";

    if (procs.count() > 1 && parts.find('S') != std::string::npos) {
        std::cerr << "part S (settling and the bed profile) runs on one processor; "
                     "use --parts A or B under mpirun, --parts S without\n";
        return 1;
    }
    const int ranks = procs.count() > 1 ? procs.count() : threads;

    if (parts.find('A') != std::string::npos)
        for (int rep = 1; rep <= reps; ++rep) {
            auto sim = makeSimulation(scene(box), ownedHere(jitteredLattice(nx, seed), box, procs), procs);
            Traffic traffic;
            bench::printResult("fall", n, ranks, steps, rep, timeEverywhere(*sim, steps, procs, traffic));
            if (rep == 1) {
                bench::printListStatistics("fall", *sim);
                printMemoryAndTraffic("fall", n, *sim, procs, traffic);
            }
        }

    std::optional<bench::Bed> settled;
    if (parts.find('S') != std::string::npos) {
        Simulation sim(scene(box), jitteredLattice(nx, seed));
        const double t = bench::timeSteps(sim, steps + settle);
        std::cout << "# settle: " << steps + settle << " steps in " << t << " s, final KE "
                  << kineticEnergy(sim.particles()) << " J, " << sim.neighbourList().rebuildCount()
                  << " list builds\n";
        printProfile(sim, rotation ? "magDEM-settled" : "magDEM-settled-norotation");
        if (!dumpPath.empty()) bench::writeDump(dumpPath, sim, steps + settle);
        settled = bench::Bed{sim.domain(), sim.particles()};
    }

    if (parts.find('B') != std::string::npos) {
        bench::Bed bed;
        if (!bedPath.empty())
            bed = bench::tile(bench::readDump(bedPath, density), k, k);
        else if (settled)
            bed = *settled;
        else {
            std::cerr << "part B needs --bed DUMP or part S\n";
            return 1;
        }
        const long nBed = bed.particles.size();
        bed.particles = ownedHere(bed.particles, bed.box, procs); // the rest is other ranks'
        for (int rep = 1; rep <= reps; ++rep) {
            auto sim = makeSimulation(scene(bed.box), bed.particles, procs);
            Traffic traffic;
            bench::printResult("dense", nBed, ranks, denseSteps, rep,
                               timeEverywhere(*sim, denseSteps, procs, traffic));
            if (rep == 1) {
                bench::printListStatistics("dense", *sim);
                printMemoryAndTraffic("dense", nBed, *sim, procs, traffic);
            }
        }
    }
    return 0;
}
