/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    Conversions between OpenFOAM's vector and tensor and the Eigen types of
    the fiberCore kernels.

\*---------------------------------------------------------------------------*/

#ifndef eigenConversion_H
#define eigenConversion_H

#include "tensor.H"
#include "vector2D.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline Eigen::Vector3d toEigen(const vector& v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}


inline vector toFoam(const Eigen::Vector3d& v)
{
    return vector(v(0), v(1), v(2));
}


inline vector2D toFoam(const Eigen::Vector2d& v)
{
    return vector2D(v(0), v(1));
}


//- Row i, column j of T is T(i, j)
inline Eigen::Matrix3d toEigen(const tensor& T)
{
    Eigen::Matrix3d M;
    M << T.xx(), T.xy(), T.xz(),
         T.yx(), T.yy(), T.yz(),
         T.zx(), T.zy(), T.zz();
    return M;
}


inline tensor toFoam(const Eigen::Matrix3d& M)
{
    return tensor
    (
        M(0, 0), M(0, 1), M(0, 2),
        M(1, 0), M(1, 1), M(1, 2),
        M(2, 0), M(2, 1), M(2, 2)
    );
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
