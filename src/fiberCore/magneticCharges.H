/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::magneticCharges

Description
    "Magnetic Coulomb" model of magnetised fibers in a uniform field H0 e_H:
    charges +-q, q = M S (z.e_H), S = pi D^2/4, at the ends c +- (l/2) z.
    Two charges a, b (never the two poles of one fiber) act with

        F_a = (mu0/4 pi) q_a q_b r/|r|^3,   r = r_a - r_b,

    for |r| >= D; each charge is spread over a ball of the fiber's radius,
    so that poles that meet (as they do without contacts) pull with a
    finite force, zero where they coincide;
    a fiber's force is the sum over its charge pairs and its torque follows
    from the lever arms +-(l/2) z. The uniform field also turns each fiber
    towards e_H: T = mu0 q l z x H0 e_H.

    Ferromagnetic walls (mu -> infinity) at z = zMin and zMax: the image of
    a charge q at height z is -q at its mirror point; between two walls the
    images repeat, -q at 2 zMin - z + 2nH and +q at z + 2nH (H the gap);
    'reflections' k keeps the images made by up to 2k + 1 reflections
    (k = 0: the two first images).

    Magnetisation laws for the fiber's M at field H0: constant; linear,
    M = chi H0/(1 + N chi) with N the demagnetisation factor of the
    equivalent prolate spheroid of aspect ratio l/D along its axis;
    saturating, the linear law capped at M_s.

SourceFiles
    magneticCharges.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_magneticCharges_H
#define fiberCore_magneticCharges_H

#include "fiberMotionSystem.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include <array>
#include <vector>

namespace fiberCore
{

struct magneticPole
{
    Eigen::Vector3d position;
    double charge;
};


struct magneticCharges
{
    //- Vacuum permeability [H/m]
    static constexpr double mu0 = 4e-7*3.14159265358979323846;

    //- Demagnetisation factor along the axis of a prolate spheroid of
    //  aspect ratio r >= 1 (1/3 for a sphere, -> 0 for long rods)
    static double demagnetisationFactor(double r);

    //- Magnetisation: linear in H0 with susceptibility chi, the rod's
    //  demagnetisation, capped at Ms (Ms <= 0: no cap)
    static double linearMagnetisation
    (
        double chi,
        double H0,
        double aspectRatio,
        double Ms
    );

    //- The two poles of a fiber (centre c, unit axis z, length l, diameter
    //  D, magnetisation M) in the field direction eH
    static std::array<magneticPole, 2> poles
    (
        const Eigen::Vector3d& c,
        const Eigen::Vector3d& z,
        double l,
        double D,
        double M,
        const Eigen::Vector3d& eH
    );

    //- Force on charge a from charge b, each spread uniformly over a ball
    //  of the given radius (the fiber's: poles of fibers that touch end to
    //  end are a diameter apart): Coulomb's law for balls apart, |r| >= 2R;
    //  for overlapping balls the force of their interaction energy, finite,
    //  continuous with its slope at 2R and zero at r = 0
    //  (inline: summed over every pole pair)
    static inline Eigen::Vector3d coulomb
    (
        const magneticPole& a,
        const magneticPole& b,
        double radius
    );

    //- coulomb(a, b, radius), raising stiffness to pairStiffness(a, b,
    //  radius) where that is larger: one distance for both, as the pole
    //  sums need them
    static inline Eigen::Vector3d coulomb
    (
        const magneticPole& a,
        const magneticPole& b,
        double radius,
        double& stiffness
    );

    //- Bound on the Jacobian of coulomb(a, b, radius) in r:
    //  (mu0/4 pi)|q_a q_b| times 2/|r|^3, capped at 1/R^3 (the largest
    //  slope of overlapping balls, at r = 0): continuous, and above the
    //  overlapping balls' slopes
    static inline double pairStiffness
    (
        const magneticPole& a,
        const magneticPole& b,
        double radius
    );

    //- The wall images of a pole between z = zMin and zMax, up to 2k + 1
    //  reflections for k = reflections
    static void addWallImages
    (
        const magneticPole& p,
        double zMin,
        double zMax,
        int reflections,
        std::vector<magneticPole>& images
    );

    //- Scale c = mu0 M S l H0 of the field torque T = c (z.e_H)(z x e_H)
    static double fieldTorqueScale(double l, double D, double M, double H0);

    //- Torque of the uniform field on a fiber: mu0 q l z x H0 e_H
    static Eigen::Vector3d fieldTorque
    (
        const Eigen::Vector3d& z,
        double l,
        double D,
        double M,
        double H0,
        const Eigen::Vector3d& eH
    );

    //- Its gradient in the axis, dT/dz (z unconstrained)
    static Eigen::Matrix3d fieldTorqueGradient
    (
        const Eigen::Vector3d& z,
        double l,
        double D,
        double M,
        double H0,
        const Eigen::Vector3d& eH
    );

    //- Add the field torque at the axis z(omega) of the linearisation
    //  (fiberMotionSystem.H), linear in omega: the stiff field turns the
    //  fiber implicitly
    static void addFieldTorque
    (
        fiberMotionSystem& system,
        const Eigen::Vector3d& zLaw,
        const axisLinearisation& axis,
        double l,
        double D,
        double M,
        double H0,
        const Eigen::Vector3d& eH
    );
};


} // End namespace fiberCore


// * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * * //

inline Eigen::Vector3d fiberCore::magneticCharges::coulomb
(
    const magneticPole& a,
    const magneticPole& b,
    const double radius,
    double& stiffness
)
{
    const Eigen::Vector3d r = a.position - b.position;
    const double d = r.norm();
    const double c = mu0/(4*M_PI)*a.charge*b.charge;
    const double R3 = radius*radius*radius;
    if (d >= 2*radius)
    {
        const double cd3 = c/(d*d*d);
        stiffness = std::max(stiffness, 2*std::abs(cd3));
        return cd3*r;
    }
    // Overlapping balls: the force of the interaction energy
    // c/R [6/5 - x^2/2 + 3x^3/16 - x^5/160], x = d/R, over r. Its slopes
    // stay below Coulomb's bound 2|c|/|r|^3 carried on inwards and capped
    // at their largest, |c|/R^3 at r = 0: continuous at 2R, and as wide a
    // margin as the bound for balls apart where several poles overlap
    const double x = d/radius, x3 = x*x*x;
    stiffness = std::max(stiffness, std::abs(c)/R3*(x3 > 2 ? 2/x3 : 1));
    return c/R3*(1 - 9*x/16 + x3/32)*r;
}


inline Eigen::Vector3d fiberCore::magneticCharges::coulomb
(
    const magneticPole& a,
    const magneticPole& b,
    const double radius
)
{
    double stiffness = 0;
    return coulomb(a, b, radius, stiffness);
}


inline double fiberCore::magneticCharges::pairStiffness
(
    const magneticPole& a,
    const magneticPole& b,
    const double radius
)
{
    double stiffness = 0;
    coulomb(a, b, radius, stiffness);
    return stiffness;
}

#endif

// ************************************************************************* //
