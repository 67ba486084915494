#include "magDEM/integrators/ExponentialVerlet.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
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
// One pass over the particles: the translational half kick of length s and,
// with Rotation, the angular one (with or without drag each); with Drift
// also the drift x += dt v of beginStep, while v is in a register; without
// it (endStep) the stride test of stridesLookStable on the new velocities.
// Returns whether some particle is suspect (strideSuspect; Drift: false).
// The arrays are read through local pointers: stores through a Vec3 could
// alias the vectors' own pointers, which the compiler would then reload
// for every particle.
template <bool Drag, bool Rotation, bool RotationalDrag, bool Drift>
bool kickAll(Particles& p, const LinearDrag& drag, double s, double dt)
{
    const double dt2 = dt * dt;
    bool suspect = false;
    RelaxationFactors translation(s), spin(s);
    KickWeight kick(s), spinKick(s);
    const Index n = p.size();
    const unsigned char* const frozen = p.frozen.data();
    const double* const mass = p.mass.data();
    const double* const diameter = p.diameter.data();
    const Vec3* const force = p.force.data();
    [[maybe_unused]] const Vec3* const torque = p.torque.data();
    Vec3* const x = p.position.data();
    Vec3* const v = p.velocity.data();
    [[maybe_unused]] Vec3* const w = p.angularVelocity.data();
    for (Index i = 0; i < n; ++i) {
        if (!frozen[i]) {
            if constexpr (Drag) {
                const double gamma = drag.coefficient[i] / mass[i];
                translation.update(gamma * s);
                const Vec3 source = gamma * drag.liquidVelocity[i] + force[i] / mass[i];
                v[i] = translation.decay() * v[i] + translation.sourceWeight() * source;
            } else {
                v[i] += kick.over(mass[i]) * force[i];
            }
            if constexpr (Drift) x[i] += dt * v[i];
            if constexpr (Rotation) {
                const double inertia = sphereMomentOfInertia(mass[i], diameter[i]);
                if constexpr (RotationalDrag) {
                    spin.update(drag.rotationalCoefficient[i] / inertia * s); // (R6)
                    w[i] = spin.decay() * w[i] + (spin.sourceWeight() / inertia) * torque[i];
                } else {
                    w[i] += spinKick.over(inertia) * torque[i];
                }
            }
        }
        if constexpr (!Drift) suspect |= strideSuspect(x[i], v[i], diameter[i], dt2);
    }
    return suspect;
}

// Whether every value has the bits of the first (XOR-OR over the 64-bit
// words: a branch-free loop the compiler vectorises). Bitwise equal values
// give bitwise equal kick weights.
bool allBitwiseEqual(const std::vector<double>& values)
{
    std::uint64_t first, differs = 0;
    std::memcpy(&first, values.data(), sizeof first);
    for (const double value : values) {
        std::uint64_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        differs |= bits ^ first;
    }
    return differs == 0;
}

// Whether every particle has the mass and diameter of the first and none
// is frozen: then a kick without drag weighs every force alike.
bool uniformAndFree(const Particles& p)
{
    if (p.size() == 0) return false;
    unsigned char anyFrozen = 0;
    for (const unsigned char f : p.frozen) anyFrozen |= f;
    return anyFrozen == 0 && allBitwiseEqual(p.mass) && allBitwiseEqual(p.diameter);
}

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat component arrays");

// kickAll without drag for uniformAndFree particles: one pass over the flat
// arrays of components, the same arithmetic per component as kickAll (bit
// for bit) but vectorised; endStep's stride test then in a pass of its own.
template <bool Rotation, bool Drift>
bool kickUniform(Particles& p, double s, double dt)
{
    const double m = p.mass.front(), d = p.diameter.front();
    const double weight = s / m;
    [[maybe_unused]] const double spinWeight = s / sphereMomentOfInertia(m, d);
    const std::size_t components = 3 * static_cast<std::size_t>(p.size());
    // Distinct arrays (__restrict): the compiler need not test for overlap.
    const double* __restrict const f = p.force.front().data();
    [[maybe_unused]] const double* __restrict const t = p.torque.front().data();
    double* __restrict const v = p.velocity.front().data();
    [[maybe_unused]] double* __restrict const w = p.angularVelocity.front().data();
    [[maybe_unused]] double* __restrict const x = p.position.front().data();
    for (std::size_t k = 0; k < components; ++k) {
        v[k] += weight * f[k];
        if constexpr (Rotation) w[k] += spinWeight * t[k];
        if constexpr (Drift) x[k] += dt * v[k];
    }
    if constexpr (Drift) return false;
    bool suspect = false;
    for (Index i = 0; i < p.size(); ++i)
        suspect |= strideSuspect(p.position[i], p.velocity[i], d, dt * dt);
    return suspect;
}

template <bool Drift>
bool kickAllFor(bool rotation, bool uniform, Particles& p, const LinearDrag& drag, double s, double dt)
{
    const bool withDrag = drag.active();
    if (uniform && !withDrag && !drag.rotationalActive())
        return rotation ? kickUniform<true, Drift>(p, s, dt) : kickUniform<false, Drift>(p, s, dt);
    if (!rotation)
        return withDrag ? kickAll<true, false, false, Drift>(p, drag, s, dt)
                        : kickAll<false, false, false, Drift>(p, drag, s, dt);
    if (drag.rotationalActive())
        return withDrag ? kickAll<true, true, true, Drift>(p, drag, s, dt)
                        : kickAll<false, true, true, Drift>(p, drag, s, dt);
    return withDrag ? kickAll<true, true, false, Drift>(p, drag, s, dt)
                    : kickAll<false, true, false, Drift>(p, drag, s, dt);
}
} // namespace

void ExponentialVerlet::beginStep(Particles& p, const LinearDrag& drag, double dt)
{
    uniformAndFree_ = uniformAndFree(p); // for both half kicks of the step
    kickAllFor<true>(rotation_, uniformAndFree_, p, drag, 0.5 * dt, dt); // half kick, then drift
}

void ExponentialVerlet::endStep(Particles& p, const LinearDrag& drag, double dt)
{
    stridesLookStable_ = !kickAllFor<false>(rotation_, uniformAndFree_, p, drag, 0.5 * dt, dt);
}

} // namespace magDEM
