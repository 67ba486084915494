// magDEM: initial particle configurations.
//
// Random sequential insertion: candidate centres drawn uniformly in the
// region (at least one radius from the walls in z, periodic in x and y) are
// accepted when they overlap no particle inserted before, until the target
// count is reached. Each particle's diameter is drawn from the size
// distribution (SizeDistribution.hpp) before its centre, from the same
// random stream. A grid of cells of the largest diameter makes each
// overlap test local. Same seed, same configuration.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/scene/SceneSettings.hpp"
#include "magDEM/scene/SizeDistribution.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace magDEM {

struct InsertionSettings {
    double diameter = 5e-6;            // mean diameter [m] (uniform distribution)
    double diameterSpread = 0.0;       // relative half-width of a uniform size distribution
    // The size distribution: type uniform (the default) takes diameter and
    // diameterSpread, the others their own parameters.
    SizeDistributionSettings distribution;
    double solidDensity = 1400.0;      // [kg/m^3]
    double solidFraction = 0.095;      // target c_v of the region (used when count == 0),
                                       // with the distribution's mean bead volume (P5)
    long count = 0;                    // number of particles (overrides solidFraction)
    double zMin = 0.0, zMax = 0.0;     // region in z; zMax <= zMin: the whole domain
    std::uint64_t seed = 1;
    long maxAttemptsPerParticle = 100000;
};

// Throws std::runtime_error when the target cannot be reached (too dense for
// random sequential insertion, whose jamming limit is about 0.38).
Particles insertRandom(const Domain& domain, const InsertionSettings& settings);

// The size distribution of the settings (uniform: diameter and diameterSpread).
SizeDistribution sizeDistributionOf(const InsertionSettings& settings);

// Reads "x y z d" per line (m), '#' comments allowed; densities from rho.
// Every row that is not blank or a comment holds exactly four finite
// numbers with d > 0; otherwise std::runtime_error names the file, the
// line and the row. The file's line of each particle goes to *lines if
// given.
Particles readPositions(const std::string& path, double solidDensity,
                        std::vector<long>* lines = nullptr);

// Throws std::invalid_argument, naming the particle by describe(i), when a
// centre lies outside the Domain box, a bead sinks into a wall that is on
// (filter medium, liquid surface) by more than the allowed overlap, or two
// beads overlap by more than the allowed overlap f d_ij of the contact law:
// the first step would otherwise fail far from the cause.
void checkInitialParticles(const Particles& particles, const SceneSettings& settings,
                           const std::function<std::string(Index)>& describe);

} // namespace magDEM
