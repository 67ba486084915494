// The particle file of magFiltFoam's earlier hand-written ASCII VTK writer,
// kept as the baseline of VtkOutputBench: XML PolyData, one vertex per
// particle, point data id, diameter, velocity, force (and with rotation
// angularVelocity), every value as ASCII text.
#pragma once

#include "magDEM/core/Particles.hpp"

#include <string>

namespace bench {

// Throws std::runtime_error naming the file if it cannot be written.
void writeAsciiParticles(const magDEM::Particles& particles, const std::string& path, bool rotation);

} // namespace bench
