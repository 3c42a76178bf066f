/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "subStepGrid.H"

#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

double fiberCore::solvesOn(const std::vector<int>& asking, const int n)
{
    double count = 0;
    for (int own = 0; own < int(asking.size()); ++own)
    {
        // Strides of n/own sub-steps, the last cut at the step's end
        const int stride = std::max(n/std::max(own, 1), 1);
        count += double(asking[own])*((n + stride - 1)/stride);
    }
    return count;
}


int fiberCore::sharedSubSteps
(
    const std::vector<int>& asking,
    const int left,
    const int most,
    const double nAll,
    const double moveCost
)
{
    const long total = std::accumulate(asking.begin(), asking.end(), 0L);
    int median = 0;
    long below = 0;
    for (int own = 0; own < int(asking.size()); ++own)
    {
        below += asking[own];
        if (2*below >= total)
        {
            median = own;
            break;
        }
    }
    if (median < 1 || median >= left)
    {
        return left;
    }
    const int finer = (left + median - 1)/median*median;
    auto cost = [&](const int n)
    {
        return solvesOn(asking, n) + n*nAll*moveCost;
    };
    return finer <= most && cost(finer) < cost(left) ? finer : left;
}


// ************************************************************************* //
