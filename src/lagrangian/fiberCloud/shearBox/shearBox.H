/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::shearBox

Description
    The shear box a fiber case runs in, read off its mesh and checked: an
    axis-aligned box of uniform hexahedral cells, cyclic in x and y, with
    wall patches at z = zMin and z = zMax. Gives the lattice (origin,
    lengths, cell counts) for the deposition kernel, the periodic wrapping,
    and where the lattice cells near this processor's live (processor,
    local cell: latticeOwners) in parallel.

SourceFiles
    shearBox.C

\*---------------------------------------------------------------------------*/

#ifndef shearBox_H
#define shearBox_H

#include "fvMesh.H"
#include "boxKernel.H"
#include "latticeOwners.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class shearBox Declaration
\*---------------------------------------------------------------------------*/

class shearBox
{
    // Private Data

        const fvMesh& mesh_;

        //- Lower corner and lengths of the box
        vector origin_;
        vector L_;

        //- Cells per direction
        FixedList<label, 3> n_;

        //- Lattice index of each local cell
        labelList cellIndex_;

        //- Processor and local cell of the lattice cells near this
        //  processor's
        autoPtr<latticeOwners> owners_;


    // Private Member Functions

        //- Stop unless the walls and cyclics are those of the shear box
        void checkPatches() const;

        //- Lattice indices of the local cells; stop if not uniform
        void indexCells();




public:

    // Constructors

        //- Read off and check the mesh; map the lattice cells within
        //  stencilReach [m] (and the kernel's cell) of this processor's
        shearBox(const fvMesh& mesh, const scalar stencilReach);


    // Member Functions

        const vector& origin() const { return origin_; }
        const vector& L() const { return L_; }
        const FixedList<label, 3>& n() const { return n_; }
        scalar zMin() const { return origin_.z(); }
        scalar zMax() const { return origin_.z() + L_.z(); }

        //- Cell size in direction d
        scalar spacing(const direction d) const { return L_[d]/n_[d]; }

        //- Total number of cells
        label nCells() const { return n_[0]*n_[1]*n_[2]; }

        //- Lattice index of cell (i, j, k)
        label index(const std::array<int, 3>& ijk) const
        {
            return ijk[0] + n_[0]*(ijk[1] + n_[1]*ijk[2]);
        }

        //- Lattice index of a local cell
        label cellIndex(const label celli) const { return cellIndex_[celli]; }

        //- Processor owning a lattice cell near this processor's, and its
        //  local cell there
        labelPair owner(const std::array<int, 3>& ijk) const
        {
            return owners_->owner(ijk);
        }

        //- The lattice cells this processor maps, and their owners
        const latticeOwners& owners() const { return owners_(); }

        //- Cloud-in-cell deposition kernel on this lattice
        fiberCore::boxKernel kernel() const;

        //- Smallest distance of a fiber's surface from the walls (< 0: it
        //  cuts a wall), for centre, unit axis, length and diameter
        scalar wallClearance
        (
            const vector& centre,
            const vector& axis,
            const scalar length,
            const scalar diameter
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
