#include "cakeAnalysisFunctionObject.H"
#include "cakeState.H"
#include "magDEMCloud.H"
#include "readMagDEMSettings.H"
#include "readVtkOutput.H"
#include "dictionaryChecks.H"
#include "magDEMAdapter.H"
#include "particleExchange.H"
#include "addToRunTimeSelectionTable.H"

#include "magDEM/analysis/SphereBoxOverlap.hpp"
#include "magDEM/analysis/Structuring.hpp"
#include "magDEM/io/ParticleState.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cakeAnalysis, 0);
    addToRunTimeSelectionTable(functionObject, cakeAnalysis, dictionary);
}
}

namespace
{

// Filtrate velocity of a written time (the state of ruth1D or cfd3D), 0
// when there is none.
Foam::scalar writtenFiltrateVelocity(const Foam::fvMesh& mesh)
{
    using namespace Foam;
    for (const word model : {"ruth1D", "cfd3D"})
    {
        IOobject io
        (
            model, mesh.time().timeName(), "uniform", mesh.time(),
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        );
        if (io.typeHeaderOk<IOdictionary>(true))
        {
            return IOdictionary(io).getOrDefault<scalar>("filtrateVelocity", 0);
        }
    }
    return 0;
}

} // End anonymous namespace


Foam::functionObjects::cakeAnalysis::cakeAnalysis
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    porosity_
    (
        IOobject("porosity", runTime.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh_,
        dimensionedScalar("porosity", dimless, 1.0),
        "zeroGradient"
    )
{
    // the solver's dictionary when it runs in the solver, else (a
    // post-processing run) read from the case
    autoPtr<IOdictionary> readHere;
    const IOdictionary* solverProperties = mesh_.findObject<IOdictionary>("magDEMProperties");
    if (!solverProperties)
    {
        readHere.reset
        (
            new IOdictionary
            (
                IOobject("magDEMProperties", runTime.constant(), mesh_, IOobject::MUST_READ)
            )
        );
    }
    const dictionary& properties = solverProperties ? *solverProperties : readHere();
    scene_ = magDEMInput::readSceneSettings(properties, mesh_);
    propsSettings_ = readCakeSettings(properties.subOrEmptyDict("cakeAnalysisProps"));
    voxels_ = std::make_unique<meshVoxels>(mesh_, scene_.domain);
    read(dict);
    openTables();
}


Foam::functionObjects::cakeAnalysis::~cakeAnalysis() = default;


bool Foam::functionObjects::cakeAnalysis::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    cakeSettings_ = readCakeSettings(dict, propsSettings_);
    agglomerateSettings_ = magDEMInput::readAgglomerateSettings(dict);
    return true;
}


void Foam::functionObjects::cakeAnalysis::openTables()
{
    const fileName folder(fileName(name())/time_.timeName());
    cakeTable_.open(time_, folder, "cake.dat");
    // the header is the last comment line
    cakeTable_
        << "# cake: the deposit; porosity of the whole deposit; tortuosity, r_c and R_c"
        << " with resistanceTortuosity "
        << magDEM::tortuosityRuleName(cakeSettings_.resistanceTortuosity) << nl
        << "# time_s cakeHeight_m porosity tortuosity specificResistance_per_m2"
        << " resistance_per_m liquidSpeed_m_per_s E_S agglomerates"
        << " meanAgglomerateSize particleMeanAgglomerateSize largestAgglomerate"
        << " bulkPorosity bulkSpecificResistance_per_m2 geometricTortuosity"
        << " depositParticles pathTortuosity E_S_dipole" << nl;
    profileTable_.open(time_, folder, "porosityProfile.dat");
    profileTable_ << "# time_s z_m porosity" << nl;
    depositProfileTable_.open(time_, folder, "depositProfile.dat");
    depositProfileTable_ << "# time_s z_m porosity" << nl;
    sizeTable_.open(time_, folder, "agglomerateSizes.dat");
    sizeTable_ << "# time_s particlesPerAgglomerate agglomerates" << nl;
}


void Foam::functionObjects::cakeAnalysis::appendRows
(
    const Foam::cakeState& state,
    const std::vector<double>& meshProfile,
    const magDEM::DepositCake& cake,
    const magDEM::Agglomerates& groups,
    scalar liquidSpeed,
    scalar structuring,
    scalar dipoleStructuring
)
{
    const scalar t = time_.value();
    const magDEM::VoxelGrid& grid = voxels_->grid();
    cakeTable_
        << t << ' ' << state.height << ' ' << state.porosity << ' ' << state.tortuosity << ' '
        << state.specificResistance << ' ' << state.resistance << ' ' << liquidSpeed << ' '
        << structuring << ' ' << groups.count << ' ' << groups.numberMeanSize << ' '
        << groups.particleMeanSize << ' ' << groups.largest << ' ' << state.bulkPorosity << ' '
        << state.bulkSpecificResistance << ' ' << state.geometricTortuosity << ' '
        << state.depositParticles << ' ' << state.pathTortuosity << ' ' << dipoleStructuring
        << endl;
    forAll(meshProfile, k)
    {
        profileTable_
            << t << ' ' << grid.lo.z() + (k + 0.5)*grid.edge.z() << ' ' << meshProfile[k] << nl;
    }
    forAll(cake.layerPorosity, k)
    {
        // the centre of the layer below h_c (C25)
        const scalar l = cake.grid.edge.z();
        const scalar z = cake.grid.lo.z() + 0.5*(k*l + min((k + 1)*l, cake.height));
        depositProfileTable_ << t << ' ' << z << ' ' << cake.layerPorosity[k] << nl;
    }
    forAll(groups.histogram, size)
    {
        if (groups.histogram[size] > 0)
        {
            sizeTable_ << t << ' ' << size << ' ' << groups.histogram[size] << nl;
        }
    }
}


bool Foam::functionObjects::cakeAnalysis::execute()
{
    // the particles of the run, or of the written time (postProcess)
    const magDEMCloud* cloud = mesh_.findObject<magDEMCloud>("magDEMCloud");
    magDEM::Particles written;
    scalar liquidSpeed = 0;
    scalar filtrateVelocity = 0;
    scalar magnetisation = 0;
    if (cloud)
    {
        liquidSpeed = cloud->liquidSpeed();
        filtrateVelocity = cloud->filtrateVelocity();
        magnetisation = cloud->simulation().massMagnetisation();
    }
    else
    {
        const fileName state(magDEMCloud::stateFile(time_, time_.timeName()));
        if (!isFile(state))
        {
            WarningInFunction << "No particles at time " << time_.timeName()
                << " (no " << state << "): skipped" << endl;
            return false;
        }
        written = magDEMAdapter::guarded("reading the particle state", [&]
        {
            return magDEM::readParticleState(state, scene_.solidDensity);
        });
        if (Pstream::parRun())
        {
            // a decomposed case: every processor's beads (doc/theory/parallel.md)
            written = allGatherParticles(written);
        }
        liquidSpeed = writtenFiltrateVelocity(mesh_);
        filtrateVelocity = liquidSpeed;
        magnetisation = magDEMAdapter::guarded("evaluating the magnetisation law", [&]
        {
            return magDEM::makeMagnetisationLaw(scene_.magnetisationLaw, scene_.magnetisation)
                ->massMagnetisation(scene_.field.fluxDensity);
        });
    }
    // the whole scene on every processor (gathered at this cadence in a
    // distributed run): the deposit and the agglomerates cross the slabs
    const magDEM::Particles& particles = cloud ? cloud->wholeParticles() : written;
    const magDEM::VoxelGrid& grid = voxels_->grid();

    const std::vector<double> eps = magDEMAdapter::guarded("computing the porosity", [&]
    {
        return magDEM::porosityPerCell(particles, grid);
    });
    forAll(voxels_->meshCellOfVoxel(), v)
    {
        const label celli = voxels_->meshCellOfVoxel()[v];
        if (celli >= 0) porosity_[celli] = eps[v];
    }
    porosity_.correctBoundaryConditions();

    const magDEM::DepositCake cake =
        analyseDeposit(particles, scene_, grid, filtrateVelocity, cakeSettings_);
    const cakeState state = cakeStateOf(cake, scene_.domain);
    const magDEM::Agglomerates groups = magDEMAdapter::guarded("finding the agglomerates", [&]
    {
        return magDEM::findAgglomerates(particles, scene_.domain, agglomerateSettings_);
    });
    const double meanDiameter = particles.meanDiameter();
    // (S19) with the source's M, and with the M_eff of the dipole moments
    // the model uses (doc/theory/cakeAnalysis.md (C18)); without
    // magnetisation no dipole energy: E_S is infinite
    const auto structuringAt = [&](scalar M)
    {
        return M > 0
          ? magDEM::structuringParameter
            (
                scene_.viscosity, liquidSpeed, scene_.solidDensity, M, meanDiameter
            )
          : std::numeric_limits<scalar>::infinity();
    };
    const scalar structuring = structuringAt(magnetisation);
    const scalar dipoleStructuring =
        structuringAt(scene_.dipoleMagnetisationFraction*magnetisation);

    appendRows
    (
        state,
        magDEMAdapter::guarded("computing the layer porosity", [&]
        {
            return magDEM::layerPorosity(eps, grid);
        }),
        cake, groups, liquidSpeed, structuring,
        dipoleStructuring
    );

    Info<< type() << ' ' << name() << ": deposit of " << state.depositParticles
        << " particles, h_c = " << state.height << " m, eps = " << state.porosity
        << " (bulk " << state.bulkPorosity << "), tau = " << state.tortuosity << " ("
        << state.tortuosityRule << "; geometric " << state.geometricTortuosity << "), r_c = "
        << state.specificResistance << " 1/m^2, E_S = " << structuring << " (M_eff: "
        << dipoleStructuring << ")"
        << ", agglomerates " << groups.count << " (mean size " << groups.numberMeanSize
        << ")" << endl;
    return true;
}


bool Foam::functionObjects::cakeAnalysis::write()
{
    porosity_.instance() = time_.timeName();
    porosity_.write();
    // the rows so far onto the disk (each row reached the file whole)
    for (caseTable* table : {&cakeTable_, &profileTable_, &depositProfileTable_, &sizeTable_})
    {
        table->flush();
    }
    return true;
}
