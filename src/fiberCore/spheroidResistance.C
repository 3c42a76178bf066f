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
#include <initializer_list>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// sum_i c_i x^i
double polynomial(const std::initializer_list<double> c, const double x)
{
    double sum = 0;
    double power = 1;
    for (const double ci : c)
    {
        sum += ci*power;
        power *= x;
    }
    return sum;
}


// Every bracket of the resistance functions has the form
//     B = P(e) + Q(e) L,   L = ln((1 + e)/(1 - e)),
// P odd and Q even polynomials, given by their coefficients
//     P = sum_j p_j e^(2j+1),   Q = sum_i q_i e^(2i),
// with B = O(e^(2n+1)). Returns B/e^(2n+1): closed form, or for small e
// the series from L = sum_k c_k e^(2k+1), c_k = 2/(2k + 1), whose first n
// terms cancel exactly and are left out:
//     B/e^(2n+1) = sum_{m>=n} (p_m + sum_i q_i c_(m-i)) e^(2(m-n))
double bracketOverPower
(
    const double e,
    const std::initializer_list<double> p,
    const std::initializer_list<double> q,
    const int n
)
{
    const double e2 = e*e;
    if (e >= fiberCore::spheroidResistance::seriesBelow)
    {
        const double L = std::log((1 + e)/(1 - e));
        const double P = e*polynomial(p, e2);
        const double Q = polynomial(q, e2);
        return (P + Q*L)/std::pow(e, 2*n + 1);
    }

    const int nP = static_cast<int>(p.size());
    const int nQ = static_cast<int>(q.size());
    double sum = 0;
    double power = 1;
    for (int m = n; m < n + 60; ++m)
    {
        double a = m < nP ? p.begin()[m] : 0;
        for (int i = 0; i < nQ && i <= m; ++i)
        {
            a += q.begin()[i]*2.0/(2*(m - i) + 1);
        }
        const double term = a*power;
        sum += term;
        if (m >= nP && std::abs(term) < 1e-18*std::abs(sum))
        {
            break;
        }
        power *= e2;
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

    // O(e^3): -2e + (1+e^2)L, 2e + (3e^2-1)L, 2e - (1-e^2)L
    const double D1 = bracketOverPower(e, {-2}, {1, 1}, 1);
    const double D2 = bracketOverPower(e, {2}, {-1, 3}, 1);
    const double D3 = bracketOverPower(e, {2}, {-1, 1}, 1);

    XA_ = (8.0/3.0)/D1;
    YA_ = (16.0/3.0)/D2;
    XC_ = (4.0/3.0)*(1 - e2)/D3;
    YC_ = (4.0/3.0)*(2 - e2)/D1;
    YH_ = (4.0/3.0)*e2/D1;

    // Stresslet brackets. O(e^3): 2e(1-2e^2) - (1-e^2)L;
    // O(e^5): (3-e^2)L - 6e, 2e(2e^2-3) + 3(1-e^2)L,
    // 3(1-e^2)^2 L - 2e(3-5e^2)
    const double N1 = bracketOverPower(e, {2, -4}, {-1, 1}, 1);
    const double M1 = bracketOverPower(e, {-6}, {3, -1}, 2);
    const double M2 = bracketOverPower(e, {-6, 4}, {3, -3}, 2);
    const double M3 = bracketOverPower(e, {-6, 10}, {3, -6, 3}, 2);

    XM_ = (8.0/15.0)/M1;
    YM_ = (4.0/5.0)*N1/(M2*D1);
    ZM_ = (16.0/5.0)*(1 - e2)/M3;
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
