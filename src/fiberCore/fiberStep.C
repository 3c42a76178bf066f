/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberStep.H"

#include <algorithm>
#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Bisection steps of the friction scale: within 1e-6 of the largest one
const int frictionBisections = 20;

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double fiberCore::stoppingWalls::heightClear
(
    const double z,
    const vector3& axis,
    const double length,
    const double diameter
) const
{
    const double reach = 0.5*length*std::abs(axis(2)) + 0.5*diameter;
    if (2*reach >= zMax - zMin)
    {
        return 0.5*(zMin + zMax);
    }
    return std::min(std::max(z, zMin + reach), zMax - reach);
}


fiberCore::tensor3 fiberCore::fiberStepResult::heldDrag
(
    const tensor3& drag
) const
{
    return heldByWall ? drag : system.heldDrag(drag);
}


fiberCore::fiberStep::fiberStep
(
    const orientationScheme scheme,
    const bool particleInertia
)
:
    scheme_(scheme),
    particleInertia_(particleInertia)
{}


void fiberCore::fiberStep::solveWithLawsAt
(
    const fiberShape& shape,
    const fiberState& old,
    const fiberLaws& laws,
    const double dt,
    const vector3& zLaw,
    const axisLinearisation& axisMotion,
    fiberStepResult& result
) const
{
    auto solveWithFriction = [&](const double scale)
    {
        fiberMotionSystem system;
        if (particleInertia_)
        {
            system.addInertia(shape, old.axis, old.v, old.omega, dt);
        }
        laws.addTo(system, zLaw, axisMotion, scale);
        system.solve(result.v, result.omega);
        result.system = system;
        return laws.frictionRatio(result.v, result.omega);
    };

    // No friction is always within the limit
    double ratio = solveWithFriction(1);
    if (ratio > 1 + 1e-9)
    {
        double within = 0, beyond = 1;
        for (int k = 0; k < frictionBisections; ++k)
        {
            const double scale = 0.5*(within + beyond);
            (solveWithFriction(scale) > 1 ? beyond : within) = scale;
        }
        ratio = solveWithFriction(within);
    }
    result.frictionRatio = std::max(result.frictionRatio, ratio);
}


void fiberCore::fiberStep::stopAtWalls
(
    const fiberShape& shape,
    const fiberState& old,
    const double dt,
    const stoppingWalls& walls,
    fiberStepResult& result
) const
{
    const double r = 0.5*shape.diameter();
    std::vector<pointStop> stops;
    for (const double end : {-0.5, 0.5})
    {
        const vector3 lever(end*shape.length()*old.axis);
        const double height = old.centre(2) + lever(2);
        stops.push_back
        (
            {lever, vector3(0, 0, 1), -(height - r - walls.zMin)/dt}
        );
        stops.push_back
        (
            {lever, vector3(0, 0, -1), -(walls.zMax - height - r)/dt}
        );
    }
    result.heldByWall =
        result.system.solveWithStops(stops, result.v, result.omega);
    result.axis = rotateAxis(old.axis, result.omega, dt);

    const double z = old.centre(2) + dt*result.v(2);
    const double clear = walls.heightClear
    (
        z, result.axis, shape.length(), shape.diameter()
    );
    result.heldByWall = result.heldByWall || clear != z;
    result.v(2) += (clear - z)/dt;
}


fiberCore::fiberStepResult fiberCore::fiberStep::take
(
    const fiberShape& shape,
    const fiberState& old,
    const fiberLaws& laws,
    const double dt,
    const stoppingWalls* walls
) const
{
    fiberStepResult result;
    result.frictionRatio = 0;
    result.heldByWall = false;
    result.zLaw = old.axis;

    const bool midpoint = scheme_ == orientationScheme::midpoint;
    result.lever = midpoint ? 0.5*dt : dt;
    solveWithLawsAt
    (
        shape, old, laws, dt, result.zLaw,
        {old.axis, result.lever, vector3::Zero()}, result
    );
    if (midpoint)
    {
        const vector3 omegaPredicted(result.omega);
        result.zLaw = rotateAxis(old.axis, omegaPredicted, 0.5*dt);
        solveWithLawsAt
        (
            shape, old, laws, dt, result.zLaw,
            {old.axis, result.lever, omegaPredicted}, result
        );
    }

    if (walls)
    {
        stopAtWalls(shape, old, dt, *walls, result);
    }
    else
    {
        result.axis = rotateAxis(old.axis, result.omega, dt);
    }
    return result;
}


// ************************************************************************* //
