/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "stressletDipoles.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::array<fiberCore::pointForce, 6> fiberCore::stressletDipoles
(
    const Eigen::Matrix3d& S,
    const double d
)
{
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal
    (
        0.5*(S + S.transpose())
    );
    std::array<pointForce, 6> dipoles;
    for (int k = 0; k < 3; ++k)
    {
        const Eigen::Vector3d e = principal.eigenvectors().col(k);
        const Eigen::Vector3d f = (principal.eigenvalues()(k)/d)*e;
        dipoles[2*k] = pointForce{0.5*d*e, -f};
        dipoles[2*k + 1] = pointForce{-0.5*d*e, f};
    }
    return dipoles;
}


// ************************************************************************* //
