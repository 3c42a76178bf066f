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

std::vector<fiberCore::periodicPoleSum::chargeSource>
fiberCore::periodicPoleSum::sourcesOf
(
    const magneticFiber& f,
    const bool real
) const
{
    // The images of the centre, in the order of each pole's images, are
    // the centres of the image fibers
    std::vector<magneticPole> centres;
    if (settings_.wallImages)
    {
        magneticCharges::addWallImages
        (
            {f.centre, 1}, zMin(), zMax(), settings_.reflections, centres
        );
    }

    std::vector<chargeSource> sources;
    for
    (
        const magneticPole& pole
      : magneticCharges::poles
        (
            f.centre, f.axis, f.length, f.diameter, settings_.M, settings_.eH
        )
    )
    {
        if (real)
        {
            sources.push_back
            (
                {{pole.position - f.centre, pole.charge}, vector3::Zero()}
            );
        }
        if (!settings_.wallImages)
        {
            continue;
        }
        std::vector<magneticPole> images;
        magneticCharges::addWallImages
        (
            pole, zMin(), zMax(), settings_.reflections, images
        );
        for (std::size_t k = 0; k < images.size(); ++k)
        {
            sources.push_back
            (
                {
                    {images[k].position - f.centre, images[k].charge},
                    centres[k].position - f.centre
                }
            );
        }
    }
    return sources;
}


fiberCore::vector3 fiberCore::periodicPoleSum::minimumImage
(
    const vector3& d
) const
{
    vector3 nearest(d);
    for (int c = 0; c < 2; ++c)
    {
        nearest(c) -= L_(c)*std::round(d(c)/L_(c));
    }
    return nearest;
}


void fiberCore::periodicPoleSum::addSources
(
    const magneticFiber& f,
    const std::array<magneticPole, 2>& poles,
    const chargeSource* begin,
    const chargeSource* end,
    const vector3& c,
    poleAction& action
) const
{
    // Summed in locals, which the compiler keeps in registers
    const double radius = 0.5*f.diameter;
    vector3 F(vector3::Zero()), T(vector3::Zero());
    tensor3 W(tensor3::Zero());
    std::array<vector3, 2> walls{vector3::Zero(), vector3::Zero()};
    double stiffness = action.stiffness;
    for (const chargeSource* b = begin; b != end; ++b)
    {
        const magneticPole charge{c + b->pole.position, b->pole.charge};
        vector3 Fb(vector3::Zero());
        for (const magneticPole& a : poles)
        {
            const vector3 Fab
            (
                magneticCharges::coulomb(a, charge, radius, stiffness)
            );
            Fb += Fab;
            T += (a.position - f.centre).cross(Fab);
        }
        F += Fb;
        const double z = charge.position(2);
        if (z < zMin() || z > zMax())
        {
            walls[z > zMax()] += Fb;
            const double wall = z > zMax() ? zMax() : zMin();
            W += pairVirial(vector3(0, 0, f.centre(2) - wall), Fb);
        }
        else
        {
            W += pairVirial(0.5*(f.centre - c - b->owner), Fb);
        }
    }
    action.force += F;
    action.torque += T;
    action.stress += W;
    action.wallForces[0] += walls[0];
    action.wallForces[1] += walls[1];
    action.stiffness = stiffness;
    action.evaluations += 2*(end - begin);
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
    const double distance = d.norm();
    if
    (
        distance >= range.inner
     && (range.outer == 0 || distance < range.outer)
    )
    {
        addSources
        (
            f, poles, sources_.data() + first_[j],
            sources_.data() + first_[j + 1], f.centre + d, action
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
    L_(L)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::periodicPoleSum::setFibers
(
    const std::vector<magneticFiber>& fibers
)
{
    fibers_ = fibers;
    sources_.clear();
    first_.assign(1, 0);
    for (const magneticFiber& f : fibers_)
    {
        const std::vector<chargeSource> own(sourcesOf(f, true));
        sources_.insert(sources_.end(), own.begin(), own.end());
        first_.push_back(sources_.size());
    }

    bins_.reset();
    const double cutoff = settings_.cutoff;
    if (cutoff > 0 && cutoff < 0.5*std::min(L_(0), L_(1)))
    {
        bins_.reset(new periodicBins(origin_, L_, cutoff, {true, true, false}));
        for (std::size_t j = 0; j < fibers_.size(); ++j)
        {
            bins_->insert(int(j), fibers_[j].centre);
        }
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
        for (const int j : bins_->neighbours(f.centre))
        {
            if (fibers_[j].id != f.id)
            {
                addPartner
                (
                    f, poles, j, minimumImage(fibers_[j].centre - f.centre),
                    range, action
                );
            }
        }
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
        const std::vector<chargeSource> images(sourcesOf(f, false));
        addSources
        (
            f, poles, images.data(), images.data() + images.size(), f.centre,
            action
        );
    }

    action.stress += coupleStress(action.torque);
    return action;
}


// ************************************************************************* //
