/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noHydrodynamics.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicModels
{
    defineTypeNameAndDebug(noHydrodynamics, 0);
    addToRunTimeSelectionTable
    (
        hydrodynamicModel,
        noHydrodynamics,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicModels::noHydrodynamics::noHydrodynamics
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    hydrodynamicModel(dict, cloud)
{}


// ************************************************************************* //
