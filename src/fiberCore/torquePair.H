/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    A torque T on a fluid without torques, as a pair of opposite point
    forces: +(1/D) T x tau at +(D/2) tau and -(1/D) T x tau at -(D/2) tau
    from the fiber centre, tau = (T x z)/|T x z| for the fiber axis z (any
    unit tau normal to T when T is along z). Their moment is exactly T and
    their sum zero. (For T = -T_h this is the paper's pair for a fiber's
    hydrodynamic torque T_h.)

SourceFiles
    torquePair.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_torquePair_H
#define fiberCore_torquePair_H

#include <Eigen/Dense>

#include <array>

namespace fiberCore
{

struct pointForce
{
    //- Position relative to the fiber centre
    Eigen::Vector3d offset;
    Eigen::Vector3d force;
};


//- The pair for torque T on a fiber of axis z and diameter D; empty
//  forces for T = 0
std::array<pointForce, 2> torquePair
(
    const Eigen::Vector3d& T,
    const Eigen::Vector3d& z,
    double D
);


} // End namespace fiberCore

#endif

// ************************************************************************* //
