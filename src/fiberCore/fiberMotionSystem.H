/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::fiberMotionSystem

Description
    The 6x6 linear system for a fiber's velocity v and angular velocity
    omega at the new time, implicit in both:

        m/dt (v - v0)                  = F(v, omega)
        Idot0 omega + I0/dt (omega - omega0) = T(v, omega)

    Idot0 = (I_par - I_perp)(zdot z + z zdot), zdot = omega0 x z0, is the
    rate of the inertia tensor at the old orientation. Forces enter either
    explicitly or as linear laws F = F0 - K_v v - K_w omega, whose
    resistance moves to the left-hand side. heldDrag() gives how much of a
    drag law's change with the fluid velocity the solved fiber passes on:
    the stiffness of its exchange with the fluid. The matrix, equilibrated
    by its diagonal, is factorised (LU with partial pivoting) at the first
    solve and the factors kept for the solves that follow until a law
    changes it; a system whose reciprocal condition number lies within
    64 round-offs of zero is refused as singular (a contact some 1e13
    times stiffer than the fiber's drag), the number estimated where a
    pivot falls below a millionth of the largest.

SourceFiles
    fiberMotionSystem.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_fiberMotionSystem_H
#define fiberCore_fiberMotionSystem_H

#include "fiberShape.H"

#include <vector>

namespace fiberCore
{

//- How the axis at which a law is evaluated moves with the unknown
//  angular velocity omega, to first order:
//      z(omega) = zLaw + lever (omega - omegaRef) x z0
//  (lever 0: the law is explicit in the axis)
struct axisLinearisation
{
    vector3 z0;
    double lever;
    vector3 omegaRef;
};


//- The matrix [a]x with [a]x b = a x b
tensor3 crossMatrix(const vector3& a);


//- A point of the fiber (lever from its centre) whose speed along the
//  normal must be at least leastSpeed: a wall that stops it, and can push
//  but not pull
struct pointStop
{
    vector3 lever;
    vector3 normal;
    double leastSpeed;
};


class fiberMotionSystem
{
    // Private data

        //- Unknowns (v, omega)
        Eigen::Matrix<double, 6, 6> A_;
        Eigen::Matrix<double, 6, 1> b_;

        //- The factors of the equilibrated matrix S = D A D, D the
        //  diagonal scale, once factorised (since the last change of A)
        mutable Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu_;
        mutable Eigen::Matrix<double, 6, 1> scale_;
        mutable bool factorised_;


    // Private member functions

        //- Factorise A unless it is; throws std::runtime_error if singular
        void factorise() const;

        //- Solve A x = rhs for each column of rhs; throws
        //  std::runtime_error if singular
        template<int Columns>
        Eigen::Matrix<double, 6, Columns> solveFor
        (
            const Eigen::Matrix<double, 6, Columns>& rhs
        ) const
        {
            factorise();
            return scale_.asDiagonal()*lu_.solve(scale_.asDiagonal()*rhs);
        }


public:

    // Constructors

        //- An empty system (no inertia, no force)
        fiberMotionSystem();


    // Member functions

        //- Particle inertia over a step dt from the old state
        void addInertia
        (
            const fiberShape& shape,
            const vector3& z0,
            const vector3& v0,
            const vector3& omega0,
            double dt
        );

        //- Explicit force and torque
        void addForce(const vector3& F);
        void addTorque(const vector3& T);

        //- Linear force law F = F0 - Kv v - Kw omega
        void addLinearForce
        (
            const tensor3& Kv,
            const tensor3& Kw,
            const vector3& F0
        );

        //- Linear torque law T = T0 - Kv v - Kw omega
        void addLinearTorque
        (
            const tensor3& Kv,
            const tensor3& Kw,
            const vector3& T0
        );

        //- Solve for (v, omega); throws std::runtime_error if singular
        //  (no inertia and no resistance)
        void solve(vector3& v, vector3& omega) const;

        //- Solve with normal forces f_k >= 0 at the stops where they are
        //  needed to keep each stop's speed (complementarity, by active
        //  sets); returns whether any force acts
        bool solveWithStops
        (
            const std::vector<pointStop>& stops,
            vector3& v,
            vector3& omega
        ) const;

        //- The part of a drag law F = drag (u - v) that the fiber does not
        //  follow: dF/du = drag (I - dv/du) with the fiber's response dv/du
        //  to a uniform change du of the fluid velocity, every law of the
        //  system included. Zero for a free inertia-free fiber (it moves
        //  with the fluid), drag for a held one, and
        //  drag m/dt/(drag + m/dt) for a free sphere with inertia
        tensor3 heldDrag(const tensor3& drag) const;
};


//- Largest eigenvalue of the symmetric part of T
double largestSymmetricEigenvalue(const tensor3& T);


//- Axis z rotated by the angle |omega| dt about omega: exact rotation,
//  returned as a unit vector
vector3 rotateAxis(const vector3& z, const vector3& omega, double dt);


} // End namespace fiberCore

#endif

// ************************************************************************* //
