/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "buoyantGravity.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyForceModels
{
    defineTypeNameAndDebug(buoyantGravity, 0);
    addToRunTimeSelectionTable(bodyForceModel, buoyantGravity, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyForceModels::buoyantGravity::buoyantGravity
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    bodyForceModel(dict, cloud),
    g_(dict.get<vector>("g"))
{
    warnUnknownKeys(dict, {"type", "g"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::vector3 Foam::bodyForceModels::buoyantGravity::force
(
    const fiberCore::fiberShape& shape
) const
{
    return (shape.density() - cloud_.fluidDensity())*shape.volume()
       *toEigen(g_);
}


// ************************************************************************* //
