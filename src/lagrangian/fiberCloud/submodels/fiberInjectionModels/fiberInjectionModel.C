/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberInjectionModel.H"
#include "selectSubmodel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fiberInjectionModel, 0);
    defineRunTimeSelectionTable(fiberInjectionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberInjectionModel::fiberInjectionModel
(
    const dictionary&,
    const fiberCloud& cloud
)
:
    cloud_(cloud)
{}


Foam::autoPtr<Foam::fiberInjectionModel> Foam::fiberInjectionModel::New
(
    const dictionary& dict,
    const fiberCloud& cloud
)
{
    return selectSubmodel<fiberInjectionModel>(dict, cloud);
}


// ************************************************************************* //
