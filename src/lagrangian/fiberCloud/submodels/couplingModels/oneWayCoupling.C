/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "oneWayCoupling.H"
#include "fiberCloud.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{
    defineTypeNameAndDebug(oneWayCoupling, 0);
    addToRunTimeSelectionTable(couplingModel, oneWayCoupling, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingModels::oneWayCoupling::oneWayCoupling
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    couplingModel(dict, cloud),
    source_
    (
        cellFieldIO(cloud.mesh(), "fiberMomentumSource"),
        cloud.mesh(),
        dimensionedVector(dimAcceleration, Zero)
    ),
    dragRate_
    (
        cellFieldIO(cloud.mesh(), "fiberDragRate"),
        cloud.mesh(),
        dimensionedScalar(inv(dimTime), Zero)
    )
{
    warnUnknownKeys(dict, {"type"});
}


// ************************************************************************* //
