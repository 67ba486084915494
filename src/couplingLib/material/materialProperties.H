/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::materialProperties

Description
    The material of the case, the sub-dictionary material of
    constant/magDEMProperties, read once and registered on the mesh: the DEM
    scene (readMagDEMSettings), the flow models (ruth1D, cfd3D and the
    filter medium's kinematic viscosity) and the function objects all read
    it from here (materialProperties::New(mesh, magDEMProperties)).
    Absent entries take the DEM's defaults (magDEM::SceneSettings).

Usage
    \verbatim
    material
    {
        solidDensity    1400;   // rho_s, kg/m^3
        liquidDensity   1000;   // rho_l, kg/m^3
        viscosity       1e-3;   // eta, Pa s (dynamic)
    }
    \endverbatim

SourceFiles
    materialProperties.C

\*---------------------------------------------------------------------------*/

#ifndef materialProperties_H
#define materialProperties_H

#include "MeshObject.H"
#include "fvMesh.H"

namespace Foam
{

class materialProperties
:
    public MeshObject<fvMesh, TopologicalMeshObject, materialProperties>
{
    fileName dictName_;           // of the sub-dictionary, for messages
    scalar solidDensity_;         // rho_s, kg/m^3
    scalar liquidDensity_;        // rho_l, kg/m^3
    scalar viscosity_;            // eta, Pa s

public:

    TypeName("materialProperties");

    //- Read the sub-dictionary material of magDEMProperties (the first
    //  New(mesh, magDEMProperties) constructs, later ones return it)
    materialProperties(const fvMesh& mesh, const dictionary& magDEMProperties);

    //- The name of the dictionary read, for messages
    const fileName& dictName() const { return dictName_; }

    scalar solidDensity() const { return solidDensity_; }
    scalar liquidDensity() const { return liquidDensity_; }

    //- Dynamic viscosity eta [Pa s]
    scalar viscosity() const { return viscosity_; }

    //- Kinematic viscosity eta/rho_l [m^2/s]; a fatal error naming the
    //  entry when the liquid density is zero (no liquid)
    scalar kinematicViscosity() const;
};

} // End namespace Foam

#endif
