/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::contactModels::roughContact

Description
    Contacts of rough spherocylinders (fiberCore::fiberContact): the
    continuous normal law with roughness delta and scale F_c from the fiber
    means, friction and lubrication implicit in each fiber's velocities,
    with each other and with both walls at both fiber ends.

    F_c = 3/2 pi eta l w* + 1/2 rho D l w*_perp^2 + (mu0/4 pi)(pi^2/16) M^2
    D^2, w* the mean fiber-fluid slip of the previous step, floored at a
    reference velocity (default: shear rate times l), M the magnetisation,
    times forceScaleFactor (default 1, the paper's). The magnetic term
    equals the pull of two touching poles; since the normal law gives F_c/2
    at zero gap, magnetised fibers end to end overlap until the exponential
    branch holds them (0.15-0.7 D seen with the paper's F_c): a factor of 4
    keeps them within the roughness. Friction: coulomb normalises the slip
    by the previous step's, floored at 1e-3 of the reference velocity;
    paper by w* (-mu |F_n| (I - nn).dv/w*).

    Neighbours: the pairs that may come within range within the fluid
    step, each fiber reaching by its own speed and turn
    (fiberCore::reachSearch), over the local fibers and the halo
    (processorHalo) of the other processors' fibers that can touch them,
    with periodic images across the cyclic faces.

    The normal law's linear branch has stiffness k = F_c/(2 delta); explicit
    in the positions, it is stable (damped) only below the step of
    fiberCore::contactStepLimit over each fiber's contacts (those within
    two roughnesses), and, where a contact may form within the fluid step
    at the bodies' present speeds, of loneContactStepLimit: maxDeltaT().

    \verbatim
        contact
        {
            type                roughContact;
            roughness           5e-7;       // delta [m]
            friction            0.3;        // mu_f
            frictionLaw         coulomb;    // coulomb | paper
            lubrication         reynolds;   // reynolds | paper | none
            outerGap            5e-6;       // lubrication below this gap [m]
            referenceVelocity   1e-3;       // floor of w* [m/s]; default
                                            // shear rate times l
            forceScaleFactor    1;          // F_c multiplier
        }
    \endverbatim

SourceFiles
    roughContact.C

\*---------------------------------------------------------------------------*/

#ifndef roughContact_H
#define roughContact_H

#include "contactModel.H"
#include "fiberContact.H"
#include "reachSearch.H"
#include "boundBox.H"
#include "Enum.H"
#include "localFiberValues.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                         Class roughContact Declaration
\*---------------------------------------------------------------------------*/

class roughContact
:
    public contactModel
{
    // Private Data

        static const Enum<fiberCore::contactLaws::friction> frictionNames;
        static const Enum<fiberCore::contactLaws::lubrication>
            lubricationNames;

        //- The cloud's fiber shape (every fiber has it)
        const fiberCore::fiberShape shape_;

        //- Laws and settings; forceScale is set each update()
        fiberCore::contactParameters parameters_;

        scalar referenceVelocity_;

        scalar forceScaleFactor_;

        //- Old states of the local and halo fibers, and their ids
        std::vector<fiberCore::bodyState> states_;
        std::vector<label> ids_;

        //- Room for an update's arrays, kept between updates: whether
        //  each local fiber is wanted; each body's half turn, the reaches
        //  by the speeds and by the slips, the centres, whether each is
        //  wanted; a fiber's candidates
        DynamicList<bool> wanted_;
        std::vector<scalar> turns_;
        std::vector<double> reaches_;
        std::vector<double> slipReaches_;
        std::vector<Eigen::Vector3d> centres_;
        std::vector<bool> wantedPoints_;
        std::vector<int> candidates_;

        //- The pairs of states that may come within range in the step,
        //  and their periodic separations
        autoPtr<fiberCore::reachSearch> search_;

        //- The widest search of the step [m] (the halo's width), and the
        //  fibers that searched beyond the bins' neighbours
        scalar searchRadius_;
        label nFarReaching_;

        //- Per local fiber the states within contact range, kept from
        //  update to update for their room (addTo reads those the last
        //  update set)
        localFiberValues<std::vector<label>> near_;

        //- The contacts of the last addTo
        mutable std::vector<fiberCore::contactRecord> records_;

        //- This step's statistics: touching pairs, smallest gap over D
        label touching_;
        scalar smallestGap_;

        //- The most bodies (fibers and walls) any fiber touches this step
        label mostContacts_;

        //- The largest overlap a warning has named [m]
        mutable scalar warnedOverlap_;

        //- The contacts' step limit this step (fiberCore::contactStepLimit)
        scalar stepLimit_;

        //- Whether a contact may form within the fluid step (the bodies'
        //  gaps against their speeds; true before the first update)
        bool contactsNear_;

        //- Each local fiber's own step limit (stepLimit())
        localFiberValues<scalar> fiberLimits_;


    // Private Member Functions

        //- F_c and w* from the cloud's last mean slip, floored by the
        //  reference velocity
        void setForceScale();

        //- The normal law's stiffness F_c/(2 delta)
        scalar stiffness() const;


public:

    //- Runtime type information
    TypeName("roughContact");


    // Constructors

        roughContact(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool walls() const
        {
            return true;
        }

        virtual scalar maxDeltaT() const;

        virtual void update(bool subSteppingOnly);

        virtual scalar stepLimit(const fiberParticle& p) const;

        virtual void addTo
        (
            const fiberParticle& p,
            fiberCore::fiberMotionSystem& system,
            const scalar frictionScale = 1
        ) const;

        virtual scalar frictionRatio
        (
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega
        ) const;

        virtual contactAction action
        (
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega
        ) const;

        virtual void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
