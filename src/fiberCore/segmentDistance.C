/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "segmentDistance.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

double clamp(const double x, const double halfLength)
{
    return std::min(std::max(x, -halfLength), halfLength);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

fiberCore::closestPoints fiberCore::segmentDistance
(
    const Eigen::Vector3d& ci,
    const Eigen::Vector3d& zi,
    const double li,
    const Eigen::Vector3d& cj,
    const Eigen::Vector3d& zj,
    const double lj
)
{
    // Minimise |r + s zi - t zj|^2, r = ci - cj:
    //     s = t b - c,  t = f + s b
    const Eigen::Vector3d r = ci - cj;
    const double hi = 0.5*li, hj = 0.5*lj;
    const double b = zi.dot(zj);
    const double c = zi.dot(r);
    const double f = zj.dot(r);
    const double denominator = 1 - b*b;

    double s;
    if (denominator > 1e-12)
    {
        s = clamp((b*f - c)/denominator, hi);
    }
    else
    {
        // Parallel: j spans [-c - hj, -c + hj] along i's axis; the middle
        // of the overlap, or the end nearest to j without overlap
        const double lo = std::max(-hi, -c - hj);
        const double up = std::min(hi, -c + hj);
        s = clamp(0.5*(lo + up), hi);
    }
    const double t = clamp(f + s*b, hj);
    s = clamp(t*b - c, hi);

    return {s, t, (cj + t*zj) - (ci + s*zi)};
}


// ************************************************************************* //
