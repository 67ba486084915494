#include "BenchSupport.hpp"

#include <ctime>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace bench {

using namespace magDEM;

Options::Options(int argc, char** argv)
{
    for (int k = 1; k < argc; ++k) {
        const std::string key = argv[k];
        if (key.rfind("--", 0) != 0 || k + 1 >= argc)
            throw std::invalid_argument("expected --key value, got '" + key + "'");
        values_[key.substr(2)] = argv[++k];
    }
}

std::string Options::get(const std::string& key, const std::string& fallback) const
{
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
}

double Options::number(const std::string& key, double fallback) const
{
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : std::stod(it->second);
}

long Options::integer(const std::string& key, long fallback) const
{
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : std::stol(it->second);
}

double timeSteps(Simulation& sim, long steps)
{
    const Stopwatch clock;
    for (long k = 0; k < steps; ++k) sim.step();
    return clock.seconds();
}

double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void printResult(const std::string& part, long n, int threads, long steps, int rep, double seconds)
{
    std::printf("RESULT\tmagDEM\t%s\t%ld\t%d\t%ld\t%d\t%.6g\t%.4g\n", part.c_str(), n, threads,
                steps, rep, seconds, double(n) * double(steps) / seconds);
    std::fflush(stdout);
}

Bed readDump(const std::string& path, double density)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open dump '" + path + "'");
    Bed bed;
    std::string line;
    std::vector<std::string> columns;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
            for (int a = 0; a < 3; ++a) {
                std::getline(in, line);
                std::istringstream bounds(line);
                bounds >> bed.box.lo[a] >> bed.box.hi[a];
            }
        } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
            std::istringstream names(line.substr(11));
            for (std::string c; names >> c;) columns.push_back(c);
            break;
        }
    }
    const auto column = [&](const std::string& name) {
        const auto it = std::find(columns.begin(), columns.end(), name);
        if (it == columns.end()) throw std::runtime_error(path + ": no column '" + name + "'");
        return static_cast<std::size_t>(it - columns.begin());
    };
    const std::size_t cid = column("id"), cx = column("x"), cy = column("y"), cz = column("z"),
                      cvx = column("vx"), cvy = column("vy"), cvz = column("vz"),
                      cr = column("radius");
    std::vector<double> v(columns.size());
    std::vector<std::pair<long, Index>> byId;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::size_t k = 0;
        while (k < v.size() && fields >> v[k]) ++k;
        if (k < v.size()) continue;
        const Index i = bed.particles.add(Vec3(v[cx], v[cy], v[cz]), 2.0 * v[cr], density,
                                          Vec3(v[cvx], v[cvy], v[cvz]));
        bed.particles.id[i] = static_cast<ParticleId>(v[cid]);
    }
    if (bed.particles.size() == 0) throw std::runtime_error(path + ": no particle");
    ParticleId maxId = 0;
    for (ParticleId id : bed.particles.id) maxId = std::max(maxId, id);
    bed.particles.nextId = maxId + 1;
    return bed;
}

std::vector<int> contactCounts(const Simulation& sim)
{
    const Particles& p = sim.particles();
    const NeighbourList& list = sim.neighbourList();
    std::vector<int> count(p.size(), 0);
    for (Index i = 0; i < p.size(); ++i)
        for (Index k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
            const Index j = list.neighbours()[k];
            const double contact = 0.5 * (p.diameter[i] + p.diameter[j]);
            if (sim.domain().minimumImage(p.position[i] - p.position[j]).squaredNorm()
                < contact * contact) {
                ++count[i];
                ++count[j];
            }
        }
    return count;
}

void printListStatistics(const std::string& part, const Simulation& sim)
{
    const std::vector<int> contacts = contactCounts(sim);
    double sum = 0.0;
    for (int c : contacts) sum += c;
    const double n = sim.particles().size();
    std::printf("# %s: mean contacts per sphere %.4f, list pairs per sphere %.3f, %lld list builds"
                " in %ld steps\n",
                part.c_str(), sum / n, sim.neighbourList().pairCount() / n,
                static_cast<long long>(sim.neighbourList().rebuildCount()), sim.stepCount());
}

void writeDump(const std::string& path, const Simulation& sim, long step)
{
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write dump '" + path + "'");
    const Particles& p = sim.particles();
    const Domain& box = sim.domain();
    const std::vector<int> contacts = contactCounts(sim);
    out << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n" << p.size()
        << "\nITEM: BOX BOUNDS pp pp ff\n";
    out.precision(9);
    for (int a = 0; a < 3; ++a) out << box.lo[a] << " " << box.hi[a] << "\n";
    out << "ITEM: ATOMS id type x y z vx vy vz radius c_cn \n";
    out.precision(6);
    for (Index i = 0; i < p.size(); ++i) {
        const Vec3 x = box.wrap(p.position[i]);
        out << p.id[i] << " 1 " << x.x() << " " << x.y() << " " << x.z() << " "
            << p.velocity[i].x() << " " << p.velocity[i].y() << " " << p.velocity[i].z() << " "
            << 0.5 * p.diameter[i] << " " << contacts[i] << " \n";
    }
}

Bed tile(const Bed& bed, int kx, int ky)
{
    Bed tiled;
    const Vec3 L = bed.box.length();
    tiled.box = bed.box;
    tiled.box.hi.x() = bed.box.lo.x() + kx * L.x();
    tiled.box.hi.y() = bed.box.lo.y() + ky * L.y();
    const Particles& p = bed.particles;
    tiled.particles.reserve(kx * ky * p.size());
    for (int i = 0; i < kx; ++i)
        for (int j = 0; j < ky; ++j)
            for (Index k = 0; k < p.size(); ++k) {
                const Index n = tiled.particles.add(p.position[k] + Vec3(i * L.x(), j * L.y(), 0.0),
                                                    p.diameter[k], 1.0, p.velocity[k]);
                tiled.particles.mass[n] = p.mass[k];
            }
    return tiled;
}

namespace {
// Volume of the sphere (centre zc, radius r) between the planes z1 < z2.
double slabVolume(double zc, double r, double z1, double z2)
{
    const double a = std::max(z1, zc - r), b = std::min(z2, zc + r);
    if (b <= a) return 0.0;
    return constants::pi * (r * r * (b - a) - (std::pow(b - zc, 3) - std::pow(a - zc, 3)) / 3.0);
}
} // namespace

BedProfile bedProfile(const Simulation& sim)
{
    const Particles& p = sim.particles();
    const Domain& box = sim.domain();
    const double area = box.length().x() * box.length().y();
    const double zlo = box.lo.z();
    const Index n = p.size();
    double sumRadius = 0.0, zmax = -1e300;
    for (Index i = 0; i < n; ++i) {
        const double r = 0.5 * p.diameter[i];
        sumRadius += r;
        zmax = std::max(zmax, p.position[i].z() + r);
    }
    BedProfile out;
    const double d = 2.0 * sumRadius / n;
    out.diameter = d;
    const double dz = 0.25 * d, edge = 2.0;
    const long slabs = static_cast<long>(std::ceil((zmax - zlo) / dz)) + 1;
    std::vector<double> volume(slabs, 0.0);
    for (Index i = 0; i < n; ++i) {
        const double z = p.position[i].z(), r = 0.5 * p.diameter[i];
        const long k0 = std::max(0L, static_cast<long>((z - r - zlo) / dz));
        const long k1 = std::min(slabs - 1, static_cast<long>((z + r - zlo) / dz));
        for (long k = k0; k <= k1; ++k) volume[k] += slabVolume(z, r, zlo + k * dz, zlo + (k + 1) * dz);
    }
    const auto band = [&](double z1, double z2) {
        double v = 0.0;
        for (Index i = 0; i < n; ++i) v += slabVolume(p.position[i].z(), 0.5 * p.diameter[i], z1, z2);
        return v / (area * (z2 - z1));
    };
    out.referenceFraction = band(zlo + edge * d, zlo + (edge + 3.0) * d);
    double H = 0.0;
    for (long k = 0; k < slabs; ++k)
        if (volume[k] / (area * dz) >= 0.5 * out.referenceFraction) H = (k + 0.5) * dz;
    out.heightOverD = H / d;
    const double z1 = zlo + edge * d, z2 = zlo + H - edge * d;
    out.bulkFraction = band(z1, z2);
    const std::vector<int> contacts = contactCounts(sim);
    long sum = 0;
    for (Index i = 0; i < n; ++i)
        if (p.position[i].z() >= z1 && p.position[i].z() <= z2) {
            ++out.bulkCentres;
            sum += contacts[i];
        }
    out.bulkCoordination = out.bulkCentres > 0 ? double(sum) / out.bulkCentres : 0.0;
    return out;
}

long residentBytes()
{
    long pages = 0, resident = 0;
    std::ifstream statm("/proc/self/statm");
    statm >> pages >> resident;
    return resident * sysconf(_SC_PAGESIZE);
}

long peakResidentBytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss * 1024L; // Linux: KiB
}

void releaseFreeMemory() { malloc_trim(0); }

} // namespace bench
