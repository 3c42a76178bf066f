/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    A fiber's stresslet S given to the fluid as three force dipoles along
    S's principal axes e_k (eigenvalues s_k): -(s_k/d) e_k at +(d/2) e_k
    and +(s_k/d) e_k at -(d/2) e_k from the centre, d the arm. Their sum
    and their moment vanish, and their first moment, sum f x^T, is -S: the
    fluid receives the opposite of the fiber's first moment of traction,
    as it receives -F and -T. Spread by a kernel that reproduces linear
    functions (cloud-in-cell), the cells' first moment is exactly -S too.
    Only S's symmetric part counts.

SourceFiles
    stressletDipoles.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_stressletDipoles_H
#define fiberCore_stressletDipoles_H

#include "torquePair.H"

namespace fiberCore
{

//- The dipoles for stresslet S with arm d; zero forces for S = 0
std::array<pointForce, 6> stressletDipoles
(
    const Eigen::Matrix3d& S,
    double d
);

} // End namespace fiberCore

#endif

// ************************************************************************* //
