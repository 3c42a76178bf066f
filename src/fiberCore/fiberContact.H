/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::fiberContact

Description
    The contact of fiber i with another fiber j (or a wall) put into i's
    implicit motion system. Geometry: the closest points of the two axis
    segments, g from i to j, n = g/|g| (the previous normal when g = 0),
    gap d = |g| - (D_i + D_j)/2, lever arm r = s_i z_i + g/2 from i's
    centre. The normal force is explicit; friction and lubrication act on
    the relative velocity of the contact points,

        dv = v_i + omega_i x r - (v_j + omega_j x r_j),

    with j's velocities from the previous step (order-independent; the
    price is an O(dt) error in the pair's momentum), and are implicit in
    i's: F = F_n - K dv with K = k_f (I - nn) + k_l nn, torque r x F.
    A wall is a body at rest whose closest point is the end's foot on the
    plane; both ends are tested, each at the point of its cap nearest the
    wall (lever s z +- a e_z, a = D/2).

SourceFiles
    fiberContact.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_fiberContact_H
#define fiberCore_fiberContact_H

#include "contactLaws.H"
#include "fiberMotionSystem.H"

#include <vector>

namespace fiberCore
{

//- A body's state at the start of the step
struct bodyState
{
    vector3 centre;
    vector3 axis;
    vector3 v;
    vector3 omega;
    double length;
    double diameter;
};


struct contactParameters
{
    double roughness;
    double forceScale;
    double friction;
    contactLaws::friction frictionLaw;

    //- Floor of the previous slip (coulomb friction)
    double slipFloor;

    //- Mean fiber-fluid slip w*, floored (F_c and the paper's friction)
    double meanSlip;

    contactLaws::lubrication lubricationLaw;
    double viscosity;
    double outerGap;

    //- Multiplies the friction resistance (the cloud lowers it where the
    //  Coulomb limit would be exceeded)
    double frictionScale = 1;
};


//- What one contact did (for statistics and the next step)
struct contactRecord
{
    bool active;
    double gap;
    vector3 normal;
    vector3 normalForce;
    double frictionResistance;
    double lubricationResistance;

    //- Lever arm from i's centre and the other body's contact-point
    //  velocity, for the friction force at solved velocities
    vector3 lever;
    vector3 otherVelocity;

    //- The wall touched: -1 the bottom, 1 the top, 0 none (a fiber)
    int wall;

    //- The fiber's share of the separation in the interaction virial:
    //  half the centres' separation x_i - x_j from the other fiber, or the
    //  whole distance x_i - y from the contact point y on a wall
    vector3 virialArm;
};


//- Friction force of a contact for fiber i's velocities v, omega
vector3 frictionForce
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
);


//- Largest friction force over its Coulomb limit mu |F_n| among the
//  records, at fiber i's velocities v, omega (0 without friction)
double frictionRatio
(
    const std::vector<contactRecord>& records,
    double mu,
    const vector3& v,
    const vector3& omega
);


//- The whole contact force (normal, friction, lubrication) on fiber i
//  for its velocities v, omega
vector3 contactForce
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
);


//- Fiber i's share of the particle stress of a contact at its velocities
//  v, omega: the virial -F virialArm^T and the couple 1/2 eps.(lever x F)
//  (spheroidStresslet.H)
tensor3 contactStress
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
);


//- Add fiber i's contact with fiber j (j's centre already the nearest
//  periodic image); lastNormal is used when the axes touch
contactRecord addFiberContact
(
    fiberMotionSystem& system,
    const bodyState& i,
    const bodyState& j,
    const vector3& lastNormal,
    const contactParameters& parameters
);


//- The shear box's walls: the planes z = zMin and z = zMax, moving at
//  uMin and uMax (along the planes)
struct wallPair
{
    double zMin;
    double zMax;
    vector3 uMin;
    vector3 uMax;
};


//- Where a fiber touches (lever from its centre) and along which normal
struct contactPoint
{
    vector3 lever;
    vector3 normal;
};


//- Largest stable step of the explicit normal springs (stiffness k) of
//  one fiber's contacts. Q(r, r') = T^-1 + [r]x^T R^-1 [r']x takes a force
//  at r' to the velocity at r (T, R the drag tensors); the springs'
//  stiffest mode is at most
//      lambda = 2 k max_c sum_c' |n_c.Q(r_c, r_c') n_c'|
//  (Gershgorin over the contacts; 2 for the partner's own share, which a
//  wall does not take: conservative there). Within dt = 1.5/lambda no
//  drag-held mode flips by more than half its amplitude a step (forward
//  Euler is stable to 2/lambda); with inertia, the larger of that and
//  1.5/sqrt(lambda_m), lambda_m the same bound with the inverse mass and
//  inertia for Q, which is stable (omega dt below 2) but undamped without
//  drag. A fiber that
//  touches two others end to end gets half the step of one that touches
//  one: a single contact's step let such chains ring from sub-step to
//  sub-step.
double contactStepLimit
(
    const fiberShape& shape,
    const vector3& axis,
    double viscosity,
    double stiffness,
    const std::vector<contactPoint>& contacts,
    bool inertia
);


//- contactStepLimit of one contact at the most mobile point of a fiber
//  (an end, at its surface, in the most mobile direction): the limit for
//  contacts that form during the step
double loneContactStepLimit
(
    const fiberShape& shape,
    double viscosity,
    double stiffness,
    bool inertia
);


//- Add fiber i's contacts with the walls at both of its ends; appends
//  their records
void addWallContacts
(
    fiberMotionSystem& system,
    const bodyState& i,
    const wallPair& walls,
    const contactParameters& parameters,
    std::vector<contactRecord>& records
);


} // End namespace fiberCore

#endif

// ************************************************************************* //
