/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "spheroidHydrodynamics.H"
#include "fiberCloud.H"
#include "spheroidStresslet.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicModels
{
    defineTypeNameAndDebug(spheroidHydrodynamics, 0);
    addToRunTimeSelectionTable
    (
        hydrodynamicModel,
        spheroidHydrodynamics,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicModels::spheroidHydrodynamics::spheroidHydrodynamics
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    hydrodynamicModel(dict, cloud)
{
    warnUnknownKeys(dict, {"type"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::hydrodynamicModels::spheroidHydrodynamics::addTo
(
    const fiberCore::fiberShape& shape,
    const fiberCore::vector3& axis,
    const fiberCore::localFlow& flow,
    fiberCore::fiberMotionSystem& system
) const
{
    fiberCore::spheroidDrag(shape, cloud_.fluidViscosity())
        .addTo(system, axis, flow);
}


fiberCore::tensor3
Foam::hydrodynamicModels::spheroidHydrodynamics::translationalDrag
(
    const fiberCore::fiberShape& shape,
    const fiberCore::vector3& axis
) const
{
    return fiberCore::spheroidDrag(shape, cloud_.fluidViscosity())
        .translation(axis);
}


void Foam::hydrodynamicModels::spheroidHydrodynamics::forceAndTorque
(
    const fiberCore::fiberShape& shape,
    const fiberCore::vector3& axis,
    const fiberCore::localFlow& flow,
    const fiberCore::vector3& v,
    const fiberCore::vector3& omega,
    fiberCore::vector3& F,
    fiberCore::vector3& T
) const
{
    const fiberCore::spheroidDrag drag(shape, cloud_.fluidViscosity());
    F = drag.force(axis, flow, v);
    T = drag.torque(axis, flow, omega);
}


fiberCore::tensor3
Foam::hydrodynamicModels::spheroidHydrodynamics::stresslet
(
    const fiberCore::fiberShape& shape,
    const fiberCore::vector3& axis,
    const fiberCore::localFlow& flow,
    const fiberCore::vector3& omega
) const
{
    return fiberCore::spheroidStresslet(shape, cloud_.fluidViscosity())
        .stresslet(axis, flow.E, flow.Omega - omega);
}


// ************************************************************************* //
