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

std::array<fiberCore::pointForce, 4> fiberCore::torquePairs
(
    const Eigen::Vector3d& T,
    const Eigen::Vector3d& z,
    const double D
)
{
    std::array<pointForce, 4> forces;
    const double magT = T.norm();
    if (magT == 0)
    {
        forces.fill({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
        return forces;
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

    const Eigen::Vector3d halfT = 0.5*T;
    const std::array<Eigen::Vector3d, 2> levers{{tau, T.cross(tau)/magT}};
    for (int k = 0; k < 2; ++k)
    {
        const Eigen::Vector3d f = halfT.cross(levers[k])/D;
        forces[2*k] = {0.5*D*levers[k], f};
        forces[2*k + 1] = {-0.5*D*levers[k], -f};
    }
    return forces;
}


// ************************************************************************* //
