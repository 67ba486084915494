// PISO pressure corrections of (D5)-(D6), doc/theory/cfd3D.md (D9)-(D11).
//
// With A the diagonal and H the off-diagonal and source part of UEqn,
//   eps U = eps (H - grad p)/A   on the faces:
//   phi = Dp (H' . S + phi^o/dt) - Dp snGrad(p) |S|
// - (D9)  Dp = 1/<A/eps>_f: the harmonic mean of eps/A. In a bed A/eps is
//         the Darcy resistance nu/P_c (per length): the mean adds the two
//         half cells in series, so a layered bed gives its series resistance
//         exactly, however it meets the cell faces.
// - (D10) H' = H - eps^o U^o/dt: the old-time part with the old face flux
//         instead of the interpolated old cell velocity, so the steady
//         state does not depend on the time step.
// - (D11) U = R(phi)/eps: the cell velocity reconstructed from the
//         superficial fluxes (the momentum balance lives on the faces, as
//         on a staggered grid); a cell of a bed under clear liquid gets its
//         Darcy velocity, not the mean of two face gradients.

const dimensionedScalar rDeltaT(1.0/mesh_.time().deltaT());

// nCorrectors of system/fvSolution PISO (pisoControl); the last one
// solves with pFinal
while (piso_.correct())
{
    const volScalarField rAU(1.0/UEqn.A());

    surfaceScalarField Dp("Dp", 1.0/fvc::interpolate(1.0/(eps_*rAU)));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        Dp
       *(
            (
                fvc::interpolate(UEqn.H() - rDeltaT*eps_.oldTime()*U_.oldTime())
              & mesh_.Sf()
            )
          + rDeltaT*phi_.oldTime()
        )
    );

    // (D5) with the filter medium implicit in p (filterMediumPressure)
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p_) == fvc::div(phiHbyA) + fvc::ddt(eps_)
    );
    pEqn.solve(mesh_.solverDict(piso_.corrPISO() == piso_.nCorrPISO() ? "pFinal" : "p"));

    phi_ = phiHbyA - pEqn.flux();

    U_.primitiveFieldRef() = fvc::reconstruct(phi_)().primitiveField()/eps_.primitiveField();
    U_.correctBoundaryConditions();
}
