/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    A torque T on a fluid without torques, as a pure couple of point
    forces: two orthogonal pairs, each carrying T/2. With tau1 = (T x z)/
    |T x z| for the fiber axis z (any unit vector normal to T when T is
    along z) and tau2 = (T/|T|) x tau1, pair k puts +-(1/D) (T/2) x tau_k
    at +-(D/2) tau_k from the fiber centre. Their sum is zero, their moment
    exactly T, and their first moment sum f x^T is the antisymmetric
    1/2 [T]x alone. A single pair (the paper's, for T = -T_h of a fiber's
    hydrodynamic torque T_h) has the moment T too, but its first moment
    (T x tau) tau^T also has a symmetric part as large: it would give the
    fluid a stresslet the fiber does not have.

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


//- The two pairs for torque T on a fiber of axis z and diameter D; zero
//  forces for T = 0
std::array<pointForce, 4> torquePairs
(
    const Eigen::Vector3d& T,
    const Eigen::Vector3d& z,
    double D
);


} // End namespace fiberCore

#endif

// ************************************************************************* //
