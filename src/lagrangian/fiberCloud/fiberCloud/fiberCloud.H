/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberCloud

Description
    The cloud of rigid fibers in the shear box. Each time step, evolve()
    orders the fibers by position, takes the fluid's velocity profile
    across the gap (its plane averages, the contact search's reference
    flow), and:

    1. samples the fluid at every fiber centre (velocity and its gradient,
       with the selected sampling);
    2. solves every fiber's 6x6 implicit motion system (fiberCore) with the
       selected hydrodynamics and body force, and particle inertia;
    3. rotates the axis exactly by omega*dt (Euler: laws at the old axis;
       midpoint: solved again with the laws half a step on);
    4. keeps both fiber ends off the walls (a geometric constraint);
    5. gives the hydrodynamic force and torque back to the fluid through
       the selected coupling, with the drag the fiber does not follow
       (held by a wall, a contact or its inertia) for the fluid to take
       implicitly (SU());
    6. tracks the centres through the mesh (cyclic and processor faces are
       OpenFOAM's own).

    Settings: constant/fiberCloudProperties (see the tutorials); the fluid's
    nu and rho: constant/transportProperties. The cloud's fields are written
    with every write time (lagrangian/<name>/) and as rods for ParaView
    (VTK/<name>/); the fiber count and the mean slips behind the contact
    force scale, which a restart reads back, in uniform/<name>State.

    Fibers are placed (initialFibers) only where the case starts: at a time
    no run wrote, without fibers given there. A time a run wrote (serial,
    or decomposed or reconstructed by decomposePar and reconstructPar,
    which carry the fields) is read, and a read that does not restore every
    fiber and field it wrote stops, naming what is missing.

SourceFiles
    fiberCloud.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCloud_H
#define fiberCloud_H

#include "Cloud.H"
#include "fiberParticle.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "Enum.H"
#include "shearBox.H"
#include "processorHalo.H"
#include "hydrodynamicModel.H"
#include "bodyForceModel.H"
#include "couplingModel.H"
#include "fiberInjectionModel.H"
#include "samplingModel.H"
#include "contactModel.H"
#include "magneticModel.H"
#include "fiberHistory.H"
#include "fiberStress.H"
#include "cloudTimes.H"
#include "fiberStep.H"
#include "gapProfile.H"
#include "fiberRecord.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class fiberCloud Declaration
\*---------------------------------------------------------------------------*/

class fiberCloud
:
    public Cloud<fiberParticle>
{
public:

    //- Where the laws are evaluated for the axis update
    static const Enum<fiberCore::orientationScheme> orientationSchemeNames;

    //- Which fibers take the sub-steps: all, or those whose own limits
    //  (their contacts', their pole pairs', the field torque's) ask for
    //  them, the rest taking the fluid step
    enum class subStepSelection { all, needing };

    static const Enum<subStepSelection> subStepSelectionNames;


private:

    // Private Data

        const fvMesh& mesh_;

        //- Fluid velocity
        const volVectorField& U_;

        IOdictionary dict_;

        //- Fluid density and kinematic viscosity
        scalar rho_;
        scalar nu_;

        //- Fiber length, diameter and density (of injected fibers)
        scalar length_;
        scalar diameter_;
        scalar density_;

        bool particleInertia_;

        //- One fiber's time step (orientation scheme, particle inertia)
        fiberCore::fiberStep step_;

        shearBox box_;

        //- The other processors' fibers near this one's, and hand-overs
        processorHalo halo_;

        autoPtr<samplingModel> sampling_;
        autoPtr<hydrodynamicModel> hydrodynamics_;
        autoPtr<bodyForceModel> bodyForce_;
        autoPtr<couplingModel> coupling_;
        autoPtr<magneticModel> magnetic_;
        autoPtr<contactModel> contact_;

        //- Where the cloud's time goes, by component
        cloudTimes times_;

        //- Most cloud sub-steps per fluid step that contacts may ask for
        label maxSubCycles_;

        //- The sub-step as a fraction of the tightest step limit
        scalar subStepFraction_;

        //- Which fibers take the sub-steps
        subStepSelection subStepFibers_;

        //- The walls' velocities (bottom, top) and their shear rate
        FixedList<vector, 2> wallVelocities_;
        scalar shearRate_;

        //- The fluid's velocity profile across the gap, this step
        autoPtr<fiberCore::gapProfile> flowProfile_;

        //- The local fibers' states at this sub-step, in the cloud's order
        //  (the submodels' updates read them; the room kept)
        DynamicList<fiberRecord> records_;

        //- The cloud's state beyond the fiber fields, written with every
        //  write time (<time>/uniform/<name>State) for exact restarts: the
        //  fiber count (nFibers) a restart must read, the mean slips
        IOdictionary state_;

        //- Mean fiber-fluid slip |u - v| and its part across the axis, of
        //  the last step (in state_)
        scalar meanSlip_;
        scalar meanPerpendicularSlip_;

        //- Largest friction over its Coulomb limit after the solves, this
        //  step
        scalar frictionRatio_;

        //- History of chosen fibers (optional)
        autoPtr<fiberHistory> history_;

        //- The suspension's stress, each step (writeStress, default true)
        autoPtr<fiberStress> stress_;

        //- Totals on all fibers this step: force, torque about the origin
        vector forceOnFibers_;
        vector torqueOnFibers_;


    // Private Member Functions

        //- Read rho and nu of the fluid
        void readFluidProperties();

        //- Refuse n fibers too long for the box: longer than its side or
        //  gap, or (with contacts or several fibers) half its side
        void checkFitsBox(const label n) const;

        //- The bottom and top walls' mean velocities
        FixedList<vector, 2> meanWallVelocities() const;

        //- Check the placements and make the fibers each processor owns
        void addFibers(const List<fiberPlacement>& placements);

        //- Read the fibers of a time a run wrote: all of them, as many as
        //  its state records, or stop naming what is missing
        void readWrittenFibers();

        //- Print the scene's dimensionless groups, warn when outside the
        //  validated range
        void printScene() const;

        //- Print each term's share of the force or torque on a typical
        //  fiber (fiberCore::sceneEstimates) at number density n, which
        //  are negligible, and warn where one that matters is off
        void printTermShares
        (
            const fiberCore::fiberShape& shape,
            const scalar n
        ) const;

        //- Add a fiber's stress, of stresslet S, solved at v, omega with
        //  the laws at zLaw (the axis z0 turning by omega over lever)
        void addStress
        (
            const fiberParticle& p,
            const fiberCore::fiberShape& shape,
            const tensor& stresslet,
            const fiberCore::vector3& z0,
            const fiberCore::vector3& zLaw,
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega,
            const scalar lever,
            const scalar weight
        );

        //- Solve one fiber's velocities over dt, rotate its axis for the
        //  move it takes now (dtMove, at most dt), keep it off the walls,
        //  deposit its reaction on the fluid and add its stress (over a
        //  sub-step dt of the fluid step, deposit and stress weighted)
        void evolveFiber
        (
            fiberParticle& p,
            const scalar dt,
            const scalar dtMove,
            const scalar weight,
            scalar& slip,
            scalar& perpendicularSlip
        );

        //- Order the fibers along the Morton curve through the box, so
        //  that neighbours lie together in memory for the sampling and
        //  the pair updates, in blocks rather than rows; the particles
        //  themselves are copied into memory in that order
        void orderByPosition();

        //- The fluid's plane averages over the layers of cells, between
        //  the walls' velocities
        void sampleFlowProfile();

        //- Take the local fibers' states into records_, each fiber's
        //  place among them into the fiber
        void recordFibers();

        //- A fiber's own step limit, at the sub-step fraction
        scalar fiberStepLimit(const fiberParticle& p) const;

        //- A sub-stepping fiber's step: the largest multiple of the
        //  sub-step within its own limit, at least one, at most the left
        scalar ownStep
        (
            const fiberParticle& p,
            const scalar dtSub,
            const label left
        ) const;

        //- Mark as subStepping the fibers whose own step limits are below
        //  the fluid step dt (their nextSolve() now, the others' at the
        //  step's end); how many here, and how many of all processors'
        //  ask for each count of sub-steps (the last: that count or more)
        label selectSubStepping(const scalar dt, labelList& asking);


public:

    // Constructors

        //- Construct for the fluid velocity U; reads the cloud of a written
        //  time, places the initial fibers at the start of the case
        fiberCloud(const word& cloudName, const volVectorField& U);

        //- The case's cloud when it has constant/<cloudName>Properties,
        //  else none (the carrier fluid alone)
        static autoPtr<fiberCloud> New
        (
            const word& cloudName,
            const volVectorField& U
        );

        //- No copy construct
        fiberCloud(const fiberCloud&) = delete;

        //- No copy assignment
        void operator=(const fiberCloud&) = delete;


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }
            const shearBox& box() const { return box_; }

            //- The halo exchanges with the other processors
            const processorHalo& halo() const { return halo_; }
            const dictionary& dict() const { return dict_; }

            scalar fluidDensity() const { return rho_; }

            //- Dynamic viscosity of the fluid
            scalar fluidViscosity() const { return rho_*nu_; }

            scalar fiberLength() const { return length_; }
            scalar fiberDiameter() const { return diameter_; }
            scalar fiberDensity() const { return density_; }
            bool particleInertia() const { return particleInertia_; }

            //- Total fiber count on all processors
            label nFibers() const;

            scalar shearRate() const { return shearRate_; }

            //- Mean velocities of the bottom and the top wall
            const FixedList<vector, 2>& wallVelocities() const
            {
                return wallVelocities_;
            }

            //- The local fibers' states at this sub-step, in the cloud's
            //  order
            const List<fiberRecord>& fiberRecords() const
            {
                return records_;
            }

            //- The fluid's velocity profile across the gap, this step
            const fiberCore::gapProfile& flowProfile() const
            {
                return flowProfile_();
            }
            scalar magnetisation() const
            {
                return magnetic_->magnetisation();
            }
            //- The body force on a fiber of this shape
            fiberCore::vector3 bodyForceOn
            (
                const fiberCore::fiberShape& shape
            ) const
            {
                return bodyForce_->force(shape);
            }

            //- The largest torque of the field on a fiber
            scalar largestFieldTorque() const
            {
                return magnetic_->largestFieldTorque();
            }

            scalar meanSlip() const { return meanSlip_; }
            scalar meanPerpendicularSlip() const
            {
                return meanPerpendicularSlip_;
            }


        // Evolution

            //- Advance the fibers by one fluid time step
            void evolve();

            //- Kinematic momentum source for the fluid [m/s^2], explicit
            const volVectorField::Internal& momentumSource() const
            {
                return coupling_->momentumSource();
            }

            //- The fibers' momentum source for U's equation, linearly
            //  implicit: momentumSource() + K (U_old - U) with the held
            //  drag rate K of the coupling
            tmp<fvVectorMatrix> SU(const volVectorField& U) const;

            //- Log the force the implicit part K (U_old - U) gave the fluid
            //  in this step, once U is solved: the momentum it adds beyond
            //  the fibers' reaction
            void reportHeldDrag(const volVectorField& U) const;


        // I-O

            //- Write the fiber fields and the rods for ParaView
            virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
