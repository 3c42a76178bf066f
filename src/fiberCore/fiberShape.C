/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberShape.H"
#include "coxEquivalence.H"

#include "formatNumber.H"

#include <cmath>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

double positive(const double value, const char* name)
{
    if (!(value > 0) || !std::isfinite(value))
    {
        throw std::domain_error
        (
            std::string("fiber ") + name + " must be positive, got "
          + fiberCore::formatNumber(value)
        );
    }
    return value;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::fiberShape::fiberShape
(
    const double length,
    const double diameter,
    const double density
)
:
    length_(positive(length, "length")),
    diameter_(positive(diameter, "diameter")),
    density_(positive(density, "density")),
    spheroidAspectRatio_
    (
        coxEquivalence::spheroidAspectRatio(length/diameter)
    ),
    resistance_(spheroidResistance::fromAspectRatio(spheroidAspectRatio_))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double fiberCore::fiberShape::volume() const
{
    return M_PI*diameter_*diameter_*length_/4;
}


double fiberCore::fiberShape::mass() const
{
    return density_*volume();
}


double fiberCore::fiberShape::inertiaParallel() const
{
    return mass()*diameter_*diameter_/8;
}


double fiberCore::fiberShape::inertiaPerpendicular() const
{
    return mass()*(length_*length_/12 + diameter_*diameter_/16);
}


fiberCore::tensor3 fiberCore::fiberShape::inertia(const vector3& z) const
{
    const tensor3 zz = z*z.transpose();
    return inertiaPerpendicular()*(tensor3::Identity() - zz)
         + inertiaParallel()*zz;
}


// ************************************************************************* //
