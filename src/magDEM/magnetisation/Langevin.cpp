#include "magDEM/magnetisation/Langevin.hpp"

#include "magDEM/core/Types.hpp"

#include <cmath>
#include <stdexcept>

namespace magDEM {

Langevin::Langevin(const Params& params) : p_(params)
{
    if (!(p_.saturation > 0.0 && p_.initialSusceptibility > 0.0 && p_.solidDensity > 0.0))
        throw std::invalid_argument(
            "langevin: saturation, initialSusceptibility and solidDensity must be positive");
    xPerTesla_ = 3.0 * p_.initialSusceptibility / (constants::mu0 * p_.solidDensity * p_.saturation);
}

double Langevin::massMagnetisation(double B) const
{
    return p_.saturation * langevinFunction(xPerTesla_ * B);
}

double Langevin::langevinFunction(double x)
{
    // coth(x) - 1/x cancels for small x (relative error ~ 3 eps/x^2). Below
    // |x| = 2 use Lambert's continued fraction instead (a series without
    // cancellation, x/3 - x^3/45 + ... near 0):
    //     L(x) = x / (3 + x^2 / (5 + x^2 / (7 + ...)))
    // 11 levels: truncation < 3e-18 relative at |x| = 2.
    if (std::abs(x) < 2.0) {
        const double x2 = x * x;
        double d = 23.0;
        for (int k = 10; k >= 1; --k) d = (2 * k + 1) + x2 / d;
        return x / d;
    }
    return 1.0 / std::tanh(x) - 1.0 / x;
}

} // namespace magDEM
