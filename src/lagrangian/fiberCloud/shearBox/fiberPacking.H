/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberPacking

Description
    A growing set of non-overlapping fibers (spherocylinders of length l and
    diameter D) in the shear box: the wall clearance of a candidate (both
    ends at least D/2 from each wall) and the first accepted fiber it would
    overlap, found with a cell list across the cyclic sides.

SourceFiles
    fiberPacking.C

\*---------------------------------------------------------------------------*/

#ifndef fiberPacking_H
#define fiberPacking_H

#include "shearBox.H"
#include "fiberInjectionModel.H"
#include "periodicBins.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fiberPacking Declaration
\*---------------------------------------------------------------------------*/

class fiberPacking
{
    // Private Data

        const shearBox& box_;
        const scalar length_;
        const scalar diameter_;

        fiberCore::periodicBins bins_;

        DynamicList<fiberPlacement> placed_;


public:

    // Constructors

        fiberPacking(const shearBox& box, scalar length, scalar diameter);


    // Member Functions

        //- Smallest distance of the fiber's surface from a wall (< 0: cuts)
        scalar wallClearance(const fiberPlacement& p) const;

        //- Index of an accepted fiber that p overlaps, or -1
        label overlapping(const fiberPlacement& p) const;

        //- Accept a fiber (not checked)
        void add(const fiberPlacement& p);

        const DynamicList<fiberPlacement>& placed() const
        {
            return placed_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
