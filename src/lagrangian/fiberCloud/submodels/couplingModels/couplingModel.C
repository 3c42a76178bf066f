/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "couplingModel.H"
#include "selectSubmodel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(couplingModel, 0);
    defineRunTimeSelectionTable(couplingModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingModel::couplingModel
(
    const dictionary&,
    const fiberCloud& cloud
)
:
    cloud_(cloud)
{}


Foam::autoPtr<Foam::couplingModel> Foam::couplingModel::New
(
    const dictionary& dict,
    const fiberCloud& cloud
)
{
    return selectSubmodel<couplingModel>(dict, cloud);
}


// ************************************************************************* //
