// magDEM: the pair loop, compiled once per combination of active pair laws.
//
// The active set is resolved once per scene (Simulation picks the
// instantiation); inside the loop there is no virtual call and no test of a
// switched-off law, so the compiler inlines only the arithmetic a scene needs.
//
// Per-pair constants: in a scene of one diameter and one mass (monodisperse)
// the contact coefficients, the contact distance and the allowed overlap are
// the same for every pair, so Simulation computes them once
// (PairLaws::uniform) and the loop reads neither diameters nor masses of j.
// Otherwise they are computed per contact.
//
// Rotation (the template parameter Rot, only with contact): the contact
// velocity includes the spin of both spheres and the tangential force adds
// its torque to both (doc/models/rotation.md, R1-R3).
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/forces/Contact.hpp"
#include "magDEM/forces/Dipole.hpp"
#include "magDEM/forces/DoubleLayer.hpp"
#include "magDEM/forces/VanDerWaals.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace magDEM {

// The contact constants of a monodisperse scene (every pair alike).
struct UniformPair {
    Contact::PairCoefficients contact; // for a_i = a_j, m_i = m_j
    double radius;                     // a [m]
    double inverseAllowedOverlap;      // 1 / (allowedOverlapFraction d) [1/m]
    Contact::PairCoefficients wall;    // a particle and the filter medium (Simulation)
    Contact::PairCoefficients surface; // a particle and the liquid surface (Simulation)
};

struct PairLaws {
    const VanDerWaals* vanDerWaals;
    const DoubleLayer* doubleLayer;
    const Dipole* dipole;
    const Contact* contact;
    const std::vector<double>* moment; // dipole moment magnitudes [A m^2]
    double uniformDipolePrefactor;     // monodisperse: Dipole::pairPrefactor of every pair
    Vec3 momentDirection;
    double cutoffFactor;               // pair cut-off = cutoffFactor (a_i + a_j)
    double allowedOverlapFraction;     // for the overlap diagnosis
    const UniformPair* uniform;        // monodisperse scene, else nullptr
};

// Periodic minimum image along one axis of d = x_i - x_j for positions in
// the primary box (|d| < L; Simulation wraps them at construction and after
// every move): d - L if d > L/2, d + L if d < -L/2 (two compares, no
// division and no library call as in Domain::minimumImage). For such d
// it equals d - L nearbyint(d/L) except at |d| = L/2 exactly, far outside
// any cut-off (the box is at least two list radii long).
inline double periodicImage(double d, double length, double halfLength)
{
    return d - (d > halfLength ? length : 0.0) + (d < -halfLength ? length : 0.0);
}

// Whether a tangential spring is set (a component != 0, as the floating-point
// comparison: -0.0 counts as zero, NaN as set), by the bits without the sign:
// three loads, two ors and a shift instead of three compares with NaN tests.
inline bool springSet(const Vec3& h)
{
    std::uint64_t bits[3];
    std::memcpy(bits, h.data(), sizeof bits);
    return ((bits[0] | bits[1] | bits[2]) << 1) != 0;
}

// Scenes with more particles than this prefetch positions in the pair loop:
// their positions (24 B each) exceed a core's L2 cache; smaller ones stay
// in it and the prefetch would only cost instructions.
inline constexpr Index prefetchAbove = 1 << 16;

// Adds the pair forces of the list rows [firstRow, lastRow) to `force`
// (indexed like the particles; Newton's third law applied, so entries outside
// the rows change too), and with Rot their torques to `torque` (else unused).
// Returns the largest overlap / allowed overlap seen.
// Rows are independent, so disjoint row ranges may run concurrently, each
// into its own force array (Simulation sums them in a fixed order).
//
// Rows are taken in blocks of blockRows particles, each in two passes. The
// first, without data-dependent branches, computes the separations, keeps
// the pairs within reach (the cut-off, or contact when contact is the only
// pair law) and notes the open contacts whose tangential spring is still
// set; the second evaluates the laws on the kept pairs of the whole block.
// A dense bed has about as many open as closed pairs in its list, so one
// pass per row would mispredict the contact test half the time. The first
// pass is compiled for monodisperse scenes (constant reach, no diameter
// read) and others, with and without prefetching (prefetchAbove).
template <bool VdW, bool DL, bool Dip, bool Cont, bool Rot>
double accumulatePairForces(const Particles& p, Vec3* const force, [[maybe_unused]] Vec3* const torque,
                            Index firstRow, Index lastRow, const Domain& domain,
                            NeighbourList& list, const PairLaws& laws, double dt)
{
    static_assert(Cont || !Rot, "rotation acts through the contact");
    constexpr bool longRange = VdW || DL || Dip;
    constexpr Index blockRows = 64;
    constexpr Index prefetchDistance = 16; // list entries
    double maxOverlapRatio = 0.0;
    const Index* const offsets = list.offsets().data();
    const Index* const neighbours = list.neighbours().data();
    Vec3* const history = list.history().data();
    const Vec3* const x = p.position.data();
    const Vec3* const v = p.velocity.data();
    [[maybe_unused]] const Vec3* const w = p.angularVelocity.data();
    const Index lastEntry = offsets[lastRow] - 1;
    const Vec3 L = domain.length();
    const double Lx = L.x(), Ly = L.y();
    const double inf = std::numeric_limits<double>::infinity(); // bounded axis: no image
    const double halfLx = domain.periodicX ? 0.5 * Lx : inf;
    const double halfLy = domain.periodicY ? 0.5 * Ly : inf;
    const UniformPair* const uniform = laws.uniform;
    const auto radius = [&](Index i) { return uniform ? uniform->radius : 0.5 * p.diameter[i]; };

    struct Near {
        Vec3 rij;   // x_i - x_j, minimum image
        double r2;
        Index i, k; // row and list entry
    };
    std::vector<Near> near;     // kept pairs of the block
    std::vector<Index> opened;  // list entries of contacts that just opened

    for (Index first = firstRow; first < lastRow; first += blockRows) {
        const Index last = std::min(lastRow, first + blockRows);
        const auto entries = static_cast<std::size_t>(offsets[last] - offsets[first]);
        if (near.size() < entries) {
            near.resize(entries);
            opened.resize(entries);
        }

        // Pass 1: branch-free compaction (write always, advance on a hit).
        const auto compact = [&](auto uniformScene, auto prefetch) {
            constexpr bool monodisperse = decltype(uniformScene)::value;
            // monodisperse: one contact distance and reach for all pairs
            const double uniformContact = monodisperse ? 2.0 * uniform->radius : 0.0;
            const double uniformReach = longRange ? laws.cutoffFactor * uniformContact : uniformContact;
            const double uniformContact2 = uniformContact * uniformContact;
            const double uniformReach2 = uniformReach * uniformReach;
            Index kept = 0, released = 0;
            for (Index i = first; i < last; ++i) {
                const Vec3 xi = x[i];
                const double ai = monodisperse ? 0.0 : 0.5 * p.diameter[i];
                for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
                    const Index j = neighbours[k];
                    // Large scenes: fetch the position of a later column ahead of use.
                    if constexpr (decltype(prefetch)::value)
                        __builtin_prefetch(&x[neighbours[std::min(k + prefetchDistance, lastEntry)]]);
                    const Vec3 d = xi - x[j];
                    const Vec3 rij(periodicImage(d.x(), Lx, halfLx),
                                   periodicImage(d.y(), Ly, halfLy), d.z());
                    const double r2 = rij.squaredNorm();
                    double contact2 = uniformContact2, reach2 = uniformReach2;
                    if constexpr (!monodisperse) {
                        const double contactDistance = ai + 0.5 * p.diameter[j];
                        const double reach = longRange ? laws.cutoffFactor * contactDistance
                                                       : contactDistance;
                        contact2 = contactDistance * contactDistance;
                        reach2 = reach * reach;
                    }
                    near[kept] = {rij, r2, i, k};
                    kept += r2 < reach2;
                    if constexpr (Cont) {
                        opened[released] = k;
                        released += (r2 >= contact2) & springSet(history[k]);
                    }
                }
            }
            return std::pair<Index, Index>(kept, released);
        };
        const bool prefetch = p.size() > prefetchAbove;
        using Yes = std::true_type;
        using No = std::false_type;
        const auto [kept, released] = uniform ? (prefetch ? compact(Yes{}, Yes{}) : compact(Yes{}, No{}))
                                              : (prefetch ? compact(No{}, Yes{}) : compact(No{}, No{}));
        // Contact open: the tangential spring is released (written only if
        // set, so open pairs leave their cache lines clean).
        for (Index c = 0; c < released; ++c) history[opened[c]].setZero();

        // Pass 2: the laws on the kept pairs.
        for (Index c = 0; c < kept; ++c) {
            const Vec3& rij = near[c].rij;
            const double r2 = near[c].r2;
            const Index i = near[c].i;
            const Index k = near[c].k;
            const Index j = neighbours[k];
            const double ai = radius(i), aj = radius(j);
            const double contactDistance = ai + aj;
            Vec3 f = Vec3::Zero();
            // |rij| and its inverse, once per pair for all laws that need them
            [[maybe_unused]] double r = 0.0, invR = 0.0;
            if constexpr (longRange) r = std::sqrt(r2);
            if constexpr (Dip) invR = 1.0 / r;
            if constexpr (VdW || DL) {
                double radial = 0.0;
                if constexpr (VdW) radial += laws.vanDerWaals->radialForce(r, ai, aj);
                if constexpr (DL) radial += laws.doubleLayer->radialForce(r, ai, aj);
                f += (radial / r) * rij;
            }
            if constexpr (Dip) {
                const double prefactor = uniform ? laws.uniformDipolePrefactor
                                                 : Dipole::pairPrefactor((*laws.moment)[i], (*laws.moment)[j]);
                f += laws.dipole->forceAlignedFrom(rij, invR, prefactor, laws.momentDirection);
            }
            if constexpr (Cont) {
                if (!longRange || r2 < contactDistance * contactDistance) {
                    if constexpr (!longRange) r = std::sqrt(r2);
                    if constexpr (!Dip) invR = 1.0 / r;
                    const double overlap = contactDistance - r;
                    const Vec3 normal = rij * invR;
                    const auto contactForce = [&](const Contact::PairCoefficients& c)
                                                  __attribute__((always_inline)) -> Vec3 {
                        if constexpr (Rot) {
                            // (R1) lever arms to the contact point, (R2) its
                            // relative velocity, (R3) the torques.
                            // Monodisperse: both lever arms are one.
                            const double leverI = ai - 0.5 * overlap, leverJ = aj - 0.5 * overlap;
                            const Vec3 spin = uniform ? Vec3(leverI * (w[i] + w[j]))
                                                      : Vec3(leverI * w[i] + leverJ * w[j]);
                            const Vec3 vContact = v[i] - v[j] - spin.cross(normal);
                            const Contact::Parts parts = laws.contact->forceParts(
                                c, normal, overlap, vContact, history[k], dt);
                            const Vec3 moment = parts.tangential.cross(normal);
                            const Vec3 torqueI = leverI * moment;
                            torque[i] += torqueI;
                            torque[j] += uniform ? torqueI : Vec3(leverJ * moment);
                            return parts.normal + parts.tangential;
                        } else {
                            return laws.contact->force(c, normal, overlap, v[i] - v[j], history[k], dt);
                        }
                    };
                    double overlapRatio;
                    if (uniform) {
                        f += contactForce(uniform->contact);
                        overlapRatio = overlap * uniform->inverseAllowedOverlap;
                    } else {
                        const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
                        f += contactForce(laws.contact->coefficients(ai, aj, meff));
                        const double dij = 4.0 * ai * aj / contactDistance; // harmonic mean diameter
                        overlapRatio = overlap / (laws.allowedOverlapFraction * dij);
                    }
                    maxOverlapRatio = std::max(maxOverlapRatio, overlapRatio);
                }
            }
            force[i] += f;
            force[j] -= f;
        }
    }
    return maxOverlapRatio;
}

} // namespace magDEM
