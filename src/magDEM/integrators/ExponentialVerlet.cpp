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

namespace {
// One pass over the particles: the translational half kick and, with
// Rotation, the angular one (with or without drag each).
template <bool Drag, bool Rotation, bool RotationalDrag>
void kickAll(Particles& p, const LinearDrag& drag, double s)
{
    RelaxationFactors translation(s), spin(s);
    KickWeight kick(s), spinKick(s);
    const Index n = p.size();
    for (Index i = 0; i < n; ++i) {
        if (p.frozen[i]) continue;
        if constexpr (Drag) {
            const double gamma = drag.coefficient[i] / p.mass[i];
            translation.update(gamma * s);
            const Vec3 source = gamma * drag.liquidVelocity[i] + p.force[i] / p.mass[i];
            p.velocity[i] = translation.decay() * p.velocity[i] + translation.sourceWeight() * source;
        } else {
            p.velocity[i] += kick.over(p.mass[i]) * p.force[i];
        }
        if constexpr (Rotation) {
            const double inertia = sphereMomentOfInertia(p.mass[i], p.diameter[i]);
            if constexpr (RotationalDrag) {
                spin.update(drag.rotationalCoefficient[i] / inertia * s); // (R6)
                p.angularVelocity[i] = spin.decay() * p.angularVelocity[i]
                                       + (spin.sourceWeight() / inertia) * p.torque[i];
            } else {
                p.angularVelocity[i] += spinKick.over(inertia) * p.torque[i];
            }
        }
    }
}
} // namespace

void ExponentialVerlet::halfKick(Particles& p, const LinearDrag& drag, double s) const
{
    const bool withDrag = drag.active();
    if (!rotation_)
        withDrag ? kickAll<true, false, false>(p, drag, s) : kickAll<false, false, false>(p, drag, s);
    else if (drag.rotationalActive())
        withDrag ? kickAll<true, true, true>(p, drag, s) : kickAll<false, true, true>(p, drag, s);
    else
        withDrag ? kickAll<true, true, false>(p, drag, s) : kickAll<false, true, false>(p, drag, s);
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
