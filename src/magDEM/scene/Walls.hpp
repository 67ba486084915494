// magDEM: the two walls of a filtration column — the filter medium at the
// bottom of the domain (contact with friction, no sliding unless set) and
// the liquid surface at its top (frictionless, moving with the filtrate) —
// with the medium's tangential springs and the beads that may touch them.
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/forces/Contact.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"
#include "magDEM/scene/SceneSettings.hpp"

#include <cstdint>
#include <vector>

namespace magDEM {

struct UniformPair; // PairKernel.hpp

class Walls {
public:
    Walls(const WallSettings& walls, const Contact::Params& contact, bool rotation, Index particleCount);

    // Adds the walls' forces (and with rotation the medium's torques) on
    // every bead touching them to p.force (p.torque); releases the spring of
    // a medium contact that opened. Returns the largest overlap / allowed
    // overlap at the medium.
    double addForces(Particles& p, const Domain& box, const NeighbourList& list,
                     const UniformPair* uniform, double dt);
    // Both walls' force on bead i; updates its medium spring `filterSpring`
    // and adds the medium's torque to `torque`.
    Vec3 forceOn(const Particles& p, Index i, const Domain& box, const UniformPair* uniform, double dt,
                 Vec3& filterSpring, Vec3& torque) const;

    const WallSettings& settings() const { return walls_; }
    const Contact& medium() const { return medium_; }
    const Contact& surface() const { return surface_; }
    // The liquid surface's velocity [m/s] (negative: descending).
    double surfaceVelocity() const { return surfaceVelocity_; }
    void setSurfaceVelocity(double velocity) { surfaceVelocity_ = velocity; }
    // The medium's tangential spring of each bead (storage order).
    std::vector<Vec3>& springs() { return springs_; }
    const std::vector<Vec3>& springs() const { return springs_; }
    void permute(const std::vector<Index>& order);
    // Collect the candidates again at the next evaluation (after a restore).
    void forgetCandidates() { candidatesBuild_ = -1; }

private:
    // The medium's rolling resistance torque on bead i (zero when off).
    Vec3 mediumRollingTorque(const Particles& p, Index i, double normalForce, double dt) const;
    void collectCandidates(const Particles& p, const Domain& box, const NeighbourList& list);

    WallSettings walls_;
    Contact medium_;
    Contact surface_; // frictionless
    bool rotation_;
    double surfaceVelocity_ = 0.0;
    std::vector<Vec3> springs_;
    std::vector<Index> candidates_;      // the beads that may touch a wall
    std::int64_t candidatesBuild_ = -1;  // neighbour-list build they were collected at
    double candidatesSurface_ = 0.0;     // liquid-surface height then [m]
};

} // namespace magDEM
