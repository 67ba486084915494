// Momentum (D6) for the interstitial velocity U, kinematic pressure p:
//
//   d(eps U)/dt + div(phi U) - div(eps nu grad U) - div(eps nu dev2(T(grad U)))
//       = -grad p - Kd U + Kd Up
//
// The drag is implicit (Sp); the pressure gradient enters through the
// face fluxes of pEqn.H (no momentum predictor, (D9)-(D11)).

const volScalarField epsNu("epsNu", eps_*dimensionedScalar("nu", dimViscosity, nu));

fvVectorMatrix UEqn
(
    fvm::ddt(eps_, U_)
  + fvm::div(phi_, U_)
  - fvm::laplacian(epsNu, U_)
  - fvc::div(epsNu*dev2(T(fvc::grad(U_))))
  + fvm::Sp(Kd_, U_)
 ==
    KdUp_
);
