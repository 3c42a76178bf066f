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

#include "createFvOptions.H"
#include "createBodyForce.H"

// The fiber cloud, when the case has one (constant/fiberCloudProperties)
autoPtr<fiberCloud> fibers(fiberCloud::New("fiberCloud", U));

// The fibers' drag, contacts and coupling take one Newtonian viscosity: a
// stress model of the fluid's own (Maxwell, turbulence) would go unseen
if (fibers.valid() && turbulence->type() != "Stokes")
{
    FatalErrorInFunction
        << "the momentum transport model is " << turbulence->type()
        << ": the fiber cloud needs a Newtonian carrier fluid; set"
        << " simulationType laminar with laminarModel Stokes in"
        << " constant/turbulenceProperties" << exit(FatalError);
}
