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


fiberCore::periodicBins fiberCore::reachSearch::typicalBins
(
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L,
    const std::array<bool, 3>& periodic,
    const double floor,
    const double base,
    const std::pair<double, double>& e
)
{
    // Wide enough for two typical points, and for the farthest-reaching
    // point to search within periodicBins::maxReach bins (with a margin
    // for the rounding of the bins' width)
    const double size = std::max
    (
        std::max(floor, base + 2*e.first),
        std::max(floor, base + 2*e.second)/periodicBins::maxReach
       *(1 + 1e-9)
    );
    return periodicBins(origin, L, size, periodic);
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
    points_(points),
    reach_(typicalAndFarthest(reaches, floor, base)),
    far_(points.size(), false),
    bins_(typicalBins(origin, L, periodic, floor, base, reach_)),
    reachedBy_(points.size())
{
    const int n = int(points.size());
    if (int(reaches.size()) != n || int(wanted.size()) != n)
    {
        throw std::invalid_argument
        (
            "reachSearch: points, reaches and wanted differ in size"
        );
    }
    const double typical = reach_.first;
    // The bins that hold a wanted point: a far-reaching point that is not
    // wanted looks only in those
    std::vector<bool> holdsWanted(bins_.size(), false);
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
    std::vector<int> seen(n, -1);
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<int> fiberCore::reachSearch::candidates(const int i) const
{
    std::vector<int> ids;
    if (!far_[i])
    {
        ids = bins_.neighbours(points_[i]);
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
    return ids;
}


// ************************************************************************* //
