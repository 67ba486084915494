#include "magDEM/integrators/ExponentialVerlet.hpp"

#include <cmath>
#include <limits>

namespace magDEM {

double phi1(double z)
{
    if (std::abs(z) < 1e-8) return 1.0 - 0.5 * z;
    return -std::expm1(-z) / z;
}

namespace {
// The factors exp(-z) and s phi1(z) of a half kick of length s, z = gamma s.
// Scenes of one diameter have one gamma: the factors of the previous
// particle are reused while z repeats (the same values, bit for bit).
class RelaxationFactors {
public:
    explicit RelaxationFactors(double s) : s_(s) {}
    void update(double z)
    {
        if (z == z_) return;
        z_ = z;
        decay_ = std::exp(-z);
        sourceWeight_ = s_ * phi1(z);
    }
    double decay() const { return decay_; }
    double sourceWeight() const { return sourceWeight_; }

private:
    double s_;
    double z_ = std::numeric_limits<double>::quiet_NaN(); // never equal: first update computes
    double decay_ = 0.0, sourceWeight_ = 0.0;
};

// s / m of a kick without drag, divided again only when m changes (scenes
// of one diameter: once per half kick; the same value, bit for bit).
class KickWeight {
public:
    explicit KickWeight(double s) : s_(s) {}
    double over(double m)
    {
        if (m != m_) {
            m_ = m;
            weight_ = s_ / m;
        }
        return weight_;
    }

private:
    double s_;
    double m_ = std::numeric_limits<double>::quiet_NaN();
    double weight_ = 0.0;
};
} // namespace

void ExponentialVerlet::halfKick(Particles& p, const LinearDrag& drag, double s) const
{
    if (rotation_) halfKickRotation(p, drag, s);
    const Index n = p.size();
    if (!drag.active()) {
        KickWeight kick(s);
        for (Index i = 0; i < n; ++i) {
            if (p.frozen[i]) continue;
            p.velocity[i] += kick.over(p.mass[i]) * p.force[i];
        }
        return;
    }
    RelaxationFactors factors(s);
    for (Index i = 0; i < n; ++i) {
        if (p.frozen[i]) continue;
        const double gamma = drag.coefficient[i] / p.mass[i];
        factors.update(gamma * s);
        const Vec3 source = gamma * drag.liquidVelocity[i] + p.force[i] / p.mass[i];
        p.velocity[i] = factors.decay() * p.velocity[i] + factors.sourceWeight() * source;
    }
}

void ExponentialVerlet::halfKickRotation(Particles& p, const LinearDrag& drag, double s)
{
    const Index n = p.size();
    if (!drag.rotationalActive()) {
        KickWeight kick(s);
        for (Index i = 0; i < n; ++i) {
            if (p.frozen[i]) continue;
            p.angularVelocity[i] += kick.over(sphereMomentOfInertia(p.mass[i], p.diameter[i])) * p.torque[i];
        }
        return;
    }
    RelaxationFactors factors(s);
    for (Index i = 0; i < n; ++i) {
        if (p.frozen[i]) continue;
        const double inertia = sphereMomentOfInertia(p.mass[i], p.diameter[i]);
        factors.update(drag.rotationalCoefficient[i] / inertia * s); // (R6)
        p.angularVelocity[i] = factors.decay() * p.angularVelocity[i]
                               + (factors.sourceWeight() / inertia) * p.torque[i];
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
