/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "boxKernel.H"

#include "formatNumber.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Lower cell index (unwrapped) and the upper cell's weight in one direction
struct weights1D
{
    int lower;
    double upper;
};

weights1D linearWeights(const double s, const int n, const bool periodic)
{
    // s: position in cell units from the first cell centre
    int lower = int(std::floor(s));
    if (!periodic)
    {
        // Beyond the outer centres: extrapolate from the two wall cells
        lower = std::min(std::max(lower, 0), n - 2);
    }
    return {lower, s - lower};
}

int wrap(const int i, const int n)
{
    return ((i % n) + n) % n;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::boxKernel::boxKernel
(
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L,
    const std::array<int, 3>& n,
    const std::array<bool, 3>& periodic
)
:
    origin_(origin),
    n_(n),
    periodic_(periodic)
{
    for (int d = 0; d < 3; ++d)
    {
        if (n[d] < (periodic[d] ? 1 : 2) || !(L(d) > 0))
        {
            throw std::domain_error
            (
                "boxKernel: direction " + std::to_string(d) + " has "
              + std::to_string(n[d]) + " cells (a wall-bounded direction"
                " needs at least 2) and length " + formatNumber(L(d))
            );
        }
        spacing_(d) = L(d)/n[d];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::boxKernel::stencil
fiberCore::boxKernel::weights(const Eigen::Vector3d& p) const
{
    std::array<weights1D, 3> w;
    for (int d = 0; d < 3; ++d)
    {
        const double s = (p(d) - origin_(d))/spacing_(d) - 0.5;
        w[d] = linearWeights(s, n_[d], periodic_[d]);
    }

    stencil result;
    int entry = 0;
    for (int k = 0; k < 2; ++k)
    {
        for (int j = 0; j < 2; ++j)
        {
            for (int i = 0; i < 2; ++i)
            {
                const std::array<int, 3> corner{i, j, k};
                kernelWeight& cell = result[entry++];
                cell.weight = 1;
                for (int d = 0; d < 3; ++d)
                {
                    const int index = w[d].lower + corner[d];
                    cell.ijk[d] = wrap(index, n_[d]);
                    cell.centre(d) = origin_(d) + (index + 0.5)*spacing_(d);
                    cell.weight *=
                        corner[d] ? w[d].upper : 1 - w[d].upper;
                }
            }
        }
    }
    return result;
}


fiberCore::boxKernel::stencil
fiberCore::boxKernel::dominatingWeights(const Eigen::Vector3d& p) const
{
    stencil result(weights(p));
    double sum = 0;
    for (const kernelWeight& c : result)
    {
        sum += std::abs(c.weight);
    }
    for (kernelWeight& c : result)
    {
        c.weight = std::abs(c.weight)*sum;
    }
    return result;
}


// ************************************************************************* //
