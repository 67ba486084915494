// Structuring parameter (S19) against a hand evaluation for the reference
// scene, its classes (C18), the magnetophoretic factor (C19) and the
// extended Ruth law (C20): hand values, and dt/dV = 1/(A v_Ruth) for a cake
// growing as h_c = kappa V / A.
#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/analysis/Structuring.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace magDEM;

TEST(Structuring, ReferenceSceneHandValue)
{
    // eta = 1e-3 Pa s, v = 0.06 m/s (empty filter), rho_s = 1400 kg/m^3,
    // M = M_S = 22.6 A m^2/kg, d = 5e-6 m:
    // 432 * 1e-3 * 0.06 = 0.02592; rho_s M = 31640 A/m;
    // mu_0 (rho_s M)^2 d = 1.25663706212e-6 * 1.0010896e9 * 5e-6 = 6.290031469314432e-3;
    // E_S = 0.02592 / 6.290031469314432e-3 = 4.1208060923779595.
    const double es = structuringParameter(1e-3, 0.06, 1400.0, 22.6, 5e-6);
    EXPECT_NEAR(es, 4.1208060923779595, 1e-12 * 4.12);
    EXPECT_EQ(classifyStructure(es), StructureClass::partlyStructured);
    // E_S ~ v / M^2: ten times slower filtration at the same field is ordered.
    EXPECT_EQ(classifyStructure(structuringParameter(1e-3, 0.006, 1400.0, 22.6, 5e-6)),
              StructureClass::ordered);
}

TEST(Structuring, ClassBoundaries)
{
    EXPECT_EQ(classifyStructure(0.999), StructureClass::ordered);
    EXPECT_EQ(classifyStructure(1.0), StructureClass::partlyStructured);
    EXPECT_EQ(classifyStructure(10.0), StructureClass::partlyStructured);
    EXPECT_EQ(classifyStructure(10.001), StructureClass::unstructured);
    EXPECT_EQ(classifyStructure(1.0 / 0.0), StructureClass::unstructured); // no field: M = 0
    EXPECT_EQ(std::string(structureClassName(StructureClass::ordered)), "ordered");
}

TEST(Structuring, MagnetophoreticFactor)
{
    EXPECT_DOUBLE_EQ(magnetophoreticFactor(1.91, 22.6, 3.82, 22.6), 0.5);
    EXPECT_DOUBLE_EQ(magnetophoreticFactor(-1.91, 22.6, 3.82, 22.6), 0.5); // |grad B|
    EXPECT_EQ(magnetophoreticFactor(0.0, 0.0, 3.82, 22.6), 1.0);
    EXPECT_EQ(magnetophoreticFactor(5.0, 22.6, 3.82, 22.6), 0.0); // beyond critical: floored
    EXPECT_THROW(magnetophoreticFactor(1.0, 1.0, 0.0, 22.6), std::invalid_argument);
}

TEST(Structuring, ExtendedRuthLawFiltrationCurve)
{
    ExtendedRuthLaw law;
    law.area = 0.01;
    law.cakeVolumeRatio = 0.1;
    law.specificResistance = 1e13;
    law.mediumResistance = 1e9;
    law.pressureDifference = 6e4;
    law.viscosity = 1e-3;
    law.magnetophoreticFactor = 0.5;
    // slope = 1e-3 * 0.1 * 1e13 * 0.5 / (2 * 1e-4 * 6e4) = 5e8 / 12
    // intercept = 1e-3 * 1e9 / (0.01 * 6e4) = 1e6 / 600
    EXPECT_NEAR(law.slope(), 5e8 / 12.0, 1e-12 * 5e8 / 12.0);
    EXPECT_NEAR(law.intercept(), 1e6 / 600.0, 1e-12 * 1e6 / 600.0);
    EXPECT_NEAR(law.timePerVolume(1e-4), 5e4 / 12.0 + 1e6 / 600.0, 1e-12 * 5833.3);
    EXPECT_NEAR(law.time(1e-4), 1e-4 * (5e4 / 12.0 + 1e6 / 600.0), 1e-12 * 0.58333);

    // phi_m = 1: dt/dV = 2 slope V + intercept = 1/(A v), v the Ruth
    // velocity (S16) of the cake h_c = kappa V / A.
    law.magnetophoreticFactor = 1.0;
    for (double V : {0.0, 1e-5, 3e-4}) {
        const double dtdV = 2.0 * law.slope() * V + law.intercept();
        const double v = ruthVelocity(6e4, 1e-3, 1e9, 0.1 * V / 0.01, 1e13);
        EXPECT_NEAR(dtdV, 1.0 / (law.area * v), 1e-12 * dtdV);
    }
}
