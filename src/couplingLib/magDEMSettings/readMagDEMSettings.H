/*---------------------------------------------------------------------------*\
Description
    constant/magDEMProperties -> magDEM::SceneSettings and the initial
    particles. The domain is the mesh's bounding box; x and y are periodic
    when the mesh has cyclic patches normal to them.

Usage
    \verbatim
    forceModels (gravity drag magneticGradient vanDerWaals doubleLayer dipole contact);

    material      { solidDensity 1400; liquidDensity 1000; viscosity 1e-3; }
    magneticField { B 0.05; gradB 1.91; }      // gradB default: 38.2 1/m * B
    magnetisation { law langevin; saturation 22.6; initialSusceptibility 1;
                    dipoleFraction 0.39; dipoles fixed; }  // or law tabulated; table ((B M) ...);
                                               // dipoles induced: doc/models/inducedDipoles.md
    vanDerWaalsProps { hamaker 1e-20; minimumGap 1e-9; }
    doubleLayerProps { zetaPotential -5e-3; ionConcentration 1e-7; valence 1;
                       relativePermittivity 78.5; temperature 298.15; }
    contactProps  { forceScale auto; allowedOverlapFraction 0.015;
                    dampingCoefficient 0.3; muStatic 0.075; muDynamic 0.025; }
    neighbourSearch { cutoffDiameters 3; skinDiameters 0.3; }
    integration   { integrator exponentialVerlet; timeStep 1e-6; slowInterval 100; }
    walls         { filterMedium yes; liquidSurface yes; }
    particles     { insertion random; diameter 5e-6; solidFraction 0.095; seed 1; }
    \endverbatim

SourceFiles
    readMagDEMSettings.C

\*---------------------------------------------------------------------------*/

#ifndef readMagDEMSettings_H
#define readMagDEMSettings_H

#include "fvMesh.H"
#include "dictionary.H"

#include "magDEM/scene/SceneSettings.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/scene/Insertion.hpp"

namespace Foam
{
namespace magDEMInput
{

//- grad B / B of the source's apparatus [1/m]: magneticField/gradB when
//  only B is given
constexpr scalar referenceGradientPerTesla = 38.2;

//- The dictionary of a pair law's parameters: <name>Props
inline word propsName(const char* lawName)
{
    return word(word(lawName) + "Props");
}

//- Scene settings from the dictionary and the mesh bounds
magDEM::SceneSettings readSceneSettings(const dictionary& dict, const fvMesh& mesh);

//- The random insertion of dictionary particles
magDEM::InsertionSettings readInsertionSettings
(
    const dictionary& dict,
    const magDEM::SceneSettings& settings
);

//- forceModels auto: the audit's choice (magDEM::chooseForceModels) for the
//  smallest, mean and largest bead of the scene (of every processor in a
//  parallel run), printed and applied; nothing without auto.
//  Needs settings.auditLiquidSpeed (the flow model's characteristic speed).
void resolveAutomaticForceModels
(
    magDEM::SceneSettings& settings,
    const magDEM::Particles& particles
);

//- Initial particles: random insertion or a file (relative to the case)
magDEM::Particles readInitialParticles
(
    const dictionary& dict,
    const magDEM::SceneSettings& settings,
    const fileName& caseDir
);

} // End namespace magDEMInput
} // End namespace Foam

#endif
