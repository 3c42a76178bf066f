/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "torquePair.H"

#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::array<fiberCore::pointForce, 2> fiberCore::torquePair
(
    const Eigen::Vector3d& T,
    const Eigen::Vector3d& z,
    const double D
)
{
    const double magT = T.norm();
    if (magT == 0)
    {
        return {{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                 {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}}};
    }

    Eigen::Vector3d tau = T.cross(z);
    if (tau.norm() < 1e-12*magT)
    {
        // T along the axis: any direction normal to T
        tau = T.cross
        (
            std::abs(T(0)) < 0.5*magT
          ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(0, 1, 0)
        );
    }
    tau.normalize();

    const Eigen::Vector3d f = T.cross(tau)/D;
    return {{{0.5*D*tau, f}, {-0.5*D*tau, -f}}};
}


// ************************************************************************* //
