/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "periodicPoleSum.H"
#include "spheroidStresslet.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void fiberCore::periodicPoleSum::addSourcesOf
(
    const magneticFiber& f,
    const bool real,
    std::vector<magneticPole>& sources,
    std::vector<double>& shifts,
    std::vector<std::size_t>& first
) const
{
    const auto poles = magneticCharges::poles
    (
        f.centre, f.axis, f.length, f.diameter, settings_.M, settings_.eH
    );
    std::vector<magneticPole>& images = images_;
    images.clear();
    if (settings_.wallImages)
    {
        for (const magneticPole& pole : poles)
        {
            magneticCharges::addWallImages
            (
                pole, zMin(), zMax(), settings_.reflections, images
            );
        }
    }
    // Each pole's charges by kind: the pole itself, and its images below
    // and above, mirrored (the charge reversed) or translated
    const double middle = zMin() + 0.5*L_(2);
    const std::size_t perPole = images.size()/2;
    for (int b = 0; b < 2; ++b)
    {
        for (int k = 0; k < nKinds; ++k)
        {
            first.push_back(sources.size());
            if (k == real_ && real)
            {
                sources.push_back
                (
                    {poles[b].position - f.centre, poles[b].charge}
                );
                shifts.push_back(0);
            }
            for (std::size_t m = b*perPole; m < (b + 1)*perPole; ++m)
            {
                const magneticPole& image = images[m];
                const bool above = image.position(2) > middle;
                // (A pole without charge has images without force, of
                // either kind)
                const bool mirrored = image.charge*poles[b].charge <= 0;
                if (k == kindOf(above, mirrored))
                {
                    sources.push_back
                    (
                        {image.position - f.centre, image.charge}
                    );
                    // The image's fiber's centre: the pole's image of it
                    const double z = poles[b].position(2);
                    shifts.push_back
                    (
                        mirrored
                      ? image.position(2) + z - 2*f.centre(2)
                      : image.position(2) - z
                    );
                }
            }
        }
    }
}


fiberCore::vector3 fiberCore::periodicPoleSum::minimumImage
(
    const vector3& d
) const
{
    vector3 nearest(d);
    for (int c = 0; c < 2; ++c)
    {
        if (std::abs(d(c)) > 0.5*L_(c))
        {
            nearest(c) -= L_(c)*std::round(d(c)/L_(c));
        }
    }
    return nearest;
}


inline bool fiberCore::periodicPoleSum::inRange
(
    const vector3& d,
    const pairRange& range
)
{
    const double distance2 = d.squaredNorm();
    return
        distance2 >= range.inner*range.inner
     && (range.outer == 0 || distance2 < range.outer*range.outer);
}


void fiberCore::periodicPoleSum::forcesOf
(
    const std::array<magneticPole, 2>& poles,
    const double radius,
    const magneticPole* sources,
    const double* shifts,
    const std::size_t* first,
    const vector3& centre,
    const vector3& d,
    const pairRange* range,
    rangeForces& forces
) const
{
    // Summed in locals, which the compiler keeps in registers
    const vector3 c(centre + d);
    double stiffness = 0;
    long evaluated = 0;
    forces.onPole = {vector3::Zero(), vector3::Zero()};
    for (int r = 0; r < nRanges; ++r)
    {
        vector3 F0(vector3::Zero()), F1(vector3::Zero());
        for (std::size_t b = first[r]; b < first[r + 1]; ++b)
        {
            if (range && !inRange(d + vector3(0, 0, shifts[b]), *range))
            {
                continue;
            }
            ++evaluated;
            const magneticPole charge
            {
                c + sources[b].position, sources[b].charge
            };
            F0 += magneticCharges::coulomb(poles[0], charge, radius, stiffness);
            F1 += magneticCharges::coulomb(poles[1], charge, radius, stiffness);
        }
        forces.onPole[0] += F0;
        forces.onPole[1] += F1;
        forces.ofRange[r] = F0 + F1;
    }
    forces.stiffness = stiffness;
    forces.evaluations = 2*evaluated;
}


void fiberCore::periodicPoleSum::addRealPair
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const std::size_t j,
    const vector3& d,
    poleAction& action,
    poleAction* reaction
) const
{
    // The four pole pairs, and from them both actions directly: no
    // images, so no ranges and no walls' shares to keep apart
    const double radius = 0.5*f.diameter;
    const vector3 c(f.centre + d);
    double stiffness = 0;
    vector3 onPole0(vector3::Zero()), onPole1(vector3::Zero());
    std::array<vector3, 2> ofSource;
    for (int b = 0; b < 2; ++b)
    {
        const magneticPole& source = realPoles_[2*j + b];
        const magneticPole charge{c + source.position, source.charge};
        const vector3 F0
        (
            magneticCharges::coulomb(poles[0], charge, radius, stiffness)
        );
        const vector3 F1
        (
            magneticCharges::coulomb(poles[1], charge, radius, stiffness)
        );
        onPole0 += F0;
        onPole1 += F1;
        ofSource[b] = F0 + F1;
    }
    const vector3 F(ofSource[0] + ofSource[1]);
    action.force += onPole0 + onPole1;
    action.torque +=
        (poles[0].position - f.centre).cross(onPole0)
      + (poles[1].position - f.centre).cross(onPole1);
    action.stress += pairVirial(0.5*(f.centre - c), F);
    action.stiffness = std::max(action.stiffness, stiffness);
    action.evaluations += 4;
    if (reaction)
    {
        for (int b = 0; b < 2; ++b)
        {
            reaction->force -= ofSource[b];
            reaction->torque -= realPoles_[2*j + b].position.cross(ofSource[b]);
        }
        reaction->stress += pairVirial(0.5*d, -F);
        reaction->stiffness = std::max(reaction->stiffness, stiffness);
    }
}


bool fiberCore::periodicPoleSum::imagesReach
(
    const vector3& centre,
    const vector3& d,
    const pairRange& range
) const
{
    // The first mirror images lie the two centres' heights above the
    // bottom wall (below the top wall) apart, at least; the others the gap
    const double H = L_(2);
    const double heights = 2*(centre(2) - zMin()) + d(2);
    return
        range.outer == 0 || H < range.outer
     || std::min(heights, 2*H - heights) < range.outer;
}


void fiberCore::periodicPoleSum::addTo
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const rangeForces& forces,
    const vector3& c,
    poleAction& action
) const
{
    // The stress: the pair's force over half the centres' separation, an
    // image's against its wall over the fiber's distance from the wall
    std::array<vector3, 3> ofGroup{vector3::Zero(), vector3::Zero(),
        vector3::Zero()};
    for (int r = 0; r < nRanges; ++r)
    {
        ofGroup[groupOf(r % nKinds)] += forces.ofRange[r];
    }
    action.force += forces.onPole[0] + forces.onPole[1];
    action.torque +=
        (poles[0].position - f.centre).cross(forces.onPole[0])
      + (poles[1].position - f.centre).cross(forces.onPole[1]);
    addStress(f, 0.5*(f.centre - c), ofGroup, action);
    action.stiffness = std::max(action.stiffness, forces.stiffness);
    action.evaluations += forces.evaluations;
}


void fiberCore::periodicPoleSum::addReaction
(
    const std::size_t j,
    const rangeForces& forces,
    const vector3& d,
    poleAction& action
) const
{
    // The charges of f and their images act on fiber j's poles as j's on
    // f's, reversed: a translated image's force reversed (from the
    // opposite wall's side), a mirrored image's reversed and reflected
    // in z (from the same side)
    const magneticFiber& g = fibers_[j];
    std::array<vector3, 3> ofGroup{vector3::Zero(), vector3::Zero(),
        vector3::Zero()};
    for (int b = 0; b < 2; ++b)
    {
        vector3 onPole(vector3::Zero());
        for (int kind = 0; kind < nKinds; ++kind)
        {
            vector3 F(-forces.ofRange[nKinds*b + kind]);
            if (mirrored(kind))
            {
                F(2) = -F(2);
            }
            ofGroup[reactionGroupOf(kind)] += F;
            onPole += F;
        }
        // Pole b of g, relative to its centre
        const vector3& lever = realPoles_[2*j + b].position;
        action.force += onPole;
        action.torque += lever.cross(onPole);
    }
    addStress(g, 0.5*d, ofGroup, action);
    action.stiffness = std::max(action.stiffness, forces.stiffness);
}


void fiberCore::periodicPoleSum::addStress
(
    const magneticFiber& f,
    const vector3& lever,
    const std::array<vector3, 3>& ofGroup,
    poleAction& action
) const
{
    // The images' levers lie along z: their virials fill one column
    action.stress += pairVirial(lever, ofGroup[0]);
    action.stress.col(2) -=
        (f.centre(2) - zMin())*ofGroup[1] + (f.centre(2) - zMax())*ofGroup[2];
    action.wallForces[0] += ofGroup[1];
    action.wallForces[1] += ofGroup[2];
}


void fiberCore::periodicPoleSum::addPair
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const std::size_t j,
    const vector3& d,
    const pairRange* range,
    poleAction& action,
    poleAction* reaction
) const
{
    // Without images in reach, the real poles alone (stored apart)
    if
    (
        !settings_.wallImages
     || (range && !imagesReach(f.centre, d, *range))
    )
    {
        if (!range || inRange(d, *range))
        {
            addRealPair(f, poles, j, d, action, reaction);
        }
        return;
    }
    rangeForces forces;
    forcesOf
    (
        poles, 0.5*f.diameter, sources_.data(), shifts_.data(),
        first_.data() + nRanges*j, f.centre, d, range, forces
    );
    if (forces.evaluations == 0)
    {
        return;
    }
    addTo(f, poles, forces, f.centre + d, action);
    if (reaction)
    {
        addReaction(j, forces, d, *reaction);
    }
}


inline void fiberCore::periodicPoleSum::addPartner
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const std::size_t j,
    const vector3& d,
    const pairRange& range,
    poleAction& action,
    poleAction* reaction
) const
{
    // Inline: most candidates of a cell list lie out of range. Each
    // image by its own centre, where the cut-off takes them so: no nearer
    // than its fiber's, in the box (the fibers' centres lie between the
    // walls, which the cloud keeps them to), so that a partner beyond the
    // range, and a bin of the cell list beyond it, has none in range
    if (!settings_.cutoffEachImage)
    {
        if (inRange(d, range))
        {
            addPair(f, poles, j, d, nullptr, action, reaction);
        }
    }
    else if (range.outer == 0 || d.squaredNorm() < range.outer*range.outer)
    {
        addPair(f, poles, j, d, &range, action, reaction);
    }
}


fiberCore::poleAction fiberCore::poleAction::zero()
{
    return
    {
        vector3::Zero(), vector3::Zero(), tensor3::Zero(),
        {vector3::Zero(), vector3::Zero()}, 0, 0
    };
}


fiberCore::poleAction& fiberCore::poleAction::operator+=
(
    const poleAction& other
)
{
    force += other.force;
    torque += other.torque;
    stress += other.stress;
    wallForces[0] += other.wallForces[0];
    wallForces[1] += other.wallForces[1];
    stiffness = std::max(stiffness, other.stiffness);
    evaluations += other.evaluations;
    return *this;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::periodicPoleSum::periodicPoleSum
(
    const poleSumSettings& settings,
    const vector3& origin,
    const vector3& L
)
:
    settings_(settings),
    origin_(origin),
    L_(L),
    binSize_(0),
    me_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::periodicPoleSum::setFibers
(
    const std::vector<magneticFiber>& fibers
)
{
    setFibers(fibers, {}, 0);
}


void fiberCore::periodicPoleSum::setFibers
(
    const std::vector<magneticFiber>& fibers,
    const std::vector<int>& processors,
    const int me
)
{
    if (!processors.empty() && processors.size() != fibers.size())
    {
        throw std::invalid_argument
        (
            "periodicPoleSum: " + std::to_string(processors.size())
          + " processors for " + std::to_string(fibers.size()) + " fibers"
        );
    }
    fibers_ = fibers;
    processor_ = processors;
    me_ = me;
    const double cutoff = settings_.cutoff;
    if (cutoff > 0 && cutoff < 0.5*std::min(L_(0), L_(1)))
    {
        // Bins no smaller than a fiber's share of the box: a tiny cut-off
        // (a small nearRadius) would otherwise make millions of empty bins
        const double share = std::cbrt
        (
            L_.prod()/std::max<std::size_t>(fibers_.size(), 1)
        );
        const double binSize = std::max(cutoff/binReach, share);
        if (!bins_ || binSize != binSize_)
        {
            binSize_ = binSize;
            bins_.reset
            (
                new periodicBins(origin_, L_, binSize, {true, true, false})
            );
        }
        // Counted into their bins in their order (a stable sort)
        binStart_.assign(bins_->size() + 1, 0);
        binOfFiber_.resize(fibers.size());
        for (std::size_t j = 0; j < fibers.size(); ++j)
        {
            binOfFiber_[j] = bins_->binOf(fibers[j].centre);
            ++binStart_[binOfFiber_[j] + 1];
        }
        for (std::size_t b = 0; b < bins_->size(); ++b)
        {
            binStart_[b + 1] += binStart_[b];
        }
        std::vector<std::size_t>& next = binFill_;
        next.assign(binStart_.begin(), binStart_.end() - 1);
        binOfPlace_.resize(fibers.size());
        for (std::size_t j = 0; j < fibers.size(); ++j)
        {
            const std::size_t k = next[binOfFiber_[j]]++;
            fibers_[k] = fibers[j];
            binOfPlace_[k] = binOfFiber_[j];
            if (!processors.empty())
            {
                processor_[k] = processors[j];
            }
        }
    }

    sources_.clear();
    shifts_.clear();
    first_.clear();
    realPoles_.clear();
    indexOf_.clear();
    for (std::size_t j = 0; j < fibers_.size(); ++j)
    {
        addSourcesOf(fibers_[j], true, sources_, shifts_, first_);
        for (int b = 0; b < 2; ++b)
        {
            realPoles_.push_back
            (
                sources_[first_[nRanges*j + nKinds*b + real_]]
            );
        }
        indexOf_[fibers_[j].id] = j;
    }
    first_.push_back(sources_.size());
}


void fiberCore::periodicPoleSum::addOwnImages
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const pairRange& range,
    poleAction& action
) const
{
    // Its real poles excluded; each image by its own centre, where the
    // cut-off takes them so
    const bool each = settings_.cutoffEachImage;
    if (settings_.wallImages && (each || range.inner == 0))
    {
        std::vector<magneticPole> images;
        std::vector<double> shifts;
        std::vector<std::size_t> first;
        addSourcesOf(f, false, images, shifts, first);
        first.push_back(images.size());
        rangeForces forces;
        forcesOf
        (
            poles, 0.5*f.diameter, images.data(), shifts.data(),
            first.data(), f.centre, vector3::Zero(), each ? &range : nullptr,
            forces
        );
        addTo(f, poles, forces, f.centre, action);
    }
}


fiberCore::poleAction fiberCore::periodicPoleSum::actionOn
(
    const magneticFiber& f,
    const pairRange& range
) const
{
    const auto poles = magneticCharges::poles
    (
        f.centre, f.axis, f.length, f.diameter, settings_.M, settings_.eH
    );
    poleAction action(poleAction::zero());

    if (bins_ && range.outer > 0 && range.outer <= settings_.cutoff)
    {
        bins_->forBinsAround
        (
            f.centre, binReach,
            [&](const std::size_t bin, const vector3& shift)
            {
                const vector3 offset(shift - f.centre);
                const std::size_t end = binStart_[bin + 1];
                for (std::size_t j = binStart_[bin]; j < end; ++j)
                {
                    if (fibers_[j].id != f.id)
                    {
                        addPartner
                        (
                            f, poles, j, fibers_[j].centre + offset, range,
                            action, nullptr
                        );
                    }
                }
            },
            range.outer
        );
    }
    else
    {
        const int n = settings_.shells;
        for (std::size_t j = 0; j < fibers_.size(); ++j)
        {
            const vector3 d(minimumImage(fibers_[j].centre - f.centre));
            const bool self = fibers_[j].id == f.id;
            for (int nx = -n; nx <= n; ++nx)
            {
                for (int ny = -n; ny <= n; ++ny)
                {
                    if (!(self && nx == 0 && ny == 0))
                    {
                        addPartner
                        (
                            f, poles, j, d + vector3(nx*L_(0), ny*L_(1), 0),
                            range, action, nullptr
                        );
                    }
                }
            }
        }
    }

    // The fiber's own wall images (its real poles excluded)
    addOwnImages(f, poles, range, action);
    action.stress += coupleStress(action.torque);
    return action;
}


std::vector<fiberCore::poleAction> fiberCore::periodicPoleSum::actionsOn
(
    const std::vector<int>& ids,
    const pairRange& range
) const
{
    std::vector<poleReaction> reactions;
    return pairsOnce(ids, range, false, reactions);
}


std::vector<fiberCore::poleAction> fiberCore::periodicPoleSum::actionsOn
(
    const std::vector<int>& ids,
    const pairRange& range,
    std::vector<poleReaction>& reactions
) const
{
    return pairsOnce(ids, range, shared(), reactions);
}


std::vector<fiberCore::poleAction> fiberCore::periodicPoleSum::pairsOnce
(
    const std::vector<int>& ids,
    const pairRange& range,
    const bool shared,
    std::vector<poleReaction>& reactions
) const
{
    std::vector<poleAction> actions;
    if (!bins_ || range.outer <= 0 || range.outer > settings_.cutoff)
    {
        for (const int id : ids)
        {
            actions.push_back(actionOn(fibers_[indexOf_.at(id)], range));
        }
        return actions;
    }

    // Each pair once, from the wanted fibers: from the first in the order
    // of the bins where both are; a pair across processors where its ids'
    // parity gives it to this one (the lower processor for an even sum)
    const std::size_t N = fibers_.size();
    std::vector<char>& wanted = wanted_;
    std::vector<char>& reacted = reacted_;
    std::vector<poleAction>& all = all_;
    std::vector<std::size_t>& wantedInBin = wantedInBin_;
    wanted.resize(N, 0);
    reacted.resize(N, 0);
    all.resize(N, poleAction::zero());
    wantedInBin.resize(bins_->size(), 0);
    // The wanted fibers visited in the order given: ordered by position
    // along a space-filling curve (the cloud's), the bins around one fiber
    // are mostly those around the last, where the bins' own order (rows)
    // sweeps through planes of them larger than the cache. The partners
    // reacted on that are not wanted, to reset after. Whatever stops the
    // call (a refusal, an allocation that fails) leaves no fiber marked
    // and no action kept for the next
    std::vector<std::size_t> places, partners;
    struct unmarkOnStop
    {
        std::vector<char>& wanted;
        std::vector<char>& reacted;
        std::vector<poleAction>& all;
        std::vector<std::size_t>& wantedInBin;
        const std::vector<std::size_t>& binOfPlace;
        const std::vector<std::size_t>& places;
        const std::vector<std::size_t>& partners;
        bool finished;

        ~unmarkOnStop()
        {
            for (std::size_t k = 0; !finished && k < places.size(); ++k)
            {
                wanted[places[k]] = 0;
                all[places[k]] = poleAction::zero();
                wantedInBin[binOfPlace[places[k]]] = 0;
            }
            for (std::size_t k = 0; !finished && k < partners.size(); ++k)
            {
                reacted[partners[k]] = 0;
                all[partners[k]] = poleAction::zero();
            }
        }
    } unmark
    {
        wanted, reacted, all, wantedInBin, binOfPlace_, places, partners,
        false
    };
    places.reserve(ids.size());
    const auto refuse = [](const std::string& why)
    {
        throw std::invalid_argument("periodicPoleSum: " + why);
    };
    for (const int id : ids)
    {
        const auto place = indexOf_.find(id);
        if (place == indexOf_.end())
        {
            refuse("fiber " + std::to_string(id) + " is not among its fibers");
        }
        const std::size_t i = place->second;
        if (wanted[i])
        {
            refuse("fiber " + std::to_string(id) + " asked for twice");
        }
        places.push_back(i);
        wanted[i] = 1;
        ++wantedInBin[binOfPlace_[i]];
    }
    for (std::size_t j = 0; shared && j < N; ++j)
    {
        if (bool(wanted[j]) != (processor_[j] == me_))
        {
            refuse
            (
                "the pairs across processors are shared only for the"
                " actions on all of this processor's fibers"
            );
        }
    }
    const auto evaluatedHere = [&](const std::size_t i, const std::size_t j)
    {
        if (wanted[j])
        {
            // From the first of the two in the bins' order, never itself
            return i < j;
        }
        if (!shared)
        {
            return true;
        }
        const bool even = (fibers_[i].id + fibers_[j].id) % 2 == 0;
        return even == (me_ < processor_[j]);
    };
    for (const std::size_t i : places)
    {
        const magneticFiber& f = fibers_[i];
        const auto poles = magneticCharges::poles
        (
            f.centre, f.axis, f.length, f.diameter, settings_.M, settings_.eH
        );
        const std::size_t ownBin = binOfPlace_[i];
        bins_->forBinsAround
        (
            f.centre, binReach,
            [&](const std::size_t bin, const vector3& shift)
            {
                // A bin before the fiber's own holds fibers placed before
                // it: where all are wanted, their pairs with it are
                // evaluated from them
                const std::size_t end = binStart_[bin + 1];
                if (bin < ownBin && wantedInBin[bin] == end - binStart_[bin])
                {
                    return;
                }
                const vector3 offset(shift - f.centre);
                for (std::size_t j = binStart_[bin]; j < end; ++j)
                {
                    if (evaluatedHere(i, j))
                    {
                        // The reaction where the partner's action is
                        // wanted, here or on its processor
                        const bool react = wanted[j] || shared;
                        if (react && !wanted[j] && !reacted[j])
                        {
                            partners.push_back(j);
                            reacted[j] = 1;
                        }
                        addPartner
                        (
                            f, poles, j, fibers_[j].centre + offset, range,
                            all[i], react ? &all[j] : nullptr
                        );
                    }
                }
            },
            range.outer
        );
    }
    for (const std::size_t i : places)
    {
        const magneticFiber& f = fibers_[i];
        addOwnImages
        (
            f,
            magneticCharges::poles
            (
                f.centre, f.axis, f.length, f.diameter, settings_.M,
                settings_.eH
            ),
            range, all[i]
        );
        all[i].stress += coupleStress(all[i].torque);
        actions.push_back(all[i]);
        all[i] = poleAction::zero();
        wanted[i] = 0;
        wantedInBin[binOfPlace_[i]] = 0;
    }
    std::sort(partners.begin(), partners.end());
    for (const std::size_t j : partners)
    {
        // The couple stress is linear in the torque: each part its own
        all[j].stress += coupleStress(all[j].torque);
        reactions.push_back({fibers_[j].id, processor_[j], all[j]});
        all[j] = poleAction::zero();
        reacted[j] = 0;
    }
    unmark.finished = true;
    return actions;
}


// ************************************************************************* //
