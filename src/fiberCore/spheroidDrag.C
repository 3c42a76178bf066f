/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "spheroidDrag.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

fiberCore::tensor3 axisymmetric
(
    const fiberCore::vector3& z,
    const double axial,
    const double transverse
)
{
    const fiberCore::tensor3 zz = z*z.transpose();
    return axial*zz + transverse*(fiberCore::tensor3::Identity() - zz);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::spheroidDrag::spheroidDrag(const fiberShape& shape, const double eta)
{
    const double a = shape.a();
    const spheroidResistance& r = shape.resistance();
    const double t = 6*M_PI*eta*a;
    const double R = 8*M_PI*eta*a*a*a;
    translationAxial_ = t*r.XA();
    translationTransverse_ = t*r.YA();
    rotationAxial_ = R*r.XC();
    rotationTransverse_ = R*r.YC();
    strain_ = R*r.YH();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::tensor3 fiberCore::spheroidDrag::translation(const vector3& z) const
{
    return axisymmetric(z, translationAxial_, translationTransverse_);
}


fiberCore::tensor3 fiberCore::spheroidDrag::rotation(const vector3& z) const
{
    return axisymmetric(z, rotationAxial_, rotationTransverse_);
}


fiberCore::vector3 fiberCore::spheroidDrag::strainTorque
(
    const vector3& z,
    const tensor3& E
) const
{
    return strain_*z.cross(E*z);
}


void fiberCore::spheroidDrag::addTo
(
    fiberMotionSystem& system,
    const vector3& z,
    const localFlow& flow
) const
{
    const tensor3 Kt = translation(z);
    const tensor3 Kr = rotation(z);
    system.addLinearForce(Kt, tensor3::Zero(), Kt*flow.u);
    system.addLinearTorque
    (
        tensor3::Zero(),
        Kr,
        Kr*flow.Omega + strainTorque(z, flow.E)
    );
}


fiberCore::vector3 fiberCore::spheroidDrag::force
(
    const vector3& z,
    const localFlow& flow,
    const vector3& v
) const
{
    return translation(z)*(flow.u - v);
}


fiberCore::vector3 fiberCore::spheroidDrag::torque
(
    const vector3& z,
    const localFlow& flow,
    const vector3& omega
) const
{
    return rotation(z)*(flow.Omega - omega) + strainTorque(z, flow.E);
}


// ************************************************************************* //
