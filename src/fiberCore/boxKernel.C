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
    // In each direction the two cells' wrapped index, unwrapped centre and
    // weight
    std::array<std::array<int, 2>, 3> index;
    std::array<std::array<double, 2>, 3> centre, weight;
    for (int d = 0; d < 3; ++d)
    {
        const double s = (p(d) - origin_(d))/spacing_(d) - 0.5;
        const weights1D w = linearWeights(s, n_[d], periodic_[d]);
        for (int corner = 0; corner < 2; ++corner)
        {
            const int i = w.lower + corner;
            index[d][corner] = wrap(i, n_[d]);
            centre[d][corner] = origin_(d) + (i + 0.5)*spacing_(d);
        }
        weight[d] = {1 - w.upper, w.upper};
    }

    stencil result;
    int entry = 0;
    for (int k = 0; k < 2; ++k)
    {
        for (int j = 0; j < 2; ++j)
        {
            for (int i = 0; i < 2; ++i)
            {
                kernelWeight& cell = result[entry++];
                cell.ijk = {index[0][i], index[1][j], index[2][k]};
                cell.centre =
                    Eigen::Vector3d(centre[0][i], centre[1][j], centre[2][k]);
                cell.weight = weight[0][i]*weight[1][j]*weight[2][k];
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
