// magDEM: O(N^2) all-pairs search, the reference for the neighbour search.
//
// Algorithm
//   For every pair i < j (storage indices), the separation of the wrapped
//   positions is tried against the 3 x 3 lateral periodic images (shifts of
//   -L, 0, +L along each periodic axis) and the pair is reported if any image
//   is closer than `radius`. This does not rely on the minimum-image
//   convention, so it checks the linked-cell search independently. Meant for
//   tests and validation only: it costs N^2 / 2 distance evaluations.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

#include <utility>
#include <vector>

namespace magDEM {

// All pairs (i, j), i < j, with some periodic image closer than radius,
// sorted by i then j.
std::vector<std::pair<Index, Index>> bruteForcePairs(const Particles& particles,
                                                     const Domain& domain, double radius);

} // namespace magDEM
