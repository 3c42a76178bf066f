/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberInjectionModels::randomPlacement

Description
    Fibers placed at random (uniform centres, isotropic axes, or all along a
    given axis) without overlap and clear of the walls, by random
    sequential addition with a cell list. The count is given directly or
    as a volume fraction of the box.

    \verbatim
        initialFibers
        {
            type            random;
            number          100;        // or: volumeFraction 0.01;
            seed            1;          // default 1
            axis            isotropic;  // default; or a vector, e.g. (1 0 0)
            maxAttempts     1000;       // per fiber, default 1000
        }
    \endverbatim

SourceFiles
    randomPlacement.C

\*---------------------------------------------------------------------------*/

#ifndef randomPlacement_H
#define randomPlacement_H

#include "fiberInjectionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{

/*---------------------------------------------------------------------------*\
                       Class randomPlacement Declaration
\*---------------------------------------------------------------------------*/

class randomPlacement
:
    public fiberInjectionModel
{
    // Private Data

        const dictionary dict_;

        label number_;
        label seed_;
        label maxAttempts_;

        //- Common axis; zero for isotropic
        vector axis_;


public:

    //- Runtime type information
    TypeName("random");


    // Constructors

        randomPlacement(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual List<fiberPlacement> placements() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fiberInjectionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
