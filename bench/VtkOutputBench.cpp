// magDEM benchmark: particle output, the VTK-library writer (magDEMVtk:
// binary, zlib, appended) against the earlier hand-written ASCII writer
// (AsciiVtkWriter.hpp), per bead: write time and file size.
//
// Scene: N beads of d = 5 um on a simple-cubic lattice of spacing 0.995 d,
// jittered by up to +-0.01 d per axis, random velocities up to +-1e-4 m/s,
// contact and gravity only; one step is taken so that the forces and the
// contact history are those of a run. Writers, run interleaved --reps times
// (the order rotated each repetition):
//   ascii        the earlier writer, particles
//   vtk          VtkSeriesWriter, particles (with agglomerate ids)
//   vtkContacts  VtkSeriesWriter, particles and the contact network
// Times are wall times of the write calls (into the page cache, no fsync).
// Prints one RUN line per write and a Markdown table: median and range
// (min - max) over the repetitions, microseconds and bytes per bead.
//
//   magDEMBenchVtkOutput --n 100000 [--reps 5] [--dir vtkOutputBench] [--seed 1]
#include "AsciiVtkWriter.hpp"
#include "BenchSupport.hpp"

#include "magDEM/analysis/ContactNetwork.hpp"
#include "magDEM/core/Random.hpp"
#include "magDEMVtk/VtkSeriesWriter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

using namespace magDEM;

namespace {

constexpr double diameter = 5e-6;
constexpr double density = 1400.0;
constexpr double spacing = 0.995 * diameter;

std::unique_ptr<Simulation> denseScene(long n, std::uint64_t seed)
{
    const int nx = int(std::lround(std::cbrt(double(n))));
    const int layers = int((n + long(nx) * nx - 1) / (long(nx) * nx));
    SceneSettings s;
    s.domain.lo = Vec3::Zero();
    s.domain.hi = Vec3(nx * spacing, nx * spacing, (layers + 2) * spacing);
    s.solidDensity = density;
    s.models = ModelSelection{};
    s.models.drag = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.neighbours.cutoffDiameters = 1.0;
    s.neighbours.skinDiameters = 0.1;
    s.integration.timeStep = 1e-9;
    Random random(seed);
    Particles p;
    p.reserve(Index(n));
    for (long k = 0; k < n; ++k) {
        Vec3 x = spacing * Vec3(k % nx + 0.5, (k / nx) % nx + 0.5, k / (long(nx) * nx) + 0.5);
        Vec3 v;
        for (int a = 0; a < 3; ++a) {
            x[a] += 0.01 * diameter * random.uniform(-1.0, 1.0);
            v[a] = 1e-4 * random.uniform(-1.0, 1.0);
        }
        p.add(x, diameter, density, v);
    }
    auto sim = std::make_unique<Simulation>(s, std::move(p));
    sim->step();
    return sim;
}

struct Writer {
    Writer(const char* name, std::function<std::uintmax_t(int rep)> write)
        : name(name), write(std::move(write)) {}
    const char* name;
    std::function<std::uintmax_t(int rep)> write; // returns the bytes written
    std::vector<double> seconds;
    std::uintmax_t bytes = 0;
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::uintmax_t bytesOf(const std::string& path)
{
    return std::filesystem::exists(path) ? std::filesystem::file_size(path) : 0;
}

} // namespace

int main(int argc, char** argv)
{
    const bench::Options options(argc, argv);
    const long n = options.integer("n", 100000);
    const int reps = int(options.integer("reps", 5));
    const std::string dir = options.get("dir", "vtkOutputBench");
    std::filesystem::create_directories(dir);

    const auto scene = denseScene(n, std::uint64_t(options.integer("seed", 1)));
    const Simulation& sim = *scene;
    const Index beads = sim.particles().size();
    VtkSeriesWriter particlesOnly(dir, "vtk");
    VtkSeriesWriter withContacts(dir, "vtkContacts", VtkOutputSettings{true, {}});
    std::vector<Writer> writers{
        {"ascii", [&](int rep) {
             const std::string path = dir + "/ascii_" + std::to_string(rep) + ".vtp";
             bench::writeAsciiParticles(sim.particles(), path, false);
             return bytesOf(path);
         }},
        {"vtk", [&](int rep) {
             const std::string path = particlesOnly.write(sim, rep);
             return bytesOf(path);
         }},
        {"vtkContacts", [&](int rep) {
             const std::string path = withContacts.write(sim, rep);
             const std::string contacts = dir + "/vtkContactsContacts_" + std::to_string(rep) + ".vtp";
             return bytesOf(path) + bytesOf(contacts);
         }},
    };
    for (int rep = 0; rep < reps; ++rep)
        for (std::size_t k = 0; k < writers.size(); ++k) {
            Writer& w = writers[(k + rep) % writers.size()];
            const bench::Stopwatch clock;
            w.bytes = w.write(rep);
            w.seconds.push_back(clock.seconds());
            std::printf("RUN\t%s\tN=%d\trep=%d\t%.4f s\t%ju bytes\n", w.name, beads, rep,
                        w.seconds.back(), w.bytes);
        }
    std::printf("# %d beads, %ld contacts, %d repetitions\n", beads,
                long(contactNetwork(sim).size()), reps);
    std::printf("| writer | beads | time per bead, median [us] | range [us] | bytes per bead |\n"
                "|---|---|---|---|---|\n");
    for (const Writer& w : writers) {
        const auto [lo, hi] = std::minmax_element(w.seconds.begin(), w.seconds.end());
        std::printf("| %s | %d | %.3f | %.3f - %.3f | %.1f |\n", w.name, beads,
                    1e6 * median(w.seconds) / beads, 1e6 * *lo / beads, 1e6 * *hi / beads,
                    double(w.bytes) / beads);
    }
}
