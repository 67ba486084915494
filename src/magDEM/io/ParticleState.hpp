// magDEM: the particle state as a plain text table, for restarts and for
// post-processing of written time directories:
//
//   # magDEM particle state: id x y z vx vy vz d wx wy wz (SI units)
//   0 1.25e-05 ... 5e-06 0 0 0
//
// (w: the angular velocity, rad/s; a row without it, as written before
// rotation existed, reads as w = 0.) Values are written with 17 significant
// digits, so a restart continues from the same positions and velocities to
// the last bit. Rows are in storage order (a spatial sort permutes it; the
// pair forces are summed in that order). The rest of the engine's state
// (contact and integrator history, clock, neighbour list) is in
// EngineState.hpp. Written atomically (AtomicFile.hpp).
#pragma once

#include "magDEM/core/Particles.hpp"

#include <string>

namespace magDEM {

void writeParticleState(const std::string& path, const Particles& particles);

// Masses from the solid density. Throws std::runtime_error naming the file
// and line on a malformed row.
Particles readParticleState(const std::string& path, double solidDensity);

} // namespace magDEM
