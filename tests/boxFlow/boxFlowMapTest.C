/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Application
    boxFlowMapTest

Description
    Test of boxFlowMap on a case's shear box (serial or -parallel): the
    cell centres come out in lattice order (i + n_x (j + n_y k) at
    origin + (i + 1/2, j + 1/2, k + 1/2) h) on every processor; a field
    goes to the grid and back unchanged, and a node list to the grid and
    back; the walls' velocities are read off U. Prints each check and
    exits non-zero on a failure (tests/cases/boxFlowMap.py).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "boxFlowMap.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    // Mapping the lattice cells within two cells of this processor's
    const shearBox box(mesh, mesh.bounds().span().x()/1e3);
    const boxFlowMap map(box);
    const vorticityPotential::boxGrid& grid = map.grid();
    label failures = 0;
    auto check = [&failures](const char* what, const scalar error)
    {
        const bool passed = error <= 1e-12;
        failures += !passed;
        Info<< "boxFlowMapTest: " << what << ": largest error " << error
            << (passed ? " PASS" : " FAIL") << endl;
    };

    // The cell centres in lattice order, the whole lattice on every
    // processor
    const vorticityPotential::vectorGrid centres =
        map.toGrid(mesh.C().primitiveField());
    scalar error = 0;
    for (label k = 0; k < box.n()[2]; ++k)
    {
        for (label j = 0; j < box.n()[1]; ++j)
        {
            for (label i = 0; i < box.n()[0]; ++i)
            {
                const label c = grid.index(i, j, k);
                const Eigen::Vector3d expected
                (
                    toEigen(box.origin())
                  + grid.h().cwiseProduct(Eigen::Vector3d(i, j, k)
                  + Eigen::Vector3d::Constant(0.5))
                );
                for (direction d = 0; d < 3; ++d)
                {
                    error = max(error, mag(centres[d][c] - expected(d)));
                }
            }
        }
    }
    check
    (
        "cell centres in lattice order",
        returnReduce(error, maxOp<scalar>())/box.L().x()
    );

    // A field to the grid and back
    volVectorField f("f", U);
    forAll(f, celli)
    {
        const vector& x = mesh.C()[celli];
        f[celli] =
            vector(Foam::sin(1e3*x.x()), Foam::cos(2e3*x.y()), x.z()*x.x());
    }
    const vectorField original(f.primitiveField());
    f.primitiveFieldRef() = Zero;
    map.toField(map.toGrid(original), f);
    check
    (
        "a field to the grid and back",
        returnReduce(max(mag(f.primitiveField() - original)), maxOp<scalar>())
    );

    // A node list to the grid and back
    vectorField nodes(grid.nNodes());
    forAll(nodes, i)
    {
        nodes[i] = vector(i, -2.0*i, 0.5*i);
    }
    check
    (
        "a node list to the grid and back",
        returnReduce
        (
            max(mag(boxFlowMap::toList(map.nodesFromList(nodes, "nodes"))
          - nodes)),
            maxOp<scalar>()
        )
    );

    // The walls' velocities: the case's top patch moves, the bottom is still
    const vector top
    (
        gMax(U.boundaryField()[mesh.boundaryMesh().findPatchID("top")])
    );
    check
    (
        "the walls' velocities",
        max
        (
            (map.wallVelocity(U, 1) - Eigen::Vector2d(top.x(), top.y()))
           .norm(),
            map.wallVelocity(U, 0).norm()
        )/mag(top)
    );

    // Each lattice cell within two of a local one (periodic in x and y)
    // maps to the processor and cell whose centre it is
    labelHashSet near;
    forAll(mesh.C(), celli)
    {
        const label i = box.cellIndex(celli);
        const FixedList<label, 3> ijk
        ({
            i % box.n()[0], (i/box.n()[0]) % box.n()[1],
            i/(box.n()[0]*box.n()[1])
        });
        for (label dk = -2; dk <= 2; ++dk)
        {
            for (label dj = -2; dj <= 2; ++dj)
            {
                for (label di = -2; di <= 2; ++di)
                {
                    const label k = ijk[2] + dk;
                    if (k >= 0 && k < box.n()[2])
                    {
                        near.insert
                        (
                            box.index
                            ({
                                int((ijk[0] + di + box.n()[0]) % box.n()[0]),
                                int((ijk[1] + dj + box.n()[1]) % box.n()[1]),
                                int(k)
                            })
                        );
                    }
                }
            }
        }
    }
    PstreamBuffers requests(Pstream::commsTypes::nonBlocking);
    List<labelList> indices(Pstream::nProcs());
    {
        List<DynamicList<label>> cells(Pstream::nProcs());
        List<DynamicList<label>> sorted(Pstream::nProcs());
        for (const label i : near.sortedToc())
        {
            const labelPair owner
            (
                box.owner
                ({{
                    int(i % box.n()[0]), int((i/box.n()[0]) % box.n()[1]),
                    int(i/(box.n()[0]*box.n()[1]))
                }})
            );
            cells[owner.first()].append(owner.second());
            sorted[owner.first()].append(i);
        }
        forAll(cells, proci)
        {
            indices[proci] = sorted[proci];
            UOPstream toProc(proci, requests);
            toProc << labelList(cells[proci]);
        }
    }
    requests.finishedSends();
    PstreamBuffers replies(Pstream::commsTypes::nonBlocking);
    forAll(indices, proci)
    {
        UIPstream fromProc(proci, requests);
        const labelList cells(fromProc);
        UOPstream toProc(proci, replies);
        toProc << pointField(mesh.C().primitiveField(), cells);
    }
    replies.finishedSends();
    scalar mapError = 0;
    forAll(indices, proci)
    {
        UIPstream fromProc(proci, replies);
        const pointField centres(fromProc);
        forAll(centres, n)
        {
            const label i = indices[proci][n];
            const vector expected
            (
                box.origin()
              + cmptMultiply
                (
                    vector
                    (
                        i % box.n()[0] + 0.5,
                        (i/box.n()[0]) % box.n()[1] + 0.5,
                        i/(box.n()[0]*box.n()[1]) + 0.5
                    ),
                    vector(box.spacing(0), box.spacing(1), box.spacing(2))
                )
            );
            mapError = max(mapError, mag(centres[n] - expected));
        }
    }
    check
    (
        "lattice cells near a processor's map to their owner",
        returnReduce(mapError, maxOp<scalar>())/box.L().x()
    );

    if (failures)
    {
        FatalErrorInFunction
            << failures << " boxFlowMap checks failed" << exit(FatalError);
    }
    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
