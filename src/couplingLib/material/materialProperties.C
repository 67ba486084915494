#include "materialProperties.H"
#include "dictionaryChecks.H"

#include "magDEM/scene/SceneSettings.hpp"

namespace Foam
{
    defineTypeNameAndDebug(materialProperties, 0);
}

Foam::materialProperties::materialProperties
(
    const fvMesh& mesh,
    const dictionary& magDEMProperties
)
:
    MeshObject<fvMesh, TopologicalMeshObject, materialProperties>(mesh)
{
    using namespace magDEMInput;
    const dictionary dict(magDEMInput::optionalDict(magDEMProperties, "material"));
    const magDEM::SceneSettings defaults;
    dictName_ = dict.name();
    solidDensity_ = checkedScalar(dict, "solidDensity", 1.0, 1e5, defaults.solidDensity);
    liquidDensity_ = checkedScalar(dict, "liquidDensity", 0.0, 1e5, defaults.liquidDensity);
    viscosity_ = checkedScalar(dict, "viscosity", 1e-7, 1e3, defaults.viscosity);
    warnImplausible(dict, "solidDensity", solidDensity_, 500, 2e4, "kg/m^3");
    warnImplausible(dict, "liquidDensity", liquidDensity_, 500, 2e3, "kg/m^3");
    warnImplausible(dict, "viscosity", viscosity_, 1e-4, 1, "Pa s");
}


Foam::scalar Foam::materialProperties::kinematicViscosity() const
{
    if (liquidDensity_ <= 0)
    {
        FatalErrorInFunction
            << "Entry 'liquidDensity' of dictionary " << dictName_ << " is " << liquidDensity_
            << "; the liquid flow needs a liquid: expected a value in (0, 1e5]"
            << exit(FatalError);
    }
    return viscosity_/liquidDensity_;
}
