/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberStress

Description
    The suspension's stress, each time step, to
    postProcessing/<cloud>/<startTime>/stress.dat: the particle stress per
    unit box volume (Batchelor) by contribution, the shear stress each wall
    measures, the orientation tensor <pp> and the mean magnetisation.

    Convention: Sigma_ij is the force component i on a plane of normal j
    (traction t_i = Sigma_ij n_j); with flow x and gradient z the walls
    measure Sigma_xz. The particle stress, summed over the fibers:

        stresslet    S (hydrodynamic, at the fiber's angular velocity)
        fieldCouple  1/2 eps.T of the applied field's torque
        contacts     -F r^T over the centres' separations (the contact
                     point on a wall) and 1/2 eps.(r x F) about the centre
        magnetic     the same for the pole-pole forces, periodic and wall
                     images included
        inertia      -m v' v'^T, v' the velocity off the walls' shear flow
                     (with particle inertia)

    The bulk shear stress is eta gammaDot + total_xz; a dilute suspension's
    viscosity is eta (1 + total_xz/(eta gammaDot)). A wall's Sigma_xz is
    what a rheometer's wall measures: eta du_x/dz averaged over it, plus
    the force the fibers exert on it per area, by contact and on its
    magnetic images (the top wall pulled by F_x/A where it pulls the
    fibers by F_x, the bottom wall by -F_x/A; an image below the box is
    the bottom wall's, above it the top's). A restarted run writes a new
    file under its start time.

SourceFiles
    fiberStress.C

\*---------------------------------------------------------------------------*/

#ifndef fiberStress_H
#define fiberStress_H

#include "OFstream.H"
#include "volFields.H"
#include "tensorField.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                          Class fiberStress Declaration
\*---------------------------------------------------------------------------*/

class fiberStress
{
public:

    //- The parts of the particle stress
    enum class contribution
    {
        stresslet,
        fieldCouple,
        contacts,
        magnetic,
        inertia
    };

    static const Enum<contribution> contributionNames;


private:

    // Private Data

        const fiberCloud& cloud_;

        //- This step's sums over the local fibers, by contribution
        tensorField parts_;

        //- The walls' forces on the fibers (bottom, top)
        FixedList<vector, 2> wallForces_;

        //- Sums of the fibers' pair contact forces and of their
        //  magnitudes: the first vanishes where action equals reaction
        vector pairForce_;
        scalar pairForceMagnitude_;

        //- Sums of pp and of the magnetic moments, and the weight of the
        //  fibers summed
        symmTensor orientation_;
        vector moment_;
        scalar fibers_;

        //- Output file (master only)
        autoPtr<OFstream> file_;


    // Private Member Functions

        //- The suspension's Sigma_xz, Sigma_yz on the bottom and the top
        //  wall: the fluid's eta dU/dz and the fibers' pull on the wall
        scalarField wallShear(const volVectorField& U) const;


public:

    // Constructors

        explicit fiberStress(const fiberCloud& cloud);


    // Member Functions

        //- Start a step
        void clear();

        //- Add a fiber's part of the stress, with the sub-step's weight
        void add(const contribution part, const tensor& S, const scalar w)
        {
            parts_[label(part)] += w*S;
        }

        //- Add the bottom and the top wall's forces on a fiber (contacts,
        //  magnetic images), with the sub-step's weight
        void addWallForces(const FixedList<vector, 2>& F, const scalar w)
        {
            wallForces_[0] += w*F[0];
            wallForces_[1] += w*F[1];
        }

        //- Add the other fibers' contact forces on a fiber, with the
        //  sub-step's weight
        void addPairForce(const vector& F, const scalar w)
        {
            pairForce_ += w*F;
            pairForceMagnitude_ += w*mag(F);
        }

        //- Add a fiber's axis and magnetic moment, with the sub-step's
        //  weight
        void addFiber(const vector& axis, const vector& moment, const scalar w)
        {
            orientation_ += w*sqr(axis);
            moment_ += w*moment;
            fibers_ += w;
        }

        //- Write the step's row, with the walls' traction from U
        void write(const volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
