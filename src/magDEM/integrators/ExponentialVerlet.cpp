#include "magDEM/integrators/ExponentialVerlet.hpp"

#include <cmath>

namespace magDEM {

double phi1(double z)
{
    if (std::abs(z) < 1e-8) return 1.0 - 0.5 * z;
    return -std::expm1(-z) / z;
}

void ExponentialVerlet::halfKick(Particles& p, const LinearDrag& drag, double s)
{
    const Index n = p.size();
    if (!drag.active()) {
        for (Index i = 0; i < n; ++i) {
            if (p.frozen[i]) continue;
            p.velocity[i] += (s / p.mass[i]) * p.force[i];
        }
        return;
    }
    for (Index i = 0; i < n; ++i) {
        if (p.frozen[i]) continue;
        const double gamma = drag.coefficient[i] / p.mass[i];
        const double z = gamma * s;
        const Vec3 source = gamma * drag.liquidVelocity[i] + p.force[i] / p.mass[i];
        p.velocity[i] = std::exp(-z) * p.velocity[i] + (s * phi1(z)) * source;
    }
}

void ExponentialVerlet::beginStep(Particles& p, const LinearDrag& drag, double dt)
{
    halfKick(p, drag, 0.5 * dt);
    const Index n = p.size();
    for (Index i = 0; i < n; ++i) {
        if (p.frozen[i]) continue;
        p.position[i] += dt * p.velocity[i];
    }
}

void ExponentialVerlet::endStep(Particles& p, const LinearDrag& drag, double dt)
{
    halfKick(p, drag, 0.5 * dt);
}

} // namespace magDEM
