#include "ruth1D.H"
#include "magDEMCloud.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOdictionary.H"

namespace Foam
{
namespace flowModels
{
    defineTypeNameAndDebug(ruth1D, 0);
    addToRunTimeSelectionTable(flowModel, ruth1D, dictionary);
}
}

namespace
{
const Foam::word stateName("ruth1D");
}


Foam::flowModels::ruth1D::ruth1D(const fvMesh& mesh, const dictionary& dict)
:
    flowModel(mesh, dict),
    pressureDifference_(0),
    mediumResistance_(0),
    viscosity_(0),
    analysisInterval_(0),
    analysisDict_(dict.subOrEmptyDict("cakeAnalysisProps")),
    filterArea_(0),
    surfaceHeight_(mesh.bounds().max().z()),
    filtrateVolume_(0),
    velocity_(0),
    lastAnalysisTime_(-GREAT),
    finished_(false),
    cake_()
{
    const dictionary props(dict.subDict("ruth1DProps"));
    pressureDifference_ = magDEMInput::checkedScalar(props, "pressureDifference", 0, 1e9);
    mediumResistance_ = magDEMInput::checkedScalar(props, "mediumResistance", 1, 1e16);
    analysisInterval_ = magDEMInput::checkedScalar(props, "analysisInterval", 0, 1e3, 1e-4);
    viscosity_ = magDEMInput::checkedScalar
    (
        dict.subOrEmptyDict("material"), "viscosity", 1e-7, 1e3, 1e-3
    );
    const boundBox& bb = mesh.bounds();
    filterArea_ = (bb.max().x() - bb.min().x())*(bb.max().y() - bb.min().y());
    velocity_ = characteristicSpeed();

    // restart: the liquid surface and filtrate volume of the start time
    IOobject stateIO
    (
        stateName, mesh.time().timeName(), "uniform", mesh.time(),
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary state(stateIO);
        surfaceHeight_ = state.get<scalar>("liquidSurface");
        filtrateVolume_ = state.get<scalar>("filtrateVolume");
        Info<< "ruth1D: continuing with the liquid surface at " << surfaceHeight_
            << " m and filtrate volume " << filtrateVolume_ << " m^3" << endl;
    }

    const fileName dir(mesh.time().path()/"postProcessing"/"ruth1D"/mesh.time().timeName());
    mkDir(dir);
    table_.reset(new OFstream(dir/"filtration.dat"));
    table_().precision(10);
    table_()
        << "# time_s filtrateVelocity_m_per_s filtrateVolume_m3 liquidSurface_m"
        << " cakeHeight_m porosity tortuosity specificResistance_per_m2" << nl;

    Info<< "ruth1D: dp = " << pressureDifference_ << " Pa, R_m = " << mediumResistance_
        << " 1/m, filter area " << filterArea_ << " m^2, clean-medium velocity "
        << characteristicSpeed() << " m/s" << endl;
}


Foam::scalar Foam::flowModels::ruth1D::characteristicSpeed() const
{
    // (S16) with no cake
    return pressureDifference_/(viscosity_*mediumResistance_);
}


void Foam::flowModels::ruth1D::analyse(const magDEMCloud& cloud)
{
    cake_ = analyseCake(cloud, analysisDict_);
    // (S16)-(S17), the cake's layers in series
    velocity_ = pressureDifference_/(viscosity_*(mediumResistance_ + cake_.resistance));
    lastAnalysisTime_ = mesh_.time().value();
}


void Foam::flowModels::ruth1D::evolve(magDEMCloud& cloud, scalar deltaT)
{
    if (mesh_.time().value() - lastAnalysisTime_ >= analysisInterval_ - SMALL*deltaT)
    {
        analyse(cloud);
    }
    cloud.setLiquidVelocity(vector(0, 0, -velocity_));

    // the surface descends steadily through the DEM substeps of this step
    cloud.simulation().setLiquidSurface(surfaceHeight_, -velocity_);
    surfaceHeight_ -= velocity_*deltaT;
    filtrateVolume_ += velocity_*filterArea_*deltaT;
    writeRow();

    // the liquid is gone when the surface reaches the cake (or the medium)
    finished_ = surfaceHeight_ <= cake_.height + cake_.layerHeight;
}


void Foam::flowModels::ruth1D::writeRow()
{
    table_()
        << mesh_.time().value() << ' ' << velocity_ << ' ' << filtrateVolume_ << ' '
        << surfaceHeight_ << ' ' << cake_.height << ' ' << cake_.porosity << ' '
        << cake_.tortuosity << ' ' << cake_.specificResistance << nl;
}


void Foam::flowModels::ruth1D::write() const
{
    IOdictionary state
    (
        IOobject
        (
            stateName, mesh_.time().timeName(), "uniform", mesh_.time(),
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    state.add("liquidSurface", surfaceHeight_);
    state.add("filtrateVolume", filtrateVolume_);
    state.add("filtrateVelocity", velocity_);
    // all digits: a restart continues from exactly this surface and volume
    const unsigned precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    state.regIOobject::write();
    IOstream::defaultPrecision(precision);
    table_().flush();
}
