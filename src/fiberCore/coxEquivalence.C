/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "coxEquivalence.H"

#include "formatNumber.H"

#include <cmath>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double fiberCore::coxEquivalence::spheroidAspectRatio(const double rc)
{
    if (!(rc >= minCylinderAspectRatio))
    {
        throw std::domain_error
        (
            "Cox's cylinder-spheroid equivalence needs l/D >= "
          + fiberCore::formatNumber(minCylinderAspectRatio) + ", got l/D = "
          + fiberCore::formatNumber(rc)
        );
    }
    return 1.24*rc/std::sqrt(std::log(rc));
}


// ************************************************************************* //
