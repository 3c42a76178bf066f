Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

// The fibers' drag, contacts and coupling take one Newtonian viscosity: a
// stress model of the fluid's own (Maxwell, turbulence) would go unseen
if (turbulence->type() != "Stokes")
{
    FatalErrorInFunction
        << "the momentum transport model is " << turbulence->type()
        << ": fiberFoam solves a Newtonian carrier fluid; set"
        << " simulationType laminar with laminarModel Stokes in"
        << " constant/turbulenceProperties" << exit(FatalError);
}

#include "createFvOptions.H"
#include "createBodyForce.H"

Info<< "Constructing the fiber cloud" << endl;
fiberCloud fibers("fiberCloud", U);
