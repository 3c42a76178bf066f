/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "periodicBins.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::periodicBins::periodicBins
(
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L,
    const double minBinSize,
    const std::array<bool, 3>& periodic
)
:
    origin_(origin),
    L_(L),
    periodic_(periodic)
{
    // Bins no smaller than minBinSize, and no more of them than maxBins
    double size = minBinSize;
    while
    (
        std::floor(L(0)/size)*std::floor(L(1)/size)*std::floor(L(2)/size)
      > maxBins
    )
    {
        size *= 1.25;
    }
    for (int d = 0; d < 3; ++d)
    {
        n_[d] = std::max(1, int(std::floor(L(d)/size)));
        binSize_(d) = L(d)/n_[d];
    }
    bins_.resize(std::size_t(n_[0])*n_[1]*n_[2]);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

int fiberCore::periodicBins::coordinate(const Eigen::Vector3d& p, int d) const
{
    const int i = int(std::floor((p(d) - origin_(d))/binSize_(d)));
    return periodic_[d]
        ? ((i % n_[d]) + n_[d]) % n_[d]
        : std::min(std::max(i, 0), n_[d] - 1);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::periodicBins::insert(const int id, const Eigen::Vector3d& p)
{
    bins_[binOf(p)].push_back(id);
}


std::size_t fiberCore::periodicBins::binOf(const Eigen::Vector3d& p) const
{
    const int i = coordinate(p, 0), j = coordinate(p, 1), k = coordinate(p, 2);
    return i + std::size_t(n_[0])*(j + std::size_t(n_[1])*k);
}


std::vector<int>
fiberCore::periodicBins::neighbours(const Eigen::Vector3d& p) const
{
    // The distinct bin coordinates around p in each direction
    std::array<std::vector<int>, 3> around;
    for (int d = 0; d < 3; ++d)
    {
        const int c = coordinate(p, d);
        for (int offset = -1; offset <= 1; ++offset)
        {
            int i = c + offset;
            if (periodic_[d])
            {
                i = ((i % n_[d]) + n_[d]) % n_[d];
            }
            else if (i < 0 || i >= n_[d])
            {
                continue;
            }
            if (std::find(around[d].begin(), around[d].end(), i)
             == around[d].end())
            {
                around[d].push_back(i);
            }
        }
    }

    std::vector<int> ids;
    for (const int k : around[2])
    {
        for (const int j : around[1])
        {
            for (const int i : around[0])
            {
                const std::vector<int>& bin = bins_[i + n_[0]*(j + n_[1]*k)];
                ids.insert(ids.end(), bin.begin(), bin.end());
            }
        }
    }
    return ids;
}


double fiberCore::periodicBins::smallestBinSize() const
{
    double size = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 3; ++d)
    {
        if (n_[d] > 1)
        {
            size = std::min(size, binSize_(d));
        }
    }
    return size;
}


Eigen::Vector3d
fiberCore::periodicBins::minimumImage(const Eigen::Vector3d& d) const
{
    Eigen::Vector3d image(d);
    for (int c = 0; c < 3; ++c)
    {
        if (periodic_[c])
        {
            image(c) -= L_(c)*std::round(d(c)/L_(c));
        }
    }
    return image;
}


// ************************************************************************* //
