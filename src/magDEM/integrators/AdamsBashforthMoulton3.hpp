// magDEM: the third-order Adams-Bashforth-Moulton predictor-corrector of the
// source study (doc/theory/physics.md S12-S14), drag treated explicitly:
//   predictor  x* = x_n + h/12 (23 v_n - 16 v_{n-1} + 5 v_{n-2})
//              v* = v_n + h/12 (23 a_n - 16 a_{n-1} + 5 a_{n-2})
//   a_{n+1} = a(x*, v*)
//   corrector  v_{n+1} = v_n + h/12 (5 a_{n+1} + 8 a_n - a_{n-1})
//              x_{n+1} = x_n + h/12 (5 v_{n+1} + 8 v_n - v_{n-1})
// The first two steps start with the lower-order members of the family
// (Euler/trapezoid, then AB2/AM3). Explicit drag makes it conditionally
// stable in h/tau_p (measured in tests/magDEM/integrators).
#pragma once

#include "magDEM/integrators/Integrator.hpp"

namespace magDEM {

class AdamsBashforthMoulton3 final : public Integrator {
public:
    const char* name() const override { return "ABM3"; }
    void beginStep(Particles& p, const LinearDrag& drag, double dt) override;
    void endStep(Particles& p, const LinearDrag& drag, double dt) override;
    void permute(const std::vector<Index>& order) override;
    void reset() override { stepsKnown_ = 0; }
    // x_n, v_n, v_{n-1}, v_{n-2}, a_n, a_{n-1}, a_{n-2} (none before the first step)
    IntegratorHistory history() const override;
    void setHistory(const IntegratorHistory& history) override;

private:
    // acceleration including the explicit drag, from the current force
    static Vec3 acceleration(const Particles& p, const LinearDrag& drag, Index i);
    void ensureSize(Index n);

    // history: index 0 = step n, 1 = n-1, 2 = n-2
    std::vector<Vec3> x0_;
    std::vector<Vec3> v_[3];
    std::vector<Vec3> a_[3];
    int stepsKnown_ = 0; // how many past accelerations are valid (0..3)
};

} // namespace magDEM
