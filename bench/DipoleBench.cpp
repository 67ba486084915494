// magDEM benchmark: point dipoles of fixed orientation, the scene of LAMMPS's
// in.dipole (bench/peers/lammps/in.dipole and bench/peers/runLammpsDipole).
//
// Same as the peer: N spheres at volume fraction 0.1 in a cube of edge
// (N pi/6/0.1)^(1/3) d, dipole moments all along +z (never rotated), the
// dipole force cut at 3 d centre to centre, a neighbour skin of 0.3 d,
// --equilibrate untimed steps, then --steps timed steps.
// Different from the peer, in magDEM's own terms:
//   - the beads of the reference scene (d = 5 um, rho_s = 1400 kg/m^3) in
//     water at B = 0.05 T (Langevin M(B), M_eff = 0.39 M), dt = 1e-6 s;
//   - the short-range repulsion is magDEM's contact (forceScale mode, the
//     reference defaults), not a WCA potential; the LAMMPS Langevin
//     thermostat's friction is the Stokes drag (liquid at rest), and there is
//     no thermal noise (magDEM has no Brownian force);
//   - z is bounded by the two walls of a magDEM scene (filter medium below,
//     liquid surface above), x and y are periodic (LAMMPS: periodic in z too);
//   - no gravity, no field gradient, no van der Waals or double layer.
// Start: random sequential insertion (no overlap), so no push-off is needed.
//
// --dipoles induced: the moments induced by the local field
// (doc/models/inducedDipoles.md), solved at the slow cadence or, with
// --inducedSolve everyStep, at every step; the part column then reads
// dipole-induced-slowCadence or dipole-induced-everyStep.
//
//   magDEMBenchDipole [--n 10000] [--steps 2000] [--equilibrate 1000] [--reps 3] [--seed 1]
//       [--threads 1] [--dipoles fixed|induced] [--inducedSolve slowCadence|everyStep]
#include "BenchSupport.hpp"

#include "magDEM/scene/Insertion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

using namespace magDEM;

namespace {
// The slow cadence's error: the moments held since the last solve against
// a solve at the positions of the step before the next one, as a fraction
// of the largest moment, next to the induced part itself (the moments
// less those of the applied field).
void printHeldMomentChange(Simulation& sim, const std::string& part)
{
    const SceneSettings& s = sim.settings();
    while ((sim.stepCount() + 1) % s.integration.slowInterval != 0) sim.step();
    const auto law = makeMagnetisationLaw(s.magnetisationLaw, s.magnetisation);
    const Vec3 B0 = s.field.fluxDensity * s.field.direction;
    const InducedDipoleSolver solver(*law, s.solidDensity, s.dipoleMagnetisationFraction, B0, s.inducedDipoles);
    std::vector<Vec3> fresh = sim.momentVectors();
    SerialCommunicator serial;
    const Domain box = sim.pairDomain();
    solver.solve({sim.particles(), box, sim.neighbourList(), sim.ownedCount(), s.neighbours.cutoffDiameters},
                 fresh, serial, [](std::vector<Vec3>&) {});
    double held = 0.0, inducedPart = 0.0, largest = 0.0;
    for (Index i = 0; i < sim.ownedCount(); ++i) {
        held = std::max(held, (fresh[i] - sim.momentVectors()[i]).norm());
        inducedPart = std::max(inducedPart, (fresh[i] - solver.moment(sim.particles().diameter[i], B0)).norm());
        largest = std::max(largest, fresh[i].norm());
    }
    std::cout << "# " << part << ": moments held " << s.integration.slowInterval - 1
              << " steps differ from a solve at the current positions by " << held / largest
              << " of the largest moment; the induced part is " << inducedPart / largest << "\n";
}
} // namespace

int main(int argc, char** argv)
{
    const bench::Options opt(argc, argv);
    const long n = opt.integer("n", 10000);
    const long steps = opt.integer("steps", 2000);
    const long equilibrate = opt.integer("equilibrate", 1000);
    const int reps = static_cast<int>(opt.integer("reps", 3));
    const std::uint64_t seed = static_cast<std::uint64_t>(opt.integer("seed", 1));
    const int threads = static_cast<int>(opt.integer("threads", 1));
    const std::string dipoles = opt.get("dipoles", "fixed");
    const std::string inducedSolve = opt.get("inducedSolve", "slowCadence");
    if ((dipoles != "fixed" && dipoles != "induced") || (inducedSolve != "slowCadence" && inducedSolve != "everyStep")) {
        std::cerr << "magDEMBenchDipole: --dipoles fixed|induced, --inducedSolve slowCadence|everyStep expected\n";
        return 1;
    }

    SceneSettings s; // the reference scene, then:
    const double d = 5e-6, fraction = 0.1;
    const double edge = std::cbrt(n * constants::pi / 6.0 / fraction) * d;
    s.domain.lo = Vec3::Zero();
    s.domain.hi = Vec3(edge, edge, edge);
    s.models.gravity = s.models.magneticGradient = false;
    s.pairLaw<VanDerWaals>().on = s.pairLaw<DoubleLayer>().on = false;
    s.models.drag = s.pairLaw<Dipole>().on = s.models.contact = true;
    s.field.fluxDensity = 0.05;
    s.field.gradient = 0.0;
    s.integration.timeStep = 1e-6;
    s.neighbours.cutoffDiameters = 3.0;
    s.neighbours.skinDiameters = 0.3;
    s.threads = threads;
    const bool induced = dipoles == "induced";
    if (induced) {
        s.inducedDipoles.moments = DipoleMoments::induced;
        s.inducedDipoles.solve = inducedSolve == "everyStep" ? InducedSolve::everyStep : InducedSolve::slowCadence;
    }
    const std::string part = induced ? "dipole-induced-" + inducedSolve : "dipole";

    InsertionSettings insert;
    insert.diameter = d;
    insert.solidDensity = s.solidDensity;
    insert.count = n;
    insert.seed = seed;
    const Particles start = insertRandom(s.domain, insert);
    std::cout << "# magDEM dipole benchmark: N = " << n << ", box edge " << edge / d
              << " d, volume fraction " << fraction << ", threads " << threads << "\n";

    for (int rep = 1; rep <= reps; ++rep) {
        Simulation sim(s, start);
        for (long k = 0; k < equilibrate; ++k) sim.step();
        const long builds = sim.neighbourList().rebuildCount();
        bench::printResult(part, n, threads, steps, rep, bench::timeSteps(sim, steps));
        if (induced)
            std::cout << "# " << part << ": last solve " << sim.lastInducedSolve().iterations
                      << " iterations, residual " << sim.lastInducedSolve().residual << "\n";
        if (rep == 1) {
            if (induced && s.inducedDipoles.solve == InducedSolve::slowCadence) printHeldMomentChange(sim, part);
            bench::printListStatistics(part, sim);
            std::cout << "# dipole: " << sim.neighbourList().rebuildCount() - builds
                      << " list builds in the timed steps (slowInterval "
                      << s.integration.slowInterval << ")\n";
        }
    }
    return 0;
}
