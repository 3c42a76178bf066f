/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "roughContact.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "segmentDistance.H"
#include "spheroidDrag.H"
#include "dictionaryKeys.H"
#include "fiberRecord.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(roughContact, 0);
    addToRunTimeSelectionTable(contactModel, roughContact, dictionary);
}
}

const Foam::Enum<fiberCore::contactLaws::friction>
Foam::contactModels::roughContact::frictionNames
({
    { fiberCore::contactLaws::friction::coulomb, "coulomb" },
    { fiberCore::contactLaws::friction::paper, "paper" },
});

const Foam::Enum<fiberCore::contactLaws::lubrication>
Foam::contactModels::roughContact::lubricationNames
({
    { fiberCore::contactLaws::lubrication::reynolds, "reynolds" },
    { fiberCore::contactLaws::lubrication::paper, "paper" },
    { fiberCore::contactLaws::lubrication::none, "none" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::roughContact::roughContact
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    contactModel(dict, cloud),
    shape_
    (
        cloud.fiberLength(), cloud.fiberDiameter(), cloud.fiberDensity()
    ),
    parameters_(),
    referenceVelocity_(dict.getOrDefault<scalar>("referenceVelocity", 0)),
    forceScaleFactor_(dict.getOrDefault<scalar>("forceScaleFactor", 1)),
    searchRadius_(0),
    nFarReaching_(0),
    near_("near contacts"),
    touching_(0),
    smallestGap_(GREAT),
    mostContacts_(0),
    warnedOverlap_(0),
    stepLimit_(GREAT),
    contactsNear_(true),
    fiberLimits_("contacts' step limit")
{
    warnUnknownKeys
    (
        dict,
        {
            "type", "roughness", "friction", "frictionLaw", "lubrication",
            "outerGap", "referenceVelocity", "forceScaleFactor"
        }
    );
    parameters_.roughness = dict.get<scalar>("roughness");
    parameters_.friction = dict.get<scalar>("friction");
    parameters_.frictionLaw =
        frictionNames.getOrDefault("frictionLaw", dict,
            fiberCore::contactLaws::friction::coulomb);
    parameters_.outerGap = dict.get<scalar>("outerGap");
    parameters_.viscosity = cloud.fluidViscosity();
    parameters_.forceScale = 0;

    parameters_.lubricationLaw = lubricationNames.get("lubrication", dict);
    if
    (
        parameters_.lubricationLaw
     == fiberCore::contactLaws::lubrication::none
    )
    {
        parameters_.outerGap = 0;
    }

    if (parameters_.roughness <= 0 || parameters_.friction < 0
     || parameters_.outerGap < 0 || referenceVelocity_ < 0
     || forceScaleFactor_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "roughness and forceScaleFactor must be positive; friction,"
            << " outerGap and referenceVelocity not negative"
            << exit(FatalIOError);
    }
    if (parameters_.roughness >= 0.5*cloud.fiberDiameter())
    {
        FatalIOErrorInFunction(dict)
            << "roughness " << parameters_.roughness << " m must stay below"
            << " the fiber radius " << 0.5*cloud.fiberDiameter() << " m (the"
            << " contact law acts over gaps of +-roughness; the paper's is"
            << " 0.05 D)" << exit(FatalIOError);
    }
    if (referenceVelocity_ == 0)
    {
        referenceVelocity_ = cloud.shearRate()*cloud.fiberLength();
        if (referenceVelocity_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "the walls do not shear the fluid: give"
                << " referenceVelocity [m/s], the floor of the fiber-fluid"
                << " slip in the contact force scale" << exit(FatalIOError);
        }
    }
    parameters_.slipFloor = 1e-3*referenceVelocity_;
    setForceScale();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::contactModels::roughContact::stepLimit
(
    const fiberParticle& p
) const
{
    return fiberLimits_[p];
}


Foam::scalar Foam::contactModels::roughContact::maxDeltaT() const
{
    if (!contactsNear_)
    {
        return stepLimit_;
    }
    return min
    (
        stepLimit_,
        fiberCore::loneContactStepLimit
        (
            shape_, cloud_.fluidViscosity(), stiffness(),
            cloud_.particleInertia()
        )
    );
}


Foam::scalar Foam::contactModels::roughContact::stiffness() const
{
    return parameters_.forceScale/(2*parameters_.roughness);
}


void Foam::contactModels::roughContact::setForceScale()
{
    parameters_.meanSlip = max(cloud_.meanSlip(), referenceVelocity_);
    parameters_.forceScale = forceScaleFactor_
       *fiberCore::contactLaws::forceScale
        (
            cloud_.fluidViscosity(),
            cloud_.fluidDensity(),
            cloud_.fiberLength(),
            cloud_.fiberDiameter(),
            parameters_.meanSlip,
            max(cloud_.meanPerpendicularSlip(), referenceVelocity_),
            cloud_.magnetisation(),
            cloud_.bodyForceOn(shape_).norm()
          + cloud_.largestFieldTorque()/(0.5*shape_.length())
        );
}


void Foam::contactModels::roughContact::update(const bool subSteppingOnly)
{
    const scalar l = cloud_.fiberLength(), D = cloud_.fiberDiameter();
    setForceScale();

    const List<fiberRecord>& mine = cloud_.fiberRecords();
    DynamicList<bool>& wanted = wanted_;
    wanted.setSize(cloud_.size());
    label i = 0;
    for (const fiberParticle& p : cloud_)
    {
        wanted[i++] = !subSteppingOnly || p.subStepping();
    }
    // The fibers within contact range of each local one (the lists of
    // those not wanted kept, unread, till the fluid step), and the gaps
    near_.newUpdate(mine.size());
    touching_ = 0;
    smallestGap_ = GREAT;
    label mostContacts = 0;
    stepLimit_ = GREAT;
    // Contacts within a roughness of the normal law's reach count for the
    // step limit; a lone contact's limit holds where one may form within
    // the fluid step at the bodies' present speeds (two bodies': their
    // relative speed), or at the speed the body force drives them to
    // (fibers that start at rest and settle), or at the shear across the
    // fiber turning it (fibers that start at rest in the shear): the
    // walls' shear rate, or near a wall that starts moving the steeper
    // slope of the fluid's profile across the gap over the heights the
    // fiber spans
    const scalar engaged = 2*parameters_.roughness;
    const scalar dt = cloud_.mesh().time().deltaTValue();
    const fiberCore::vector3 along(0, 0, 1);
    const scalar settling = cloud_.bodyForceOn(shape_).norm()/along.dot
    (
        fiberCore::spheroidDrag(shape_, cloud_.fluidViscosity())
       .translation(along)*along
    );
    const fiberCore::gapProfile& flow = cloud_.flowProfile();
    const scalar shearRate = cloud_.shearRate();
    auto halfTurn = [&](const fiberCore::bodyState& b)
    {
        const scalar half = 0.5*(b.length + b.diameter);
        const scalar z = b.centre(2);
        const scalar across =
            0.5*(b.length*std::abs(b.axis(2)) + b.diameter);
        return half*max
        (
            b.omega.norm(),
            max(shearRate, flow.slope(z - across, z + across))
        );
    };
    // The bodies here and in the halo (states_, after the local ones),
    // each with its half turn
    states_.clear();
    ids_.clear();
    std::vector<scalar>& turns = turns_;
    turns.clear();
    auto addBody = [&](const fiberRecord& r)
    {
        states_.push_back(r.body());
        ids_.push_back(r.id);
        turns.push_back(halfTurn(states_.back()));
    };
    // How far body k may close on a wall within the step, and two bodies
    // on each other: by their relative velocity, which in a sheared pack
    // is far below the speeds themselves
    auto closing = [&](const label k)
    {
        return dt*(max(states_[k].v.norm(), settling) + turns[k]);
    };
    auto pairClosing = [&](const label k, const label m)
    {
        return dt*
        (
            max((states_[k].v - states_[m].v).norm(), settling)
          + turns[k] + turns[m]
        );
    };
    // Each fiber's reach e, so that a pair may come within range within
    // the step only where its centres are within base + e_a + e_b: by the
    // speeds, pairClosing(a, b) <= closing(a) + closing(b); or by the
    // slips from the fluid's profile across the gap u_f (the walls'
    // Couette flow once developed, the flow starting up from rest before),
    // as two bodies' relative speed is at most their slips plus u_f's
    // difference between them, at most its slope G times their distance r:
    // r < l + D + range + dt (slip_a + slip_b + settling + turn_a + turn_b)
    //   + G dt r.
    // The bound with the shorter mean search is taken
    const scalar G = flow.slope();
    const scalar range = max(parameters_.outerGap, parameters_.roughness);
    const scalar always = l + D + max(range, engaged);
    const scalar sheared = G*dt < 1 ? 1/(1 - G*dt) : 0;
    auto slipReach = [&](const label k)
    {
        const fiberCore::bodyState& b = states_[k];
        return
            sheared*dt
           *((b.v - flow(b.centre(2))).norm() + 0.5*settling + turns[k]);
    };
    const label nLocal = mine.size();
    const scalar n = max(returnReduce(nLocal, sumOp<label>()), 1);
    // The local fibers' reaches by both bounds, then by the one taken
    std::vector<double>& reaches = reaches_;
    std::vector<double>& slipReaches = slipReaches_;
    reaches.resize(nLocal);
    slipReaches.resize(nLocal);
    scalar sumClosing = 0, sumSlip = 0;
    forAll(mine, k)
    {
        addBody(mine[k]);
        reaches[k] = closing(k);
        slipReaches[k] = slipReach(k);
        sumClosing += reaches[k];
        sumSlip += slipReaches[k];
    }
    reduce(sumClosing, sumOp<scalar>());
    reduce(sumSlip, sumOp<scalar>());
    const bool bySlip =
        sheared > 0
     && sheared*(l + D + range) + 2*sumSlip/n
      < l + D + range + 2*sumClosing/n;
    const scalar base = (bySlip ? sheared : 1)*(l + D + range);
    if (bySlip)
    {
        reaches.swap(slipReaches);
    }
    const scalar farthestReach =
        reaches.empty() ? 0 : *std::max_element(reaches.begin(), reaches.end());
    searchRadius_ =
        max(always, base + 2*returnReduce(farthestReach, maxOp<scalar>()));

    for (const fiberRecord& r : cloud_.halo().exchange(mine, searchRadius_))
    {
        addBody(r);
    }
    // The halo's reaches after the local ones
    std::vector<Eigen::Vector3d>& centres = centres_;
    std::vector<bool>& wantedPoints = wantedPoints_;
    centres.clear();
    wantedPoints.assign(states_.size(), false);
    for (std::size_t k = 0; k < states_.size(); ++k)
    {
        centres.push_back(states_[k].centre);
        if (label(k) >= nLocal)
        {
            reaches.push_back(bySlip ? slipReach(k) : closing(k));
        }
        wantedPoints[k] = label(k) < nLocal && wanted[k];
    }
    if (search_.valid())
    {
        search_->search(always, base, centres, reaches, wantedPoints);
    }
    else
    {
        search_.reset
        (
            new fiberCore::reachSearch
            (
                toEigen(cloud_.box().origin()), toEigen(cloud_.box().L()),
                {true, true, false}, always, base, centres, reaches,
                wantedPoints
            )
        );
    }
    nFarReaching_ = 0;
    for (label k = 0; k < nLocal; ++k)
    {
        nFarReaching_ += search_->far(k);
    }

    contactsNear_ = false;
    const scalar lone = fiberCore::loneContactStepLimit
    (
        shape_, cloud_.fluidViscosity(), stiffness(), cloud_.particleInertia()
    );
    fiberLimits_.newUpdate(nLocal);
    for (label k = 0; k < nLocal; ++k)
    {
        if (!wanted[k])
        {
            continue;
        }
        const fiberCore::bodyState& i = states_[k];
        bool mayForm = false;
        std::vector<label>& list = near_.set(k, ids_[k]);
        list.clear();
        std::vector<fiberCore::contactPoint> contacts;
        search_->candidates(k, candidates_);
        for (const int m : candidates_)
        {
            if (ids_[m] == ids_[k])
            {
                continue;
            }
            const fiberCore::bodyState& j = states_[m];
            const Eigen::Vector3d cj
            (
                i.centre + search_->minimumImage(j.centre - i.centre)
            );
            // The surfaces are no nearer than the centres less the half
            // lengths and radii: past the range, and past the closing
            // distances (or with a contact that may form already found),
            // the pair counts for nothing
            const scalar farthest =
                (cj - i.centre).norm() - 0.5*(i.length + j.length)
              - 0.5*(i.diameter + j.diameter);
            if
            (
                farthest >= max(range, engaged)
             && (
                    mayForm
                 || farthest >= range + pairClosing(k, m)
                )
            )
            {
                continue;
            }
            const fiberCore::closestPoints closest = fiberCore::segmentDistance
            (
                i.centre, i.axis, i.length, cj, j.axis, j.length
            );
            const scalar gap =
                closest.g.norm() - 0.5*(i.diameter + j.diameter);
            if (gap < range)
            {
                list.push_back(m);
                smallestGap_ = min(smallestGap_, gap/i.diameter);
                touching_ += gap < parameters_.roughness;
            }
            // Pairs that may come within lubrication's reach are near
            // contact too
            mayForm = mayForm || gap < range + pairClosing(k, m);
            if (gap < engaged && closest.g.norm() > 0)
            {
                contacts.push_back
                ({
                    closest.si*i.axis + 0.5*closest.g,
                    closest.g.normalized()
                });
            }
        }
        for (const scalar s : {-0.5, 0.5})
        {
            const scalar z = i.centre(2) + s*i.length*i.axis(2);
            const scalar gap = min(z - cloud_.box().zMin(),
                cloud_.box().zMax() - z) - 0.5*i.diameter;
            smallestGap_ = min(smallestGap_, gap/i.diameter);
            mayForm = mayForm || gap < parameters_.roughness + closing(k);
            if (gap < engaged)
            {
                const scalar side =
                    z < 0.5*(cloud_.box().zMin() + cloud_.box().zMax())
                  ? -1 : 1;
                const fiberCore::vector3 normal(0, 0, side);
                contacts.push_back
                ({
                    s*i.length*i.axis + 0.5*i.diameter*normal, normal
                });
            }
        }
        mostContacts = max(mostContacts, label(contacts.size()));
        const scalar own = fiberCore::contactStepLimit
        (
            shape_, i.axis, cloud_.fluidViscosity(), stiffness(), contacts,
            cloud_.particleInertia()
        );
        stepLimit_ = min(stepLimit_, own);
        contactsNear_ = contactsNear_ || mayForm;
        fiberLimits_.set(k, ids_[k]) = mayForm ? min(own, lone) : own;
    }
    mostContacts_ = returnReduce(mostContacts, maxOp<label>());
    reduce(stepLimit_, minOp<scalar>());
    reduce(contactsNear_, orOp<bool>());
}


void Foam::contactModels::roughContact::addTo
(
    const fiberParticle& p,
    fiberCore::fiberMotionSystem& system,
    const scalar frictionScale
) const
{
    fiberCore::contactParameters parameters(parameters_);
    parameters.frictionScale = frictionScale;
    records_.clear();

    const fiberCore::bodyState i(fiberRecord(p).body());
    for (const label m : near_[p])
    {
        fiberCore::bodyState j = states_[m];
        j.centre = i.centre + search_->minimumImage(j.centre - i.centre);
        records_.push_back
        (
            fiberCore::addFiberContact
            (
                system, i, j, (j.centre - i.centre).normalized(), parameters
            )
        );
    }
    const FixedList<vector, 2>& U = cloud_.wallVelocities();
    const fiberCore::wallPair walls
    {
        cloud_.box().zMin(), cloud_.box().zMax(), toEigen(U[0]), toEigen(U[1])
    };
    fiberCore::addWallContacts(system, i, walls, parameters, records_);
}


Foam::scalar Foam::contactModels::roughContact::frictionRatio
(
    const fiberCore::vector3& v,
    const fiberCore::vector3& omega
) const
{
    return fiberCore::frictionRatio
    (
        records_, parameters_.friction, v, omega
    );
}


Foam::contactAction Foam::contactModels::roughContact::action
(
    const fiberCore::vector3& v,
    const fiberCore::vector3& omega
) const
{
    contactAction result
    {
        fiberCore::tensor3::Zero(), FixedList<vector, 2>(Zero), Zero
    };
    for (const fiberCore::contactRecord& r : records_)
    {
        result.stress += fiberCore::contactStress(r, v, omega);
        const vector F(toFoam(fiberCore::contactForce(r, v, omega)));
        if (r.wall)
        {
            result.wallForces[r.wall > 0] += F;
        }
        else
        {
            result.pairForce += F;
        }
    }
    return result;
}


void Foam::contactModels::roughContact::report() const
{
    const scalar l = cloud_.fiberLength(), D = cloud_.fiberDiameter();
    const scalar smallestGap = returnReduce(smallestGap_, minOp<scalar>());
    Info<< "contact: F_c " << parameters_.forceScale << " N, "
        << returnReduce(touching_, sumOp<label>())/2 << " touching pairs,"
        << " smallest gap/D " << smallestGap << " (roughness/D "
        << parameters_.roughness/D << "), at most " << mostContacts_
        << " contacts on a fiber; search out to " << searchRadius_/l
        << " l, beyond its bins for "
        << returnReduce(nFarReaching_, sumOp<label>()) << " fibers" << endl;

    // Overlaps beyond the roughness: the contacts carry more than F_c (a
    // pile's weight, a chain's pull); warned again where they grow by half
    const scalar overlap = -smallestGap*D;
    if
    (
        overlap > parameters_.roughness
     && overlap > 1.5*warnedOverlap_
    )
    {
        warnedOverlap_ = overlap;
        WarningInFunction
            << "fibers overlap by " << overlap/parameters_.roughness
            << " roughnesses: their contacts carry more than the force"
            << " scale F_c = " << parameters_.forceScale << " N; raise"
            << " forceScaleFactor (or the roughness) to keep them apart"
            << endl;
    }
}


// ************************************************************************* //
