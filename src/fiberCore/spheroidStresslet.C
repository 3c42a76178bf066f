/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "spheroidStresslet.H"

#include "fiberMotionSystem.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::spheroidStresslet::spheroidStresslet
(
    const double a,
    const spheroidResistance& r,
    const double eta
)
{
    const double a3 = a*a*a;
    const double M = (20.0/3.0)*M_PI*eta*a3;
    axial_ = M*r.XM();
    shear_ = M*r.YM();
    transverse_ = M*r.ZM();
    rotation_ = 4*M_PI*eta*a3*r.YH();
}


fiberCore::spheroidStresslet::spheroidStresslet
(
    const fiberShape& shape,
    const double eta
)
:
    spheroidStresslet(shape.a(), shape.resistance(), eta)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::tensor3 fiberCore::spheroidStresslet::strainPart
(
    const vector3& p,
    const tensor3& E
) const
{
    const tensor3 I = tensor3::Identity();
    const tensor3 symE = 0.5*(E + E.transpose());
    const tensor3 D = symE - (symE.trace()/3)*I;

    const vector3 q = D*p;
    const double s = p.dot(q);
    const tensor3 pp = p*p.transpose();
    const tensor3 pq = p*q.transpose() + q*p.transpose();

    const tensor3 d0 = 1.5*s*(pp - I/3);
    const tensor3 d1 = pq - 2*s*pp;
    const tensor3 d2 = D + 0.5*s*(I + pp) - pq;

    return axial_*d0 + shear_*d1 + transverse_*d2;
}


fiberCore::tensor3 fiberCore::spheroidStresslet::rotationPart
(
    const vector3& p,
    const vector3& Delta
) const
{
    const vector3 w = Delta.cross(p);
    return rotation_*(w*p.transpose() + p*w.transpose());
}


fiberCore::tensor3 fiberCore::spheroidStresslet::stresslet
(
    const vector3& p,
    const tensor3& E,
    const vector3& Delta
) const
{
    return strainPart(p, E) + rotationPart(p, Delta);
}


// ************************************************************************* //
