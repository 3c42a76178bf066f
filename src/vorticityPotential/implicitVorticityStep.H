/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::implicitVorticityStep

Description
    The implicit part of a semi-implicit step of the vorticity-vector-
    potential flow: the vorticity w at the new time from

        (sigma - Lap) w = r   inside,   -Lap(psi) = w,

    with the wall vorticity by Thom's formula from the new potential
    itself, so that no-slip holds at the new time and diffusion puts no
    limit on the step. sigma = gamma0/(nu dt) and r (explicit terms over
    nu) come from the time scheme.

    Thom's formula couples each wall value to the potential next to the
    wall, which depends on both walls' values. In Fourier modes (x, y) the
    problem splits: per mode the responses of the potential next to the
    walls to a unit wall vorticity (the influence matrix, two numbers by
    symmetry, kept for the last sigma) give a 2x2 system for the two wall
    values; then one Helmholtz and one Poisson solve per mode. psi_z and
    w_z (zero on the walls) come first, as w_x and w_y's wall values need
    d(psi_z)/dx and d(psi_z)/dy there.

    The mean mode carries the fluxes: the potential's top wall value is
    psi(top) = p0 + p1 (w(top) - w(bottom)) (the time scheme's discrete
    momentum balance), which joins the 2x2 system.

SourceFiles
    implicitVorticityStep.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_implicitVorticityStep_H
#define vorticityPotential_implicitVorticityStep_H

#include "poissonSolver.H"

namespace vorticityPotential
{

class implicitVorticityStep
{
    // Private data

        const boxGrid& grid_;
        const poissonSolver& poisson_;

        //- In-plane velocities of the bottom and top walls
        const std::array<Eigen::Vector2d, 2> wallVelocity_;

        //- sigma of the influence coefficients below (0: none yet)
        double shift_;

        //- Potential next to a wall, per unit vorticity on the same wall
        //  and on the other wall, per mode
        Eigen::ArrayXd sameWall_;
        Eigen::ArrayXd otherWall_;


    // Private member functions

        //- The influence coefficients for sigma
        void influence(const double shift);


public:

    // Constructors

        implicitVorticityStep
        (
            const boxGrid& grid,
            const poissonSolver& poisson,
            const std::array<Eigen::Vector2d, 2>& wallVelocity
        );


    // Member functions

        //- Vorticity and potential (every node) of the new time, for the
        //  right-hand side r (interior nodes), sigma, and the top wall
        //  values of psi_x and psi_y: p0[d] + p1 (w_d(top) - w_d(bottom))
        void solve
        (
            const vectorGrid& r,
            const double shift,
            const Eigen::Vector2d& p0,
            const double p1,
            vectorGrid& vorticity,
            vectorGrid& potential
        );
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
