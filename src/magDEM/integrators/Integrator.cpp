#include "magDEM/integrators/Integrator.hpp"

#include "magDEM/integrators/AdamsBashforthMoulton3.hpp"
#include "magDEM/integrators/ExponentialVerlet.hpp"

#include <stdexcept>

namespace magDEM {

bool Integrator::stridesLookStable(const Particles& p, double dt) const
{
    const Index n = p.size();
    const double* const diameter = p.diameter.data();
    const Vec3* const x = p.position.data();
    const Vec3* const v = p.velocity.data();
    bool suspect = false;
    for (Index i = 0; i < n; ++i) suspect |= strideSuspect(x[i], v[i], diameter[i], dt * dt);
    return !suspect;
}

void Integrator::setHistory(const IntegratorHistory& history)
{
    if (!history.arrays.empty())
        throw std::invalid_argument(std::string("integrator ") + name()
                                    + " keeps no history, but the state holds one");
}

std::vector<std::string> integratorNames() { return {"ABM3", "exponentialVerlet", overdampedImplicit}; }

std::unique_ptr<Integrator> makeIntegrator(const std::string& name)
{
    if (name == "ABM3") return std::make_unique<AdamsBashforthMoulton3>();
    if (name == "exponentialVerlet") return std::make_unique<ExponentialVerlet>();
    if (isOverdamped(name))
        throw std::invalid_argument(std::string(overdampedImplicit)
                                    + " is the implicit step of Simulation, not an explicit integrator");
    std::string valid;
    for (const auto& n : integratorNames()) valid += " " + n;
    throw std::invalid_argument("unknown integrator '" + name + "'; valid:" + valid);
}

bool integratesRotation(const std::string& name)
{
    return !isOverdamped(name) && makeIntegrator(name)->integratesRotation();
}

} // namespace magDEM
