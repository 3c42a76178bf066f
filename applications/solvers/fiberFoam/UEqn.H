// Momentum predictor

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + turbulence->divDevReff(U)
 ==
    bodyForce
  + fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();
if (fibers.valid())
{
    UEqn -= fibers->SU(U);
}

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));

    fvOptions.correct(U);
}
