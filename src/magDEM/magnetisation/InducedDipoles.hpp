// magDEM: induced (mutual) dipole moments, solved self-consistently.
//
// Description
//     doc/models/inducedDipoles.md. Each bead's moment follows its local
//     field, the applied field plus the dipole fields of its neighbours
//     within the pair cut-off, through the magnetisation law:
//
//         B_i = B_0 + sum_{j, r_ij < cut} B_dip(x_i - x_j, m_j)          (I1)
//         m_i = V_i rho_s f M(|B_i|) B_i / |B_i|                         (I2)
//
//     with B_dip of Dipole::field and f the dipoleMagnetisationFraction.
//     Fixed-point iteration (Jacobi) from the moments given, until
//
//         residual = max_i |m_i^(k+1) - m_i^(k)| / max_i |m_i^(k+1)|     (I3)
//
//     is at most the tolerance; more than maxIterations throws. The moment
//     direction is free (along the local field, not only the applied one).
//
//     Distributed: the fields are summed over the half list of the owned
//     beads' rows (an owned bead sees every neighbour, owned or ghost), the
//     owned moments updated, the residual reduced over the processors and
//     the ghosts' moments set to their owners' after every iteration.
//
// Usage
//     InducedDipoleSolver solver(law, rhoS, 0.39, B0 * Vec3::UnitZ(), settings.inducedDipoles);
//     const InducedSolveReport r = solver.solve({particles, domain, list, owned, 3.0}, moments,
//                                               communicator, copyToGhosts);
#pragma once

#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/core/Types.hpp"
#include "magDEM/magnetisation/MagnetisationLaw.hpp"
#include "magDEM/neighbour/NeighbourList.hpp"
#include "magDEM/parallel/Communicator.hpp"

#include <functional>
#include <vector>

namespace magDEM {

// magnetisation/dipoles: moments of the applied field only (S6), or induced (I1)-(I3).
enum class DipoleMoments { fixed, induced };
// magnetisation/inducedSolve: at the slow cadence (every slowInterval steps,
// the moment update of physics.md 3) or at every step.
enum class InducedSolve { slowCadence, everyStep };

struct InducedDipoleSettings {
    DipoleMoments moments = DipoleMoments::fixed;
    InducedSolve solve = InducedSolve::slowCadence;
    double tolerance = 1e-8; // (I3)
    int maxIterations = 100;
};

// Throws std::invalid_argument naming the entry unless tolerance is in
// (0, 1) and maxIterations >= 1.
void checkInducedDipoleSettings(const InducedDipoleSettings& settings);

struct InducedSolveReport {
    int iterations = 0;    // fixed-point updates of the last solve
    double residual = 0.0; // (I3) of its last update
};

class InducedDipoleSolver {
public:
    // What the field sum (I1) runs over: the list's rows are those of the
    // first `owned` particles; pairs count within cutoffFactor (a_i + a_j).
    struct Scene {
        const Particles& particles;
        const Domain& domain;
        const NeighbourList& list;
        Index owned;
        double cutoffFactor;
    };
    using GhostCopy = std::function<void(std::vector<Vec3>&)>;

    InducedDipoleSolver(const MagnetisationLaw& law, double solidDensity, double dipoleFraction,
                        const Vec3& appliedField, const InducedDipoleSettings& settings);

    // Solves (I1)-(I2) starting from `moments` (one per particle, A m^2);
    // returns the iterations and residual. Throws std::runtime_error after
    // maxIterations without reaching the tolerance.
    InducedSolveReport solve(const Scene& scene, std::vector<Vec3>& moments, Communicator& communicator,
                             const GhostCopy& copyToGhosts) const;

    // (I2): the moment of a bead of `diameter` in the local field B.
    Vec3 moment(double diameter, const Vec3& B) const;

private:
    // The pairs within the cut-off and their field tensors (fixed during a solve).
    struct FieldPair {
        Index i, j;
        Vec3 n;       // (x_i - x_j) / r
        double scale; // mu_0 / (4 pi r^3)
    };
    std::vector<FieldPair> pairsInReach(const Scene& scene) const;
    // (I1) at every particle (complete at the owned ones).
    void localFields(const std::vector<FieldPair>& pairs, const std::vector<Vec3>& moments,
                     std::vector<Vec3>& fields) const;

    const MagnetisationLaw& law_;
    double solidDensity_, dipoleFraction_;
    Vec3 appliedField_;
    InducedDipoleSettings settings_;
};

} // namespace magDEM
