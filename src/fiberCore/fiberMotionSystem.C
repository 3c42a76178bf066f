/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberMotionSystem.H"

#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::fiberMotionSystem::fiberMotionSystem()
:
    A_(Eigen::Matrix<double, 6, 6>::Zero()),
    b_(Eigen::Matrix<double, 6, 1>::Zero())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fiberCore::fiberMotionSystem::addInertia
(
    const fiberShape& shape,
    const vector3& z0,
    const vector3& v0,
    const vector3& omega0,
    const double dt
)
{
    const double m = shape.mass();
    const tensor3 I0 = shape.inertia(z0);
    const vector3 zDot = omega0.cross(z0);
    const tensor3 IDot0 =
        (shape.inertiaParallel() - shape.inertiaPerpendicular())
       *(zDot*z0.transpose() + z0*zDot.transpose());

    A_.topLeftCorner<3, 3>() += (m/dt)*tensor3::Identity();
    A_.bottomRightCorner<3, 3>() += IDot0 + I0/dt;
    b_.head<3>() += (m/dt)*v0;
    b_.tail<3>() += I0*omega0/dt;
}


void fiberCore::fiberMotionSystem::addForce(const vector3& F)
{
    b_.head<3>() += F;
}


void fiberCore::fiberMotionSystem::addTorque(const vector3& T)
{
    b_.tail<3>() += T;
}


void fiberCore::fiberMotionSystem::addLinearForce
(
    const tensor3& Kv,
    const tensor3& Kw,
    const vector3& F0
)
{
    A_.topLeftCorner<3, 3>() += Kv;
    A_.topRightCorner<3, 3>() += Kw;
    b_.head<3>() += F0;
}


void fiberCore::fiberMotionSystem::addLinearTorque
(
    const tensor3& Kv,
    const tensor3& Kw,
    const vector3& T0
)
{
    A_.bottomLeftCorner<3, 3>() += Kv;
    A_.bottomRightCorner<3, 3>() += Kw;
    b_.tail<3>() += T0;
}


Eigen::Matrix<double, 6, Eigen::Dynamic>
fiberCore::fiberMotionSystem::solveFor
(
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& rhs
) const
{
    // Forces and torques differ by a length squared in scale: equilibrate
    // with the diagonal before judging singularity
    Eigen::Matrix<double, 6, 1> scale;
    for (int k = 0; k < 6; ++k)
    {
        const double a = std::abs(A_(k, k));
        if (!(a > 0) || !std::isfinite(a))
        {
            throw std::runtime_error
            (
                "fiber motion system is singular: a fiber has neither"
                " inertia nor hydrodynamic resistance"
            );
        }
        scale(k) = 1/std::sqrt(a);
    }
    const Eigen::Matrix<double, 6, 6> S =
        scale.asDiagonal()*A_*scale.asDiagonal();
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(S);
    if (!lu.isInvertible())
    {
        throw std::runtime_error("fiber motion system is singular");
    }
    return scale.asDiagonal()*lu.solve(scale.asDiagonal()*rhs);
}


void fiberCore::fiberMotionSystem::solve(vector3& v, vector3& omega) const
{
    const Eigen::Matrix<double, 6, 1> x = solveFor(b_);
    v = x.head<3>();
    omega = x.tail<3>();
}


fiberCore::tensor3 fiberCore::fiberMotionSystem::heldDrag
(
    const tensor3& drag
) const
{
    // A uniform change du of the fluid velocity adds drag*du to the force
    // rows; the fiber answers with dv = (A^-1)_vv drag du
    Eigen::Matrix<double, 6, Eigen::Dynamic> rhs(6, 3);
    rhs.topRows<3>() = drag;
    rhs.bottomRows<3>().setZero();
    const tensor3 dvdu = solveFor(rhs).topRows<3>();
    return drag*(tensor3::Identity() - dvdu);
}


fiberCore::tensor3 fiberCore::crossMatrix(const vector3& a)
{
    tensor3 A;
    A << 0, -a.z(), a.y(),
         a.z(), 0, -a.x(),
         -a.y(), a.x(), 0;
    return A;
}


double fiberCore::largestSymmetricEigenvalue(const tensor3& T)
{
    Eigen::SelfAdjointEigenSolver<tensor3> solver;
    solver.computeDirect(0.5*(T + T.transpose()), Eigen::EigenvaluesOnly);
    return solver.eigenvalues().maxCoeff();
}


fiberCore::vector3 fiberCore::rotateAxis
(
    const vector3& z,
    const vector3& omega,
    const double dt
)
{
    const double magOmega = omega.norm();
    if (magOmega*dt == 0)
    {
        return z.normalized();
    }
    const vector3 k = omega/magOmega;
    const double angle = magOmega*dt;
    const vector3 rotated =
        z*std::cos(angle) + k.cross(z)*std::sin(angle)
      + k*k.dot(z)*(1 - std::cos(angle));
    return rotated.normalized();
}


// ************************************************************************* //
