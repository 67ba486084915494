// flowModel cfd3D: the exchange between particles and cells,
// doc/theory/cfd3D.md (D1)-(D4), (D7), (D8), (D13), (D26)-(D30).
// In a distributed run on the owned and ghost beads and the cells of this
// processor (doc/theory/parallel.md, "Coupling on each processor").

#include "cfd3D.H"
#include "bedDragLaw.H"
#include "magDEMCloud.H"
#include "magDEMAdapter.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"

#include "magDEM/analysis/SphereBoxOverlap.hpp"
#include "magDEM/core/Types.hpp"

void Foam::flowModels::cfd3D::particlesToCells(const magDEMCloud& cloud)
{
    const magDEM::Particles& P = cloud.simulation().particles();
    const magDEM::VoxelGrid& grid = cloud.voxels().grid();
    const labelList& cellOf = cloud.voxels().meshCellOfVoxel();
    const label n = P.size();  // owned, then ghosts

    weights_.build(P, grid, cellOf);
    meanDiameter_ = 0;
    for (label i = 0; i < cloud.ownedCount(); ++i)
    {
        meanDiameter_ += P.diameter[i];
    }
    if (cloud.distributed())
    {
        reduce(meanDiameter_, sumOp<scalar>());
    }
    meanDiameter_ /= max(cloud.totalCount(), 1);

    // (D1) fluid fraction from the exact solid volume per cell (of the
    // processor's cells: every bead overlapping them is owned or a ghost)
    const std::vector<double> solid = magDEM::solidVolumePerCell(P, grid);
    const scalar cellVolume = grid.cellVolume();
    scalarField& eps = eps_.primitiveFieldRef();
    forAll(cellOf, v)
    {
        if (cellOf[v] >= 0)
        {
            eps[cellOf[v]] = max(1 - solid[v]/cellVolume, minFluidFraction_);
        }
    }
    eps_.correctBoundaryConditions();
    if (smoothing_)
    {
        smooth(eps_);
    }

    // (D3) drag coefficient of every particle at its fluid fraction (D2)
    // and its slip against the liquid of the last solve
    List<scalar> epsAtParticle(weights_.gather(eps_.primitiveField()));
    List<vector> liquidOfLastSolve(weights_.gather(U_.primitiveField()));
    cloud.sumOverCopies(epsAtParticle);
    cloud.sumOverCopies(liquidOfLastSolve);
    beta_.setSize(n);
    List<vector> betaV(n);
    for (label i = 0; i < n; ++i)
    {
        const scalar slip = mag(liquidOfLastSolve[i] - magDEMAdapter::toVector(P.velocity[i]));
        beta_[i] = bedDragLaw::dragCoefficient
        (
            dragLaw_, material_.viscosity(), material_.liquidDensity(), P.diameter[i],
            epsAtParticle[i], slip, tortuosity_, kozenyConstant_
        );
        betaV[i] = beta_[i]*magDEMAdapter::toVector(P.velocity[i]);
    }
    if (selfInducedCorrection_)
    {
        correctSelfInducedDrag(cloud, liquidOfLastSolve, betaV);
    }
    // the ghosts' drag that of their owners (the owners alone are corrected)
    cloud.copyToGhosts(beta_);
    cloud.copyToGhosts(betaV);

    // (D7), (D8): prorated to the cells, per unit liquid mass
    scalarField& Kd = Kd_.primitiveFieldRef();
    vectorField& KdUp = KdUp_.primitiveFieldRef();
    Kd = 0;
    KdUp = Zero;
    weights_.scatter(beta_, Kd);
    weights_.scatter(betaV, KdUp);
    const scalarField& V = mesh_.V();
    Kd /= material_.liquidDensity()*V;
    KdUp /= material_.liquidDensity()*V;
    Kd_.correctBoundaryConditions();
    KdUp_.correctBoundaryConditions();
    if (smoothing_)
    {
        smooth(Kd_);
        smooth(KdUp_);
    }

    // drag-weighted particle velocity, for output
    Up_.primitiveFieldRef() = KdUp/max(Kd, VSMALL);
    Up_.correctBoundaryConditions();
}


void Foam::flowModels::cfd3D::correctSelfInducedDrag
(
    const magDEMCloud& cloud, const List<vector>& liquidOfLastSolve, List<vector>& betaV
)
{
    const magDEM::Particles& P = cloud.simulation().particles();
    if (!selfInduced_)
    {
        selfInduced_.reset
        (
            new cfd3DCoupling::selfInducedVelocity(cloud.voxels().grid(), nu_)
        );
        Info<< "cfd3D: self-induced correction, lattice constant c (D21) of the forced cell"
            << " along x, y, z: " << selfInduced_->latticeConstant(nu_) << endl;
    }
    // the slip against the liquid of the last solve sets the direction of (D27)
    List<vector> slip(liquidOfLastSolve);
    forAll(slip, i)
    {
        slip[i] -= magDEMAdapter::toVector(P.velocity[i]);
    }
    selfInduced_->correct
    (
        P, cloud.ownedCount(), cloud.distributed(), weights_, slip, material_.viscosity(),
        material_.liquidDensity(), beta_
    );
    forAll(betaV, i)
    {
        betaV[i] = beta_[i]*magDEMAdapter::toVector(P.velocity[i]);
    }
    if (debug && selfInduced_->nUncorrected() > 0)
    {
        Info<< "cfd3D: " << selfInduced_->nUncorrected() << " beads too large for their cells"
            << " for the self-induced correction (m beta_0 >= 1), left uncorrected" << endl;
    }
}


void Foam::flowModels::cfd3D::cellsToParticles(magDEMCloud& cloud)
{
    // (D13): u_i = sum_c w_ic U_c, of the smoothed U when eps is smoothed
    // (the transpose of the smoothing of the drag: momentum is conserved)
    if (smoothing_)
    {
        volVectorField Us
        (
            IOobject("Usmoothed", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedVector("zero", dimVelocity, Zero),
            zeroGradientFvPatchVectorField::typeName
        );
        Us.primitiveFieldRef() = U_.primitiveField();
        Us.correctBoundaryConditions();
        smooth(Us);
        liquidAtParticle_ = weights_.gather(Us.primitiveField());
    }
    else
    {
        liquidAtParticle_ = weights_.gather(U_.primitiveField());
    }
    cloud.sumOverCopies(liquidAtParticle_);

    // the mean filtrate velocity for the cloud's report (E_S of the cake
    // analysis), then the velocity of every particle
    cloud.setLiquidVelocity(vector(0, 0, -mag(velocity_)));
    if (!dragToParticles_)
    {
        return;
    }
    const label n = liquidAtParticle_.size();
    std::vector<magDEM::Vec3> u(n);
    std::vector<double> beta(n);
    for (label i = 0; i < n; ++i)
    {
        u[i] = magDEMAdapter::toVec3(liquidAtParticle_[i]);
        beta[i] = beta_[i];
    }
    cloud.simulation().setLiquidVelocity(u);
    cloud.simulation().setDragCoefficients(beta);
}


void Foam::flowModels::cfd3D::smooth(volScalarField& field) const
{
    // (D4): (1 - L^2 laplacian) f_s = f, zero gradient at the medium and
    // the top; conserves the integral and keeps f within its bounds
    const dimensionedScalar L2("L2", dimArea, sqr(smoothingLength_*meanDiameter_));
    volScalarField f
    (
        IOobject(field.name() + "Smoothed", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensioned<scalar>("zero", field.dimensions(), 0),
        zeroGradientFvPatchScalarField::typeName
    );
    f.primitiveFieldRef() = field.primitiveField();
    f.correctBoundaryConditions();
    const volScalarField source(field.name() + "Source", f);
    fvScalarMatrix eqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), f) - fvm::laplacian(L2, f) == source
    );
    eqn.solve(mesh_.solverDict(smoothingSolverName));
    field.primitiveFieldRef() = f.primitiveField();
    field.correctBoundaryConditions();
}


void Foam::flowModels::cfd3D::smooth(volVectorField& field) const
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        volScalarField component(field.component(d));
        smooth(component);
        field.replace(d, component);
    }
}
