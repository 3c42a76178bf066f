/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sceneEstimates.H"
#include "magneticCharges.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::sceneEstimates::sceneEstimates
(
    const fiberShape& shape,
    const double eta,
    const double gammaDot,
    const double n,
    const double bodyForce,
    const double largestFieldTorque,
    const double M
)
{
    if (!(gammaDot > 0) || !(eta > 0) || n < 0)
    {
        throw std::domain_error
        (
            "sceneEstimates: the shares are against the shear's force and"
            " need a positive shear rate and viscosity"
        );
    }
    const spheroidResistance& r = shape.resistance();
    const double a = shape.a();
    const double translation = 6*M_PI*eta*a*r.YA();
    const double rotation = 8*M_PI*eta*a*a*a*r.YC();
    const double shearForce = translation*gammaDot*a;
    const double shearTorque = 0.5*rotation*gammaDot;

    inertia = gammaDot*std::max
    (
        shape.mass()/translation, shape.inertiaPerpendicular()/rotation
    );
    this->bodyForce = bodyForce/shearForce;
    fieldTorque = largestFieldTorque/shearTorque;
    const double q = M*0.25*M_PI*shape.diameter()*shape.diameter();
    const double pull = magneticCharges::mu0/(4*M_PI)*q*q/shearForce;
    magneticPairs = pull*std::cbrt(n*n);
    touchingPoles = pull/(shape.diameter()*shape.diameter());
    contacts = n*std::pow(shape.length(), 3);
}


// ************************************************************************* //
