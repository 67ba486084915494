#include "magDEM/integrators/Integrator.hpp"

#include "magDEM/integrators/AdamsBashforthMoulton3.hpp"
#include "magDEM/integrators/ExponentialVerlet.hpp"

#include <stdexcept>

namespace magDEM {

std::vector<std::string> integratorNames() { return {"ABM3", "exponentialVerlet"}; }

std::unique_ptr<Integrator> makeIntegrator(const std::string& name)
{
    if (name == "ABM3") return std::make_unique<AdamsBashforthMoulton3>();
    if (name == "exponentialVerlet") return std::make_unique<ExponentialVerlet>();
    std::string valid;
    for (const auto& n : integratorNames()) valid += " " + n;
    throw std::invalid_argument("unknown integrator '" + name + "'; valid:" + valid);
}

} // namespace magDEM
