/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "hydrodynamicModel.H"
#include "selectSubmodel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(hydrodynamicModel, 0);
    defineRunTimeSelectionTable(hydrodynamicModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicModel::hydrodynamicModel
(
    const dictionary&,
    const fiberCloud& cloud
)
:
    cloud_(cloud)
{}


Foam::autoPtr<Foam::hydrodynamicModel> Foam::hydrodynamicModel::New
(
    const dictionary& dict,
    const fiberCloud& cloud
)
{
    return selectSubmodel<hydrodynamicModel>(dict, cloud);
}


// ************************************************************************* //
