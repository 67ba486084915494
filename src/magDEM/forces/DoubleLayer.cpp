#include "magDEM/forces/DoubleLayer.hpp"

#include "magDEM/core/Types.hpp"

#include <stdexcept>
#include <string>

namespace magDEM {

namespace {
void requirePositive(double value, const char* what)
{
    if (!(value > 0.0))
        throw std::invalid_argument(std::string("doubleLayer: ") + what
                                    + " must be positive, got " + std::to_string(value));
}
} // namespace

DoubleLayer::DoubleLayer(const Params& params) : p_(params)
{
    requirePositive(p_.ionConcentration, "ionConcentration [mol/l]");
    requirePositive(p_.valence, "valence");
    requirePositive(p_.relativePermittivity, "relativePermittivity");
    requirePositive(p_.temperature, "temperature [K]");
    if (!(p_.minimumGap >= 0.0))
        throw std::invalid_argument("doubleLayer: minimumGap [m] must be >= 0");

    using namespace constants;
    const double kT = boltzmann * p_.temperature;
    const double z = p_.valence;
    const double e = elementaryCharge;
    nInf_ = 1000.0 * avogadro * p_.ionConcentration;
    gamma_ = std::tanh(z * e * p_.zetaPotential / (4.0 * kT));
    // kappa^2 = e^2 sum_k(z_k^2 n_k) / (eps_r eps_0 k T), two species of n_inf each.
    const double kappa2 = e * e * 2.0 * z * z * nInf_ / (p_.relativePermittivity * epsilon0 * kT);
    kappa_ = std::sqrt(kappa2);
    prefactor_ = 128.0 * pi * kT * nInf_ * gamma_ * gamma_ / kappa2;
}

} // namespace magDEM
