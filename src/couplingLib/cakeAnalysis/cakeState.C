#include "cakeState.H"
#include "magDEMCloud.H"
#include "dictionaryChecks.H"
#include "magDEMAdapter.H"
#include "volFields.H"

#include <cmath>
#include <limits>
#include <utility>

Foam::meshVoxels::meshVoxels(const fvMesh& mesh, const magDEM::Domain& domain)
{
    // edge lengths from the first cell's bounding box; bounds and cell count
    // of the whole mesh, so that a decomposed mesh maps its cells into the
    // one grid of the whole case
    const boundBox cellBox(mesh.points(), mesh.cellPoints()[0], false);
    const vector edge = cellBox.span();
    const boundBox& bb = mesh.bounds();
    const vector length = bb.span();
    std::array<magDEM::Index, 3> count;
    for (direction a = 0; a < 3; ++a)
    {
        count[a] = label(std::round(length[a]/edge[a]));
    }
    const label meshCells = returnReduce(mesh.nCells(), sumOp<label>());
    if (count[0]*count[1]*count[2] != meshCells)
    {
        FatalErrorInFunction
            << "The cake analysis needs a uniform Cartesian mesh (blockMesh, one"
            << " block, no grading): " << meshCells << " cells, but the first"
            << " cell's edges " << edge << " give " << count[0] << " x " << count[1]
            << " x " << count[2] << exit(FatalError);
    }
    grid_ = magDEM::VoxelGrid::make
    (
        magDEMAdapter::toVec3(bb.min()),
        count,
        magDEM::Vec3(length.x()/count[0], length.y()/count[1], length.z()/count[2]),
        domain
    );
    meshCellOfVoxel_.setSize(grid_.size(), -1);
    forAll(mesh.C(), celli)
    {
        const vector local = mesh.C()[celli] - bb.min();
        const label ix = min(count[0] - 1, label(local.x()/grid_.edge.x()));
        const label iy = min(count[1] - 1, label(local.y()/grid_.edge.y()));
        const label iz = min(count[2] - 1, label(local.z()/grid_.edge.z()));
        meshCellOfVoxel_[grid_.index(ix, iy, iz)] = celli;
    }
}


magDEM::DepositCakeSettings Foam::readCakeSettings
(
    const dictionary& dict,
    const magDEM::DepositCakeSettings& defaults
)
{
    using magDEMInput::checkedScalar;
    if (dict.found("cakeThreshold"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'cakeThreshold' of dictionary " << dict.name() << " is no longer used:"
            << " the cake is the deposit, the beads resting on the filter medium"
            << " (doc/theory/cakeAnalysis.md, (C21)-(C23)); remove it" << nl
            << exit(FatalIOError);
    }
    magDEM::DepositCakeSettings s = defaults;
    s.kozenyConstant = checkedScalar(dict, "kozenyConstant", 1e-3, 1e3, s.kozenyConstant);
    s.voxelDiameters = checkedScalar(dict, "voxelDiameters", 0.05, 1, s.voxelDiameters);
    s.bulkMarginDiameters =
        checkedScalar(dict, "bulkMarginDiameters", 0, 10, s.bulkMarginDiameters);
    s.fluidPorosity = checkedScalar(dict, "fluidVoxelPorosity", 0.05, 0.95, s.fluidPorosity);
    s.resistanceLayerDiameters =
        checkedScalar(dict, "resistanceLayerDiameters", 0.05, 10, s.resistanceLayerDiameters);
    s.deposit.speedFraction =
        checkedScalar(dict, "depositSpeedFraction", 1e-6, 1, s.deposit.speedFraction);
    s.deposit.contactTolerance =
        checkedScalar(dict, "contactTolerance", 0, 0.5, s.deposit.contactTolerance);
    const word rule = magDEMInput::checkedWord
    (
        dict, "resistanceTortuosity", {"pathRule", "geometric"},
        magDEM::tortuosityRuleName(s.resistanceTortuosity)
    );
    s.resistanceTortuosity =
        rule == "geometric" ? magDEM::TortuosityRule::geometric : magDEM::TortuosityRule::pathRule;
    return s;
}


Foam::dictionary Foam::cakeSettingsDict(const magDEM::DepositCakeSettings& s)
{
    dictionary d;
    d.add("kozenyConstant", s.kozenyConstant);
    d.add("voxelDiameters", s.voxelDiameters);
    d.add("bulkMarginDiameters", s.bulkMarginDiameters);
    d.add("fluidVoxelPorosity", s.fluidPorosity);
    d.add("resistanceLayerDiameters", s.resistanceLayerDiameters);
    d.add("depositSpeedFraction", s.deposit.speedFraction);
    d.add("contactTolerance", s.deposit.contactTolerance);
    d.add("resistanceTortuosity", word(magDEM::tortuosityRuleName(s.resistanceTortuosity)));
    return d;
}


Foam::scalar Foam::depositReferenceSpeed
(
    scalar filtrateVelocity,
    const magDEM::SceneSettings& scene,
    const magDEM::Particles& particles
)
{
    if (filtrateVelocity > 0 || !scene.models.gravity) return max(filtrateVelocity, scalar(0));
    const scalar inf = GREAT;
    const scalar d = magDEM::sauterMeanDiameter(particles, -inf, inf);
    return mag(scene.solidDensity - scene.liquidDensity)*scene.gravity.norm()*sqr(d)
        /(18*scene.viscosity);
}


magDEM::DepositCake Foam::analyseDeposit
(
    const magDEM::Particles& particles,
    const magDEM::SceneSettings& scene,
    const magDEM::VoxelGrid& grid,
    scalar filtrateVelocity,
    const magDEM::DepositCakeSettings& settings
)
{
    return magDEMAdapter::guarded("analysing the cake", [&]
    {
        return magDEM::analyseDeposit
        (
            particles, scene.domain, grid,
            depositReferenceSpeed(filtrateVelocity, scene, particles), settings
        );
    });
}


Foam::cakeState Foam::cakeStateOf
(
    const magDEM::DepositCake& cake,
    const magDEM::Domain& domain
)
{
    cakeState state;
    state.height = cake.height;
    state.top = cake.deposit.count > 0 ? cake.deposit.top : domain.lo.z();
    state.bedTop = cake.deposit.bedTop;
    state.porosity = cake.porosity;
    state.bulkPorosity = cake.bulkPorosity;
    state.tortuosity = cake.tortuosity;
    state.tortuosityRule = magDEM::tortuosityRuleName(cake.tortuosityRule);
    state.pathTortuosity = cake.pathRule.tortuosity;
    state.geometricTortuosity = cake.geometric.tortuosity;
    state.specificResistance = cake.specificResistance;
    state.bulkSpecificResistance = cake.bulkSpecificResistance;
    state.resistance = cake.resistance;
    state.depositParticles = cake.deposit.count;
    state.slabPorosity = cake.slabPorosity;
    state.slabThickness = cake.slabThickness;
    return state;
}


Foam::cakeState Foam::analyseCake
(
    const magDEMCloud& cloud,
    const magDEM::DepositCakeSettings& settings
)
{
    // the whole scene: the deposit joins beads through contacts across the
    // processors' slabs (doc/theory/parallel.md, "Coupling on each processor")
    const magDEM::Simulation& sim = cloud.simulation();
    return cakeStateOf
    (
        analyseDeposit
        (
            cloud.wholeParticles(), sim.settings(), cloud.voxels().grid(),
            cloud.filtrateVelocity(), settings
        ),
        sim.domain()
    );
}


namespace
{

// The scalars of a cakeState by their names in the restart state
const std::pair<const char*, Foam::scalar Foam::cakeState::*> cakeScalars[] =
{
    {"height", &Foam::cakeState::height},
    {"top", &Foam::cakeState::top},
    {"bedTop", &Foam::cakeState::bedTop},
    {"porosity", &Foam::cakeState::porosity},
    {"bulkPorosity", &Foam::cakeState::bulkPorosity},
    {"tortuosity", &Foam::cakeState::tortuosity},
    {"pathTortuosity", &Foam::cakeState::pathTortuosity},
    {"geometricTortuosity", &Foam::cakeState::geometricTortuosity},
    {"specificResistance", &Foam::cakeState::specificResistance},
    {"bulkSpecificResistance", &Foam::cakeState::bulkSpecificResistance},
    {"resistance", &Foam::cakeState::resistance},
    {"slabThickness", &Foam::cakeState::slabThickness}
};

} // End anonymous namespace


void Foam::addAnalysisState(dictionary& state, scalar analysisTime, const cakeState& cake)
{
    state.add("lastAnalysisTime", analysisTime);
    dictionary d;
    for (const auto& entry : cakeScalars)
    {
        const scalar v = cake.*entry.second;
        if (std::isfinite(v)) d.add(entry.first, v);
    }
    d.add("tortuosityRule", cake.tortuosityRule);
    d.add("depositParticles", cake.depositParticles);
    d.add("slabPorosity", scalarList(cake.slabPorosity.begin(), cake.slabPorosity.end()));
    state.add("cake", d);
}


bool Foam::readAnalysisState(const dictionary& state, scalar& analysisTime, cakeState& cake)
{
    const dictionary* d = state.findDict("cake");
    if (!d || !state.found("lastAnalysisTime")) return false;
    analysisTime = state.get<scalar>("lastAnalysisTime");
    for (const auto& entry : cakeScalars)
    {
        cake.*entry.second =
            d->getOrDefault<scalar>(entry.first, std::numeric_limits<scalar>::quiet_NaN());
    }
    cake.tortuosityRule = d->get<word>("tortuosityRule");
    cake.depositParticles = d->get<label>("depositParticles");
    const scalarList slabs(d->get<scalarList>("slabPorosity"));
    cake.slabPorosity.assign(slabs.begin(), slabs.end());
    return true;
}
