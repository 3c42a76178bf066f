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
warnUnknownKeys(controls, {"timeScheme", "maxDiffusionNumber", "maxCourant"});
// A positive explicit step limit of the dictionary, or its default
const auto stepLimit = [&controls](const word& key, const scalar byDefault)
{
    const scalar value = controls.getOrDefault<scalar>(key, byDefault);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(controls)
            << key << " = " << value << ": the explicit step limits"
            << " (maxDiffusionNumber, maxCourant) must be positive"
            << " (defaults 0.5, 0.5)" << exit(FatalIOError);
    }
    return value;
};
const Enum<vorticityPotential::timeScheme> timeSchemeNames
({
    { vorticityPotential::timeScheme::RK4, "RK4" },
    { vorticityPotential::timeScheme::SBDF2, "SBDF2" },
});
const word schemeName(controls.getOrDefault<word>("timeScheme", "RK4"));
if (!timeSchemeNames.found(schemeName))
{
    FatalIOErrorInFunction(controls)
        << "timeScheme " << schemeName << ": choose RK4 (explicit Runge-"
        << "Kutta, step limited by diffusion) or SBDF2 (implicit diffusion"
        << " and wall vorticity, second order)" << exit(FatalIOError);
}
const vorticityPotential::timeScheme scheme = timeSchemeNames[schemeName];
const scalar maxDiffusionNumber = stepLimit("maxDiffusionNumber", 0.5);
const scalar maxCourant = stepLimit("maxCourant", 0.5);
if
(
    scheme == vorticityPotential::timeScheme::RK4
 && maxDiffusionNumber > 0.68
)
{
    WarningInFunction
        << "maxDiffusionNumber " << maxDiffusionNumber << " is beyond the"
        << " measured stable range (stable at 0.68, unstable at 0.70;"
        << " four-stage Runge-Kutta's bound for the Laplacian is 0.696)"
        << endl;
}

Info<< "Reading the shear box\n" << endl;
const shearBox box(mesh, 0);
const boxFlowMap boxMap(box);

vorticityPotential::vorticityPotentialFlow flow
(
    boxMap.grid(),
    nu.value(),
    boxMap.wallVelocity(U, 0),
    boxMap.wallVelocity(U, 1),
    scheme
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

// The fiber cloud, when the case has one (constant/fiberCloudProperties)
autoPtr<fiberCloud> fibers(fiberCloud::New("fiberCloud", U));
