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

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace magDEM {

// Whether a particle's state at the end of a step looks unstable: a stride
// |v| dt above half its diameter d (dt2 = dt^2), or a non-finite position
// or velocity. Without root or division: a NaN fails both comparisons, an
// infinite coordinate makes the sum of magnitudes exceed the largest double
// (an overflowing finite sum is a false alarm, cleared by a closer look).
inline bool strideSuspect(const Vec3& x, const Vec3& v, double d, double dt2)
{
    const double extent = std::abs(x.x()) + std::abs(x.y()) + std::abs(x.z());
    return !(v.squaredNorm() * dt2 <= 0.25 * d * d)
           | !(extent <= std::numeric_limits<double>::max());
}

// Linear drag felt by each particle: coefficient beta_i [kg/s] and the
// liquid velocity u_i [m/s] it relaxes to. Empty vectors mean no drag.
// With rotation, the rotational drag torque -beta_rot,i omega_i against a
// quiescent liquid, beta_rot = pi eta d^3 [N m s] (doc/models/rotation.md,
// R5); empty: none.
struct LinearDrag {
    std::vector<double> coefficient;
    std::vector<Vec3> liquidVelocity;
    std::vector<double> rotationalCoefficient;
    bool active() const { return !coefficient.empty(); }
    bool rotationalActive() const { return !rotationalCoefficient.empty(); }
};

// What an integrator carries from one step to the next (a multistep
// history), for an exact restart: per-particle arrays in storage order and
// how many past steps they hold.
struct IntegratorHistory {
    int stepsKnown = 0;
    std::vector<std::vector<Vec3>> arrays;
};

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual const char* name() const = 0;
    virtual void beginStep(Particles& p, const LinearDrag& drag, double dt) = 0;
    virtual void endStep(Particles& p, const LinearDrag& drag, double dt) = 0;
    // Keep per-particle history aligned after Particles::permute(order).
    virtual void permute(const std::vector<Index>& order) = 0;
    // Forget the history (the trajectory starts again, e.g. another step length).
    virtual void reset() = 0;
    // The history carried to the next step (default: none) and its
    // restoration (same particle order; throws std::invalid_argument if it
    // is not one this integrator wrote).
    virtual IntegratorHistory history() const { return {}; }
    virtual void setHistory(const IntegratorHistory& history);
    // Whether endStep changes positions (then the caller wraps them again).
    virtual bool movesPositionsAtEnd() const { return true; }
    // After endStep: false if strideSuspect holds for some particle (the
    // caller then looks for the culprit). Default: one pass over the
    // particles; an integrator may instead note it during endStep.
    virtual bool stridesLookStable(const Particles& p, double dt) const;
    // Whether the integrator can advance Particles::angularVelocity.
    virtual bool integratesRotation() const { return false; }
    // Rotation on: angular velocities follow Particles::torque (and the
    // rotational drag) with I = m d^2/10. Off (default): they are not touched.
    void setRotation(bool on) { rotation_ = on; }

protected:
    bool rotation_ = false;
};

// The inertia-free integrator: the overdamped beads take implicit steps on
// the contact network, set by how far they move (Simulation, OverdampedStep.cpp;
// doc/theory/integrators.md, O1-O6). Not an explicit Integrator.
inline constexpr const char* overdampedImplicit = "overdampedImplicit";
inline bool isOverdamped(const std::string& name) { return name == overdampedImplicit; }

// Explicit integrators: "ABM3", "exponentialVerlet". Throws
// std::invalid_argument naming the valid ones for any other.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name);
// Every valid integration/integrator: the explicit ones and overdampedImplicit.
std::vector<std::string> integratorNames();
// Whether the integrator advances angular velocities (valid names only).
bool integratesRotation(const std::string& name);

} // namespace magDEM
