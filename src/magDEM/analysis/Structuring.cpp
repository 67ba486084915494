// magDEM: structuring parameter, magnetophoretic factor, extended Ruth law
// (Structuring.hpp).
#include "magDEM/analysis/Structuring.hpp"

#include "magDEM/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace magDEM {

double structuringParameter(double viscosity, double velocity, double solidDensity,
                            double massMagnetisation, double diameter)
{
    const double volumeMagnetisation = solidDensity * massMagnetisation; // rho_s M, A/m
    return 432.0 * viscosity * velocity
           / (constants::mu0 * volumeMagnetisation * volumeMagnetisation * diameter);
}

StructureClass classifyStructure(double structuringParameter)
{
    if (structuringParameter < 1.0) return StructureClass::ordered;
    if (structuringParameter <= 10.0) return StructureClass::partlyStructured;
    return StructureClass::unstructured;
}

const char* structureClassName(StructureClass c)
{
    switch (c) {
    case StructureClass::ordered: return "ordered";
    case StructureClass::partlyStructured: return "partlyStructured";
    case StructureClass::unstructured: return "unstructured";
    }
    return "unstructured";
}

double magnetophoreticFactor(double fieldGradient, double massMagnetisation,
                             double criticalFieldGradient, double criticalMassMagnetisation)
{
    const double critical = std::abs(criticalFieldGradient) * criticalMassMagnetisation;
    if (!(critical > 0.0) || !std::isfinite(critical)) {
        std::ostringstream msg;
        msg << "magDEM::magnetophoreticFactor: |grad B_crit| M_crit must be positive and finite, got "
            << std::abs(criticalFieldGradient) << " T/m x " << criticalMassMagnetisation
            << " A m^2/kg";
        throw std::invalid_argument(msg.str());
    }
    const double phi = (critical - std::abs(fieldGradient) * massMagnetisation) / critical;
    return std::clamp(phi, 0.0, 1.0);
}

double ExtendedRuthLaw::slope() const
{
    return viscosity * cakeVolumeRatio * specificResistance * magnetophoreticFactor
           / (2.0 * area * area * pressureDifference);
}

double ExtendedRuthLaw::intercept() const
{
    return viscosity * mediumResistance / (area * pressureDifference);
}

double ExtendedRuthLaw::timePerVolume(double filtrateVolume) const
{
    return slope() * filtrateVolume + intercept();
}

double ExtendedRuthLaw::time(double filtrateVolume) const
{
    return filtrateVolume * timePerVolume(filtrateVolume);
}

} // namespace magDEM
