/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::filterMediumPressureFvPatchScalarField

Group
    grpOutletBoundaryConditions

Description
    Kinematic pressure at the outlet face of a filter medium of Darcy
    resistance R_m [1/m] (doc/theory/cfd3D.md, (D12)):

        p_b = p_0 + nu R_m u_n,      u_n = phi_b / |S_f|

    with phi the superficial volumetric flux (positive out of the domain)
    and nu the kinematic viscosity: eta R_m u_n is the pressure drop of the
    Ruth law (S16) across the medium, divided by the liquid density.

    The condition is implicit in the pressure equation (a mixed condition).
    When the pressure equation writes its flux as
    phi = phiHbyA - Dp snGrad(p) |S_f| and registers the fields Dp and
    phiHbyA (as flowModel cfd3D does), the relation above holds for the
    flux of the same solve:

        p_b = f p_0' + (1 - f) p_c,
        f = 1/(1 + nu R_m Dp_b delta),   p_0' = p_0 + nu R_m phiHbyA_b/|S_f|

    (delta the patch delta coefficient, p_c the adjacent cell value).
    Without these fields (another solver) the value is p_0 + nu R_m phi_b/|S_f|
    with the flux of the previous solve (explicit; converges only where the
    medium resistance is small against the rest of the flow path).

    R_m and nu have one place, constant/magDEMProperties: flowModel cfd3D
    sets them from cfd3DProps/mediumResistance and material (viscosity /
    liquidDensity) before the first solve; the condition neither reads nor
    writes them, and an entry mediumResistance or nu in the field's
    dictionary (an old case) is a fatal error naming the new place.

Usage
    \table
        Property         | Description                        | Required | Default
        p0               | outlet (filtrate) pressure [m2/s2] | no       | 0
        phi              | superficial flux field             | no       | phi
        Dp               | face conductance of the p equation | no       | Dp
        phiHbyA          | predicted flux of the p equation   | no       | phiHbyA
    \endtable

    \verbatim
    filterMedium
    {
        type                filterMediumPressure;
        p0                  uniform 0;
        value               uniform 0;
    }
    \endverbatim

SourceFiles
    filterMediumPressureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef filterMediumPressureFvPatchScalarField_H
#define filterMediumPressureFvPatchScalarField_H

#include "mixedFvPatchFields.H"

namespace Foam
{

class filterMediumPressureFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    //- Outlet pressure [m^2/s^2]
    scalarField p0_;

    //- Medium resistance R_m [1/m]
    scalar mediumResistance_;

    //- Kinematic viscosity [m^2/s]
    scalar nu_;

    word phiName_;
    word DpName_;
    word phiHbyAName_;

public:

    TypeName("filterMediumPressure");

    filterMediumPressureFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&
    );

    filterMediumPressureFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const dictionary&
    );

    filterMediumPressureFvPatchScalarField
    (
        const filterMediumPressureFvPatchScalarField&,
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const fvPatchFieldMapper&
    );

    filterMediumPressureFvPatchScalarField
    (
        const filterMediumPressureFvPatchScalarField&
    );

    filterMediumPressureFvPatchScalarField
    (
        const filterMediumPressureFvPatchScalarField&,
        const DimensionedField<scalar, volMesh>&
    );

    tmp<fvPatchScalarField> clone() const override
    {
        return tmp<fvPatchScalarField>
        (
            new filterMediumPressureFvPatchScalarField(*this)
        );
    }

    tmp<fvPatchScalarField> clone
    (
        const DimensionedField<scalar, volMesh>& iF
    ) const override
    {
        return tmp<fvPatchScalarField>
        (
            new filterMediumPressureFvPatchScalarField(*this, iF)
        );
    }

    // Access

        const scalarField& p0() const { return p0_; }

        //- Set the medium resistance [1/m] and kinematic viscosity [m^2/s]
        void setMedium(scalar mediumResistance, scalar nu);

    // Mapping

        void autoMap(const fvPatchFieldMapper&) override;
        void rmap(const fvPatchScalarField&, const labelList&) override;

    // Evaluation

        void updateCoeffs() override;

    void write(Ostream&) const override;
};

} // End namespace Foam

#endif
