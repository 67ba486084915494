#include "ruth1D.H"
#include "bedDragLaw.H"
#include "magDEMCloud.H"
#include "magDEMAdapter.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/analysis/SphereBoxOverlap.hpp"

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

// ruth1DProps/loading: consistent (F3c) or source (F3s, the default)
bool readConsistentLoading(const Foam::dictionary& props)
{
    return Foam::magDEMInput::checkedWord
    (
        props, "loading", {"source", "consistent"}, "source"
    ) == "consistent";
}

// (C7) eps_k of every layer of the cloud's voxel grid, of the whole scene
// (the beads the cake analysis gathered)
std::vector<double> layerPorosityOf(const Foam::magDEMCloud& cloud)
{
    const magDEM::VoxelGrid& grid = cloud.voxels().grid();
    return Foam::magDEMAdapter::guarded("computing the layer porosity", [&]
    {
        return magDEM::layerPorosity
        (
            magDEM::porosityPerCell(cloud.wholeParticles(), grid), grid
        );
    });
}

// The voxel layer holding height z (the bottom or top one outside the grid)
Foam::label layerOf(Foam::scalar z, const magDEM::VoxelGrid& grid)
{
    const Foam::label k = std::floor((z - grid.lo.z())/grid.edge.z());
    return Foam::min(Foam::max(k, 0), grid.layers() - 1);
}

} // End anonymous namespace


Foam::flowModels::ruth1D::ruth1D(const fvMesh& mesh, const dictionary& dict)
:
    filtrationModel(mesh, dict, typeName, true),
    consistentLoading_(readConsistentLoading(props_)),
    dragLaw_(bedDragLaw::readLaw(props_)),
    flowStage_(cost_.add("flowModel"))
{
    if (column_.startState().found("layerPorosity"))
    {
        const scalarList eps(column_.startState().get<scalarList>("layerPorosity"));
        layerPorosity_.assign(eps.begin(), eps.end());
    }
    if (consistentLoading_ && layerPorosity_.empty())
    {
        // no eps_k in the start state (one of loading source): analyse first
        lastAnalysisTime_ = -GREAT;
    }

    table_.open(mesh.time(), fileName("ruth1D")/mesh.time().timeName(), "filtration.dat");
    // the header is the last comment line
    table_
        << "# loading " << loadingName() << nl
        << "# cake: the deposit; tortuosity and r_c = R_c/h_c with resistanceTortuosity "
        << magDEM::tortuosityRuleName(cakeSettings_.resistanceTortuosity) << nl
        << "# time_s filtrateVelocity_m_per_s filtrateVolume_m3 liquidSurface_m"
        << " cakeHeight_m porosity tortuosity specificResistance_per_m2"
        << " particleDragZ_N" << nl;

    Info<< "ruth1D: dp = " << pressureDifference_ << " Pa, R_m = " << mediumResistance_
        << " 1/m, filter area " << column_.filterArea() << " m^2, clean-medium velocity "
        << characteristicSpeed() << " m/s" << nl
        << "ruth1D: loading " << loadingName()
        << (props_.found("loading") ? "" : " (the default; ruth1DProps/loading not given)")
        << ": "
        << (
               consistentLoading_
             ? "the drag law (D3) " + bedDragLaw::lawName(dragLaw_) + " of each particle's"
               " layer porosity eps_k against the interstitial velocity -v/eps_k"
             : "Stokes drag against the superficial velocity -v for every particle"
               " (the source's model)"
           )
        << endl;
}


void Foam::flowModels::ruth1D::writeSettings(dictionary& dict) const
{
    flowModel::writeSettings(dict);
    dictionary props;
    writeFilterSettings(props);
    props.add("loading", loadingName());
    props.add("dragLaw", bedDragLaw::lawName(dragLaw_));
    dict.add("ruth1DProps", props);
    dict.add("cakeAnalysisProps", cakeSettingsDict(cakeSettings_));
}


Foam::word Foam::flowModels::ruth1D::loadingName() const
{
    return consistentLoading_ ? "consistent" : "source";
}


Foam::scalar Foam::flowModels::ruth1D::cakePressure
(
    label nParticles,
    scalar diameter
) const
{
    // (F3c): the drag of a layer is the pressure drop across it, so the
    // cake carries at most dp; (F3s): Stokes drag at the clean-medium speed
    if (consistentLoading_) return pressureDifference_;
    const scalar stokes = 3*constant::mathematical::pi*material_.viscosity()*diameter;
    return nParticles*stokes*characteristicSpeed()/column_.filterArea();
}


void Foam::flowModels::ruth1D::analyse(const magDEMCloud& cloud)
{
    analyseCake(cloud);
    if (consistentLoading_)
    {
        layerPorosity_ = layerPorosityOf(cloud);
    }
    // (S16)-(S17), the deposit's layers in series (C28)
    velocity_ = ruthVelocity();
}


Foam::scalar Foam::flowModels::ruth1D::loadingPorosity
(
    scalar z,
    const magDEM::VoxelGrid& grid
) const
{
    // (F3c): in the deposit the slab of R_c (C28), above it the mesh layer
    const scalar above = z - grid.lo.z();
    if (above < cake_.height && !cake_.slabPorosity.empty())
    {
        const label j = min(label(above/cake_.slabThickness), label(cake_.slabPorosity.size()) - 1);
        return cake_.slabPorosity[j];
    }
    return layerPorosity_[layerOf(z, grid)];
}


void Foam::flowModels::ruth1D::setConsistentDrag(magDEMCloud& cloud) const
{
    const magDEM::Particles& P = cloud.simulation().particles();
    const magDEM::VoxelGrid& grid = cloud.voxels().grid();
    const label n = P.size();
    std::vector<magDEM::Vec3> u(n);
    std::vector<double> beta(n);
    for (label i = 0; i < n; ++i)
    {
        const scalar eps = loadingPorosity(P.position[i].z(), grid);
        // (F3c): the interstitial velocity of the layer and (D3) at its eps
        u[i] = magDEM::Vec3(0, 0, -velocity_/eps);
        beta[i] = bedDragLaw::dragCoefficient
        (
            dragLaw_, material_.viscosity(), material_.liquidDensity(), P.diameter[i], eps,
            (u[i] - P.velocity[i]).norm(), cake_.tortuosity, cakeSettings_.kozenyConstant
        );
    }
    cloud.simulation().setLiquidVelocity(u);
    cloud.simulation().setDragCoefficients(beta);
}


void Foam::flowModels::ruth1D::evolve(magDEMCloud& cloud, scalar deltaT)
{
    cost_.time(flowStage_, [&]
    {
        if (analysisDue(deltaT))
        {
            analyse(cloud);
        }
        // (F3s); with (F3c) the filtrate velocity for the cloud's report
        cloud.setLiquidVelocity(vector(0, 0, -velocity_));
        cloud.setFiltrateVelocity(velocity_);
        if (consistentLoading_ && cloud.simulation().settings().models.drag)
        {
            setConsistentDrag(cloud);
        }
        endStep(cloud, deltaT);
    });
}


void Foam::flowModels::ruth1D::writeRow(const magDEMCloud& cloud)
{
    table_
        << mesh_.time().value() << ' ' << velocity_ << ' ' << column_.filtrateVolume() << ' '
        << column_.surfaceHeight() << ' ' << cake_.height << ' ' << cake_.porosity << ' '
        << cake_.tortuosity << ' ' << cake_.specificResistance << ' '
        << cloud.dragOnParticles().z() << nl;
}


void Foam::flowModels::ruth1D::writeState() const
{
    dictionary entries;
    entries.add("loading", loadingName());
    if (consistentLoading_)
    {
        // eps_k of the last analysis: the drag until the next one (F3c)
        entries.add("layerPorosity", scalarList(layerPorosity_.begin(), layerPorosity_.end()));
    }
    column_.write(velocity_, lastAnalysisTime_, cake_, entries);
    table_.flush();
}
