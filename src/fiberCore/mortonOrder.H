/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    The place of a point on the Morton (Z-order) curve through a box: its
    coordinates in 2^21 steps per side, their bits interleaved. Points in
    order of their keys fill the box block by block (each octant before
    the next, recursively), so that points near each other in the order
    lie near each other in space, in every direction: a pair sum over
    points in that order keeps its working set to the neighbours of a
    compact block, where an order along rows spans whole planes.

SourceFiles
    mortonOrder.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_mortonOrder_H
#define fiberCore_mortonOrder_H

#include <Eigen/Dense>

#include <cstdint>

namespace fiberCore
{

//- The key of p in the box from origin with sides L (outside it: the
//  nearest face's)
std::uint64_t mortonKey
(
    const Eigen::Vector3d& p,
    const Eigen::Vector3d& origin,
    const Eigen::Vector3d& L
);

} // End namespace fiberCore

#endif

// ************************************************************************* //
