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
    periodic_(periodic),
    n_{{0, 0, 0}}
{
    resize(minBinSize);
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

void fiberCore::periodicBins::resize(const double minBinSize)
{
    // Bins no smaller than minBinSize, and no more of them than maxBins
    double size = minBinSize;
    while
    (
        std::floor(L_(0)/size)*std::floor(L_(1)/size)*std::floor(L_(2)/size)
      > maxBins
    )
    {
        size *= 1.25;
    }
    std::array<int, 3> n;
    for (int d = 0; d < 3; ++d)
    {
        n[d] = std::max(1, int(std::floor(L_(d)/size)));
        binSize_(d) = L_(d)/n[d];
    }
    if (n == n_)
    {
        for (std::vector<int>& bin : bins_)
        {
            bin.clear();
        }
    }
    else
    {
        n_ = n;
        bins_.assign(std::size_t(n_[0])*n_[1]*n_[2], std::vector<int>());
    }
}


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
    std::vector<int> ids;
    neighbours(p, ids);
    return ids;
}


void fiberCore::periodicBins::neighbours
(
    const Eigen::Vector3d& p,
    std::vector<int>& ids
) const
{
    // The distinct bin coordinates around p in each direction
    std::array<std::array<int, 3>, 3> around;
    std::array<int, 3> count{{0, 0, 0}};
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
            const auto end = around[d].begin() + count[d];
            if (std::find(around[d].begin(), end, i) == end)
            {
                around[d][count[d]++] = i;
            }
        }
    }

    ids.clear();
    for (int c = 0; c < count[2]; ++c)
    {
        const int k = around[2][c];
        for (int b = 0; b < count[1]; ++b)
        {
            const int j = around[1][b];
            for (int a = 0; a < count[0]; ++a)
            {
                const std::vector<int>& bin =
                    bins_[around[0][a] + n_[0]*(j + n_[1]*k)];
                ids.insert(ids.end(), bin.begin(), bin.end());
            }
        }
    }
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
