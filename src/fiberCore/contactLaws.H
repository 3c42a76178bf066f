/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::contactLaws

Description
    Force laws between two rough spherocylinders (or a spherocylinder and a
    wall) at surface gap d, for fiber i whose contact normal n points from i
    to the other body:

    Normal (continuous; roughness delta, d0 = D_i/4, force scale F_c, the
    paper's or the load of a resting fiber where that is larger, so that a
    fiber pressed by its weight or the field torque stays within the
    roughness):
        F_n = -F_c exp(-(d + delta)/d0) n     d <= -delta
        F_n = -F_c (1/2 - d/(2 delta)) n      -delta < d <= delta
        F_n = 0                               d > delta

    Friction, on the tangential slip P dv (P = I - nn) of i's contact point
    relative to the other's, linear in the current velocities:
        coulomb: -mu |F_n| P dv/max(|slip_0|, slipFloor), with slip_0 the
                 previous step's slip; the solver caps it at mu |F_n|
        paper:   -mu |F_n| P dv/w*, w* the mean fiber-fluid slip (floored
                 by the reference velocity, as in F_c); exceeds mu |F_n|
                 when the slip exceeds w*

    Lubrication along n, F_l = k ddot n (ddot > 0 separating), at gap
    h = max(d, delta), only below the outer gap: the smaller of the
    crossed-cylinder force (axes at angle alpha) and the near-parallel one
    over the overlap length Delta,
        reynolds: k_x = 12 pi eta (a1 a2)^(3/2)/((a1 + a2) h sin(alpha))
                  k_p = Delta eta (A0 + A1 h/R)(h/R)^(-3/2), R = 4 a1 a2/
                        (a1 + a2); both reproduce the Reynolds-equation
                  asymptotes 6 pi eta a^2/h (crossed at right angles) and
                  (3 pi/2) eta (a/h)^(3/2) per length (parallel)
        paper:    k_x = 12 pi eta R^2/(h sin(alpha)), R = 2/(1/a1 + 1/a2),
                  k_p as above with that R (2x and 1/(2 sqrt 2) the
                  asymptotes)
    A0 = 3 pi sqrt(2)/8, A1 = 207 pi sqrt(2)/160.

SourceFiles
    contactLaws.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_contactLaws_H
#define fiberCore_contactLaws_H

namespace fiberCore
{

struct contactLaws
{
    enum class friction { coulomb, paper };
    enum class lubrication { reynolds, paper, none };

    //- Magnitude of the normal force (>= 0) at gap d
    static double normalForce
    (
        double d,
        double Fc,
        double roughness,
        double d0
    );

    //- Force scale F_c from the fiber means: viscous, inertial, magnetic
    //  (M the magnetisation; mu0 in SI), or the load that presses a
    //  resting fiber onto a wall or another (its buoyant weight and the
    //  field torque over the half length) where that is larger
    static double forceScale
    (
        double eta,
        double rho,
        double meanLength,
        double meanDiameter,
        double relativeSpeed,
        double perpendicularSpeed,
        double magnetisation,
        double load
    );

    //- Friction resistance k, F_f = -k P dv: coulomb from the previous
    //  slip (floored), paper from the mean slip w*
    static double frictionResistance
    (
        friction law,
        double mu,
        double normalForce,
        double previousSlip,
        double slipFloor,
        double meanSlip
    );

    //- Lubrication resistance k, F_l = k ddot n, at gap h (floored at the
    //  roughness by the caller) for radii a1, a2, sin of the angle between
    //  the axes and the near-parallel overlap length
    static double lubricationResistance
    (
        lubrication law,
        double eta,
        double h,
        double a1,
        double a2,
        double sinAlpha,
        double overlap
    );

    //- Lubrication resistance of a fiber against a wall: the smaller of
    //  the end cap's (a sphere of radius a on a plane, 6 pi eta a^2/h) and
    //  the near-parallel body's over the facing length (R = 4a; the paper's
    //  R_eq = 2a)
    static double wallLubricationResistance
    (
        lubrication law,
        double eta,
        double h,
        double a,
        double facing
    );
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
