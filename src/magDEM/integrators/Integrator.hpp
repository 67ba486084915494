// magDEM: time integrators.
//
// A step is split in two so that the force evaluation sits between them:
//   beginStep : move positions (and velocities) to where forces are evaluated
//   (forces computed by the caller into Particles::force, drag excluded)
//   endStep   : final velocities and positions of the step
// The linear drag  F_drag = beta_i (u_i - v_i)  is passed separately so that
// an integrator may treat it exactly (doc/theory/integrators.md).
#pragma once

#include "magDEM/core/Particles.hpp"

#include <memory>
#include <string>
#include <vector>

namespace magDEM {

// Linear drag felt by each particle: coefficient beta_i [kg/s] and the
// liquid velocity u_i [m/s] it relaxes to. Empty vectors mean no drag.
struct LinearDrag {
    std::vector<double> coefficient;
    std::vector<Vec3> liquidVelocity;
    bool active() const { return !coefficient.empty(); }
};

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual const char* name() const = 0;
    virtual void beginStep(Particles& p, const LinearDrag& drag, double dt) = 0;
    virtual void endStep(Particles& p, const LinearDrag& drag, double dt) = 0;
    // Keep per-particle history aligned after Particles::permute(order).
    virtual void permute(const std::vector<Index>& order) = 0;
    // Forget the history (the trajectory restarts, e.g. after a restart).
    virtual void reset() = 0;
};

// Valid names: "ABM3", "exponentialVerlet". Throws std::invalid_argument
// naming the valid ones for any other.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name);
std::vector<std::string> integratorNames();

} // namespace magDEM
