/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberContact.H"
#include "segmentDistance.H"
#include "spheroidDrag.H"
#include "spheroidStresslet.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using fiberCore::tensor3;
using fiberCore::vector3;

tensor3 skew(const vector3& r)
{
    tensor3 S;
    S << 0, -r(2), r(1),
         r(2), 0, -r(0),
         -r(1), r(0), 0;
    return S;
}

// Length over which two near-parallel segments face each other: the
// overlap of their projections on the bisector of the axes, plus a mean
// diameter, at most the shorter length
double facingLength
(
    const fiberCore::bodyState& i,
    const fiberCore::bodyState& j
)
{
    const vector3 zj = i.axis.dot(j.axis) < 0 ? vector3(-j.axis) : j.axis;
    const vector3 b = (i.axis + zj).normalized();
    const double ci = i.centre.dot(b), cj = j.centre.dot(b);
    const double hi = 0.5*i.length*std::abs(i.axis.dot(b));
    const double hj = 0.5*j.length*std::abs(j.axis.dot(b));
    const double overlap =
        std::max(0.0, std::min(ci + hi, cj + hj) - std::max(ci - hi, cj - hj));
    return std::min
    (
        overlap + 0.5*(i.diameter + j.diameter),
        std::min(i.length, j.length)
    );
}

// The laws for a contact at gap d along n, lever arm r from i's centre,
// the other body's contact-point velocity vOther, the lubrication
// resistance at that gap and the fiber's share of the virial's separation
fiberCore::contactRecord addContact
(
    fiberCore::fiberMotionSystem& system,
    const fiberCore::bodyState& i,
    const double d,
    const vector3& n,
    const vector3& r,
    const vector3& vOther,
    const double lubrication,
    const vector3& virialArm,
    const fiberCore::contactParameters& p
)
{
    using fiberCore::contactLaws;

    fiberCore::contactRecord record
    {
        false, d, n, vector3::Zero(), 0, 0, r, vOther, 0, virialArm
    };
    if (d > std::max(p.roughness, p.outerGap))
    {
        return record;
    }
    record.active = true;

    const double magFn = contactLaws::normalForce
    (
        d, p.forceScale, p.roughness, 0.25*i.diameter
    );
    record.normalForce = -magFn*n;

    const tensor3 nn = n*n.transpose();
    const tensor3 P = tensor3::Identity() - nn;
    const vector3 slip0 = P*(i.v + i.omega.cross(r) - vOther);

    tensor3 K = tensor3::Zero();
    if (magFn > 0 && p.friction > 0)
    {
        record.frictionResistance = contactLaws::frictionResistance
        (
            p.frictionLaw, p.friction, magFn, slip0.norm(), p.slipFloor,
            p.meanSlip
        )*p.frictionScale;
        K += record.frictionResistance*P;
    }
    if (d < p.outerGap)
    {
        record.lubricationResistance = lubrication;
        K += lubrication*nn;
    }

    // F = F_n - K (v + omega x r - vOther), torque r x F
    const tensor3 R = skew(r);
    const vector3 F0 = record.normalForce + K*vOther;
    system.addLinearForce(K, -K*R, F0);
    system.addLinearTorque(R*K, -R*K*R, r.cross(F0));
    return record;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

fiberCore::vector3 fiberCore::frictionForce
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
)
{
    const vector3& n = record.normal;
    const vector3 slip = v + omega.cross(record.lever) - record.otherVelocity;
    return -record.frictionResistance*(slip - n.dot(slip)*n);
}


double fiberCore::frictionRatio
(
    const std::vector<contactRecord>& records,
    const double mu,
    const vector3& v,
    const vector3& omega
)
{
    double ratio = 0;
    for (const contactRecord& r : records)
    {
        const double limit = mu*r.normalForce.norm();
        if (r.frictionResistance > 0 && limit > 0)
        {
            ratio = std::max(ratio, frictionForce(r, v, omega).norm()/limit);
        }
    }
    return ratio;
}


fiberCore::vector3 fiberCore::contactForce
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
)
{
    const vector3& n = record.normal;
    const vector3 slip = v + omega.cross(record.lever) - record.otherVelocity;
    return record.normalForce + frictionForce(record, v, omega)
        - record.lubricationResistance*n.dot(slip)*n;
}


fiberCore::tensor3 fiberCore::contactStress
(
    const contactRecord& record,
    const vector3& v,
    const vector3& omega
)
{
    const vector3 F = contactForce(record, v, omega);
    return pairVirial(record.virialArm, F)
        + coupleStress(record.lever.cross(F));
}


fiberCore::contactRecord fiberCore::addFiberContact
(
    fiberMotionSystem& system,
    const bodyState& i,
    const bodyState& j,
    const vector3& lastNormal,
    const contactParameters& parameters
)
{
    const closestPoints cp = segmentDistance
    (
        i.centre, i.axis, i.length, j.centre, j.axis, j.length
    );
    const double magG = cp.g.norm();
    const vector3 n =
        magG > 1e-12*i.diameter ? vector3(cp.g/magG) : lastNormal;
    const double d = magG - 0.5*(i.diameter + j.diameter);

    const vector3 r = cp.si*i.axis + 0.5*cp.g;
    const vector3 rj = cp.sj*j.axis - 0.5*cp.g;
    const vector3 vOther = j.v + j.omega.cross(rj);

    const double lubrication = d < parameters.outerGap
      ? contactLaws::lubricationResistance
        (
            parameters.lubricationLaw,
            parameters.viscosity,
            std::max(d, parameters.roughness),
            0.5*i.diameter,
            0.5*j.diameter,
            i.axis.cross(j.axis).norm(),
            facingLength(i, j)
        )
      : 0;

    return addContact
    (
        system, i, d, n, r, vOther, lubrication, 0.5*(i.centre - j.centre),
        parameters
    );
}


double fiberCore::contactStepLimit
(
    const fiberShape& shape,
    const vector3& axis,
    const double viscosity,
    const double stiffness,
    const std::vector<contactPoint>& contacts,
    const bool inertia
)
{
    if (stiffness <= 0 || contacts.empty())
    {
        return HUGE_VAL;
    }
    const spheroidDrag drag(shape, viscosity);
    const tensor3 dragT(drag.translation(axis).inverse());
    const tensor3 dragR(drag.rotation(axis).inverse());
    const tensor3 massT(tensor3::Identity()/shape.mass());
    const tensor3 massR(shape.inertia(axis).inverse());

    // Gershgorin: the largest absolute row sum over the contacts
    auto bound = [&](const tensor3& T, const tensor3& R)
    {
        double largest = 0;
        for (const contactPoint& c : contacts)
        {
            const tensor3 arm(crossMatrix(c.lever).transpose()*R);
            double row = 0;
            for (const contactPoint& d : contacts)
            {
                row += std::abs
                (
                    c.normal.dot((T + arm*crossMatrix(d.lever))*d.normal)
                );
            }
            largest = std::max(largest, row);
        }
        return 2*stiffness*largest;
    };
    const double viscous = 1.5/bound(dragT, dragR);
    return inertia
      ? std::max(viscous, 1.5/std::sqrt(bound(massT, massR)))
      : viscous;
}


double fiberCore::loneContactStepLimit
(
    const fiberShape& shape,
    const double viscosity,
    const double stiffness,
    const bool inertia
)
{
    // The end of a fiber along z, at its surface; the most mobile
    // direction there is the largest eigenvector of Q(r, r)
    const vector3 z(0, 0, 1);
    const vector3 r(0.5*shape.diameter(), 0, 0.5*shape.length());
    const spheroidDrag drag(shape, viscosity);
    const tensor3 arm(crossMatrix(r));
    const tensor3 Q
    (
        drag.translation(z).inverse()
      + arm.transpose()*drag.rotation(z).inverse()*arm
    );
    const Eigen::SelfAdjointEigenSolver<tensor3> eigen(Q);
    const vector3 n(eigen.eigenvectors().col(2));
    return contactStepLimit(shape, z, viscosity, stiffness, {{r, n}}, inertia);
}


void fiberCore::addWallContacts
(
    fiberMotionSystem& system,
    const bodyState& i,
    const wallPair& walls,
    const contactParameters& parameters,
    std::vector<contactRecord>& records
)
{
    const double a = 0.5*i.diameter;
    // The end's cap faces a wall over about its radius; a fiber lying
    // along the wall faces it over half its length at each end
    const double facing = std::max
    (
        a, 0.5*i.length*std::sqrt(std::max(0.0, 1 - i.axis(2)*i.axis(2)))
    );

    for (const double s : {-0.5*i.length, 0.5*i.length})
    {
        const vector3 end = i.centre + s*i.axis;
        for (const int side : {-1, 1})
        {
            const double wall = side < 0 ? walls.zMin : walls.zMax;
            const double d = side*(wall - end(2)) - a;
            const vector3 lever(s*i.axis + vector3(0, 0, side*a));
            const double lubrication = d < parameters.outerGap
              ? contactLaws::wallLubricationResistance
                (
                    parameters.lubricationLaw,
                    parameters.viscosity,
                    std::max(d, parameters.roughness),
                    a,
                    facing
                )
              : 0;
            records.push_back
            (
                addContact
                (
                    system, i, d, vector3(0, 0, side), lever,
                    side < 0 ? walls.uMin : walls.uMax, lubrication, -lever,
                    parameters
                )
            );
            records.back().wall = side;
        }
    }
}


// ************************************************************************* //
