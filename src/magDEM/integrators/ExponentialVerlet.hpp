// magDEM: velocity Verlet with the linear drag integrated exactly.
//
// Strang splitting of  dv/dt = a + gamma (u - v),  gamma = beta/m:
//   v_{n+1/2} = E(v_n, a_n, h/2);  x_{n+1} = x_n + h v_{n+1/2};
//   a_{n+1} = F(x_{n+1}, v_{n+1/2})/m;  v_{n+1} = E(v_{n+1/2}, a_{n+1}, h/2)
// with the exact solution for constant a and u over a time s
//   E(v, a, s) = v exp(-gamma s) + (gamma u + a) s phi1(gamma s),
//   phi1(z) = (1 - exp(-z))/z.
// Without drag it is velocity Verlet (second order, symplectic); for
// gamma h >> 1 it relaxes to the terminal velocity u + a/gamma without the
// explicit stability limit h < 2/gamma (doc/theory/integrators.md, eq. I3).
// With rotation the angular velocities take the same half kicks,
//   omega <- omega exp(-gamma_r s) + s phi1(gamma_r s) T/I,
// gamma_r = beta_rot/I = 60 eta/(rho_s d^2) (doc/models/rotation.md, R6):
// exact for the rotational Stokes drag, omega += s T/I without it.
#pragma once

#include "magDEM/integrators/Integrator.hpp"

namespace magDEM {

class ExponentialVerlet final : public Integrator {
public:
    const char* name() const override { return "exponentialVerlet"; }
    void beginStep(Particles& p, const LinearDrag& drag, double dt) override;
    void endStep(Particles& p, const LinearDrag& drag, double dt) override;
    void permute(const std::vector<Index>&) override {}
    void reset() override {}
    bool integratesRotation() const override { return true; }
    bool movesPositionsAtEnd() const override { return false; } // endStep kicks only
    // Noted by endStep's kick, on the velocities it has just computed.
    bool stridesLookStable(const Particles&, double) const override { return stridesLookStable_; }

private:
    bool stridesLookStable_ = true;
    // Noted by beginStep: one mass and diameter, none frozen (the fast kick).
    bool uniformAndFree_ = false;
};

// phi1(z) = (1 - exp(-z))/z, accurate also for z -> 0.
double phi1(double z);

} // namespace magDEM
