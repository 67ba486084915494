#include "magDEM/scene/PairKernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace magDEM {

void PairBlock::reserve(std::size_t entries)
{
    if (near.size() >= entries) return;
    near.resize(entries);
    opened.resize(entries);
    r.resize(entries);
    invR.resize(entries);
    radial.resize(entries);
    vectorForce.resize(entries);
}

namespace {

constexpr Index blockRows = 64;
constexpr Index prefetchDistance = 16; // list entries

struct BlockRange {
    Index first, last; // rows
};

// Pass 1: branch-free compaction (write always, advance on a hit) of the
// pairs within reach; with contact, the open contacts whose spring is set.
// Compiled for monodisperse scenes (constant reach, no diameter read) and
// others, with and without prefetching (prefetchAbove), with and without
// contact.
template <bool Monodisperse, bool Prefetch, bool Cont>
void keepPairsInReach(const Particles& p, const Domain& domain, const NeighbourList& list,
                      const PairLoop& loop, BlockRange rows, PairBlock& b, Index& released)
{
    const Index* const offsets = list.offsets().data();
    const Index* const neighbours = list.neighbours().data();
    const Vec3* const history = list.history().data();
    const Vec3* const x = p.position.data();
    const Index lastEntry = list.offsets()[p.size()] - 1;
    const Vec3 L = domain.length();
    const double Lx = L.x(), Ly = L.y();
    const double inf = std::numeric_limits<double>::infinity(); // bounded axis: no image
    const double halfLx = domain.periodicX ? 0.5 * Lx : inf;
    const double halfLy = domain.periodicY ? 0.5 * Ly : inf;
    const bool acrossGaps = loop.acrossGaps();
    // monodisperse: one contact distance and reach for all pairs
    const double uniformContact = Monodisperse ? 2.0 * loop.uniform->radius : 0.0;
    const double uniformReach = acrossGaps ? loop.cutoffFactor * uniformContact : uniformContact;
    const double uniformContact2 = uniformContact * uniformContact;
    const double uniformReach2 = uniformReach * uniformReach;
    Index kept = 0;
    released = 0;
    for (Index i = rows.first; i < rows.last; ++i) {
        const Vec3 xi = x[i];
        const double ai = Monodisperse ? 0.0 : 0.5 * p.diameter[i];
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            // Large scenes: fetch the position of a later column ahead of use.
            if constexpr (Prefetch)
                __builtin_prefetch(&x[neighbours[std::min(k + prefetchDistance, lastEntry)]]);
            const Vec3 d = xi - x[j];
            const Vec3 rij(periodicImage(d.x(), Lx, halfLx), periodicImage(d.y(), Ly, halfLy), d.z());
            const double r2 = rij.squaredNorm();
            double contact2 = uniformContact2, reach2 = uniformReach2;
            if constexpr (!Monodisperse) {
                const double contactDistance = ai + 0.5 * p.diameter[j];
                const double reach = acrossGaps ? loop.cutoffFactor * contactDistance : contactDistance;
                contact2 = contactDistance * contactDistance;
                reach2 = reach * reach;
            }
            b.near[kept] = {rij, r2, i, k};
            kept += r2 < reach2;
            if constexpr (Cont) {
                b.opened[released] = k;
                released += (r2 >= contact2) & springSet(history[k]);
            }
        }
    }
    b.kept = kept;
}

// What every law stage reads: |rij| and its inverse.
void prepareStages(PairBlock& b)
{
    for (Index c = 0; c < b.kept; ++c) {
        b.r[c] = std::sqrt(b.near[c].r2);
        b.invR[c] = 1.0 / b.r[c];
    }
}

void runStages(const std::vector<PairStage>& stages, PairBlock& b)
{
    bool first = true;
    for (const PairStage& stage : stages) {
        stage.run(stage.evaluator, b, first);
        first = false;
    }
}

// The rolling resistance torque (doc/models/rollingResistance.md, RR3) on i
// of a contact of i and j, added to both beads (-M_r on j). Monodisperse:
// I_r = I/2 from i's mass alone.
void addRollingTorque(const Particles& p, Vec3* const torque, const RollingResistance& rolling,
                      bool monodisperse, Index i, Index j, double ai, double aj, const Vec3& normal,
                      double normalForce, double dt)
{
    const double Ii = sphereMomentOfInertia(p.mass[i], 2.0 * ai);
    const double inertia = monodisperse ? 0.5 * Ii
                                        : RollingResistance::pairInertia(Ii, sphereMomentOfInertia(p.mass[j], 2.0 * aj));
    const Vec3 moment = rolling.torque(normal, p.angularVelocity[i] - p.angularVelocity[j], normalForce,
                                       RollingResistance::pairRadius(ai, aj), inertia, dt);
    torque[i] += moment;
    torque[j] -= moment;
}

// The final stage: the laws' force of each kept pair, plus its contact force
// (Cont; with Rot its torques, with Roll the rolling resistance), applied to
// both beads. Returns the largest overlap / allowed overlap.
template <bool AcrossGaps, bool Cont, bool Rot, bool Roll = false>
double applyPairForces(const Particles& p, Vec3* const force, [[maybe_unused]] Vec3* const torque,
                       NeighbourList& list, const PairLoop& loop, const PairBlock& b, double dt)
{
    static_assert(Cont || !Rot, "rotation acts through the contact");
    static_assert(Rot || !Roll, "rolling resistance acts with rotation");
    const Index* const neighbours = list.neighbours().data();
    Vec3* const history = list.history().data();
    const Vec3* const v = p.velocity.data();
    [[maybe_unused]] const Vec3* const w = p.angularVelocity.data();
    const UniformPair* const uniform = loop.uniform;
    const bool central = !loop.centralStages.empty(), vector = !loop.vectorStages.empty();
    double maxOverlapRatio = 0.0;
    for (Index c = 0; c < b.kept; ++c) {
        const Vec3& rij = b.near[c].rij;
        const double r2 = b.near[c].r2;
        const Index i = b.near[c].i;
        const Index k = b.near[c].k;
        const Index j = neighbours[k];
        Vec3 f = Vec3::Zero();
        if constexpr (AcrossGaps) {
            if (central) f += (b.radial[c] / b.r[c]) * rij;
            if (vector) f += b.vectorForce[c];
        }
        if constexpr (Cont) {
            const double ai = uniform ? uniform->radius : 0.5 * p.diameter[i];
            const double aj = uniform ? uniform->radius : 0.5 * p.diameter[j];
            const double contactDistance = ai + aj;
            if (!AcrossGaps || r2 < contactDistance * contactDistance) {
                const double r = AcrossGaps ? b.r[c] : std::sqrt(r2);
                const double invR = AcrossGaps ? b.invR[c] : 1.0 / r;
                const double overlap = contactDistance - r;
                const Vec3 normal = rij * invR;
                const auto contactForce = [&](const Contact::PairCoefficients& coefficients)
                                              __attribute__((always_inline)) -> Vec3 {
                    if constexpr (Rot) {
                        // (R1) lever arms to the contact point, (R2) its
                        // relative velocity, (R3) the torques.
                        // Monodisperse: both lever arms are one.
                        const double leverI = ai - 0.5 * overlap, leverJ = aj - 0.5 * overlap;
                        const Vec3 spin = uniform ? Vec3(leverI * (w[i] + w[j]))
                                                  : Vec3(leverI * w[i] + leverJ * w[j]);
                        const Vec3 vContact = v[i] - v[j] - spin.cross(normal);
                        const Contact::Parts parts = loop.contact->forceParts(
                            coefficients, normal, overlap, vContact, history[k], dt);
                        const Vec3 moment = parts.tangential.cross(normal);
                        const Vec3 torqueI = leverI * moment;
                        torque[i] += torqueI;
                        torque[j] += uniform ? torqueI : Vec3(leverJ * moment);
                        if constexpr (Roll)
                            addRollingTorque(p, torque, loop.contact->rollingResistance(), uniform != nullptr,
                                             i, j, ai, aj, normal, parts.normal.dot(normal), dt);
                        return parts.normal + parts.tangential;
                    } else {
                        return loop.contact->force(coefficients, normal, overlap, v[i] - v[j], history[k], dt);
                    }
                };
                double overlapRatio;
                if (uniform) {
                    f += contactForce(uniform->contact);
                    overlapRatio = overlap * uniform->inverseAllowedOverlap;
                } else {
                    const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
                    f += contactForce(loop.contact->coefficients(ai, aj, meff));
                    const double dij = 4.0 * ai * aj / contactDistance; // harmonic mean diameter
                    overlapRatio = overlap / (loop.allowedOverlapFraction * dij);
                }
                maxOverlapRatio = std::max(maxOverlapRatio, overlapRatio);
            }
        }
        force[i] += f;
        force[j] -= f;
    }
    return maxOverlapRatio;
}

using KeepPairs = void (*)(const Particles&, const Domain&, const NeighbourList&, const PairLoop&, BlockRange,
                          PairBlock&, Index&);

template <bool Monodisperse, bool Prefetch>
KeepPairs keepPairsWithContactOr(bool contact)
{
    return contact ? &keepPairsInReach<Monodisperse, Prefetch, true> : &keepPairsInReach<Monodisperse, Prefetch, false>;
}

KeepPairs keepPairsFor(bool monodisperse, bool prefetch, bool contact)
{
    if (monodisperse) return prefetch ? keepPairsWithContactOr<true, true>(contact) : keepPairsWithContactOr<true, false>(contact);
    return prefetch ? keepPairsWithContactOr<false, true>(contact) : keepPairsWithContactOr<false, false>(contact);
}

using FinalStage = double (*)(const Particles&, Vec3*, Vec3*, NeighbourList&, const PairLoop&,
                              const PairBlock&, double);

FinalStage finalStageFor(const PairLoop& loop)
{
    const bool gaps = loop.acrossGaps(), contact = loop.contact != nullptr;
    const bool rotation = contact && loop.rotation;
    const bool rolling = rotation && loop.contact->rollingResistance().on();
    if (rolling) return gaps ? &applyPairForces<true, true, true, true> : &applyPairForces<false, true, true, true>;
    if (!gaps) return rotation ? &applyPairForces<false, true, true> : &applyPairForces<false, true, false>;
    if (!contact) return &applyPairForces<true, false, false>;
    return rotation ? &applyPairForces<true, true, true> : &applyPairForces<true, true, false>;
}

} // namespace

double accumulatePairForces(const Particles& p, Vec3* const force, Vec3* const torque, Index firstRow,
                            Index lastRow, const Domain& domain, NeighbourList& list,
                            const PairLoop& loop, double dt, PairBlock& block)
{
    if (loop.empty()) return 0.0;
    const Index* const offsets = list.offsets().data();
    Vec3* const history = list.history().data();
    const FinalStage applyForces = finalStageFor(loop);
    const bool prefetch = p.size() > prefetchAbove;
    const auto keep = keepPairsFor(loop.uniform != nullptr, prefetch, loop.contact != nullptr);
    block.neighbours = list.neighbours().data();
    block.diameter = p.diameter.data();
    block.uniformRadius = loop.uniform ? loop.uniform->radius : 0.0;
    double maxOverlapRatio = 0.0;
    for (Index first = firstRow; first < lastRow; first += blockRows) {
        const Index last = std::min(lastRow, first + blockRows);
        block.reserve(static_cast<std::size_t>(offsets[last] - offsets[first]));
        Index released = 0;
        keep(p, domain, list, loop, {first, last}, block, released);
        // Contact open: the tangential spring is released (written only if
        // set, so open pairs leave their cache lines clean).
        for (Index c = 0; c < released; ++c) history[block.opened[c]].setZero();
        if (loop.acrossGaps()) {
            prepareStages(block);
            runStages(loop.centralStages, block);
            runStages(loop.vectorStages, block);
        }
        maxOverlapRatio = std::max(maxOverlapRatio, applyForces(p, force, torque, list, loop, block, dt));
    }
    return maxOverlapRatio;
}

} // namespace magDEM
