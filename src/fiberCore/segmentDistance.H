/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    Closest points of two fiber axes, the segments c_i + s z_i with
    |s| <= l_i/2 (unit z_i). Returns the axial coordinates s_ij, s_ji from
    the centres and g_ij = x_j - x_i joining the closest points (from i to
    j). For parallel segments that overlap along the axis, the middle of the
    overlap is taken, so the result is unique and continuous.

SourceFiles
    segmentDistance.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_segmentDistance_H
#define fiberCore_segmentDistance_H

#include <Eigen/Dense>

namespace fiberCore
{

struct closestPoints
{
    //- Axial coordinate of the closest point on i, and on j
    double si, sj;

    //- From the closest point on i to the closest point on j
    Eigen::Vector3d g;
};


closestPoints segmentDistance
(
    const Eigen::Vector3d& ci,
    const Eigen::Vector3d& zi,
    double li,
    const Eigen::Vector3d& cj,
    const Eigen::Vector3d& zj,
    double lj
);


} // End namespace fiberCore

#endif

// ************************************************************************* //
