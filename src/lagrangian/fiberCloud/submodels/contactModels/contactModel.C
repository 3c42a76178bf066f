/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "selectSubmodel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModel::contactModel
(
    const dictionary&,
    const fiberCloud& cloud
)
:
    cloud_(cloud)
{}


Foam::autoPtr<Foam::contactModel> Foam::contactModel::New
(
    const dictionary& dict,
    const fiberCloud& cloud
)
{
    return selectSubmodel<contactModel>(dict, cloud);
}


// ************************************************************************* //
