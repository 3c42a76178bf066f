/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "magneticChargeModel.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "spheroidDrag.H"
#include "fiberContact.H"
#include "spheroidStresslet.H"
#include "dictionaryKeys.H"
#include "fiberRecord.H"
#include "allProcessors.H"
#include "DynamicList.H"
#include "HashSet.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{
    defineTypeNameAndDebug(magneticChargeModel, 0);
    addToRunTimeSelectionTable(magneticModel, magneticChargeModel, dictionary);
}
}


const Foam::Enum
<
    Foam::magneticModels::magneticChargeModel::magnetisationLaw
>
Foam::magneticModels::magneticChargeModel::magnetisationLawNames
({
    { magnetisationLaw::constant, "constant" },
    { magnetisationLaw::linear, "linear" },
    { magnetisationLaw::saturating, "saturating" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::magneticModels::magneticChargeModel::readMagnetisation
(
    const dictionary& dict
) const
{
    const dictionary& law = dict.subDict("magnetisation");
    const magnetisationLaw type = magnetisationLawNames.get("type", law);
    if (type == magnetisationLaw::constant)
    {
        const scalar M = law.get<scalar>("M");
        if (M < 0)
        {
            FatalIOErrorInFunction(law)
                << "M " << M << " must not be negative: the charges' signs"
                << " follow the field direction (+q at the end along it)"
                << exit(FatalIOError);
        }
        return M;
    }
    const bool saturating = type == magnetisationLaw::saturating;
    const scalar chi = law.get<scalar>("susceptibility");
    const scalar Ms = saturating ? law.get<scalar>("saturation") : 0;
    if (chi <= 0 || (saturating && Ms <= 0))
    {
        FatalIOErrorInFunction(law)
            << "susceptibility and saturation must be positive"
            << exit(FatalIOError);
    }
    return fiberCore::magneticCharges::linearMagnetisation
    (
        chi, H0_, cloud_.fiberLength()/cloud_.fiberDiameter(), Ms
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::magneticModels::magneticChargeModel::magneticChargeModel
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    magneticModel(dict, cloud),
    shape_
    (
        cloud.fiberLength(), cloud.fiberDiameter(), cloud.fiberDensity()
    ),
    H0_(dict.get<scalar>("H0")),
    direction_(dict.get<vector>("direction")),
    fieldTorque_(dict.get<bool>("fieldTorque")),
    checkCutoff_(dict.getOrDefault<bool>("checkCutoff", false)),
    checkHeldPairs_(dict.getOrDefault<bool>("checkHeldPairs", false)),
    nearRadius_(dict.getOrDefault<scalar>("nearRadius", 0)),
    settings_
    {
        0, fiberCore::vector3::Zero(), dict.get<label>("periodicShells"),
        dict.get<bool>("wallImages"),
        dict.getOrDefault<label>("reflections", 1),
        dict.getOrDefault<scalar>("cutoff", 0),
        dict.getOrDefault<bool>("cutoffEachImage", false)
    },
    forces_("magnetic action"),
    spread_(false),
    stiffestPair_(0),
    evaluations_(0),
    heldEvaluations_(0),
    updates_(0),
    heldError_(0),
    heldScale_(0)
{
    if
    (
        mag(direction_) == 0 || H0_ < 0 || settings_.shells < 0
     || settings_.reflections < 0 || settings_.cutoff < 0
    )
    {
        FatalIOErrorInFunction(dict)
            << "direction must be non-zero; H0, periodicShells, reflections"
            << " and cutoff not negative" << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    settings_.eH = toEigen(direction_);
    if (settings_.wallImages && mag(direction_ ^ vector(0, 0, 1)) > 1e-9)
    {
        FatalIOErrorInFunction(dict)
            << "wallImages true models walls of infinite permeability, which"
            << " is consistent only with a field normal to them: direction "
            << direction_ << " has a part along the walls; set direction"
            << " (0 0 1) or wallImages false" << exit(FatalIOError);
    }
    warnUnknownKeys
    (
        dict,
        {
            "type", "H0", "direction", "magnetisation", "fieldTorque",
            "periodicShells", "wallImages", "reflections", "cutoff",
            "cutoffEachImage", "checkCutoff", "nearRadius", "checkHeldPairs"
        }
    );
    // A cut-off beyond the nearest images needs the shells that hold it
    const scalar side = min(cloud.box().L().x(), cloud.box().L().y());
    if
    (
        nearRadius_ < 0 || nearRadius_ >= 0.5*side
     || (settings_.cutoff > 0 && nearRadius_ >= settings_.cutoff)
    )
    {
        FatalIOErrorInFunction(dict)
            << "nearRadius " << nearRadius_ << " m: the pairs nearer are"
            << " summed at every sub-step, the rest held over the fluid step;"
            << " it must be at least 0 (0: none held), below half the box"
            << " side (" << 0.5*side << " m) and below the cutoff "
            << settings_.cutoff << " m where there is one"
            << exit(FatalIOError);
    }
    if
    (
        settings_.cutoffEachImage
     && (!settings_.wallImages || (settings_.cutoff == 0 && nearRadius_ == 0))
    )
    {
        WarningInFunction
            << "cutoffEachImage true takes the wall images by their own"
            << " centres into the cutoff and the nearRadius split, and here"
            << " there are no wallImages, or neither a cutoff nor a"
            << " nearRadius: it changes nothing" << endl;
    }
    if (checkHeldPairs_ && nearRadius_ == 0)
    {
        WarningInFunction
            << "checkHeldPairs true with nearRadius 0: no pairs are held,"
            << " there is nothing to check" << endl;
    }
    const label needed = label(std::ceil(settings_.cutoff/side - 0.5));
    if (settings_.cutoff > 0 && settings_.shells < needed)
    {
        WarningInFunction
            << "cutoff " << settings_.cutoff << " m reaches beyond the"
            << " nearest images (half the box side, " << 0.5*side << " m):"
            << " the pairs within it need periodicShells " << needed
            << "; with periodicShells " << settings_.shells << " the"
            << " copies beyond are left out" << endl;
    }
    settings_.M = readMagnetisation(dict);
    Info<< "    magnetisation M = " << settings_.M << " A/m at H0 = " << H0_
        << " A/m" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const fiberCore::periodicPoleSum&
Foam::magneticModels::magneticChargeModel::sumOf
(
    std::unique_ptr<fiberCore::periodicPoleSum>& sum,
    const std::vector<fiberCore::magneticFiber>& fibers,
    const std::vector<int>& processors,
    const scalar cutoff
) const
{
    if (!sum)
    {
        fiberCore::poleSumSettings settings(settings_);
        settings.cutoff = cutoff;
        sum.reset
        (
            new fiberCore::periodicPoleSum
            (
                settings, toEigen(cloud_.box().origin()),
                toEigen(cloud_.box().L())
            )
        );
    }
    sum->setFibers(fibers, processors, Pstream::myProcNo());
    return *sum;
}


std::vector<fiberCore::poleAction>
Foam::magneticModels::magneticChargeModel::actionsOn
(
    const fiberCore::periodicPoleSum& sum,
    const List<fiberCore::magneticFiber>& mine,
    const fiberCore::pairRange& range,
    const bool allMine
) const
{
    if (!allMine || !spread_)
    {
        return sum.actionsOn(idsOf(mine), range);
    }
    // The pairs across processors shared: each processor sends the
    // reactions of those it evaluated to the fibers' own (every processor
    // takes part, also one without fibers or halo)
    std::vector<fiberCore::poleReaction> reactions;
    std::vector<fiberCore::poleAction> actions
    (
        sum.shared()
      ? sum.actionsOn(idsOf(mine), range, reactions)
      : sum.actionsOn(idsOf(mine), range)
    );
    List<DynamicList<heldRecord>> toEach(Pstream::nProcs());
    for (const fiberCore::poleReaction& r : reactions)
    {
        toEach[r.processor].append(heldRecord(r.id, r.action));
    }
    Map<label> place(2*mine.size());
    forAll(mine, k)
    {
        place.insert(mine[k].id, k);
    }
    for (const heldRecord& r : cloud_.halo().sendEach(toEach))
    {
        actions[place[r.id]] += r.action();
    }
    return actions;
}


std::vector<int> Foam::magneticModels::magneticChargeModel::idsOf
(
    const List<fiberCore::magneticFiber>& fibers
)
{
    std::vector<int> ids;
    ids.reserve(fibers.size());
    for (const fiberCore::magneticFiber& f : fibers)
    {
        ids.push_back(f.id);
    }
    return ids;
}


void Foam::magneticModels::magneticChargeModel::holdFarPairs
(
    const fiberCore::periodicPoleSum& whole,
    const List<fiberCore::magneticFiber>& local
)
{
    scalar stiffest = 0;
    const std::vector<fiberCore::poleAction> actions
    (
        actionsOn(whole, local, {nearRadius_, settings_.cutoff}, true)
    );
    held_.setSize(local.size());
    heldIds_.setSize(local.size());
    forAll(local, k)
    {
        heldEvaluations_ += actions[k].evaluations;
        stiffest = max(stiffest, actions[k].stiffness);
        held_[k] = actions[k];
        heldIds_[k] = local[k].id;
    }
    reduce(stiffest, maxOp<scalar>());
    const scalar dt = cloud_.mesh().time().deltaTValue();
    const scalar limit = stepLimitOfPairs(stiffest);
    if (dt > limit)
    {
        FatalErrorInFunction
            << "the pole pairs " << nearRadius_ << " m or more apart"
            << " (nearRadius), held over the fluid step, need a step below "
            << limit << " s, and deltaT is " << dt << " s: raise nearRadius"
            << " (nearer pairs are summed at every sub-step), lower deltaT,"
            << " or set nearRadius 0" << exit(FatalError);
    }
}


void Foam::magneticModels::magneticChargeModel::handOverHeld
(
    const List<fiberRecord>& here
)
{
    // Where the local fibers are those held, in their order, none departed
    // or arrived (the usual sub-step, which builds no table of their ids)
    bool unchanged = heldIds_.size() == here.size();
    for (label i = 0; unchanged && i < here.size(); ++i)
    {
        unchanged = heldIds_[i] == here[i].id;
    }
    labelHashSet ids;
    HashTable<fiberCore::poleAction, label, Hash<label>> kept;
    DynamicList<heldRecord> departed;
    if (!unchanged)
    {
        ids.resize(2*here.size());
        for (const fiberRecord& r : here)
        {
            ids.insert(r.id);
        }
        kept.resize(2*here.size());
        forAll(heldIds_, i)
        {
            if (heldIds_[i] < 0)
            {
                continue;
            }
            if (ids.found(heldIds_[i]))
            {
                kept.insert(heldIds_[i], held_[i]);
            }
            else
            {
                departed.append(heldRecord(heldIds_[i], held_[i]));
            }
        }
    }
    for (const heldRecord& r : cloud_.halo().handOver(departed))
    {
        if (ids.found(r.id))
        {
            kept.insert(r.id, r.action());
        }
    }
    if (!unchanged)
    {
        held_.setSize(here.size());
        heldIds_.setSize(here.size());
        forAll(here, i)
        {
            const auto iter = kept.cfind(here[i].id);
            heldIds_[i] = iter.found() ? here[i].id : -1;
            held_[i] = iter.found() ? *iter : fiberCore::poleAction::zero();
        }
    }
}


const fiberCore::poleAction&
Foam::magneticModels::magneticChargeModel::heldOn
(
    const label i,
    const fiberCore::magneticFiber& f
) const
{
    if (heldIds_[i] != f.id)
    {
        FatalErrorInFunction
            << "fiber " << f.id << " crossed from a processor more than"
            << " a cell away within a sub-step, without its held pole"
            << " pairs: lower deltaT" << exit(FatalError);
    }
    return held_[i];
}


void Foam::magneticModels::magneticChargeModel::partnersOf
(
    const List<fiberRecord>& here,
    const scalar reach,
    std::vector<int>& processors,
    std::vector<fiberCore::magneticFiber>& fibers
) const
{
    processors.clear();
    fibers.clear();
    spread_ = false;
    if (reach <= 0 || checkCutoff_)
    {
        for (const fiberRecord& r : allProcessors(here))
        {
            fibers.push_back(r.magnetic());
        }
        return;
    }
    spread_ = Pstream::parRun();
    labelList sources;
    for (const fiberRecord& r : here)
    {
        fibers.push_back(r.magnetic());
    }
    for
    (
        const fiberRecord& r
      : cloud_.halo().exchange(here, reach + cloud_.fiberDiameter(), &sources)
    )
    {
        fibers.push_back(r.magnetic());
    }
    if (Pstream::parRun())
    {
        processors.assign(here.size(), Pstream::myProcNo());
        processors.insert(processors.end(), sources.begin(), sources.end());
    }
}


void Foam::magneticModels::magneticChargeModel::update
(
    const bool fluidStep,
    const bool subSteppingOnly
)
{
    const List<fiberRecord>& records = cloud_.fiberRecords();
    // The local fibers whose actions are needed, and their places among
    // the records
    DynamicList<fiberCore::magneticFiber> mine(records.size());
    DynamicList<label> places(records.size());
    for (const fiberParticle& p : cloud_)
    {
        if (!subSteppingOnly || p.subStepping())
        {
            mine.append(records[p.place()].magnetic());
            places.append(p.place());
        }
    }
    // The pairs summed at this sub-step: within the cut-off, or nearer
    // than nearRadius with the rest held; the whole sum, where needed
    const bool holding = nearRadius_ > 0;
    const bool wholeSum = holding && (fluidStep || checkHeldPairs_);
    const scalar reach = holding ? nearRadius_ : settings_.cutoff;
    std::vector<int> processors;
    std::vector<fiberCore::magneticFiber>& fibers = partnerFibers_;
    partnersOf
    (
        records, wholeSum ? settings_.cutoff : reach, processors, fibers
    );

    if (fluidStep)
    {
        evaluations_ = heldEvaluations_ = heldError_ = heldScale_ = 0;
        updates_ = 0;
    }
    ++updates_;

    const fiberCore::periodicPoleSum& sum =
        sumOf(sum_, fibers, processors, reach);
    const fiberCore::periodicPoleSum* whole =
        wholeSum
      ? &sumOf(wholeSum_, fibers, processors, settings_.cutoff)
      : nullptr;
    if (holding && fluidStep)
    {
        holdFarPairs(*whole, mine);
    }
    else if (holding)
    {
        handOverHeld(records);
    }

    forces_.newUpdate(records.size());
    stiffestPair_ = 0;
    const bool check = checkCutoff_ && settings_.cutoff > 0;
    scalar error = 0, scale = 0;
    const std::vector<fiberCore::poleAction> actions
    (
        actionsOn(sum, mine, {0, reach}, !subSteppingOnly)
    );
    forAll(mine, k)
    {
        const fiberCore::magneticFiber& f = mine[k];
        fiberCore::poleAction action(actions[k]);
        stiffestPair_ = max(stiffestPair_, action.stiffness);
        evaluations_ += action.evaluations;
        if (holding)
        {
            // The stiffness of the pairs summed at each sub-step
            const scalar stiffness = action.stiffness;
            action += heldOn(places[k], f);
            action.stiffness = stiffness;
            if (checkHeldPairs_)
            {
                const fiberCore::vector3 exact
                (
                    whole->actionOn(f, {0, settings_.cutoff}).force
                );
                heldError_ = max(heldError_, (action.force - exact).norm());
                heldScale_ = max(heldScale_, exact.norm());
            }
        }
        forces_.set(places[k], f.id) = action;
        if (check)
        {
            const fiberCore::vector3 direct(sum.actionOn(f, {0, 0}).force);
            error = max(error, (action.force - direct).norm());
            scale = max(scale, direct.norm());
        }
    }
    reduce(stiffestPair_, maxOp<scalar>());
    if (check)
    {
        Info<< "magnetic: cut-off " << settings_.cutoff << " m, force error "
            << returnReduce(error, maxOp<scalar>())
              /max(returnReduce(scale, maxOp<scalar>()), VSMALL)
            << " of the largest direct force" << endl;
    }
}


void Foam::magneticModels::magneticChargeModel::report() const
{
    Info<< "magnetic: " << returnReduce(evaluations_, sumOp<scalar>())
        << " pole-pole evaluations at " << updates_ << " updates";
    if (nearRadius_ > 0)
    {
        Info<< ", and " << returnReduce(heldEvaluations_, sumOp<scalar>())
            << " of the pairs held over the step";
        if (checkHeldPairs_)
        {
            Info<< "; the held pairs' force error "
                << returnReduce(heldError_, maxOp<scalar>())
                  /max(returnReduce(heldScale_, maxOp<scalar>()), VSMALL)
                << " of the largest force";
        }
    }
    Info<< endl;
}


Foam::scalar Foam::magneticModels::magneticChargeModel::stepLimitOfPairs
(
    const scalar stiffness
) const
{
    if (stiffness <= 0)
    {
        return GREAT;
    }
    return fiberCore::loneContactStepLimit
    (
        shape_, cloud_.fluidViscosity(), stiffness, cloud_.particleInertia()
    );
}


Foam::scalar Foam::magneticModels::magneticChargeModel::stepLimit
(
    const fiberParticle& p
) const
{
    return min(maxDeltaT(), stepLimitOfPairs(forces_[p].stiffness));
}


Foam::scalar Foam::magneticModels::magneticChargeModel::poleStepLimit() const
{
    return stepLimitOfPairs(stiffestPair_);
}


Foam::scalar
Foam::magneticModels::magneticChargeModel::meetingPolesStepLimit() const
{
    // Two fibers' poles of charge M S in one place, each a ball of the
    // fiber's radius R: (mu0/4 pi) (M S)^2/R^3
    const scalar R = 0.5*shape_.diameter();
    const scalar q = settings_.M*M_PI*sqr(R);
    return stepLimitOfPairs
    (
        fiberCore::magneticCharges::pairStiffness
        (
            {fiberCore::vector3::Zero(), q}, {fiberCore::vector3::Zero(), q},
            R
        )
    );
}


Foam::scalar
Foam::magneticModels::magneticChargeModel::largestFieldTorque() const
{
    return fieldTorque_
      ? 0.5*fiberCore::magneticCharges::fieldTorqueScale
        (
            shape_.length(), shape_.diameter(), settings_.M, H0_
        )
      : 0;
}


Foam::scalar Foam::magneticModels::magneticChargeModel::maxDeltaT() const
{
    if (!fieldTorque_ || settings_.M*H0_ == 0)
    {
        return GREAT;
    }
    // The field torque's stiffness mu0 M S l H0 over the rotational drag
    // across the axis
    const scalar stiffness = fiberCore::magneticCharges::fieldTorqueScale
    (
        shape_.length(), shape_.diameter(), settings_.M, H0_
    );
    const fiberCore::vector3 z(0, 0, 1), across(1, 0, 0);
    const scalar drag = across.dot
    (
        fiberCore::spheroidDrag(shape_, cloud_.fluidViscosity())
       .rotation(z)*across
    );
    return 2*drag/stiffness;
}


void Foam::magneticModels::magneticChargeModel::addTo
(
    const fiberParticle& p,
    const fiberCore::vector3& axis,
    const fiberCore::axisLinearisation& axisMotion,
    fiberCore::fiberMotionSystem& system
) const
{
    const fiberCore::poleAction& action = forces_[p];
    system.addForce(action.force);
    system.addTorque(action.torque);
    if (fieldTorque_)
    {
        fiberCore::magneticCharges::addFieldTorque
        (
            system, axis, axisMotion, p.length(), p.diameter(), settings_.M,
            H0_, toEigen(direction_)
        );
    }
}


fiberCore::vector3
Foam::magneticModels::magneticChargeModel::fieldTorque
(
    const fiberParticle& p,
    const fiberCore::vector3& axis
) const
{
    if (!fieldTorque_)
    {
        return fiberCore::vector3::Zero();
    }
    return fiberCore::magneticCharges::fieldTorque
    (
        axis, p.length(), p.diameter(), settings_.M, H0_, toEigen(direction_)
    );
}


fiberCore::vector3 Foam::magneticModels::magneticChargeModel::moment
(
    const fiberParticle& p
) const
{
    // Charges +-q at the ends, q = M S (z.e_H)
    const auto poles = fiberCore::magneticCharges::poles
    (
        fiberCore::vector3::Zero(), toEigen(p.axis()), p.length(),
        p.diameter(), settings_.M, toEigen(direction_)
    );
    return poles[0].charge*(poles[0].position - poles[1].position);
}


Foam::FixedList<Foam::vector, 2>
Foam::magneticModels::magneticChargeModel::wallForces
(
    const fiberParticle& p
) const
{
    const fiberCore::poleAction& action = forces_[p];
    return FixedList<vector, 2>
    ({
        toFoam(action.wallForces[0]), toFoam(action.wallForces[1])
    });
}


fiberCore::tensor3
Foam::magneticModels::magneticChargeModel::pairStress
(
    const fiberParticle& p
) const
{
    return forces_[p].stress;
}


// ************************************************************************* //
