/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "boxFlowMap.H"
#include "eigenConversion.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::boxFlowMap::boxFlowMap(const shearBox& box)
:
    box_(box),
    grid_
    (
        toEigen(box.L()),
        {int(box.n()[0]), int(box.n()[1]), int(box.n()[2])}
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vorticityPotential::vectorGrid Foam::boxFlowMap::toGrid
(
    const vectorField& f
) const
{
    // Each processor fills its own cells; the sum over processors, where
    // every entry has one contribution, is the whole field exactly
    List<vector> lattice(grid_.nCells(), Zero);
    forAll(f, celli)
    {
        lattice[box_.cellIndex(celli)] = f[celli];
    }
    Pstream::listCombineGather(lattice, plusEqOp<vector>());
    Pstream::listCombineScatter(lattice);

    vorticityPotential::vectorGrid cells = grid_.cellVectors();
    forAll(lattice, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            cells[d][i] = lattice[i][d];
        }
    }
    return cells;
}


void Foam::boxFlowMap::toField
(
    const vorticityPotential::vectorGrid& cells,
    volVectorField& f
) const
{
    forAll(f, celli)
    {
        const label i = box_.cellIndex(celli);
        f[celli] = vector(cells[0][i], cells[1][i], cells[2][i]);
    }
    f.correctBoundaryConditions();
}


Foam::vectorField Foam::boxFlowMap::toList
(
    const vorticityPotential::vectorGrid& a
)
{
    vectorField list(a[0].size());
    forAll(list, i)
    {
        list[i] = vector(a[0][i], a[1][i], a[2][i]);
    }
    return list;
}


vorticityPotential::vectorGrid Foam::boxFlowMap::nodesFromList
(
    const vectorField& list,
    const word& name
) const
{
    if (list.size() != grid_.nNodes())
    {
        FatalErrorInFunction
            << name << " has " << list.size() << " node values; this mesh's"
            << " grid has " << grid_.nNodes() << exit(FatalError);
    }
    vorticityPotential::vectorGrid a = grid_.nodeVectors();
    forAll(list, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            a[d][i] = list[i][d];
        }
    }
    return a;
}


Eigen::Vector2d Foam::boxFlowMap::wallVelocity
(
    const volVectorField& U,
    const label wall
) const
{
    // The range of U over this wall's faces, on every processor
    const scalar zWall = wall ? box_.zMax() : box_.zMin();
    const fvMesh& mesh = U.mesh();
    vector lowest(vector::uniform(GREAT));
    vector highest(vector::uniform(-GREAT));
    word name;
    forAll(mesh.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        if
        (
            !isA<wallPolyPatch>(pp) || pp.empty()
         || mag(pp.faceCentres()[0].z() - zWall) > 1e-6*box_.L().z()
        )
        {
            continue;
        }
        lowest = min(lowest, min(U.boundaryField()[patchi]));
        highest = max(highest, max(U.boundaryField()[patchi]));
        name = pp.name();
    }
    reduce(lowest, minOp<vector>());
    reduce(highest, maxOp<vector>());

    if (lowest.x() > highest.x())
    {
        FatalErrorInFunction
            << "no patch of type wall at z = " << zWall << ": the shear box's"
            << " bottom and top are wall patches" << exit(FatalError);
    }
    const scalar scale = max(mag(highest), SMALL);
    if
    (
        mag(highest - lowest) > 1e-10*scale
     || max(mag(lowest.z()), mag(highest.z())) > 1e-10*scale
    )
    {
        FatalErrorInFunction
            << "the wall patch " << name << " (z = " << zWall << ") of U"
            << " moves with " << lowest << " ... " << highest
            << ": the vorticity-vector-potential solver needs walls moving"
            << " uniformly in their plane (a uniform value with zero"
            << " z-component)" << exit(FatalError);
    }
    return Eigen::Vector2d(lowest.x(), lowest.y());
}


// ************************************************************************* //
