// magDEM: the pair loop, composed once per force evaluation from the active
// pair laws (PairLaw.hpp, PairLawRegistry.hpp) and the contact law.
//
// Rows of the neighbour list are taken in blocks of blockRows particles.
// Pass 1, without data-dependent branches, computes the separations, keeps
// the pairs within reach (the cut-off, or contact when contact is the only
// pair law) and notes the open contacts whose tangential spring is still
// set. (A dense bed has about as many open as closed pairs in its list, so
// one pass per row would mispredict the contact test half the time.) Then
// each active law acting across a gap runs once over the kept pairs of the
// block (its stage: one compiled loop per law, no virtual call per pair):
// the central laws add to the pair's radial force, the others to its force
// vector. The final stage adds the contact force and applies the pair's
// force to both beads (Newton's third law), in list order.
//
// The force of a pair is summed as
//     f = (sum of the central laws' radial forces / r) rij + (the other laws) + contact.
//
// Compiled code grows with the number of laws N as N stages plus a fixed
// set of pass-1 and final-stage variants (not 2^N kernels).
//
// Per-pair constants: in a scene of one diameter and one mass (monodisperse)
// the contact coefficients, the contact distance and the allowed overlap are
// the same for every pair (UniformPair, computed once); otherwise they are
// computed per contact.
//
// Rotation: the contact velocity includes the spin of both spheres and the
// tangential force adds its torque to both (doc/models/rotation.md, R1-R3),
// and the contact's rolling resistance, if on, its couple
// (doc/models/rollingResistance.md, RR3).
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/forces/Contact.hpp"
#include "magDEM/forces/PairLaw.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace magDEM {

// The contact constants of a monodisperse scene (every pair alike).
struct UniformPair {
    Contact::PairCoefficients contact; // for a_i = a_j, m_i = m_j
    double radius;                     // a [m]
    double inverseAllowedOverlap;      // 1 / (allowedOverlapFraction d) [1/m]
    Contact::PairCoefficients wall;    // a particle and the filter medium (Walls)
    Contact::PairCoefficients surface; // a particle and the liquid surface (Walls)
};

// The kept pairs of one block of rows and what the stages compute for them
// (the buffers are kept from block to block and step to step).
struct PairBlock {
    struct Near {
        Vec3 rij;   // x_i - x_j, minimum image
        double r2;
        Index i, k; // row and list entry
    };
    std::vector<Near> near;
    std::vector<Index> opened;     // list entries of contacts that just opened
    std::vector<double> r, invR;   // |rij| and its inverse
    std::vector<double> radial;    // sum of the central laws' radial forces
    std::vector<Vec3> vectorForce; // sum of the other laws' forces
    Index kept = 0;
    const Index* neighbours = nullptr; // the list's columns (j of entry k)
    const double* diameter = nullptr;  // the particles' diameters
    double uniformRadius = 0.0;        // monodisperse scene: every radius

    void reserve(std::size_t entries);
    Index column(Index c) const { return neighbours[near[c].k]; }
};

// One law's stage: adds the law's force on every kept pair of the block.
struct PairStage {
    void (*run)(const void* evaluator, PairBlock& block, bool first);
    const void* evaluator;
};

namespace detail {
// Each law's stage is compiled for monodisperse scenes (one radius) and others.
// The first stage of each kind sets the sum, the others add to it.
template <class Evaluator, bool Monodisperse>
void centralStage(const void* evaluator, PairBlock& b, bool first)
{
    const Evaluator& law = *static_cast<const Evaluator*>(evaluator);
    const auto force = [&](Index c) {
        const double ai = Monodisperse ? b.uniformRadius : 0.5 * b.diameter[b.near[c].i];
        const double aj = Monodisperse ? b.uniformRadius : 0.5 * b.diameter[b.column(c)];
        return law.radialForce(b.r[c], ai, aj);
    };
    if (first)
        for (Index c = 0; c < b.kept; ++c) b.radial[c] = force(c);
    else
        for (Index c = 0; c < b.kept; ++c) b.radial[c] += force(c);
}

template <class Evaluator, bool Monodisperse>
void vectorStage(const void* evaluator, PairBlock& b, bool first)
{
    const Evaluator& law = *static_cast<const Evaluator*>(evaluator);
    const auto force = [&](Index c) {
        const Index i = b.near[c].i, j = b.column(c);
        const double ai = Monodisperse ? b.uniformRadius : 0.5 * b.diameter[i];
        const double aj = Monodisperse ? b.uniformRadius : 0.5 * b.diameter[j];
        return law.pairForce({b.near[c].rij, b.r[c], b.invR[c], ai, aj, i, j});
    };
    if (first)
        for (Index c = 0; c < b.kept; ++c) b.vectorForce[c] = force(c);
    else
        for (Index c = 0; c < b.kept; ++c) b.vectorForce[c] += force(c);
}
} // namespace detail

// The pair loop of a scene: the stages of the active laws (evaluators
// outlive the loop's use), the contact law (nullptr: off) and the constants.
struct PairLoop {
    std::vector<PairStage> centralStages;
    std::vector<PairStage> vectorStages;
    const Contact* contact = nullptr;
    bool rotation = false;              // spin in the contact (with contact only)
    double cutoffFactor = 1.0;          // pair cut-off = cutoffFactor (a_i + a_j)
    double allowedOverlapFraction = 0.0; // for the overlap diagnosis
    const UniformPair* uniform = nullptr; // monodisperse scene, else nullptr

    // Set `uniform` first: the stage is compiled for the scene's kind.
    template <class Evaluator>
    void addStage(const Evaluator& law)
    {
        if constexpr (IsCentralLaw<Evaluator>::value)
            centralStages.push_back({uniform ? &detail::centralStage<Evaluator, true>
                                             : &detail::centralStage<Evaluator, false>, &law});
        else
            vectorStages.push_back({uniform ? &detail::vectorStage<Evaluator, true>
                                            : &detail::vectorStage<Evaluator, false>, &law});
    }
    bool acrossGaps() const { return !centralStages.empty() || !vectorStages.empty(); }
    bool empty() const { return !acrossGaps() && !contact; }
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
// the rows change too), and with rotation their torques to `torque` (else
// unused). Returns the largest overlap / allowed overlap seen.
// Rows are independent, so disjoint row ranges may run concurrently, each
// into its own force array and with its own block (PairForceDriver sums
// them in a fixed order).
double accumulatePairForces(const Particles& p, Vec3* force, Vec3* torque, Index firstRow,
                            Index lastRow, const Domain& domain, NeighbourList& list,
                            const PairLoop& loop, double dt, PairBlock& block);

} // namespace magDEM
