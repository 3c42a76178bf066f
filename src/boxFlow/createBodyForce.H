// Optional body force per unit mass (kinematic, m/s^2) on the cells, an
// explicit source of the momentum equation; read from the start time when
// present, and then written with every time so that restarts keep it
IOobject bodyForceHeader
(
    "bodyForce",
    runTime.timeName(),
    mesh,
    IOobject::READ_IF_PRESENT,
    IOobject::NO_WRITE
);
if (bodyForceHeader.typeHeaderOk<volVectorField>(true))
{
    Info<< "Reading field bodyForce\n" << endl;
    bodyForceHeader.writeOpt() = IOobject::AUTO_WRITE;
}

volVectorField bodyForce
(
    bodyForceHeader,
    mesh,
    dimensionedVector(dimAcceleration, Zero)
);
