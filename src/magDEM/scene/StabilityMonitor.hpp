// magDEM: tells an unstable trajectory after a step and stops it with a
// diagnosis: the particle, what went wrong, the largest force model on it,
// the step and the remedies the case has not taken (doc/theory/integrators.md).
#pragma once

#include "magDEM/core/Types.hpp"

#include <stdexcept>
#include <string>

namespace magDEM {

class Simulation;

// Thrown when the trajectory becomes unphysical; the message names the
// particle, the force model, the step and a remedy.
class InstabilityError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace stability {

// A non-finite position or velocity, or a stride |v| dt / d above 1/2.
void checkStrides(const Simulation& sim);
// An overlap of 20 allowed overlaps or more (largestRatio: the step's
// largest overlap / allowed overlap): the worst contact, pair or medium,
// looked up in the neighbour list.
void checkOverlaps(const Simulation& sim, double largestRatio);
[[noreturn]] void report(const Simulation& sim, Index i, const std::string& what);

} // namespace stability

} // namespace magDEM
