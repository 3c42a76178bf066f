/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "bodyForceModel.H"
#include "selectSubmodel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(bodyForceModel, 0);
    defineRunTimeSelectionTable(bodyForceModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyForceModel::bodyForceModel
(
    const dictionary&,
    const fiberCloud& cloud
)
:
    cloud_(cloud)
{}


Foam::autoPtr<Foam::bodyForceModel> Foam::bodyForceModel::New
(
    const dictionary& dict,
    const fiberCloud& cloud
)
{
    return selectSubmodel<bodyForceModel>(dict, cloud);
}


// ************************************************************************* //
