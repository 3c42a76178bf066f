/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::vorticityPotentialFlow

Description
    Incompressible Navier-Stokes flow in the shear box in the vorticity-
    vector-potential formulation, after E & Liu (J. Comput. Phys. 138,
    1997), on the non-staggered boxGrid:

        dw/dt + curl(w x u) = nu Lap(w) + curl(f),  -Lap(psi) = w,
        u = curl(psi),

    with f the body force per unit mass, given on the cells. Second-order
    central differences (gridOperators), direct FFT Poisson solves
    (poissonSolver), and one of two time schemes:
      - RK4: classical four-stage Runge-Kutta, explicit (the step within a
        diffusion number of 0.696 and a Courant number);
      - SBDF2: semi-implicit second-order backward differences, diffusion
        and the wall vorticity implicit (implicitVorticityStep),
        convection and forcing extrapolated from the last two steps
        (the step within a Courant number only); its first step, and the
        first after a change of step, is first order (backward Euler with
        explicit convection).

    Walls at z = 0 and z = L_z move in their plane with uniform velocities.
    On them n x psi is uniform and d(psi_z)/dz = 0; the tangential
    vorticity comes from no-slip by Thom's formula (the ghost node that
    makes the central difference of psi match the wall velocity), which
    E & Liu show gives second-order velocities; the normal vorticity of a
    uniformly moving wall is zero.

    The box has no mean pressure gradient, so the fluxes per unit width,
    Q_x = int u dz and Q_y = int v dz (mean over x, y), are unknowns set by
    the box's momentum balance,

        dQ_x/dt =   nu (w_y(top) - w_y(bottom)) + int f_x dz,
        dQ_y/dt = - nu (w_x(top) - w_x(bottom)) + int f_y dz

    (layer means; the convective flux of momentum through the walls is
    zero), and enter as the wall values psi_y(top) = -Q_x and
    psi_x(top) = Q_y, with psi_x = psi_y = 0 on the bottom. The mean of
    psi_z does not enter the velocity; its gauge is zero mean on every
    node layer.

SourceFiles
    vorticityPotentialFlow.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_vorticityPotentialFlow_H
#define vorticityPotential_vorticityPotentialFlow_H

#include "gridOperators.H"
#include "implicitVorticityStep.H"

namespace vorticityPotential
{

//- What is integrated in time: vorticity on the nodes (the wall layers
//  follow from the others) and the two fluxes
struct flowState
{
    vectorGrid vorticity;
    Eigen::Vector2d flux;
};


//- What the two-step scheme keeps of the last step: the state, its
//  explicit terms, the force's column integral and the step (0: none)
struct stepHistory
{
    flowState state;
    vectorGrid explicitTerms;
    Eigen::Vector2d forceColumn;
    double step;
};


//- The time schemes
enum class timeScheme { RK4, SBDF2 };


class vorticityPotentialFlow
{
    // Private data

        const boxGrid& grid_;
        const gridOperators operators_;
        const poissonSolver poisson_;

        //- Kinematic viscosity
        const double nu_;

        //- In-plane velocities of the bottom and top walls
        const std::array<Eigen::Vector2d, 2> wallVelocity_;

        //- Curl of the body force on the nodes, and its column integral
        vectorGrid forceCurl_;
        Eigen::Vector2d forceColumn_;

        const timeScheme scheme_;
        implicitVorticityStep implicitStep_;

        flowState state_;
        stepHistory history_;

        //- Derived from the state: potential, velocity, and the rate of
        //  change but for the body force (which may change without the
        //  state)
        vectorGrid potential_;
        vectorGrid velocity_;
        flowState rate_;


    // Private member functions

        //- The vector potential of a state's vorticity and fluxes
        vectorGrid solvePotential
        (
            const vectorGrid& vorticity,
            const Eigen::Vector2d& flux
        ) const;

        //- Thom's wall vorticity from the potential
        void setWallVorticity
        (
            const vectorGrid& potential,
            vectorGrid& vorticity
        ) const;

        //- Velocity on the nodes: curl of the potential, walls' own values
        vectorGrid velocityOf(const vectorGrid& potential) const;

        //- Convection, -curl(w x u), interior nodes
        vectorGrid convection
        (
            const vectorGrid& vorticity,
            const vectorGrid& velocity
        ) const;

        //- A rate with the body force's terms added
        flowState withForce(flowState r) const;

        //- Time derivative of a state but for the body force, setting the
        //  state's wall vorticity; also returns its potential and velocity
        flowState rate
        (
            flowState& s,
            vectorGrid& potential,
            vectorGrid& velocity
        ) const;

        //- The derived fields of the current state
        void update();

        //- One step of each scheme
        void advanceRK4(const double dt);
        void advanceSBDF2(const double dt);


public:

    // Constructors

        //- Fluid at rest between walls moving with the given in-plane
        //  velocities (x, y components)
        vorticityPotentialFlow
        (
            const boxGrid& grid,
            const double nu,
            const Eigen::Vector2d& bottomVelocity,
            const Eigen::Vector2d& topVelocity,
            const timeScheme scheme = timeScheme::RK4
        );

        //- Not copyable: the implicit step refers to the Poisson solver
        vorticityPotentialFlow(const vorticityPotentialFlow&) = delete;
        void operator=(const vorticityPotentialFlow&) = delete;


    // Member functions

        // Set-up

            //- Body force per unit mass on the cells (kinematic)
            void setBodyForce(const vectorGrid& cellForce);

            //- Start from a cell-centred velocity: vorticity the curl of
            //  its node averages (extrapolated to the walls), fluxes its
            //  column integrals
            void setVelocity(const vectorGrid& cellVelocity);

            //- Start from a saved state and the potential saved with it
            //  (restart): SBDF2 continues from that potential exactly, RK4
            //  solves for it again as after each of its steps; for SBDF2
            //  then also the saved last step
            void setState
            (
                const flowState& state,
                const vectorGrid& potential
            );
            void setHistory(const stepHistory& history);


        // Evolution

            //- Advance by one step of dt
            void advance(const double dt);

            //- The largest step within a Courant number dt sum(|u_i|/h_i)
            //  and, for RK4, a diffusion number nu dt sum(1/h^2)
            double stableTimeStep
            (
                const double maxDiffusionNumber,
                const double maxCourant
            ) const;

            //- The diffusion number and Courant number of a step dt
            double diffusionNumber(const double dt) const;
            double courantNumber(const double dt) const;


        // Access

            const boxGrid& grid() const { return grid_; }
            const gridOperators& operators() const { return operators_; }
            timeScheme scheme() const { return scheme_; }
            const stepHistory& history() const { return history_; }
            const vectorGrid& vorticity() const { return state_.vorticity; }
            const Eigen::Vector2d& flux() const { return state_.flux; }
            const vectorGrid& potential() const { return potential_; }

            //- Velocity on the nodes
            const vectorGrid& velocity() const { return velocity_; }

            //- Mean shear rate (du/dz, dv/dz) on the bottom (0) or top (1)
            //  wall
            Eigen::Vector2d wallShearRate(const int wall) const;
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
