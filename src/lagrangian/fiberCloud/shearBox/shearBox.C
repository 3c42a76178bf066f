/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "shearBox.H"
#include "volFields.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Relative tolerance of the uniform-lattice checks
const Foam::scalar latticeTol = 1e-6;

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::shearBox::checkPatches() const
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    bool bottom = false, top = false;

    for (const polyPatch& pp : patches)
    {
        if (isA<processorPolyPatch>(pp) || pp.empty())
        {
            continue;
        }
        if (isA<wallPolyPatch>(pp))
        {
            const scalarField zf(pp.faceCentres().component(vector::Z));
            const scalar tol = latticeTol*L_.z();
            if (max(mag(zf - zMin())) < tol)
            {
                bottom = true;
            }
            else if (max(mag(zf - zMax())) < tol)
            {
                top = true;
            }
            else
            {
                FatalErrorInFunction
                    << "wall patch " << pp.name() << " is not the plane"
                    << " z = " << zMin() << " or z = " << zMax()
                    << ": the shear box has walls at the bottom"
                    << " and top, and cyclic sides" << exit(FatalError);
            }
        }
        else if (isA<cyclicPolyPatch>(pp))
        {
            const cyclicPolyPatch& cpp = refCast<const cyclicPolyPatch>(pp);
            const vector s =
                cpp.separation().size() ? cpp.separation()[0] : Zero;
            const bool alongX = mag(mag(s.x()) - L_.x()) < latticeTol*L_.x();
            const bool alongY = mag(mag(s.y()) - L_.y()) < latticeTol*L_.y();
            if
            (
                !cpp.separated() || !cpp.parallel()
             || mag(s.z()) > latticeTol*L_.z()
             || !(alongX || alongY)
            )
            {
                FatalErrorInFunction
                    << "cyclic patch " << pp.name() << " is not a"
                    << " translation by the box length in x or y"
                    << " (separation " << s << ", box " << L_ << ")"
                    << exit(FatalError);
            }
        }
        else
        {
            FatalErrorInFunction
                << "patch " << pp.name() << " is of type " << pp.type()
                << "; the shear box has only wall patches (z = " << zMin()
                << ", " << zMax() << ") and cyclic patches (x, y sides)"
                << exit(FatalError);
        }
    }

    reduce(bottom, orOp<bool>());
    reduce(top, orOp<bool>());
    if (!bottom || !top)
    {
        FatalErrorInFunction
            << "the shear box needs wall patches at z = " << zMin()
            << " and z = " << zMax() << exit(FatalError);
    }
}


void Foam::shearBox::indexCells()
{
    // The cell size from the total count and volume, with cubic-ish
    // counts recovered from the bounding box of one cell
    const cellList& cells = mesh_.cells();
    const scalar V = L_.x()*L_.y()*L_.z();
    label nTotal = mesh_.nCells();
    reduce(nTotal, sumOp<label>());

    vector h(vector::uniform(GREAT));
    if (mesh_.nCells())
    {
        const boundBox cellBox
        (
            cells[0].points(mesh_.faces(), mesh_.points()),
            false
        );
        h = cellBox.span();
    }
    reduce(h, minOp<vector>());

    for (direction d = 0; d < 3; ++d)
    {
        n_[d] = label(std::round(L_[d]/h[d]));
    }
    if (n_[0]*n_[1]*n_[2] != nTotal)
    {
        FatalErrorInFunction
            << "the mesh is not a uniform box: " << nTotal << " cells, but"
            << " the first cell's size " << h << " gives " << n_
            << exit(FatalError);
    }
    if (n_[2] < 2)
    {
        FatalErrorInFunction
            << "the shear box has " << n_[2] << " cell across the gap (z):"
            << " the fibers' kernel needs at least 2 between the walls;"
            << " mesh the gap with nz >= 2 (blockMeshDict)"
            << exit(FatalError);
    }

    cellIndex_.setSize(mesh_.nCells());
    const scalar cellVolume = V/nTotal;
    forAll(cellIndex_, celli)
    {
        const vector& c = mesh_.C()[celli];
        std::array<int, 3> ijk;
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = (c[d] - origin_[d])/spacing(d) - 0.5;
            ijk[d] = int(std::round(s));
            if (mag(s - ijk[d]) > latticeTol || ijk[d] < 0 || ijk[d] >= n_[d])
            {
                FatalErrorInFunction
                    << "cell " << celli << " at " << c << " is off the"
                    << " uniform lattice " << n_ << " of the box "
                    << origin_ << " + " << L_
                    << ": the shear box needs a uniform hexahedral mesh"
                    << exit(FatalError);
            }
        }
        if (mag(mesh_.V()[celli] - cellVolume) > latticeTol*cellVolume)
        {
            FatalErrorInFunction
                << "cell " << celli << " has volume " << mesh_.V()[celli]
                << ", the uniform box cell " << cellVolume
                << exit(FatalError);
        }
        cellIndex_[celli] = index(ijk);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::shearBox::shearBox(const fvMesh& mesh, const scalar stencilReach)
:
    mesh_(mesh)
{
    boundBox bb(mesh.points(), true);
    origin_ = bb.min();
    L_ = bb.span();

    checkPatches();
    indexCells();
    const scalar h = min(spacing(0), min(spacing(1), spacing(2)));
    owners_.reset
    (
        new latticeOwners(n_, cellIndex_, 1 + label(std::ceil(stencilReach/h)))
    );
    if (Pstream::parRun())
    {
        Info<< "    lattice: each processor maps at most "
            << returnReduce(owners_->size(), maxOp<label>()) << " of the "
            << nCells() << " cells" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::boxKernel Foam::shearBox::kernel() const
{
    return fiberCore::boxKernel
    (
        Eigen::Vector3d(origin_.x(), origin_.y(), origin_.z()),
        Eigen::Vector3d(L_.x(), L_.y(), L_.z()),
        {int(n_[0]), int(n_[1]), int(n_[2])},
        {true, true, false}
    );
}


Foam::scalar Foam::shearBox::wallClearance
(
    const vector& centre,
    const vector& axis,
    const scalar length,
    const scalar diameter
) const
{
    const scalar reach = 0.5*length*mag(axis.z()) + 0.5*diameter;
    return min(centre.z() - reach - zMin(), zMax() - centre.z() - reach);
}


// ************************************************************************* //
