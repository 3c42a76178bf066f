/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "reachSearch.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

namespace
{

//- The reach of the typicalQuantile, and the largest
std::pair<double, double> typicalAndLargest
(
    const std::vector<double>& reaches,
    const double quantile
)
{
    if (reaches.empty())
    {
        return {0, 0};
    }
    std::vector<double> sorted(reaches);
    const std::size_t k = std::size_t(quantile*(sorted.size() - 1));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    return {sorted[k], *std::max_element(reaches.begin(), reaches.end())};
}

} // End anonymous namespace


std::pair<double, double> fiberCore::reachSearch::typicalAndFarthest
(
    const std::vector<double>& reaches,
    const double floor,
    const double base
)
{
    const std::pair<double, double> e =
        typicalAndLargest(reaches, typicalQuantile);
    // Where the farthest point would widen the bins by little, every
    // point is typical
    const bool little =
        std::max(floor, base + 2*e.second)
     <= widening*std::max(floor, base + 2*e.first);
    return little ? std::make_pair(e.second, e.second) : e;
}


double fiberCore::reachSearch::typicalBinSize
(
    const double floor,
    const double base,
    const std::pair<double, double>& e
)
{
    // Wide enough for two typical points, and for the farthest-reaching
    // point to search within periodicBins::maxReach bins (with a margin
    // for the rounding of the bins' width)
    return std::max
    (
        std::max(floor, base + 2*e.first),
        std::max(floor, base + 2*e.second)/periodicBins::maxReach
       *(1 + 1e-9)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::reachSearch::reachSearch
(
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L,
    const std::array<bool, 3>& periodic,
    const double floor,
    const double base,
    const std::vector<Eigen::Vector3d>& points,
    const std::vector<double>& reaches,
    const std::vector<bool>& wanted
)
:
    bins_
    (
        origin, L,
        typicalBinSize(floor, base, typicalAndFarthest(reaches, floor, base)),
        periodic
    )
{
    search(floor, base, points, reaches, wanted);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::reachSearch::search
(
    const double floor,
    const double base,
    const std::vector<Eigen::Vector3d>& points,
    const std::vector<double>& reaches,
    const std::vector<bool>& wanted
)
{
    const int n = int(points.size());
    if (int(reaches.size()) != n || int(wanted.size()) != n)
    {
        throw std::invalid_argument
        (
            "reachSearch: points, reaches and wanted differ in size"
        );
    }
    points_ = points;
    reach_ = typicalAndFarthest(reaches, floor, base);
    bins_.resize(typicalBinSize(floor, base, reach_));
    far_.assign(n, false);
    reachedBy_.resize(n);
    for (std::vector<int>& reached : reachedBy_)
    {
        reached.clear();
    }
    const double typical = reach_.first;
    // The bins that hold a wanted point: a far-reaching point that is not
    // wanted looks only in those
    std::vector<bool>& holdsWanted = holdsWanted_;
    holdsWanted.assign(bins_.size(), false);
    for (int i = 0; i < n; ++i)
    {
        far_[i] = reaches[i] > typical;
        bins_.insert(i, points[i]);
        if (wanted[i])
        {
            holdsWanted[bins_.binOf(points[i])] = true;
        }
    }

    // Each far-reaching point finds the points within reach of it: every
    // typical one, and the far-reaching ones that reach less far (a pair of
    // two once, from the side of the longer reach)
    const double binSize = bins_.smallestBinSize();
    std::vector<int>& seen = seen_;
    seen.assign(n, -1);
    auto within = [&](const int i, const int j)
    {
        const double r = std::max(floor, base + reaches[i] + reaches[j]);
        return bins_.minimumImage(points_[j] - points_[i]).squaredNorm()
            < r*r;
    };
    auto longer = [&](const int i, const int j)
    {
        return
            reaches[i] > reaches[j] || (reaches[i] == reaches[j] && i < j);
    };
    for (int f = 0; f < n; ++f)
    {
        if (!far_[f])
        {
            continue;
        }
        const double radius = std::max(floor, base + 2*reaches[f]);
        const int layers = std::max(1, int(std::ceil(radius/binSize)));
        bins_.forBinsAround
        (
            points_[f], layers,
            [&](const std::size_t bin, const Eigen::Vector3d&)
            {
                if (!wanted[f] && !holdsWanted[bin])
                {
                    return;
                }
                for (const int m : bins_.bin(bin))
                {
                    if
                    (
                        m == f || seen[m] == f
                     || (far_[m] && !longer(f, m)) || !within(f, m)
                    )
                    {
                        continue;
                    }
                    seen[m] = f;
                    if (wanted[m])
                    {
                        reachedBy_[m].push_back(f);
                    }
                    if (wanted[f])
                    {
                        reachedBy_[f].push_back(m);
                    }
                }
            }
        );
    }
}


std::vector<int> fiberCore::reachSearch::candidates(const int i) const
{
    std::vector<int> ids;
    candidates(i, ids);
    return ids;
}


void fiberCore::reachSearch::candidates
(
    const int i,
    std::vector<int>& ids
) const
{
    ids.clear();
    if (!far_[i])
    {
        bins_.neighbours(points_[i], ids);
        ids.erase
        (
            std::remove_if
            (
                ids.begin(), ids.end(),
                [&](const int m) { return m == i || far_[m]; }
            ),
            ids.end()
        );
    }
    ids.insert(ids.end(), reachedBy_[i].begin(), reachedBy_[i].end());
}


// ************************************************************************* //
