// magDEM: spatial sort of the particle storage along a Morton (Z-order) curve.
//
// Algorithm
//   Positions are wrapped into the primary box and binned on a CellGrid of
//   edge >= cellSize (LinkedCells.hpp; bounded axes clamp into the end
//   cells). Each particle gets the Morton key of its cell coordinates (bits of
//   ix, iy, iz interleaved, x in the lowest bit), and the particles are
//   ordered by (key, current index): cells follow the Z-order curve, the
//   particles of one cell stay contiguous and keep their relative order, and
//   sorting an already sorted set returns the identity. Z-order keeps nearby
//   cells close in memory along all three axes, so the neighbours of a
//   particle stay in cache during the pair loop. A cell size of about the
//   neighbour-list radius (or smaller: a finer curve) works well.
//
// Usage (slow cadence; the neighbour list must be rebuilt afterwards, and
// its history follows the particle ids):
//     particles.permute(spatialSortOrder(particles, domain, list.listRadius()));
//     list.update(particles, domain, true);
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"

#include <cstdint>
#include <vector>

namespace magDEM {

// Morton key of cell coordinates, each < 2^21 (higher bits are ignored).
std::uint64_t mortonKey(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz);

// Permutation for Particles::permute: new index k takes old index order[k].
std::vector<Index> spatialSortOrder(const Particles& particles, const Domain& domain,
                                    double cellSize);

} // namespace magDEM
