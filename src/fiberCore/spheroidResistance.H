/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::spheroidResistance

Description
    Resistance functions of a prolate spheroid of eccentricity e (Kim &
    Karrila): X_A, Y_A (translation), X_C, Y_C (rotation) and Y_H (strain
    torque and the stresslet's rotation coupling), X_M, Y_M, Z_M (the
    stresslet's strain part), normalised so that X_A, Y_A, X_C, Y_C, X_M,
    Y_M, Z_M -> 1 and Y_H -> 0 for a sphere:

        F = 6 pi eta a [X_A zz + Y_A (I - zz)].(u - v)
        T = 8 pi eta a^3 [X_C zz + Y_C (I - zz)].(Omega - omega)
          + 8 pi eta a^3 Y_H z x (E.z)
        S = (20/3) pi eta a^3 [X_M d0 + Y_M d1 + Z_M d2] : E
          + 4 pi eta a^3 Y_H [(Delta x z) z + z (Delta x z)]

    (see spheroidStresslet). The closed forms lose all digits as e -> 0
    (their brackets vanish like e^3 or e^5); below seriesBelow the functions
    are summed as power series.

SourceFiles
    spheroidResistance.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_spheroidResistance_H
#define fiberCore_spheroidResistance_H

namespace fiberCore
{

class spheroidResistance
{
    // Private data

        //- Eccentricity sqrt(1 - b^2/a^2)
        double e_;

        double XA_, YA_, XC_, YC_, YH_, XM_, YM_, ZM_;


public:

    //- Eccentricity below which the series are used
    static constexpr double seriesBelow = 0.3;


    // Constructors

        //- From the eccentricity, 0 <= e < 1
        explicit spheroidResistance(double e);

        //- From the aspect ratio a/b >= 1
        static spheroidResistance fromAspectRatio(double re);


    // Member functions

        double eccentricity() const { return e_; }

        //- Translation along and across the axis
        double XA() const { return XA_; }
        double YA() const { return YA_; }

        //- Rotation about and across the axis
        double XC() const { return XC_; }
        double YC() const { return YC_; }

        //- Strain torque
        double YH() const { return YH_; }

        //- Stresslet of the strain: axisymmetric, axial-transverse shear
        //  and transverse parts
        double XM() const { return XM_; }
        double YM() const { return YM_; }
        double ZM() const { return ZM_; }

        //- Jeffery's shape factor Y_H/Y_C = (re^2 - 1)/(re^2 + 1)
        double shapeFactor() const { return YH_/YC_; }
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
