/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::bodyForceModels::noBodyForce

Description
    No body force on the fibers.

SourceFiles
    noBodyForce.C

\*---------------------------------------------------------------------------*/

#ifndef noBodyForce_H
#define noBodyForce_H

#include "bodyForceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyForceModels
{

/*---------------------------------------------------------------------------*\
                         Class noBodyForce Declaration
\*---------------------------------------------------------------------------*/

class noBodyForce
:
    public bodyForceModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noBodyForce(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual fiberCore::vector3 force(const fiberCore::fiberShape&) const
        {
            return fiberCore::vector3::Zero();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bodyForceModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
