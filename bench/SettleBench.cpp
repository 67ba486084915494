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
#include "BenchSupport.hpp"

#include "magDEM/core/Random.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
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

} // namespace

int main(int argc, char** argv)
{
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

    if (parts.find('A') != std::string::npos)
        for (int rep = 1; rep <= reps; ++rep) {
            Simulation sim(scene(box), jitteredLattice(nx, seed));
            bench::printResult("fall", n, threads, steps, rep, bench::timeSteps(sim, steps));
            if (rep == 1) bench::printListStatistics("fall", sim);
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
        for (int rep = 1; rep <= reps; ++rep) {
            Simulation sim(scene(bed.box), bed.particles);
            bench::printResult("dense", nBed, threads, denseSteps, rep,
                               bench::timeSteps(sim, denseSteps));
            if (rep == 1) bench::printListStatistics("dense", sim);
        }
    }
    return 0;
}
