/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::magneticModels::magneticChargeModel

Description
    Magnetic Coulomb charges at the fiber ends (fiberCore::magneticCharges)
    in the uniform field H0 e_H: pole-pole forces and their torques between
    all fibers, each seeing the others (and its own copies) through the
    minimum image plus shells of periodic copies chosen relative to itself;
    ferromagnetic-wall images; the uniform field's torque as a switch;
    direct summation, or a cut-off radius with a cell list. Each pole is a
    ball of the fiber's radius (fiberCore::magneticCharges::coulomb); the
    forces are explicit, and poleStepLimit() bounds the cloud's step by
    the stiffest pole pair.

    Multiple time stepping: with nearRadius > 0 the pairs whose centres
    are nearRadius or more apart are summed once per fluid step and held
    over its sub-steps; the nearer pairs, whose forces change fast, are
    summed at every sub-step. Held pairs stay explicit over the whole
    fluid step, so their stiffest must allow it (else the run stops and
    names nearRadius). nearRadius 0 sums every pair at every sub-step.

    In parallel a processor sums its fibers' pairs with its own and with
    the halo (processorHalo) of the other processors' fibers whose centres
    lie within the cut-off of its mesh (within nearRadius at the sub-steps
    that hold the rest); a pair across two processors is evaluated on one
    of them, which sends the other its reaction, where all fibers' actions
    are summed (the fluid step). Without a cut-off, or with checkCutoff's
    direct sum, a processor gathers every fiber.

    \verbatim
        magnetic
        {
            type            magneticCharges;
            H0              2e4;            // field strength [A/m]
            direction       (0 0 1);        // e_H
            magnetisation
            {
                type        linear;         // constant (M) | linear |
                                            // saturating (+ saturation)
                susceptibility 1000;        // chi
                saturation  1.7e6;          // M_s [A/m], saturating only
            }
            fieldTorque     true;           // mu0 q l z x H0 e_H
            periodicShells  1;              // copies beyond the minimum image
            wallImages      true;           // needs the field along z
            reflections     1;              // images up to 2k+1 reflections
            cutoff          0;              // radius [m]; 0: all
            nearRadius      0;              // pairs beyond held over the
                                            // fluid step [m]; 0: none
            checkCutoff     false;          // also sum directly, log the
                                            // cut-off's force error
            checkHeldPairs  false;          // also sum the held pairs at
                                            // every sub-step, log the
                                            // holding's force error
        }
    \endverbatim

SourceFiles
    magneticChargeModel.C

\*---------------------------------------------------------------------------*/

#ifndef magneticChargeModel_H
#define magneticChargeModel_H

#include "magneticModel.H"
#include "heldRecord.H"
#include "fiberRecord.H"
#include "periodicPoleSum.H"
#include "vector.H"
#include "localFiberValues.H"
#include "DynamicList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{

/*---------------------------------------------------------------------------*\
                     Class magneticChargeModel Declaration
\*---------------------------------------------------------------------------*/

class magneticChargeModel
:
    public magneticModel
{
    //- Laws for the fibers' magnetisation at the field H0
    enum class magnetisationLaw { constant, linear, saturating };

    static const Enum<magnetisationLaw> magnetisationLawNames;


    // Private Data

        //- The cloud's fiber shape (every fiber has it)
        const fiberCore::fiberShape shape_;

        scalar H0_;
        vector direction_;
        bool fieldTorque_;
        bool checkCutoff_;
        bool checkHeldPairs_;

        //- Pairs whose centres are this far apart or more are held over
        //  the fluid step; 0: none
        scalar nearRadius_;

        //- The pole sum's settings (the magnetisation M among them)
        fiberCore::poleSumSettings settings_;

        //- The pole forces' action on the local fibers
        localFiberValues<fiberCore::poleAction> forces_;

        //- The sum of the pairs taken at every sub-step, and the whole
        //  sum where pairs are held
        std::unique_ptr<fiberCore::periodicPoleSum> sum_;
        std::unique_ptr<fiberCore::periodicPoleSum> wholeSum_;

        //- The held pairs' share of it, summed at the fluid step's start,
        //  in the order of the local fibers' records (of their ids,
        //  heldIds_; -1 for a fiber that arrived without it) at the last
        //  update, and handed over where the records changed
        DynamicList<fiberCore::poleAction> held_;
        DynamicList<label> heldIds_;

        //- Room for an update's partners' magnetic states (partnersOf),
        //  kept between updates
        std::vector<fiberCore::magneticFiber> partnerFibers_;

        //- Whether this update's partners are spread over processors (a
        //  halo, not every fiber gathered)
        mutable bool spread_;

        //- The stiffest pole pair of the cloud at the last update, of the
        //  pairs summed at each sub-step
        scalar stiffestPair_;

        //- This fluid step's pole-pole evaluations on this processor: at
        //  every sub-step, and of the held pairs; the sub-step updates
        scalar evaluations_;
        scalar heldEvaluations_;
        label updates_;

        //- The largest force error of the held pairs over the step, and
        //  the largest exact force it is relative to (checkHeldPairs)
        scalar heldError_;
        scalar heldScale_;


    // Private Member Functions

        //- Read the magnetisation law and evaluate it at H0
        scalar readMagnetisation(const dictionary& dict) const;

        //- Stable explicit step of a pole pair of the given stiffness,
        //  taken as a contact's at the fiber's most mobile point
        scalar stepLimitOfPairs(const scalar stiffness) const;

        //- The pole sum over the fibers (on the given processors, where
        //  not empty), its cell list for pairs within the given cut-off;
        //  made at the first update, kept (with the room of its arrays)
        //  for the next
        const fiberCore::periodicPoleSum& sumOf
        (
            std::unique_ptr<fiberCore::periodicPoleSum>& sum,
            const std::vector<fiberCore::magneticFiber>& fibers,
            const std::vector<int>& processors,
            const scalar cutoff
        ) const;

        //- The actions on the fibers mine of the pairs in range; where
        //  they are allMine (this processor's fibers) and the sum spread
        //  over processors, each pair across two evaluated on one of them
        //  and its reaction sent to the other
        std::vector<fiberCore::poleAction> actionsOn
        (
            const fiberCore::periodicPoleSum& sum,
            const List<fiberCore::magneticFiber>& mine,
            const fiberCore::pairRange& range,
            const bool allMine
        ) const;

        //- The fibers' ids
        static std::vector<int> idsOf
        (
            const List<fiberCore::magneticFiber>& fibers
        );

        //- Hand the held pairs of the fibers that left this processor
        //  during the step to the one they went to, and take those of
        //  the fibers that came, where the local fibers changed
        void handOverHeld(const List<fiberRecord>& here);

        //- The held pairs' action on fiber f at place i of the records;
        //  stop if it has none
        const fiberCore::poleAction& heldOn
        (
            const label i,
            const fiberCore::magneticFiber& f
        ) const;

        //- The fibers whose pairs with this processor's are summed: its
        //  own, then the halo within reach (the cut-off, or nearRadius at
        //  the sub-steps that hold the rest; all for reach 0 or with
        //  checkCutoff's direct sum), into fibers, with each one's
        //  processor in parallel runs with a halo (else processors is
        //  empty)
        void partnersOf
        (
            const List<fiberRecord>& here,
            const scalar reach,
            std::vector<int>& processors,
            std::vector<fiberCore::magneticFiber>& fibers
        ) const;

        //- Sum the held pairs of the local fibers (all of them, in the
        //  records' order) into held_; stop if the fluid step is beyond
        //  their stable step
        void holdFarPairs
        (
            const fiberCore::periodicPoleSum& whole,
            const List<fiberCore::magneticFiber>& local
        );


public:

    //- Runtime type information
    TypeName("magneticCharges");


    // Constructors

        magneticChargeModel(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual scalar magnetisation() const
        {
            return settings_.M;
        }

        virtual scalar maxDeltaT() const;

        virtual scalar poleStepLimit() const;

        virtual scalar meetingPolesStepLimit() const;

        virtual scalar largestFieldTorque() const;

        virtual void update(bool fluidStep, bool subSteppingOnly);

        virtual scalar stepLimit(const fiberParticle& p) const;

        virtual void report() const;

        virtual void addTo
        (
            const fiberParticle& p,
            const fiberCore::vector3& axis,
            const fiberCore::axisLinearisation& axisMotion,
            fiberCore::fiberMotionSystem& system
        ) const;

        virtual fiberCore::vector3 fieldTorque
        (
            const fiberParticle& p,
            const fiberCore::vector3& axis
        ) const;

        virtual fiberCore::vector3 moment(const fiberParticle& p) const;

        virtual fiberCore::tensor3 pairStress(const fiberParticle& p) const;

        virtual FixedList<vector, 2> wallForces(const fiberParticle& p) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace magneticModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
