#include "magDEM/forces/Contact.hpp"

#include <stdexcept>
#include <string>

namespace magDEM {

namespace {
void require(bool ok, const std::string& message)
{
    if (!ok) throw std::invalid_argument("contact: " + message);
}
} // namespace

Contact::Contact(const Params& params) : p_(params), rolling_(params.rollingResistance)
{
    require(p_.muStatic >= 0.0 && p_.muDynamic >= 0.0, "muStatic and muDynamic must be >= 0");
    require(p_.muDynamic <= p_.muStatic, "muDynamic must not exceed muStatic");
    frictionless_ = p_.muStatic == 0.0;

    if (p_.stiffness == Stiffness::forceScale) {
        require(p_.forceScale > 0.0, "forceScale [N] must be positive");
        require(p_.allowedOverlapFraction > 0.0, "allowedOverlapFraction must be positive");
        require(p_.dampingCoefficient >= 0.0, "dampingCoefficient must be >= 0");
        // The sliding reset xi = -F_t/k_t,dyn needs k_t,dyn = mu_dyn F_max/delta* > 0.
        require(frictionless_ || p_.muDynamic > 0.0,
                "muDynamic must be positive unless muStatic = muDynamic = 0 (frictionless)");
        cn_ = p_.dampingCoefficient;
    } else {
        require(p_.youngsModulus > 0.0, "youngsModulus [Pa] must be positive");
        require(p_.poissonRatio > -1.0 && p_.poissonRatio < 0.5, "poissonRatio must lie in (-1, 0.5)");
        require(p_.restitution > 0.0 && p_.restitution <= 1.0, "restitution must lie in (0, 1]");
        const double nu = p_.poissonRatio;
        eStar_ = p_.youngsModulus / (2.0 * (1.0 - nu * nu));
        gStar_ = p_.youngsModulus / (4.0 * (2.0 - nu) * (1.0 + nu));
        cn_ = dampingCoefficientFromRestitution(p_.restitution);
        hertzTangential_ = true;
    }
}

double Contact::dampingCoefficientFromRestitution(double e)
{
    require(e > 0.0 && e <= 1.0, "restitution must lie in (0, 1]");
    const double lnE = std::log(e);
    return std::sqrt(10.0 / 9.0) * std::abs(lnE) / std::sqrt(lnE * lnE + constants::pi * constants::pi);
}

} // namespace magDEM
