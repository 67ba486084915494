#include "cfd3D.H"
#include "magDEMCloud.H"
#include "magDEMAdapter.H"
#include "dictionaryChecks.H"
#include "bedDragLaw.H"
#include "filterMediumPressureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "fvc.H"
#include "fvm.H"
#include "fvMatrices.H"

namespace Foam
{
namespace flowModels
{
    defineTypeNameAndDebug(cfd3D, 0);
    addToRunTimeSelectionTable(flowModel, cfd3D, dictionary);
}
}

namespace
{

// 'cakeAnalysis' (true) or a number >= 1 (false, value in tau)
bool readTortuosity(const Foam::dictionary& dict, Foam::scalar& tau)
{
    using namespace Foam;
    tau = 1;
    if (!dict.found("tortuosity"))
    {
        return true;
    }
    ITstream& is = dict.lookup("tortuosity");
    const token t(is);
    if (t.isWord() && t.wordToken() == "cakeAnalysis")
    {
        return true;
    }
    if (t.isNumber() && t.number() >= 1 && t.number() <= 100)
    {
        tau = t.number();
        return false;
    }
    FatalIOErrorInFunction(dict)
        << "Entry 'tortuosity' of dictionary " << dict.name() << " is " << t
        << "; expected 'cakeAnalysis' or a value in [1, 100]" << nl
        << exit(FatalIOError);
    return true;
}

Foam::label patchOf(const Foam::fvMesh& mesh, const Foam::dictionary& dict, const Foam::word& key,
                    const Foam::word& deflt)
{
    using namespace Foam;
    const word name(dict.getOrDefault<word>(key, deflt));
    const label patchi = mesh.boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of dictionary " << dict.name() << ": the mesh has no patch '"
            << name << "'; patches: " << mesh.boundaryMesh().names() << nl << exit(FatalIOError);
    }
    return patchi;
}

// liquidSurface: descending (batch filter) or fixed (a full column)
bool surfaceDescends(const Foam::dictionary& props)
{
    return Foam::magDEMInput::checkedWord
    (
        props, "liquidSurface", {"descending", "fixed"}, "descending"
    ) == "descending";
}

bool differs(Foam::scalar a, Foam::scalar b)
{
    return Foam::mag(a - b) > 1e-12*Foam::max(Foam::mag(a), Foam::mag(b));
}

} // End anonymous namespace


Foam::flowModels::cfd3D::cfd3D(const fvMesh& mesh, const dictionary& dict)
:
    filtrationModel
    (
        mesh, dict, typeName, surfaceDescends(dict.subOrEmptyDict("cfd3DProps"))
    ),
    piso_(const_cast<fvMesh&>(mesh)),
    nu_(material_.kinematicViscosity()),
    smoothing_(false),
    smoothingLength_(1),
    selfInducedCorrection_(false),
    tortuosityFromCake_(true),
    tortuositySetting_(1),
    kozenyConstant_(2.5),
    dragLaw_(dragLaws::Law::kozenyCarmanStokes),
    minFluidFraction_(0.1),
    topPatch_(-1),
    mediumPatch_(-1),
    U_
    (
        IOobject("U", mesh.time().timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    ),
    p_
    (
        IOobject("p", mesh.time().timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    ),
    phi_
    (
        IOobject
        (
            "phi", mesh.time().timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    eps_
    (
        IOobject
        (
            "fluidFraction", mesh.time().timeName(), mesh, IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1),
        zeroGradientFvPatchScalarField::typeName
    ),
    Kd_
    (
        IOobject
        (
            "dragCoefficient", mesh.time().timeName(), mesh, IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", inv(dimTime), 0),
        zeroGradientFvPatchScalarField::typeName
    ),
    KdUp_
    (
        IOobject("KdUp", mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedVector("zero", dimVelocity/dimTime, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    Up_
    (
        IOobject
        (
            "particleVelocity", mesh.time().timeName(), mesh, IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimVelocity, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    meanDiameter_(0),
    tortuosity_(1),
    dragToParticles_(true),
    firstStep_(true),
    epsOfStartTime_(false),
    dragOnParticles_(Zero),
    sourceOnLiquid_(Zero),
    continuityError_(0),
    relativeContinuityError_(0),
    hydraulicTortuosity_(1),
    mappingStage_(cost_.add("mapping")),
    solveStage_(cost_.add("solve")),
    analysisStage_(cost_.add("analysis"))
{
    using namespace magDEMInput;
    refuseMovedEntry(props_, "nCorrectors", "system/fvSolution PISO/nCorrectors");
    checkPisoControls();
    smoothing_ = checkedWord(props_, "smoothing", {"none", "diffusion"}, "none") == "diffusion";
    smoothingLength_ = checkedScalar(props_, "smoothingLength", 0, 100, smoothingLength_);
    selfInducedCorrection_ = readSelfInducedCorrection();
    tortuosityFromCake_ = readTortuosity(props_, tortuositySetting_);
    dragLaw_ = bedDragLaw::readLaw(props_);
    minFluidFraction_ = checkedScalar(props_, "minFluidFraction", 1e-3, 0.9, minFluidFraction_);
    topPatch_ = patchOf(mesh, props_, "topPatch", "top");
    mediumPatch_ = patchOf(mesh, props_, "mediumPatch", "filterMedium");

    if (smoothing_)
    {
        checkSmoothingSolver();
    }
    kozenyConstant_ = cakeSettings_.kozenyConstant;

    tortuosity_ = tortuosityFromCake_ ? cake_.tortuosity : tortuositySetting_;
    warnIfFieldsRounded();

    setPressureBoundaries();
    mesh.setFluxRequired(p_.name());

    // the old-time levels of eps (d eps/dt) and phi (D10); a restart reads
    // the fluid fraction of the previous step from the start time
    epsOfStartTime_ = IOobject
    (
        eps_.name(), mesh.time().timeName(), mesh, IOobject::MUST_READ
    ).typeHeaderOk<volScalarField>(true);
    eps_.oldTime();
    phi_.oldTime();

    table_.open(mesh.time(), fileName("cfd3D")/mesh.time().timeName(), "flow.dat");
    table_
        << "# time_s superficialVelocity_m_per_s filtrateVolume_m3 liquidSurface_m"
        << " pressureDifference_Pa columnPressureDrop_Pa mediumPressureDrop_Pa"
        << " cakeHeight_m cakePorosity pathTortuosity hydraulicTortuosity"
        << " ruthVelocity_m_per_s dragOnParticlesZ_N sourceOnLiquidZ_N exchangeImbalance"
        << " continuityError relativeContinuityError resistanceTortuosity_"
        << word(magDEM::tortuosityRuleName(cakeSettings_.resistanceTortuosity))
        << " geometricTortuosity" << nl;

    Info<< "cfd3D: dp = " << pressureDifference_ << " Pa, R_m = " << mediumResistance_
        << " 1/m, " << piso_.nCorrPISO() << " PISO correctors (system/fvSolution), smoothing "
        << (smoothing_ ? "diffusion" : "none");
    if (smoothing_) Info<< " (" << smoothingLength_ << " diameters)";
    Info<< ", self-induced correction " << (selfInducedCorrection_ ? "on" : "off");
    Info<< ", tortuosity ";
    if (tortuosityFromCake_) Info<< "from the cake analysis";
    else Info<< tortuositySetting_;
    Info<< ", drag law " << bedDragLaw::lawName(dragLaw_);
    Info<< ", liquid surface " << (column_.descending() ? "descending" : "fixed")
        << ", clean-medium velocity " << characteristicSpeed() << " m/s" << endl;
}


void Foam::flowModels::cfd3D::writeSettings(dictionary& dict) const
{
    flowModel::writeSettings(dict);
    dictionary props;
    writeFilterSettings(props);
    props.add("smoothing", word(smoothing_ ? "diffusion" : "none"));
    props.add("smoothingLength", smoothingLength_);
    props.add("selfInducedCorrection", word(selfInducedCorrection_ ? "on" : "off"));
    if (tortuosityFromCake_) props.add("tortuosity", word("cakeAnalysis"));
    else props.add("tortuosity", tortuositySetting_);
    props.add("dragLaw", bedDragLaw::lawName(dragLaw_));
    props.add("liquidSurface", word(column_.descending() ? "descending" : "fixed"));
    props.add("minFluidFraction", minFluidFraction_);
    props.add("mediumPatch", mesh_.boundaryMesh()[mediumPatch_].name());
    props.add("topPatch", mesh_.boundaryMesh()[topPatch_].name());
    dict.add("cfd3DProps", props);
    dict.add("cakeAnalysisProps", cakeSettingsDict(cakeSettings_));
}


bool Foam::flowModels::cfd3D::readSelfInducedCorrection() const
{
    // the Green's function (D26) is that of the unsmoothed scheme: with
    // smoothing diffusion the correction is off, and refused when asked for
    const word setting =
        magDEMInput::checkedWord(props_, "selfInducedCorrection", {"on", "off"}, "on");
    if (!smoothing_)
    {
        return setting == "on";
    }
    if (props_.found("selfInducedCorrection") && setting == "on")
    {
        FatalIOErrorInFunction(props_)
            << "Entry 'selfInducedCorrection' of dictionary " << props_.name() << " is on"
            << " with 'smoothing diffusion': the correction (D26)-(D30) holds for the"
            << " unsmoothed scheme; expected 'selfInducedCorrection off' or 'smoothing none'"
            << nl << exit(FatalIOError);
    }
    return false;
}


void Foam::flowModels::cfd3D::setPressureBoundaries()
{
    auto& pb = p_.boundaryFieldRef();

    if (!isA<filterMediumPressureFvPatchScalarField>(pb[mediumPatch_]))
    {
        FatalErrorInFunction
            << "Field p, patch " << mesh_.boundary()[mediumPatch_].name()
            << ": flowModel cfd3D needs type filterMediumPressure (the filter medium),"
            << " not " << pb[mediumPatch_].type() << exit(FatalError);
    }
    auto& medium = refCast<filterMediumPressureFvPatchScalarField>(pb[mediumPatch_]);
    medium.setMedium(mediumResistance_, nu_);

    if (!isA<fixedValueFvPatchScalarField>(pb[topPatch_]))
    {
        FatalErrorInFunction
            << "Field p, patch " << mesh_.boundary()[topPatch_].name()
            << ": flowModel cfd3D needs type fixedValue (the pressure of the feed),"
            << " not " << pb[topPatch_].type() << exit(FatalError);
    }
    const scalar pOut = gAverage(medium.p0());
    const scalar pTop = pOut + pressureDifference_/material_.liquidDensity();
    const scalar pTopGiven = gAverage(pb[topPatch_]);  // collective: on every processor
    if (differs(pTopGiven, pTop))
    {
        WarningInFunction
            << "Field p, patch " << mesh_.boundary()[topPatch_].name() << ": value "
            << pTopGiven << " replaced by p0 + pressureDifference/liquidDensity = "
            << pTop << " m^2/s^2" << endl;
    }
    pb[topPatch_] == pTop;
    Info<< "cfd3D: p = " << pTop << " m^2/s^2 at patch " << mesh_.boundary()[topPatch_].name()
        << ", filter medium at patch " << mesh_.boundary()[mediumPatch_].name()
        << " (p0 = " << pOut << " m^2/s^2, nu = " << nu_ << " m^2/s)" << endl;
}


void Foam::flowModels::cfd3D::analyse(const magDEMCloud& cloud)
{
    analyseCake(cloud);
    tortuosity_ = tortuosityFromCake_ ? cake_.tortuosity : tortuositySetting_;
}


void Foam::flowModels::cfd3D::solveFlow()
{
    const scalar nu = nu_;
    #include "UEqn.H"
    #include "pEqn.H"
}


void Foam::flowModels::cfd3D::evolve(magDEMCloud& cloud, scalar deltaT)
{
    if (analysisDue(deltaT))
    {
        cost_.time(analysisStage_, [&] { analyse(cloud); });
    }

    if (firstStep_)
    {
        dragToParticles_ = cloud.simulation().settings().models.drag;
        if (!dragToParticles_)
        {
            WarningInFunction
                << "forceModels has no drag: the liquid feels the particles, the"
                << " particles do not feel the liquid (one-way coupling)" << endl;
        }
    }

    cost_.time(mappingStage_, [&] { particlesToCells(cloud); });
    if (firstStep_ && !epsOfStartTime_)
    {
        // a new run: no d(eps)/dt in the first step
        eps_.oldTime().primitiveFieldRef() = eps_.primitiveField();
        eps_.oldTime().correctBoundaryConditions();
    }
    firstStep_ = false;

    cost_.time(solveStage_, [&] { solveFlow(); });
    cost_.time(mappingStage_, [&] { cellsToParticles(cloud); });
    cost_.time(analysisStage_, [&] { diagnose(cloud); });

    cloud.setFiltrateVelocity(velocity_);
    endStep(cloud, deltaT);
}


void Foam::flowModels::cfd3D::diagnose(const magDEMCloud& cloud)
{
    const scalarField& V = mesh_.V();
    const fvPatch& medium = mesh_.boundary()[mediumPatch_];

    // superficial velocity through the medium (outflow positive)
    const scalar mediumArea = gSum(medium.magSf());
    velocity_ = gSum(phi_.boundaryField()[mediumPatch_])/mediumArea;

    // liquid source of (D6) integrated, in N (dynamic)
    sourceOnLiquid_ = Zero;
    forAll(V, c)
    {
        sourceOnLiquid_ -= material_.liquidDensity()*V[c]*(Kd_[c]*U_[c] - KdUp_[c]);
    }
    reduce(sourceOnLiquid_, sumOp<vector>());

    // drag on the particles as magDEM applies it (or would, one-way)
    dragOnParticles_ = Zero;
    const auto& P = cloud.simulation().particles();
    label largest = -1;
    scalar largestForce = 0;
    for (label i = 0; i < cloud.ownedCount(); ++i)
    {
        vector fi;
        if (dragToParticles_)
        {
            fi = cloud.dragOnParticle(i);
        }
        else
        {
            fi = beta_[i]*(liquidAtParticle_[i] - magDEMAdapter::toVector(P.velocity[i]));
        }
        dragOnParticles_ += fi;
        if (mag(fi) > largestForce)
        {
            largestForce = mag(fi);
            largest = i;
        }
    }
    if (cloud.distributed())
    {
        reduce(dragOnParticles_, sumOp<vector>());
    }
    if (debug && largest >= 0)
    {
        const magDEM::Vec3& x = P.position[largest];
        const magDEM::Vec3& v = P.velocity[largest];
        Info<< "cfd3D: largest drag " << largestForce << " N on particle " << largest
            << " (id " << P.id[largest] << ") at (" << x.x() << ' ' << x.y() << ' ' << x.z()
            << "), beta " << beta_[largest] << " kg/s, liquid " << liquidAtParticle_[largest]
            << ", particle (" << v.x() << ' ' << v.y() << ' ' << v.z() << ") m/s" << endl;
    }

    // continuity (D5): local error per step (OpenFOAM's sum local) and the
    // largest cell imbalance relative to the flow through a cell
    const volScalarField contErr(fvc::div(phi_) + fvc::ddt(eps_));
    const scalar deltaT = mesh_.time().deltaTValue();
    continuityError_ = deltaT*gSum(mag(contErr.primitiveField())*V)/gSum(V);
    const scalar dz = cloud.voxels().grid().edge.z();
    relativeContinuityError_ =
        gMax(mag(contErr.primitiveField()))*dz/max(mag(velocity_), VSMALL);

    // hydraulic tortuosity (D14): mean speed / mean axial speed in the cake
    const magDEM::VoxelGrid& grid = cloud.voxels().grid();
    const labelList& cellOf = cloud.voxels().meshCellOfVoxel();
    const label cakeLayers = label(std::round(cake_.height/grid.edge.z()));
    scalar speed = 0, axial = 0;
    for (label v = 0; v < min(cakeLayers, grid.layers())*grid.layerSize(); ++v)
    {
        if (cellOf[v] < 0) continue;  // another processor's cell
        speed += mag(U_[cellOf[v]]);
        axial += mag(U_[cellOf[v]].z());
    }
    reduce(speed, sumOp<scalar>());
    reduce(axial, sumOp<scalar>());
    hydraulicTortuosity_ = axial > 0 ? speed/axial : 1;
}


void Foam::flowModels::cfd3D::writeRow(const magDEMCloud&)
{
    const fvPatch& medium = mesh_.boundary()[mediumPatch_];
    const fvPatch& top = mesh_.boundary()[topPatch_];
    const auto& mediumBC =
        refCast<const filterMediumPressureFvPatchScalarField>(p_.boundaryField()[mediumPatch_]);
    const scalar pOut = gSum(mediumBC.p0()*medium.magSf())/gSum(medium.magSf());
    const scalar pMedium = gSum(mediumBC*medium.magSf())/gSum(medium.magSf());
    const scalar pTop =
        gSum(p_.boundaryField()[topPatch_]*top.magSf())/gSum(top.magSf());
    const scalar ruth = ruthVelocity();
    const scalar density = material_.liquidDensity();
    const scalar imbalance =
        mag(dragOnParticles_ + sourceOnLiquid_)/max(mag(dragOnParticles_), VSMALL);

    table_
        << mesh_.time().value() << ' ' << velocity_ << ' ' << column_.filtrateVolume() << ' '
        << column_.surfaceHeight() << ' ' << density*(pTop - pOut) << ' '
        << density*(pTop - pMedium) << ' ' << density*(pMedium - pOut) << ' '
        << cake_.height << ' ' << cake_.porosity << ' ' << cake_.pathTortuosity << ' '
        << hydraulicTortuosity_ << ' ' << ruth << ' ' << dragOnParticles_.z() << ' '
        << sourceOnLiquid_.z() << ' ' << imbalance << ' ' << continuityError_ << ' '
        << relativeContinuityError_ << ' ' << cake_.tortuosity << ' '
        << cake_.geometricTortuosity << nl;

    Info<< "cfd3D: superficial velocity " << velocity_ << " m/s (Ruth law of the cake "
        << ruth << "), column pressure drop " << density*(pTop - pMedium)
        << " Pa, continuity error " << continuityError_ << ", exchange imbalance "
        << imbalance << endl;
}


void Foam::flowModels::cfd3D::writeState() const
{
    column_.write(velocity_, lastAnalysisTime_, cake_);
    table_.flush();
}


void Foam::flowModels::cfd3D::warnIfFieldsRounded() const
{
    // OpenFOAM writes U, p, phi and fluidFraction with writePrecision
    // digits in ascii: a restart then continues from rounded fields
    const Time& runTime = mesh_.time();
    if (runTime.writeFormat() == IOstream::ASCII && IOstream::defaultPrecision() < 17)
    {
        Info<< "cfd3D: writeFormat ascii with writePrecision " << IOstream::defaultPrecision()
            << ": a run continued from a written time starts from fields rounded to"
            << " that many digits and is not the uninterrupted run to the last bit;"
            << " writePrecision 17 (or writeFormat binary) makes it exact" << endl;
    }
}


void Foam::flowModels::cfd3D::checkPisoControls() const
{
    const dictionary& solution = mesh_.solutionDict();
    const dictionary* piso = solution.findDict("PISO");
    if (!piso || !piso->found("nCorrectors"))
    {
        FatalIOErrorInFunction(solution)
            << "Missing entry 'nCorrectors' in sub-dictionary PISO of " << solution.name()
            << ": flowModel cfd3D needs the number of PISO pressure corrections"
            << " per coupling step, e.g. PISO { nCorrectors 3; }" << nl << exit(FatalIOError);
    }
    magDEMInput::checkedLabel(*piso, "nCorrectors", 1, 100, 1);
}


void Foam::flowModels::cfd3D::checkSmoothingSolver() const
{
    const dictionary& solution = mesh_.solutionDict();
    const dictionary* solvers = solution.findDict("solvers");
    if (!solvers || !solvers->isDict(smoothingSolverName))
    {
        FatalIOErrorInFunction(solution)
            << "Missing sub-dictionary '" << smoothingSolverName << "' in sub-dictionary"
            << " solvers of " << solution.name() << ": cfd3DProps/smoothing diffusion solves (D4)"
            << " with it; a symmetric solver to round-off, e.g. " << smoothingSolverName
            << " { solver PCG; preconditioner DIC; tolerance 1e-15; relTol 0; maxIter 1000; }"
            << nl << exit(FatalIOError);
    }
}
