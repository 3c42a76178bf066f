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
    vorticityPotential::vectorGrid cells = grid_.cellVectors();
    for (label i = 0; i < grid_.nCells(); ++i)
    {
        const vector& v = f[box_.ownerCell(i)];
        for (direction d = 0; d < 3; ++d)
        {
            cells[d][i] = v[d];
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
    for (label i = 0; i < grid_.nCells(); ++i)
    {
        f[box_.ownerCell(i)] = vector(cells[0][i], cells[1][i], cells[2][i]);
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
    const scalar zWall = wall ? box_.zMax() : box_.zMin();
    const fvMesh& mesh = U.mesh();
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

        const vectorField& Uw = U.boundaryField()[patchi];
        const vector U0 = Uw[0];
        const scalar scale = max(mag(U0), SMALL);
        if (max(mag(Uw - U0)) > 1e-10*scale || mag(U0.z()) > 1e-10*scale)
        {
            FatalErrorInFunction
                << "the wall patch " << pp.name() << " of U moves with "
                << min(Uw) << " ... " << max(Uw) << ": the vorticity-"
                << "vector-potential solver needs walls moving uniformly"
                << " in their plane (a uniform value with zero z-component)"
                << exit(FatalError);
        }
        return Eigen::Vector2d(U0.x(), U0.y());
    }

    FatalErrorInFunction
        << "no patch of type wall at z = " << zWall << ": the shear box's"
        << " bottom and top are wall patches" << exit(FatalError);
    return Eigen::Vector2d::Zero();
}


// ************************************************************************* //
