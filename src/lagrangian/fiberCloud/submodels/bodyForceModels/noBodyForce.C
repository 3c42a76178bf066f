/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noBodyForce.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyForceModels
{
    defineTypeNameAndDebug(noBodyForce, 0);
    addToRunTimeSelectionTable(bodyForceModel, noBodyForce, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyForceModels::noBodyForce::noBodyForce
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    bodyForceModel(dict, cloud)
{}


// ************************************************************************* //
