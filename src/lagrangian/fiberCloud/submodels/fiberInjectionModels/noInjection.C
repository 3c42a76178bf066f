/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noInjection.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{
    defineTypeNameAndDebug(noInjection, 0);
    addToRunTimeSelectionTable(fiberInjectionModel, noInjection, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberInjectionModels::noInjection::noInjection
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    fiberInjectionModel(dict, cloud)
{}


// ************************************************************************* //
