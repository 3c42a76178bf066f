/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noContact.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(noContact, 0);
    addToRunTimeSelectionTable(contactModel, noContact, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::noContact::noContact
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    contactModel(dict, cloud)
{}


// ************************************************************************* //
