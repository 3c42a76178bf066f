/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Application
    vorticityPotentialFoam

Group
    grpIncompressibleSolvers

Description
    Cross-check solver for fiberFoam's carrier fluid: the same incompressible
    flow in the shear box (cyclic sides, walls moving uniformly in their
    plane, no mean pressure gradient, the optional body force field
    bodyForce) solved in the vorticity-vector-potential formulation by
    second-order finite differences on a non-staggered grid (E & Liu 1997;
    see vorticityPotentialFlow), explicit (timeScheme RK4) or with implicit
    diffusion and wall vorticity (timeScheme SBDF2).

    It reads the case's mesh, which must be the uniform shear box, and
    starts from U (or from the exact state saved in
    <time>/uniform/vorticityPotentialState). When the case has a fiber
    cloud (constant/fiberCloudProperties), the fibers move first in each
    step, in the flow of the previous one, as in fiberFoam, and their
    momentum source joins the body force. Each time step of controlDict
    is split into equal sub-steps within the Courant number and, for RK4,
    the diffusion number of system/vorticityPotentialDict (maxCourant,
    maxDiffusionNumber; defaults 0.5, 0.5). U and vorticity are written on
    the cells (node values averaged in z).

    In parallel every processor solves the whole grid from the gathered
    cell fields and keeps its own cells (boxFlowMap): the fluid is solved
    redundantly, the fiber cloud in parallel, and U equals the serial U.

Usage
    blockMesh && vorticityPotentialFoam
    decomposePar && mpirun -np N vorticityPotentialFoam -parallel

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "logPrecision.H"
#include "boxFlowMap.H"
#include "vorticityPotentialFlow.H"
#include "eigenConversion.H"
#include "fiberCloud.H"
#include "dictionaryKeys.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Start from the saved state when the dictionary has one, else from U
void readFlowState
(
    const IOdictionary& state,
    vorticityPotential::vorticityPotentialFlow& flow,
    const volVectorField& U,
    const boxFlowMap& boxMap
)
{
    if (!state.found("vorticity"))
    {
        flow.setVelocity(boxMap.toGrid(U));
        return;
    }

    Info<< "Restarting from the saved vorticity and fluxes\n" << endl;
    const auto flux = [&state](const word& key)
    {
        const vector2D Q(state.get<vector2D>(key));
        return Eigen::Vector2d(Q.x(), Q.y());
    };
    const auto nodes = [&](const word& key)
    {
        return boxMap.nodesFromList
        (
            state.get<vectorField>(key), state.objectPath() + ": " + key
        );
    };
    const vorticityPotential::vectorGrid vorticity = nodes("vorticity");
    flow.setState({vorticity, flux("flux")}, nodes("potential"));

    if (state.found("previousStep"))
    {
        flow.setHistory
        ({
            {nodes("previousVorticity"), flux("previousFlux")},
            nodes("previousExplicitTerms"),
            flux("previousForceColumn"),
            state.get<scalar>("previousStep")
        });
    }
}


//- Store the exact state for a restart (with SBDF2, also the last step's)
void writeFlowState
(
    const vorticityPotential::vorticityPotentialFlow& flow,
    IOdictionary& state
)
{
    state.set("flux", toFoam(flow.flux()));
    state.set("vorticity", boxFlowMap::toList(flow.vorticity()));
    state.set("potential", boxFlowMap::toList(flow.potential()));

    const vorticityPotential::stepHistory& history = flow.history();
    if (history.step > 0)
    {
        state.set("previousStep", history.step);
        state.set("previousFlux", toFoam(history.state.flux));
        state.set("previousForceColumn", toFoam(history.forceColumn));
        state.set
        (
            "previousVorticity", boxFlowMap::toList(history.state.vorticity)
        );
        state.set
        (
            "previousExplicitTerms", boxFlowMap::toList(history.explicitTerms)
        );
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Vorticity-vector-potential solver of the shear box's incompressible"
        " flow, the cross-check of fiberFoam's carrier fluid."
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    readableLog();
    #include "createMesh.H"
    #include "createFields.H"

    const vorticityPotential::boxGrid& grid = boxMap.grid();
    Info<< "Grid " << grid.nx() << " x " << grid.ny() << " x " << grid.nz()
        << " cells, " << grid.nNodes() << " nodes; nu = " << nu.value()
        << "; walls (x, y): bottom " << toFoam(boxMap.wallVelocity(U, 0))
        << ", top " << toFoam(boxMap.wallVelocity(U, 1)) << nl
        << "Time scheme " << schemeName << "; step limit: Courant "
        << maxCourant;
    if (flow.scheme() == vorticityPotential::timeScheme::RK4)
    {
        Info<< ", diffusion number " << maxDiffusionNumber;
    }
    const scalar stepLimitNow =
        flow.stableTimeStep(maxDiffusionNumber, maxCourant);
    Info<< " -> ";
    if (std::isfinite(stepLimitNow))
    {
        Info<< stepLimitNow << " now" << nl << endl;
    }
    else
    {
        Info<< "none at rest" << nl << endl;
    }

    // U every step (the fibers sample it), the rest when written
    const vorticityPotential::gridOperators& ops = flow.operators();
    boxMap.toField(ops.nodesToCells(flow.velocity()), U);

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        readableLog();
        if (fibers.valid())
        {
            fibers->evolve();
            const vectorField force
            (
                bodyForce.primitiveField() + fibers->momentumSource().field()
            );
            flow.setBodyForce(boxMap.toGrid(force));
        }

        const scalar deltaT = runTime.deltaTValue();
        const label nSubSteps = max
        (
            1,
            label
            (
                std::ceil
                (
                    deltaT/flow.stableTimeStep(maxDiffusionNumber, maxCourant)
                  - 1e-9
                )
            )
        );
        const scalar subStep = deltaT/nSubSteps;
        for (label s = 0; s < nSubSteps; ++s)
        {
            flow.advance(subStep);
        }

        Info<< "Time = " << runTime.timeName() << nl
            << "    " << nSubSteps << " sub-steps of " << subStep
            << ": diffusion number " << flow.diffusionNumber(subStep)
            << ", Courant " << flow.courantNumber(subStep) << nl
            << "    flux per width (x, y) = " << toFoam(flow.flux())
            << "; wall shear rate du/dz bottom "
            << flow.wallShearRate(0).x() << ", top "
            << flow.wallShearRate(1).x() << endl;

        boxMap.toField(ops.nodesToCells(flow.velocity()), U);
        if (runTime.writeTime())
        {
            boxMap.toField(ops.nodesToCells(flow.vorticity()), vorticity);
            writeFlowState(flow, flowState);
        }
        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
