/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "contactLaws.H"
#include "magneticCharges.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * Constants * * * * * * * * * * * * * * * * //

namespace
{

const double A0 = 3*M_PI*std::sqrt(2.0)/8;
const double A1 = 207*M_PI*std::sqrt(2.0)/160;

// Resistance of two parallel cylinders (or a cylinder and a wall) of
// reduced radius R over a facing length at gap h
double parallelResistance
(
    const double eta,
    const double h,
    const double R,
    const double facing
)
{
    return facing*eta*(A0 + A1*h/R)*std::pow(h/R, -1.5);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double fiberCore::contactLaws::normalForce
(
    const double d,
    const double Fc,
    const double roughness,
    const double d0
)
{
    if (d > roughness)
    {
        return 0;
    }
    if (d > -roughness)
    {
        return Fc*(0.5 - d/(2*roughness));
    }
    return Fc*std::exp(-(d + roughness)/d0);
}


double fiberCore::contactLaws::forceScale
(
    const double eta,
    const double rho,
    const double meanLength,
    const double meanDiameter,
    const double relativeSpeed,
    const double perpendicularSpeed,
    const double magnetisation,
    const double load
)
{
    return std::max
    (
        1.5*M_PI*eta*meanLength*relativeSpeed
      + 0.5*rho*meanDiameter*meanLength*perpendicularSpeed*perpendicularSpeed
      + magneticCharges::mu0/(4*M_PI)*(M_PI*M_PI/16)*magnetisation*magnetisation
       *meanDiameter*meanDiameter,
        load
    );
}


double fiberCore::contactLaws::frictionResistance
(
    const friction law,
    const double mu,
    const double normalForce,
    const double previousSlip,
    const double slipFloor,
    const double meanSlip
)
{
    const double scale = law == friction::coulomb
        ? std::max(previousSlip, slipFloor)
        : meanSlip;
    return mu*normalForce/scale;
}


double fiberCore::contactLaws::lubricationResistance
(
    const lubrication law,
    const double eta,
    const double h,
    const double a1,
    const double a2,
    const double sinAlpha,
    const double overlap
)
{
    if (law == lubrication::none)
    {
        return 0;
    }
    double crossed, R;
    if (law == lubrication::reynolds)
    {
        crossed = 12*M_PI*eta*std::pow(a1*a2, 1.5)/(a1 + a2);
        R = 4*a1*a2/(a1 + a2);
    }
    else
    {
        R = 2/(1/a1 + 1/a2);
        crossed = 12*M_PI*eta*R*R;
    }
    crossed = sinAlpha > 0
        ? crossed/(h*sinAlpha) : std::numeric_limits<double>::infinity();
    return std::min(crossed, parallelResistance(eta, h, R, overlap));
}


double fiberCore::contactLaws::wallLubricationResistance
(
    const lubrication law,
    const double eta,
    const double h,
    const double a,
    const double facing
)
{
    if (law == lubrication::none)
    {
        return 0;
    }
    const double R = law == lubrication::reynolds ? 4*a : 2*a;
    const double cap = 6*M_PI*eta*a*a/h;
    return std::min(cap, parallelResistance(eta, h, R, facing));
}


// ************************************************************************* //
