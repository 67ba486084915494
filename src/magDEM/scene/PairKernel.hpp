// magDEM: the pair loop, compiled once per combination of active pair laws.
//
// The active set is resolved once per scene (Simulation picks the
// instantiation); inside the loop there is no virtual call and no test of a
// switched-off law, so the compiler inlines only the arithmetic a scene needs.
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
#include <vector>

namespace magDEM {

struct PairLaws {
    const VanDerWaals* vanDerWaals;
    const DoubleLayer* doubleLayer;
    const Dipole* dipole;
    const Contact* contact;
    const std::vector<double>* moment; // dipole moment magnitudes [A m^2]
    Vec3 momentDirection;
    double cutoffFactor;               // pair cut-off = cutoffFactor (a_i + a_j)
    double allowedOverlapFraction;     // for the overlap diagnosis
};

// Adds every active pair force to p.force (Newton's third law applied).
// Returns the largest overlap / allowed overlap seen.
template <bool VdW, bool DL, bool Dip, bool Cont>
double accumulatePairForces(Particles& p, const Domain& domain, NeighbourList& list,
                            const PairLaws& laws, double dt)
{
    double maxOverlapRatio = 0.0;
    const Index n = p.size();
    const auto& offsets = list.offsets();
    const auto& neighbours = list.neighbours();
    auto& history = list.history();
    for (Index i = 0; i < n; ++i) {
        const Vec3 xi = p.position[i];
        const double ai = 0.5 * p.diameter[i];
        Vec3 fi = Vec3::Zero();
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const Vec3 rij = domain.minimumImage(xi - p.position[j]);
            const double r2 = rij.squaredNorm();
            const double aj = 0.5 * p.diameter[j];
            const double contactDistance = ai + aj;
            Vec3 f = Vec3::Zero();
            if constexpr (VdW || DL || Dip) {
                const double rc = laws.cutoffFactor * contactDistance;
                if (r2 < rc * rc) {
                    const double r = std::sqrt(r2);
                    double radial = 0.0;
                    if constexpr (VdW) radial += laws.vanDerWaals->radialForce(r, ai, aj);
                    if constexpr (DL) radial += laws.doubleLayer->radialForce(r, ai, aj);
                    f += (radial / r) * rij;
                    if constexpr (Dip)
                        f += laws.dipole->forceAligned(rij, (*laws.moment)[i], (*laws.moment)[j],
                                                       laws.momentDirection);
                }
            }
            if constexpr (Cont) {
                if (r2 < contactDistance * contactDistance) {
                    const double r = std::sqrt(r2);
                    const double overlap = contactDistance - r;
                    const Vec3 normal = rij / r;
                    const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
                    f += laws.contact->force(normal, overlap, p.velocity[i] - p.velocity[j], meff,
                                             ai, aj, history[k], dt);
                    const double dij = 4.0 * ai * aj / contactDistance; // harmonic mean diameter
                    maxOverlapRatio = std::max(maxOverlapRatio,
                                               overlap / (laws.allowedOverlapFraction * dij));
                } else {
                    history[k].setZero(); // contact open: the tangential spring is released
                }
            }
            fi += f;
            p.force[j] -= f;
        }
        p.force[i] += fi;
    }
    return maxOverlapRatio;
}

} // namespace magDEM
