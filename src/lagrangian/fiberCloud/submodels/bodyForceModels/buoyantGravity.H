/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::bodyForceModels::buoyantGravity

Description
    Gravity with buoyancy: F = (rho_p - rho) V g, with rho the carrier
    fluid's density (iron fibers in oil are about eight times denser than
    the fluid, so they settle).

    \verbatim
        bodyForce
        {
            type    buoyantGravity;
            g       (0 0 -9.81);    // [m/s^2]
        }
    \endverbatim

SourceFiles
    buoyantGravity.C

\*---------------------------------------------------------------------------*/

#ifndef buoyantGravity_H
#define buoyantGravity_H

#include "bodyForceModel.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyForceModels
{

/*---------------------------------------------------------------------------*\
                        Class buoyantGravity Declaration
\*---------------------------------------------------------------------------*/

class buoyantGravity
:
    public bodyForceModel
{
    // Private Data

        //- Gravitational acceleration
        vector g_;


public:

    //- Runtime type information
    TypeName("buoyantGravity");


    // Constructors

        buoyantGravity(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual fiberCore::vector3 force
        (
            const fiberCore::fiberShape& shape
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bodyForceModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
