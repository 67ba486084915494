#include "magDEM/scene/Walls.hpp"

#include "magDEM/scene/PairKernel.hpp"

#include <algorithm>
#include <cmath>

namespace magDEM {

namespace {
Contact::Params frictionless(Contact::Params params)
{
    params.muStatic = params.muDynamic = 0.0;
    return params;
}
} // namespace

Walls::Walls(const WallSettings& walls, const Contact::Params& contact, bool rotation, Index particleCount)
    : walls_(walls), medium_(contact), surface_(frictionless(contact)), rotation_(rotation),
      springs_(particleCount, Vec3::Zero())
{
}

Vec3 Walls::forceOn(const Particles& p, Index i, const Domain& box, const UniformPair* uniform, double dt,
                    Vec3& filterSpring, Vec3& torque) const
{
    const double a = 0.5 * p.diameter[i];
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    Vec3 f = Vec3::Zero();
    if (walls_.filterMedium) {
        const double overlap = a - (x.z() - box.lo.z());
        if (overlap > 0.0) {
            const auto c = uniform ? uniform->wall : medium_.wallCoefficients(a, p.mass[i]);
            const bool noSlip = !walls_.filterMediumSliding;
            if (rotation_) {
                // The contact point lies on the wall plane (rotation.md, R7).
                const double lever = a - overlap;
                const Vec3 vContact = v - lever * p.angularVelocity[i].cross(Vec3::UnitZ());
                const Contact::Parts parts = medium_.forceParts(c, Vec3::UnitZ(), overlap, vContact,
                                                                filterSpring, dt, !noSlip);
                torque += lever * parts.tangential.cross(Vec3::UnitZ());
                torque += mediumRollingTorque(p, i, parts.normal.z(), dt);
                f += parts.normal + parts.tangential;
            } else {
                f += medium_.wallForce(c, Vec3::UnitZ(), overlap, v, filterSpring, dt, noSlip);
            }
        } else {
            filterSpring.setZero();
        }
    }
    if (walls_.liquidSurface) {
        const double overlap = a - (box.hi.z() - x.z());
        if (overlap > 0.0) {
            const auto c = uniform ? uniform->surface : surface_.wallCoefficients(a, p.mass[i]);
            Vec3 noSpring = Vec3::Zero(); // frictionless: no tangential spring, no torque
            const Vec3 vRel = v - surfaceVelocity_ * Vec3::UnitZ(); // the surface moves
            f += surface_.wallForce(c, -Vec3::UnitZ(), overlap, vRel, noSpring, dt, false);
        }
    }
    return f;
}

Vec3 Walls::mediumRollingTorque(const Particles& p, Index i, double normalForce, double dt) const
{
    const RollingResistance& rolling = medium_.rollingResistance();
    if (!rolling.on()) return Vec3::Zero();
    // The medium at rest with infinite inertia: R_r = a, I_r = I (rollingResistance.md, RR2, RR3).
    return rolling.torque(Vec3::UnitZ(), p.angularVelocity[i], normalForce, 0.5 * p.diameter[i],
                          sphereMomentOfInertia(p.mass[i], p.diameter[i]), dt);
}

double Walls::addForces(Particles& p, const Domain& box, const NeighbourList& list,
                        const UniformPair* uniform, double dt)
{
    // Only the candidates can touch a wall: two height tests each, and the
    // spring of a filter-medium contact that just opened is released
    // (written only if set).
    if (list.rebuildCount() != candidatesBuild_
        || std::abs(box.hi.z() - candidatesSurface_) > 0.25 * list.skin())
        collectCandidates(p, box, list);
    const bool filter = walls_.filterMedium, surface = walls_.liquidSurface;
    const double zlo = box.lo.z(), zhi = box.hi.z();
    double maxOverlapRatio = 0.0;
    for (const Index i : candidates_) {
        const double a = 0.5 * p.diameter[i];
        const double z = p.position[i].z();
        if ((filter && z - zlo < a) || (surface && zhi - z < a)) {
            p.force[i] += forceOn(p, i, box, uniform, dt, springs_[i], p.torque[i]);
            if (filter && z - zlo < a)
                maxOverlapRatio = std::max(maxOverlapRatio, (a - (z - zlo)) / medium_.wallAllowedOverlap(a));
        }
        else if (springSet(springs_[i]))
            springs_[i].setZero();
    }
    return maxOverlapRatio;
}

void Walls::collectCandidates(const Particles& p, const Domain& box, const NeighbourList& list)
{
    // Until the neighbour list's next build no particle moves more than
    // skin / 2 (its rebuild criterion), and the candidates are collected
    // again once the liquid surface has moved skin / 4: a particle farther
    // than a + skin from both walls now touches neither before then. A
    // particle whose wall spring is still set stays a candidate until it is
    // released. (Skin 0: the list is rebuilt whenever a particle moves.)
    const bool filter = walls_.filterMedium, surface = walls_.liquidSurface;
    const double zlo = box.lo.z(), zhi = box.hi.z();
    const double margin = list.skin();
    candidates_.clear();
    for (Index i = 0; i < p.size(); ++i) {
        const double reach = 0.5 * p.diameter[i] + margin;
        const double z = p.position[i].z();
        if ((filter && z - zlo < reach) || (surface && zhi - z < reach) || springSet(springs_[i]))
            candidates_.push_back(i);
    }
    candidatesBuild_ = list.rebuildCount();
    candidatesSurface_ = zhi;
}

void Walls::permute(const std::vector<Index>& order)
{
    permuteValues(springs_, order);
}

} // namespace magDEM
