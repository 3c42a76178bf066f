if (Pstream::parRun())
{
    FatalErrorInFunction
        << "vorticityPotentialFoam runs on one process: its FFT Poisson"
        << " solves span the whole box. Run it without -parallel."
        << exit(FatalError);
}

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

volVectorField vorticity
(
    IOobject
    (
        "vorticity",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector(dimless/dimTime, Zero)
);

#include "createBodyForce.H"

Info<< "Reading transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
{
    const word model(transportProperties.get<word>("transportModel"));
    if (model != "Newtonian")
    {
        FatalIOErrorInFunction(transportProperties)
            << "transportModel " << model << ": vorticityPotentialFoam"
            << " solves a Newtonian fluid (transportModel Newtonian)"
            << exit(FatalIOError);
    }
}
const dimensionedScalar nu("nu", dimViscosity, transportProperties);

Info<< "Reading system/vorticityPotentialDict\n" << endl;
IOdictionary controls
(
    IOobject
    (
        "vorticityPotentialDict",
        runTime.system(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);
const scalar maxDiffusionNumber =
    controls.getCheckOrDefault<scalar>
    (
        "maxDiffusionNumber", 0.5, scalarMinMax::ge(SMALL)
    );
const scalar maxCourant =
    controls.getCheckOrDefault<scalar>
    (
        "maxCourant", 0.5, scalarMinMax::ge(SMALL)
    );

Info<< "Reading the shear box\n" << endl;
const shearBox box(mesh);
const boxFlowMap boxMap(box);

vorticityPotential::vorticityPotentialFlow flow
(
    boxMap.grid(),
    nu.value(),
    boxMap.wallVelocity(U, 0),
    boxMap.wallVelocity(U, 1)
);
flow.setBodyForce(boxMap.toGrid(bodyForce));

// The exact state of the scheme (node vorticity, fluxes) for restarts; when
// absent, the start is the cell velocity U
IOdictionary flowState
(
    IOobject
    (
        "vorticityPotentialState",
        runTime.timeName(),
        "uniform",
        runTime,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    )
);
readFlowState(flowState, flow, U, boxMap);
