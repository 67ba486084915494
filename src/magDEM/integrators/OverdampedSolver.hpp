// magDEM: the linear system of an implicit step of overdamped beads.
//
// Description
//     doc/theory/integrators.md (O1)-(O3). Without inertia every bead obeys
//     beta_i (v_i - u_i) = F_i. A backward Euler step of length dt with the
//     contact forces linearised about the start of the step gives, for the
//     displacements dx_i,
//
//         beta_i/dt dx_i + sum_c M_c (dx_i - dx_c) = b_i            (O2)
//         M_c = (k_N + eta_N/dt) n n^T + (k_T + eta_T/dt) (I - n n^T)
//
//     over the contacts c of bead i (dx_c: the other bead's displacement,
//     or the wall's, prescribed). b_i = beta_i u_i + F_i holds every force
//     at the start of the step (the contacts' elastic part). The matrix is
//     symmetric positive definite (every k, eta >= 0): it is solved by
//     conjugate gradients, matrix-free from the contact list, with the 3x3
//     diagonal blocks as preconditioner.
//
// Usage
//     OverdampedSolver solver;
//     dx = warm start;      // e.g. the last step's displacements, scaled
//     bool ok = solver.solve(beta, frozen, b, contacts, dt, dx);
#pragma once

#include "magDEM/core/Types.hpp"

#include <vector>

namespace magDEM {

// A contact of the network at the start of a step: a pair, or a bead and a wall.
struct NetworkContact {
    static constexpr Index wall = -1;
    Index i, j;                 // j = wall: a wall
    Vec3 normal;                // unit, from j (or the wall) to i
    double normalStiffness;     // k_N, N/m
    double normalDamping;       // eta_N, N s/m
    double tangentialStiffness; // k_T (sliding or frictionless: 0), N/m
    double tangentialDamping;   // eta_T, N s/m
    Vec3 wallVelocity;          // a wall's velocity (the moving liquid surface), m/s
    Vec3 spring;                // tangential displacement xi at the start, m
    Vec3* history;              // where xi is kept (nullptr: frictionless)
    double overlap;             // lambda at the start, m
};

class OverdampedSolver {
public:
    // Solves (O2) for dx (its value on entry is the first guess); frozen
    // beads keep dx = 0 and act on their contacts as walls at rest. Beads
    // without contact take dx = dt b/beta directly; the iteration runs over
    // the beads of the network only. Returns false if it did not reach the
    // relative residual `tolerance` (or met a non-finite value).
    bool solve(const std::vector<double>& beta, const std::vector<unsigned char>& frozen,
               const std::vector<Vec3>& b, const std::vector<NetworkContact>& contacts,
               double dt, std::vector<Vec3>& dx);
    int iterations() const { return iterations_; } // of the last solve
    static constexpr double tolerance = 1e-9;

private:
    // A contact between network beads (local indices; j = wall: a wall or a frozen bead).
    struct Coupling {
        Index i, j;
        Vec3 normal;
        double along, across; // k_N + eta_N/dt, k_T + eta_T/dt
    };
    void collectCouplings(const std::vector<unsigned char>& frozen, const std::vector<Vec3>& b,
                          const std::vector<NetworkContact>& contacts, const std::vector<double>& beta,
                          double dt);
    void multiply(const std::vector<Vec3>& x, std::vector<Vec3>& y) const; // y = A x on the network
    bool conjugateGradients(std::vector<Vec3>& x);

    std::vector<Index> local_;     // bead -> network index (-1: free or frozen)
    std::vector<Index> bead_;      // network index -> bead
    std::vector<Coupling> couplings_;
    std::vector<double> diagonal_; // beta/dt of each network bead
    std::vector<Eigen::Matrix3d> blockInverse_;
    std::vector<Vec3> rhs_, x_, r_, z_, p_, q_;
    int iterations_ = 0;
};

} // namespace magDEM
