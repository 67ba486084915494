// magDEM benchmarks: shared helpers (timing, result rows, LAMMPS/LIGGGHTS
// text dumps, tiling of periodic beds, the bed's solid-fraction profile,
// memory use).
//
// Result rows have the columns of the peer scripts' results.tsv
// (bench/peers/runLiggghtsSettle, runLammpsDipole), so one
// table holds both codes:
//     code  part  N  ranks  steps  rep  loop_s  particle_steps_per_s
// printed on stdout with the prefix "RESULT\t"; every other line is
// commentary. "ranks" is the thread count for magDEM.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace bench {

using magDEM::Index;
using magDEM::Vec3;

// Command line of the form  --key value ...  (every option has a default).
class Options {
public:
    Options(int argc, char** argv);
    std::string get(const std::string& key, const std::string& fallback) const;
    double number(const std::string& key, double fallback) const;
    long integer(const std::string& key, long fallback) const;

private:
    std::map<std::string, std::string> values_;
};

class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double seconds() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

// Run `steps` steps and return the wall time [s].
double timeSteps(magDEM::Simulation& sim, long steps);

// CPU time of the process so far [s] (every thread).
double processCpuSeconds();

// One RESULT row (see the file comment).
void printResult(const std::string& part, long n, int threads, long steps, int rep,
                 double seconds);

// A periodic bed as read from a text dump: box, particles (ids from the dump).
struct Bed {
    magDEM::Domain box;
    magDEM::Particles particles;
};

// Read a LAMMPS/LIGGGHTS text dump with columns id x y z vx vy vz radius
// (any order, named in the ITEM: ATOMS line); density gives the masses.
Bed readDump(const std::string& path, double density);

// Write the LIGGGHTS 'custom' dump of in.settle (id type x y z vx vy vz
// radius c_cn), readable by bench/peers/tools/bedProfile.py and tileBed.py.
void writeDump(const std::string& path, const magDEM::Simulation& sim, long step);

// The bed repeated kx * ky times in x and y (it must be periodic there),
// as bench/peers/tools/tileBed.py does; ids are renumbered.
Bed tile(const Bed& bed, int kx, int ky);

// Particle-particle contacts (overlap > 0) of each particle, by storage index.
std::vector<int> contactCounts(const magDEM::Simulation& sim);

// "# part: mean contacts per sphere, list pairs per sphere, list builds" at the end of a run.
void printListStatistics(const std::string& part, const magDEM::Simulation& sim);

// The solid-fraction profile of bench/peers/tools/bedProfile.py (exact sphere-slab
// volumes, slabs of 0.25 d, bulk between 2 d above the floor and 2 d below
// the surface H where the profile drops to half the [2 d, 5 d] value).
struct BedProfile {
    double diameter = 0.0;       // mean diameter [m]
    double heightOverD = 0.0;    // H/d
    double bulkFraction = 0.0;   // phi_bulk
    double referenceFraction = 0.0; // phi in [2 d, 5 d]
    double bulkCoordination = 0.0;  // mean contacts of the bulk centres
    long bulkCentres = 0;
};
BedProfile bedProfile(const magDEM::Simulation& sim);

// Resident memory: now and the peak of the process [bytes].
long residentBytes();
long peakResidentBytes();
// Give freed heap pages back to the system (so residentBytes() measures live data).
void releaseFreeMemory();

} // namespace bench
