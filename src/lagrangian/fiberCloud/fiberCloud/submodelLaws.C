/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "submodelLaws.H"
#include "hydrodynamicModel.H"
#include "contactModel.H"
#include "magneticModel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::submodelLaws::submodelLaws
(
    const fiberParticle& p,
    const fiberCore::fiberShape& shape,
    const fiberCore::localFlow& flow,
    const hydrodynamicModel& hydrodynamics,
    const contactModel& contact,
    const magneticModel& magnetic,
    const fiberCore::vector3& bodyForce
)
:
    p_(p),
    shape_(shape),
    flow_(flow),
    hydrodynamics_(hydrodynamics),
    contact_(contact),
    magnetic_(magnetic),
    bodyForce_(bodyForce)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::submodelLaws::addTo
(
    fiberCore::fiberMotionSystem& system,
    const fiberCore::vector3& zLaw,
    const fiberCore::axisLinearisation& axisMotion,
    const double frictionScale
) const
{
    hydrodynamics_.addTo(shape_, zLaw, flow_, system);
    contact_.addTo(p_, system, frictionScale);
    magnetic_.addTo(p_, zLaw, axisMotion, system);
    system.addForce(bodyForce_);
}


double Foam::submodelLaws::frictionRatio
(
    const fiberCore::vector3& v,
    const fiberCore::vector3& omega
) const
{
    return contact_.frictionRatio(v, omega);
}


// ************************************************************************* //
