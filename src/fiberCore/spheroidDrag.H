/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::spheroidDrag

Description
    Hydrodynamic force and torque on a fiber's equivalent prolate spheroid
    (semi-axis a, axis z) in a locally linear flow of viscosity eta, with
    velocity u, rotation Omega = curl(u)/2 and strain rate E = sym(grad u)
    at the centre:

        F = 6 pi eta a [X_A zz + Y_A (I - zz)].(u - v)
        T = 8 pi eta a^3 [X_C zz + Y_C (I - zz)].(Omega - omega)
          + 8 pi eta a^3 Y_H z x (E.z)

    Both are linear in the fiber's (v, omega), so addTo() puts them into the
    implicit fiberMotionSystem.

SourceFiles
    spheroidDrag.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_spheroidDrag_H
#define fiberCore_spheroidDrag_H

#include "fiberMotionSystem.H"

namespace fiberCore
{

//- Fluid velocity, rotation and strain rate at a fiber centre
struct localFlow
{
    vector3 u;
    vector3 Omega;
    tensor3 E;
};


class spheroidDrag
{
    // Private data

        //- 6 pi eta a X_A, 6 pi eta a Y_A
        double translationAxial_, translationTransverse_;

        //- 8 pi eta a^3 X_C, 8 pi eta a^3 Y_C, 8 pi eta a^3 Y_H
        double rotationAxial_, rotationTransverse_, strain_;


public:

    // Constructors

        spheroidDrag(const fiberShape& shape, double eta);


    // Member functions

        //- Translational resistance tensor for axis z
        tensor3 translation(const vector3& z) const;

        //- Rotational resistance tensor for axis z
        tensor3 rotation(const vector3& z) const;

        //- Torque of the strain rate
        vector3 strainTorque(const vector3& z, const tensor3& E) const;

        //- Add force and torque, implicit in (v, omega)
        void addTo
        (
            fiberMotionSystem& system,
            const vector3& z,
            const localFlow& flow
        ) const;

        //- Force for velocity v
        vector3 force
        (
            const vector3& z,
            const localFlow& flow,
            const vector3& v
        ) const;

        //- Torque for angular velocity omega
        vector3 torque
        (
            const vector3& z,
            const localFlow& flow,
            const vector3& omega
        ) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
