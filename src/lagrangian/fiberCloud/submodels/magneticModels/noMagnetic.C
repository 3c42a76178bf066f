/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "noMagnetic.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{
    defineTypeNameAndDebug(noMagnetic, 0);
    addToRunTimeSelectionTable(magneticModel, noMagnetic, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::magneticModels::noMagnetic::noMagnetic
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    magneticModel(dict, cloud)
{
    // A field given beside type none is not applied: say so
    const scalar H0 = dict.getOrDefault<scalar>("H0", 0);
    if (H0 > 0)
    {
        WarningInFunction
            << "magnetic type none: the field H0 = " << H0 << " A/m the"
            << " dictionary gives is not applied (no charges, no field"
            << " torque); set type magneticCharges to apply it" << endl;
    }
}


// ************************************************************************* //
