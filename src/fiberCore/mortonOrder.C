/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "mortonOrder.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

constexpr int bitsPerSide = 21;

//- The lowest 21 bits of i, each moved to every third place
std::uint64_t spread(std::uint64_t i)
{
    i &= (std::uint64_t(1) << bitsPerSide) - 1;
    i = (i | i << 32) & 0x1f00000000ffffULL;
    i = (i | i << 16) & 0x1f0000ff0000ffULL;
    i = (i | i << 8) & 0x100f00f00f00f00fULL;
    i = (i | i << 4) & 0x10c30c30c30c30c3ULL;
    i = (i | i << 2) & 0x1249249249249249ULL;
    return i;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

std::uint64_t fiberCore::mortonKey
(
    const Eigen::Vector3d& p,
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L
)
{
    const double steps = double(std::uint64_t(1) << bitsPerSide);
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d)
    {
        const double s = std::floor((p(d) - origin(d))/L(d)*steps);
        key |= spread(std::uint64_t(std::min(std::max(s, 0.0), steps - 1)))
            << d;
    }
    return key;
}


// ************************************************************************* //
