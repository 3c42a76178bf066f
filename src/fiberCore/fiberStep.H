/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::fiberStep

Description
    One fiber's time step: every law acting on it (fiberLaws) in its
    implicit motion system (fiberMotionSystem), solved for the velocities
    at the new time.

    - Orientation: the axis-dependent laws at the old axis, linearised in
      the turn over the whole step (Euler: first order, L-stable), or at
      the axis half a step on, about the old axis and then again about the
      axis this predicts (midpoint: second order, A-stable). The laws
      that depend on other fibers (contacts, pole forces) take their old
      state whatever the scheme: there the step is first order.
    - Friction: where it would exceed its Coulomb limit, scaled by the
      largest factor that keeps it within (bisection).
    - Walls without contacts (stoppingWalls): a normal force at each end
      that would pass a wall within the step, with its torque, solved with
      the fiber (the wall pushes, never pulls); then the centre is held
      clear of the walls exactly.
    - The new axis by the exact rotation of the old one.

SourceFiles
    fiberStep.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_fiberStep_H
#define fiberCore_fiberStep_H

#include "fiberMotionSystem.H"

namespace fiberCore
{

//- The laws acting on one fiber, as its step adds them
class fiberLaws
{
public:

    virtual ~fiberLaws() = default;

    //- Add every law to the system: the axis-dependent ones at zLaw,
    //  linearised in the turn by axisMotion; friction resistances times
    //  frictionScale
    virtual void addTo
    (
        fiberMotionSystem& system,
        const vector3& zLaw,
        const axisLinearisation& axisMotion,
        double frictionScale
    ) const = 0;

    //- Largest friction over its Coulomb limit among the contacts of the
    //  last addTo, at the solved velocities (0 without friction)
    virtual double frictionRatio
    (
        const vector3& v,
        const vector3& omega
    ) const = 0;
};


//- Where the axis-dependent laws are evaluated over a step
enum class orientationScheme { Euler, midpoint };


//- A fiber's state at the start of its step
struct fiberState
{
    vector3 centre;
    vector3 axis;
    vector3 v;
    vector3 omega;
};


//- Walls at z = zMin and zMax that stop the fiber's ends by themselves
//  (where no contact model handles them)
struct stoppingWalls
{
    double zMin;
    double zMax;

    //- The centre height nearest z at which a fiber (axis, length,
    //  diameter) is clear of both walls; mid-gap if it cannot be
    double heightClear
    (
        double z,
        const vector3& axis,
        double length,
        double diameter
    ) const;
};


//- What a step gives
struct fiberStepResult
{
    //- Velocities at the new time (v with the hold clear of the walls)
    vector3 v;
    vector3 omega;

    //- The new axis
    vector3 axis;

    //- The axis the laws were evaluated at, and the linearisation's lever
    vector3 zLaw;
    double lever;

    //- Largest friction over its Coulomb limit, after any scaling
    double frictionRatio;

    //- Whether a wall stopped the fiber
    bool heldByWall;

    //- The last system solved
    fiberMotionSystem system;

    //- The part of the drag law F = drag (u - v) the fiber does not follow
    //  (fiberMotionSystem::heldDrag; all of it where a wall holds it)
    tensor3 heldDrag(const tensor3& drag) const;
};


class fiberStep
{
    // Private data

        orientationScheme scheme_;

        bool particleInertia_;


    // Private member functions

        //- Solve with the laws at zLaw, friction scaled where it would
        //  exceed its limit; sets v, omega, frictionRatio and system
        void solveWithLawsAt
        (
            const fiberShape& shape,
            const fiberState& old,
            const fiberLaws& laws,
            double dt,
            const vector3& zLaw,
            const axisLinearisation& axisMotion,
            fiberStepResult& result
        ) const;

        //- Stop the ends at the walls and hold the centre clear of them;
        //  sets the new axis
        void stopAtWalls
        (
            const fiberShape& shape,
            const fiberState& old,
            double dt,
            const stoppingWalls& walls,
            fiberStepResult& result
        ) const;


public:

    // Constructors

        fiberStep(orientationScheme scheme, bool particleInertia);


    // Member functions

        //- The step dt of a fiber of the given shape from its old state
        //  under the laws; walls (null: none) stop its ends
        fiberStepResult take
        (
            const fiberShape& shape,
            const fiberState& old,
            const fiberLaws& laws,
            double dt,
            const stoppingWalls* walls = nullptr
        ) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
