// magDEM: the engine state (SimulationState.hpp) as a text file beside the
// particle state, <time>/uniform/magDEM/engineState.dat in a case:
//
//   # magDEM engine state
//   version 1
//   time 0.0010000000000000002        (one "key value" line per scalar)
//   ...
//   drag 1                            (whether rows carry beta)
//   particles 2                       (then one row per particle, storage order:)
//   7 fx fy fz tx ty tz sx sy sz lx ly lz ux uy uz beta
//   integrator 3 7                    (known steps, arrays; one row per particle:)
//   7 x y z ...                       (id, 3 values per array)
//   pairSprings 1                     (then id id sx sy sz)
//   end
//
// (s: spring at the filter medium, l: position at the list's last build, u:
// liquid velocity, beta: drag coefficient.) Every value with 17 significant
// digits, so a restart continues to the last bit; written atomically
// (AtomicFile.hpp).
#pragma once

#include "magDEM/scene/SimulationState.hpp"

#include <string>

namespace magDEM {

void writeEngineState(const std::string& path, const SimulationState& state);

// Throws std::runtime_error naming the file and line of anything malformed.
SimulationState readEngineState(const std::string& path);

} // namespace magDEM
