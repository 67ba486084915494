#include "filterMediumPressureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "fvPatchFieldMapper.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "dictionaryChecks.H"

Foam::filterMediumPressureFvPatchScalarField::filterMediumPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    p0_(p.size(), Zero),
    mediumResistance_(0),
    nu_(0),
    phiName_("phi"),
    DpName_("Dp"),
    phiHbyAName_("phiHbyA")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 1;
}


Foam::filterMediumPressureFvPatchScalarField::filterMediumPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    p0_(p.size(), Zero),
    mediumResistance_(0),
    nu_(0),
    phiName_(dict.getOrDefault<word>("phi", "phi")),
    DpName_(dict.getOrDefault<word>("Dp", "Dp")),
    phiHbyAName_(dict.getOrDefault<word>("phiHbyA", "phiHbyA"))
{
    if (dict.found("p0"))
    {
        p0_ = scalarField("p0", dict, p.size());
    }
    // one place for each: the flow model's props and the material
    magDEMInput::refuseMovedEntry
    (
        dict, "mediumResistance",
        "constant/magDEMProperties cfd3DProps/mediumResistance (R_m, 1/m)"
    );
    magDEMInput::refuseMovedEntry
    (
        dict, "nu",
        "constant/magDEMProperties material/viscosity and material/liquidDensity"
        " (nu = viscosity/liquidDensity)"
    );
    refValue() = p0_;
    refGrad() = Zero;
    valueFraction() = 1;
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(p0_);
    }
}


Foam::filterMediumPressureFvPatchScalarField::filterMediumPressureFvPatchScalarField
(
    const filterMediumPressureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    p0_(ptf.p0_, mapper),
    mediumResistance_(ptf.mediumResistance_),
    nu_(ptf.nu_),
    phiName_(ptf.phiName_),
    DpName_(ptf.DpName_),
    phiHbyAName_(ptf.phiHbyAName_)
{}


Foam::filterMediumPressureFvPatchScalarField::filterMediumPressureFvPatchScalarField
(
    const filterMediumPressureFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    p0_(ptf.p0_),
    mediumResistance_(ptf.mediumResistance_),
    nu_(ptf.nu_),
    phiName_(ptf.phiName_),
    DpName_(ptf.DpName_),
    phiHbyAName_(ptf.phiHbyAName_)
{}


Foam::filterMediumPressureFvPatchScalarField::filterMediumPressureFvPatchScalarField
(
    const filterMediumPressureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    p0_(ptf.p0_),
    mediumResistance_(ptf.mediumResistance_),
    nu_(ptf.nu_),
    phiName_(ptf.phiName_),
    DpName_(ptf.DpName_),
    phiHbyAName_(ptf.phiHbyAName_)
{}


void Foam::filterMediumPressureFvPatchScalarField::setMedium
(
    scalar mediumResistance,
    scalar nu
)
{
    mediumResistance_ = mediumResistance;
    nu_ = nu;
}


void Foam::filterMediumPressureFvPatchScalarField::autoMap
(
    const fvPatchFieldMapper& m
)
{
    mixedFvPatchScalarField::autoMap(m);
    p0_.autoMap(m);
}


void Foam::filterMediumPressureFvPatchScalarField::rmap
(
    const fvPatchScalarField& ptf,
    const labelList& addr
)
{
    mixedFvPatchScalarField::rmap(ptf, addr);
    const auto& fmptf = refCast<const filterMediumPressureFvPatchScalarField>(ptf);
    p0_.rmap(fmptf.p0_, addr);
}


void Foam::filterMediumPressureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    if (nu_ <= 0)
    {
        FatalErrorInFunction
            << "Patch " << patch().name() << " of field " << internalField().name()
            << ": filterMediumPressure has no medium: its resistance and the liquid's"
            << " viscosity are set by flowModel cfd3D (cfd3DProps/mediumResistance,"
            << " material in constant/magDEMProperties)" << exit(FatalError);
    }
    const scalar c = nu_*mediumResistance_;
    const scalarField& magSf = patch().magSf();
    const objectRegistry& db = this->db();

    if
    (
        db.foundObject<surfaceScalarField>(DpName_)
     && db.foundObject<surfaceScalarField>(phiHbyAName_)
    )
    {
        // implicit: the flux of this pressure solve obeys (D12)
        const fvsPatchField<scalar>& Dp =
            patch().lookupPatchField<surfaceScalarField, scalar>(DpName_);
        const fvsPatchField<scalar>& phiHbyA =
            patch().lookupPatchField<surfaceScalarField, scalar>(phiHbyAName_);
        refValue() = p0_ + c*phiHbyA/magSf;
        valueFraction() = 1.0/(1.0 + c*Dp*patch().deltaCoeffs());
    }
    else
    {
        const fvsPatchField<scalar>& phi =
            patch().lookupPatchField<surfaceScalarField, scalar>(phiName_);
        refValue() = p0_ + c*phi/magSf;
        valueFraction() = 1;
    }
    refGrad() = Zero;

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::filterMediumPressureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    p0_.writeEntry("p0", os);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    os.writeEntryIfDifferent<word>("Dp", "Dp", DpName_);
    os.writeEntryIfDifferent<word>("phiHbyA", "phiHbyA", phiHbyAName_);
    writeEntry("value", os);
}


namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        filterMediumPressureFvPatchScalarField
    );
}
