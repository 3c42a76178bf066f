/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noMagnetic.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{
    defineTypeNameAndDebug(noMagnetic, 0);
    addToRunTimeSelectionTable(magneticModel, noMagnetic, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::magneticModels::noMagnetic::noMagnetic
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    magneticModel(dict, cloud)
{}


// ************************************************************************* //
