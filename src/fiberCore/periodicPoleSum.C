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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void fiberCore::periodicPoleSum::addSourcesOf
(
    const magneticFiber& f,
    const bool real,
    std::vector<magneticPole>& sources,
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
    // Images lie beyond one wall or the other
    const double middle = zMin() + 0.5*L_(2);
    for (int g = 0; g < nGroups; ++g)
    {
        first.push_back(sources.size());
        if (g == 0 && real)
        {
            for (const magneticPole& pole : poles)
            {
                sources.push_back({pole.position - f.centre, pole.charge});
            }
        }
        for (const magneticPole& image : images)
        {
            if (g == 1 + (image.position(2) > middle))
            {
                sources.push_back
                (
                    {image.position - f.centre, image.charge}
                );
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


void fiberCore::periodicPoleSum::addSources
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const magneticPole* sources,
    const std::size_t* first,
    const vector3& c,
    poleAction& action
) const
{
    // Each group's forces on the two poles, summed in locals, which the
    // compiler keeps in registers
    const double radius = 0.5*f.diameter;
    double stiffness = action.stiffness;
    std::array<vector3, 2> onPole{vector3::Zero(), vector3::Zero()};
    std::array<vector3, nGroups> ofGroup;
    for (int g = 0; g < nGroups; ++g)
    {
        vector3 F0(vector3::Zero()), F1(vector3::Zero());
        for (std::size_t b = first[g]; b < first[g + 1]; ++b)
        {
            const magneticPole charge
            {
                c + sources[b].position, sources[b].charge
            };
            F0 += magneticCharges::coulomb(poles[0], charge, radius, stiffness);
            F1 += magneticCharges::coulomb(poles[1], charge, radius, stiffness);
        }
        onPole[0] += F0;
        onPole[1] += F1;
        ofGroup[g] = F0 + F1;
    }

    // The stress: the pair's force over half the centres' separation, an
    // image's against its wall over the fiber's distance from the wall
    action.force += onPole[0] + onPole[1];
    action.torque +=
        (poles[0].position - f.centre).cross(onPole[0])
      + (poles[1].position - f.centre).cross(onPole[1]);
    action.stress +=
        pairVirial(0.5*(f.centre - c), ofGroup[0])
      + pairVirial(vector3(0, 0, f.centre(2) - zMin()), ofGroup[1])
      + pairVirial(vector3(0, 0, f.centre(2) - zMax()), ofGroup[2]);
    action.wallForces[0] += ofGroup[1];
    action.wallForces[1] += ofGroup[2];
    action.stiffness = stiffness;
    action.evaluations += 2*(first[nGroups] - first[0]);
}


void fiberCore::periodicPoleSum::addPartner
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const std::size_t j,
    const vector3& d,
    const pairRange& range,
    poleAction& action
) const
{
    const double distance2 = d.squaredNorm();
    if
    (
        distance2 >= range.inner*range.inner
     && (range.outer == 0 || distance2 < range.outer*range.outer)
    )
    {
        addSources
        (
            f, poles, sources_.data(), first_.data() + nGroups*j,
            f.centre + d, action
        );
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
    binSize_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::periodicPoleSum::setFibers
(
    const std::vector<magneticFiber>& fibers
)
{
    fibers_ = fibers;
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
        std::vector<std::size_t> bin;
        for (const magneticFiber& f : fibers_)
        {
            bin.push_back(bins_->binOf(f.centre));
        }
        std::vector<std::size_t> order(fibers_.size());
        for (std::size_t j = 0; j < order.size(); ++j)
        {
            order[j] = j;
        }
        std::stable_sort
        (
            order.begin(), order.end(),
            [&bin](std::size_t a, std::size_t b) { return bin[a] < bin[b]; }
        );
        binStart_.assign(bins_->size() + 1, 0);
        for (std::size_t j = 0; j < order.size(); ++j)
        {
            fibers_[j] = fibers[order[j]];
            ++binStart_[bin[order[j]] + 1];
        }
        for (std::size_t b = 0; b < bins_->size(); ++b)
        {
            binStart_[b + 1] += binStart_[b];
        }
    }

    sources_.clear();
    first_.clear();
    for (const magneticFiber& f : fibers_)
    {
        addSourcesOf(f, true, sources_, first_);
    }
    first_.push_back(sources_.size());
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
                            action
                        );
                    }
                }
            }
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
                            range, action
                        );
                    }
                }
            }
        }
    }

    // The fiber's own wall images (its real poles excluded)
    if (settings_.wallImages && range.inner == 0)
    {
        std::vector<magneticPole> images;
        std::vector<std::size_t> first;
        addSourcesOf(f, false, images, first);
        first.push_back(images.size());
        addSources(f, poles, images.data(), first.data(), f.centre, action);
    }

    action.stress += coupleStress(action.torque);
    return action;
}


// ************************************************************************* //
