/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Application
    fiberFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for a suspension of rigid fibers (fiberCloud) in an
    incompressible, laminar carrier fluid: PIMPLE pressure-velocity coupling
    with fluid inertia and finite-volume options, on the shear box (cyclic
    sides, a still bottom wall and a moving top wall). Each time step the
    fibers move first, in the flow of the previous step; then the fluid is
    solved with their reaction. A case without constant/fiberCloudProperties
    is the carrier fluid alone, on any mesh: the equations and steps of
    pimpleFoam (static mesh, no MRF).

    Momentum equation, in kinematic form (p and sources over the density):

        ddt(U) + div(phi U) - div(nu grad U) = - grad p + S_fibers + f + S_U

    where S_fibers is the fibers' momentum source (zero when one-way
    coupled), f the optional body force field bodyForce (per unit mass,
    read from the start time) and S_U collects the finite-volume options.

Usage
    blockMesh && fiberFoam
    decomposePar && mpirun -np N fiberFoam -parallel

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "logPrecision.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "fiberCloud.H"
#include "processorFvPatch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Write every old-time level of a field with it, so that a run restarted
//  from any written time continues the time scheme exactly
template<class FieldType>
void writeOldTimes(FieldType& field)
{
    FieldType* level = &field;
    while (level->nOldTimes())
    {
        level = &level->oldTime();
        level->writeOpt() = IOobject::AUTO_WRITE;
    }
}


//- Give the processor faces of a field and of its old-time levels their
//  neighbours' values, as a parallel run keeps them: decomposePar gives
//  the faces that were cyclic faces their own cells' values, which the first
//  step would use in a run continued in parallel from a serial time
template<class FieldType>
void evaluateProcessorPatches(FieldType& field)
{
    typename FieldType::Boundary& bf = field.boundaryFieldRef();
    const label nRequests = UPstream::nRequests();
    forAll(bf, patchi)
    {
        if (isA<processorFvPatch>(bf[patchi].patch()))
        {
            bf[patchi].initEvaluate(UPstream::commsTypes::nonBlocking);
        }
    }
    UPstream::waitRequests(nRequests);
    forAll(bf, patchi)
    {
        if (isA<processorFvPatch>(bf[patchi].patch()))
        {
            bf[patchi].evaluate(UPstream::commsTypes::nonBlocking);
        }
    }

    if (field.nOldTimes())
    {
        evaluateProcessorPatches(field.oldTime());
    }
}


//- Stop when PISO has too few pressure correctors for the step: with two,
//  a mode of the cell velocities that carries no face flux grows from
//  round-off at large viscous diffusion numbers nu dt/dx^2, dx the smallest
//  cell spacing (the shear box with no fibers, cubic cells, 1500 steps:
//  none at 10 to 40, 50 and 54; growth at 44 to 46, 64, 87 and 155; three
//  correctors held it at 45, 155, 620 and 1000). On cells of unequal sides
//  it grew with three correctors too (4:1 cells, nu dt/dz^2 126 and 317):
//  warn there
void checkPisoCorrectors
(
    const shearBox& box,
    const pimpleControl& pimple,
    const singlePhaseTransportModel& transport,
    const scalar dt
)
{
    const scalar maxDiffusionNumber = 40;
    const scalar dx = min(min(box.spacing(0), box.spacing(1)), box.spacing(2));
    const scalar dxMax =
        max(max(box.spacing(0), box.spacing(1)), box.spacing(2));
    const scalar nu = gMax(transport.nu()().primitiveField());
    const scalar diffusionNumber = nu*dt/sqr(dx);
    if (diffusionNumber <= maxDiffusionNumber)
    {
        return;
    }
    if (pimple.nCorrPISO() < 3)
    {
        FatalErrorInFunction
            << "the viscous diffusion number nu dt/dx^2 = " << diffusionNumber
            << " (dx the smallest cell spacing) exceeds " << maxDiffusionNumber
            << " with PIMPLE nCorrectors " << pimple.nCorrPISO() << ": with"
            << " fewer than three pressure correctors a zero-flux mode of the"
            << " cell velocities grows from round-off there. Set nCorrectors"
            << " 3 in system/fvSolution PIMPLE, or lower deltaT to "
            << maxDiffusionNumber*sqr(dx)/nu << " s" << exit(FatalError);
    }
    static bool warned = false;
    if (dxMax > 1.5*dx && !warned)
    {
        warned = true;
        WarningInFunction
            << "cells of spacing " << dx << " to " << dxMax << " m at nu"
            << " dt/dx^2 = " << diffusionNumber << ": on cells of unequal"
            << " sides a zero-flux mode of the cell velocities grew even with"
            << " three PISO correctors; use cubic cells or deltaT below "
            << maxDiffusionNumber*sqr(dx)/nu << " s" << endl;
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for the incompressible, laminar carrier fluid"
        " of a fiber suspension."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    readableLog();
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"

    evaluateProcessorPatches(U);
    evaluateProcessorPatches(p);

    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    turbulence->validate();

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;
        readableLog();

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (fibers.valid())
        {
            checkPisoCorrectors
            (
                fibers->box(), pimple, laminarTransport,
                runTime.deltaTValue()
            );
            fibers->evolve();
        }

        // Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        if (fibers.valid())
        {
            fibers->reportHeldDrag(U);
        }

        if (fibers.valid())
        {
            writeOldTimes(U);
            writeOldTimes(phi);
        }
        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
