// magDEM benchmark: the reference filtration scene with every force on
// (doc/theory/physics.md section 6, doc/userGuide/magDEMProperties.md defaults), and the
// memory per particle.
//
// Speed (--mode speed): 700 beads of 5 um (rho_s = 1400 kg/m^3) in water,
// c_v = 0.095, box 4e-5 x 4e-5 x 3e-4 m (periodic x, y; filter medium below,
// liquid surface above), B = 0.05 T with grad B = 38.2 B, gravity-buoyancy,
// Stokes drag (liquid at rest: flow model none), magnetic gradient, dipole,
// van der Waals, double layer and contact, cut-off 3 d, dt = 1e-6 s,
// integrator exponentialVerlet. --steps timed steps, --reps times.
//
// Memory (--mode memory): the same physics for --n particles (1e6) of a
// random suspension at c_v 0.095 in a cube; a few steps (one list rebuild
// with history carry-over included), then the resident memory per particle
// (/proc/self/statm after giving freed heap pages back, and the peak from
// getrusage, both above the start of the program) and a count of the
// capacities of the particle and neighbour-list arrays.
//
// Sizes (--sizes): "mono" (every bead 5 um, the monodisperse pair loop),
// "uniform:s" (5 um +- s, e.g. uniform:0.01) or "lognormal:g" (median 5 um,
// geometric sd g, truncated at 3 sd; doc/models/polydispersity.md): the cost
// of the polydisperse pair loop. --width: the box's x and y edge [m] (4e-5;
// a wider distribution needs a wider box: the neighbour list's reach, 3.3
// largest diameters, must stay below half the edge).
//
//   magDEMBenchFiltration [--mode speed|memory] [--n 700] [--steps 20000] [--reps 3] [--seed 1]
//       [--threads 1] [--sizes mono] [--width 4e-5]
#include "BenchSupport.hpp"

#include "magDEM/scene/Insertion.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

using namespace magDEM;

namespace {

SceneSettings referenceScene(const Domain& box, int threads)
{
    SceneSettings s; // the defaults are the reference scene
    s.domain = box;
    s.field.fluxDensity = 0.05;
    s.field.gradient = 38.2 * s.field.fluxDensity;
    s.integration.timeStep = 1e-6;
    s.neighbours.cutoffDiameters = 3.0;
    s.threads = threads;
    return s;
}

// The size distribution of --sizes (mono, uniform:s, lognormal:g).
SizeDistributionSettings sizesOf(const std::string& sizes)
{
    SizeDistributionSettings d;
    d.diameter = 5e-6;
    const auto colon = sizes.find(':');
    const std::string kind = sizes.substr(0, colon);
    const double value = colon == std::string::npos ? 0.0 : std::stod(sizes.substr(colon + 1));
    if (kind == "uniform") d.spread = value;
    else if (kind == "lognormal") {
        d.type = SizeDistributionSettings::Type::lognormal;
        d.median = 5e-6;
        d.geometricSd = value;
    } else if (kind != "mono")
        throw std::invalid_argument("--sizes '" + sizes + "': expected mono, uniform:s or lognormal:g");
    return d;
}

Particles suspension(const Domain& box, long n, std::uint64_t seed, const std::string& sizes = "mono")
{
    InsertionSettings insert;
    const SizeDistributionSettings d = sizesOf(sizes);
    insert.diameter = d.diameter;
    insert.diameterSpread = d.spread;
    insert.distribution = d;
    insert.solidDensity = 1400.0;
    insert.count = n;
    insert.seed = seed;
    return insertRandom(box, insert);
}

template <class T>
double bytes(const std::vector<T>& v)
{
    return double(v.capacity()) * sizeof(T);
}

int speed(const bench::Options& opt)
{
    const long n = opt.integer("n", 700);
    const long steps = opt.integer("steps", 20000);
    const int reps = static_cast<int>(opt.integer("reps", 3));
    const double width = opt.number("width", 4e-5);
    Domain box;
    box.hi = Vec3(width, width, 3e-4);
    const int threads = static_cast<int>(opt.integer("threads", 1));
    const SceneSettings s = referenceScene(box, threads);
    const std::string sizes = opt.get("sizes", "mono");
    const Particles start = suspension(box, n, static_cast<std::uint64_t>(opt.integer("seed", 1)), sizes);
    std::cout << "# magDEM reference filtration scene: N = " << n << ", threads " << threads << ", sizes "
              << sizes << "\n";
    for (int rep = 1; rep <= reps; ++rep) {
        Simulation sim(s, start);
        bench::printResult("filtration", n, threads, steps, rep,
                           bench::timeSteps(sim, steps));
        if (rep == 1) bench::printListStatistics("filtration", sim);
    }
    return 0;
}

int memory(const bench::Options& opt)
{
    const long baseline = bench::residentBytes();
    const long n = opt.integer("n", 1000000);
    const double fraction = 0.095, d = 5e-6;
    const double edge = std::cbrt(n * constants::pi / 6.0 / fraction) * d;
    Domain box;
    box.hi = Vec3(edge, edge, edge);
    Particles start = suspension(box, n, static_cast<std::uint64_t>(opt.integer("seed", 1)));
    bench::releaseFreeMemory();
    const long afterInsertion = bench::residentBytes();

    const int threads = static_cast<int>(opt.integer("threads", 1));
    Simulation sim(referenceScene(box, threads), std::move(start));
    const long steps = opt.integer("steps", 5);
    for (long k = 0; k < steps; ++k) sim.step();
    bench::releaseFreeMemory();
    const long resident = bench::residentBytes();

    const Particles& p = sim.particles();
    const NeighbourList& list = sim.neighbourList();
    const double particleArrays = bytes(p.id) + bytes(p.position) + bytes(p.velocity)
                                  + bytes(p.force) + bytes(p.diameter) + bytes(p.mass)
                                  + bytes(p.frozen);
    const double listArrays = bytes(list.offsets()) + bytes(list.neighbours()) + bytes(list.history());
    const double perN = 1.0 / n;
    std::printf("# memory: N = %ld, c_v %.3f, box edge %.4g m, %.2f list pairs per particle, %ld steps,"
                " %d threads\n",
                n, fraction, edge, list.pairCount() * perN, steps, threads);
    std::printf("MEMORY\tresident_bytes_per_particle\t%.0f\n", (resident - baseline) * perN);
    std::printf("MEMORY\tpeak_bytes_per_particle\t%.0f\n", (bench::peakResidentBytes() - baseline) * perN);
    std::printf("MEMORY\tparticles_after_insertion_bytes_per_particle\t%.0f\n",
                (afterInsertion - baseline) * perN);
    std::printf("MEMORY\tparticle_arrays_bytes_per_particle\t%.0f\n", particleArrays * perN);
    std::printf("MEMORY\tneighbour_list_bytes_per_particle\t%.0f\t(offsets, neighbours, history; capacities)\n",
                listArrays * perN);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const bench::Options opt(argc, argv);
    const std::string mode = opt.get("mode", "speed");
    if (mode == "speed") return speed(opt);
    if (mode == "memory") return memory(opt);
    std::cerr << "unknown --mode '" << mode << "' (speed or memory)\n";
    return 1;
}
