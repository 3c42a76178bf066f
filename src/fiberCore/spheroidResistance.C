/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "spheroidResistance.H"

#include "formatNumber.H"

#include <cmath>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The three denominators all have the form
//     D = beta e + (gamma0 + gamma2 e^2) L,   L = ln((1 + e)/(1 - e)),
// with D = O(e^3). Returns D/e^3: closed form, or for small e the series
// from L = sum_k c_k e^(2k+1), c_k = 2/(2k + 1), whose e and e^3... terms
// are summed exactly:
//     D/e^3 = sum_{k>=1} (gamma0 c_k + gamma2 c_{k-1}) e^(2k-2)
double denominatorOverE3
(
    const double e,
    const double beta,
    const double gamma0,
    const double gamma2
)
{
    if (e >= fiberCore::spheroidResistance::seriesBelow)
    {
        const double L = std::log((1 + e)/(1 - e));
        return (beta*e + (gamma0 + gamma2*e*e)*L)/(e*e*e);
    }

    double sum = 0;
    double power = 1;
    for (int k = 1; k < 60; ++k)
    {
        const double term =
            (gamma0*2.0/(2*k + 1) + gamma2*2.0/(2*k - 1))*power;
        sum += term;
        if (std::abs(term) < 1e-18*std::abs(sum))
        {
            break;
        }
        power *= e*e;
    }
    return sum;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::spheroidResistance::spheroidResistance(const double e)
:
    e_(e)
{
    if (!(e >= 0 && e < 1))
    {
        throw std::domain_error
        (
            "spheroidResistance: eccentricity " + fiberCore::formatNumber(e)
          + " is outside [0, 1)"
        );
    }

    const double e2 = e*e;
    const double D1 = denominatorOverE3(e, -2, 1, 1);   // -2e + (1+e^2)L
    const double D2 = denominatorOverE3(e, 2, -1, 3);   // 2e + (3e^2-1)L
    const double D3 = denominatorOverE3(e, 2, -1, 1);   // 2e - (1-e^2)L

    XA_ = (8.0/3.0)/D1;
    YA_ = (16.0/3.0)/D2;
    XC_ = (4.0/3.0)*(1 - e2)/D3;
    YC_ = (4.0/3.0)*(2 - e2)/D1;
    YH_ = (4.0/3.0)*e2/D1;
}


fiberCore::spheroidResistance
fiberCore::spheroidResistance::fromAspectRatio(const double re)
{
    if (!(re >= 1))
    {
        throw std::domain_error
        (
            "spheroidResistance: aspect ratio " + fiberCore::formatNumber(re)
          + " is below 1 (oblate spheroids are not supported)"
        );
    }
    return spheroidResistance(std::sqrt(1 - 1/(re*re)));
}


// ************************************************************************* //
