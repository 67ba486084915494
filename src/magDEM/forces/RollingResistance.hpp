// magDEM: rolling resistance of a contact, the constant directional torque
// model (Ai, Chen, Rotter & Ooi 2011, model A), regularised at rest.
//
// Description
//     doc/models/rollingResistance.md (RR1)-(RR4). Contact of i and j, n from
//     j to i (a wall: j at rest with infinite inertia):
//         omega_r = w - (w.n) n,  w = omega_i - omega_j      (RR1, rolling part)
//         M_lim   = mu_r R_r |F_n|                           (RR2)
//                   R_r = a_i a_j/(a_i + a_j), a wall: R_r = a_i
//         M_r     = -min(M_lim, I_r |omega_r|/dt) omega_r/|omega_r|   (RR3)
//                   I_r = I_i I_j/(I_i + I_j), a wall: I_r = I_i
//     on i, -M_r on j (a pure couple: angular momentum is conserved). The
//     second bound of (RR3) is the torque that stops the relative rolling
//     in one step: the torque never reverses the rolling, so that a static
//     contact stays static and the power M_r . w is never positive (RR4).
//
// Usage
//     RollingResistance rolling(params);                 // once
//     if (rolling.on()) m = rolling.torque(n, wi - wj, fn, Rr, Ir, dt);
//
// Documentation: doc/models/rollingResistance.md
#pragma once

#include "magDEM/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magDEM {

class RollingResistance {
public:
    enum class Model { none, constantTorque };

    struct Params {
        Model model = Model::none; // off, as the source
        double coefficient = 0.0;  // mu_r, dimensionless
    };

    RollingResistance() = default;
    // Throws std::invalid_argument when the coefficient lies outside [0, 1]
    // or is not positive for a model that is on.
    explicit RollingResistance(const Params& params) : p_(params)
    {
        if (!(p_.coefficient >= 0.0 && p_.coefficient <= 1.0)) {
            std::ostringstream msg;
            msg << "rolling resistance: coefficient " << p_.coefficient << " must lie in [0, 1]";
            throw std::invalid_argument(msg.str());
        }
        if (on() && !(p_.coefficient > 0.0))
            throw std::invalid_argument("rolling resistance: model constantTorque needs a coefficient > 0");
    }

    bool on() const { return p_.model != Model::none; }

    // R_r of (RR2) for two spheres of radii ai, aj, m.
    static double pairRadius(double ai, double aj) { return ai * aj / (ai + aj); }
    // I_r of (RR3) of two moments of inertia, kg m^2.
    static double pairInertia(double Ii, double Ij) { return Ii * Ij / (Ii + Ij); }

    // The torque (RR3) on i, N m: n unit from j to i, relativeSpin = omega_i -
    // omega_j [1/s], normalForce = |F_n| [N], rollingRadius R_r [m], inertia
    // I_r [kg m^2], dt the step [s].
    Vec3 torque(const Vec3& n, const Vec3& relativeSpin, double normalForce, double rollingRadius,
                double inertia, double dt) const
    {
        const Vec3 rolling = relativeSpin - relativeSpin.dot(n) * n; // (RR1)
        const double speed = rolling.norm();
        if (!(speed > 0.0)) return Vec3::Zero();
        const double limit = p_.coefficient * rollingRadius * normalForce; // (RR2)
        const double magnitude = std::min(limit, inertia * speed / dt);
        return (-magnitude / speed) * rolling;
    }

private:
    Params p_;
};

} // namespace magDEM
