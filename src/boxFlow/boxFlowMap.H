/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::boxFlowMap

Description
    Translates between a case's finite-volume fields on the shear box and
    the arrays of the vorticity-vector-potential grid: the grid of the
    mesh's lattice, cell fields in lattice order and back, and the wall
    velocities read off U's boundary conditions, which must be uniform and
    in the walls' plane.

    In parallel every processor gets the whole lattice field (each fills
    its own cells, and the sum over processors is exact since each entry
    has one contribution), so each runs the same grid solution and takes
    back its own cells: the fluid is solved redundantly, the fiber cloud
    in parallel, and the result equals the serial one.

SourceFiles
    boxFlowMap.C

\*---------------------------------------------------------------------------*/

#ifndef boxFlowMap_H
#define boxFlowMap_H

#include "shearBox.H"
#include "volFields.H"
#include "boxGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class boxFlowMap Declaration
\*---------------------------------------------------------------------------*/

class boxFlowMap
{
    // Private Data

        const shearBox& box_;

        const vorticityPotential::boxGrid grid_;


public:

    // Constructors

        //- The grid of a checked shear box
        explicit boxFlowMap(const shearBox& box);


    // Member Functions

        const vorticityPotential::boxGrid& grid() const { return grid_; }

        //- Cell values in lattice order
        vorticityPotential::vectorGrid toGrid(const vectorField& f) const;

        //- Set the internal field from cell values in lattice order
        void toField
        (
            const vorticityPotential::vectorGrid& cells,
            volVectorField& f
        ) const;

        //- Node (or any) grid values as a list, and back; stops unless
        //  the list has the grid's node count (name: what it is, for the
        //  message)
        static vectorField toList(const vorticityPotential::vectorGrid& a);
        vorticityPotential::vectorGrid nodesFromList
        (
            const vectorField& list,
            const word& name
        ) const;

        //- In-plane velocity (x, y) of the bottom (0) or top (1) wall from
        //  U's boundary values; stops unless uniform and tangential
        Eigen::Vector2d wallVelocity
        (
            const volVectorField& U,
            const label wall
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
