/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberMotionSystem.H"

#include "formatNumber.H"

#include <cmath>
#include <limits>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::fiberMotionSystem::fiberMotionSystem()
:
    A_(Eigen::Matrix<double, 6, 6>::Zero()),
    b_(Eigen::Matrix<double, 6, 1>::Zero()),
    factorised_(false)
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

    factorised_ = false;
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
    factorised_ = false;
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
    factorised_ = false;
    A_.bottomLeftCorner<3, 3>() += Kv;
    A_.bottomRightCorner<3, 3>() += Kw;
    b_.tail<3>() += T0;
}


void fiberCore::fiberMotionSystem::factorise() const
{
    if (factorised_)
    {
        return;
    }

    // Forces and torques differ by a length squared in scale: equilibrate
    // with the diagonal before judging singularity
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
        scale_(k) = 1/std::sqrt(a);
    }
    lu_.compute(scale_.asDiagonal()*A_*scale_.asDiagonal());

    // Singular to round-off: a reciprocal condition number (estimated in
    // the 1-norm) within a few round-offs of zero. The pivots alone can
    // miss it, partial pivoting not revealing the rank; the estimate, some
    // solves dearer than the solve, is taken where a pivot falls below a
    // millionth of the largest (a rank-deficient system's last pivot lies
    // at round-off), and a system whose pivots all stay above is solved
    const Eigen::Matrix<double, 6, 1> pivots =
        lu_.matrixLU().diagonal().cwiseAbs();
    const double rcond =
        pivots.minCoeff() < 1e-6*pivots.maxCoeff() ? lu_.rcond() : 1;
    if (!(rcond > 64*std::numeric_limits<double>::epsilon()))
    {
        throw std::runtime_error
        (
            "fiber motion system is singular to round-off (reciprocal"
            " condition number " + formatNumber(rcond) + ")"
        );
    }
    factorised_ = true;
}


void fiberCore::fiberMotionSystem::solve(vector3& v, vector3& omega) const
{
    const Eigen::Matrix<double, 6, 1> x = solveFor(b_);
    v = x.head<3>();
    omega = x.tail<3>();
}


bool fiberCore::fiberMotionSystem::solveWithStops
(
    const std::vector<pointStop>& stops,
    vector3& v,
    vector3& omega
) const
{
    // A unit normal force at stop k is the generalised force g_k = (n, r x n)
    // and its power over (v, omega) the stop's normal speed g_k . x
    const int m = int(stops.size());
    Eigen::Matrix<double, 6, Eigen::Dynamic> G(6, m);
    Eigen::VectorXd least(m);
    for (int k = 0; k < m; ++k)
    {
        G.col(k).head<3>() = stops[k].normal;
        G.col(k).tail<3>() = stops[k].lever.cross(stops[k].normal);
        least(k) = stops[k].leastSpeed;
    }
    const Eigen::Matrix<double, 6, 1> free = solveFor(b_);

    // Active set: the stops the free motion would pass (none: the free
    // motion, without the stops' mobility); drop a stop whose force would
    // pull, add one the others' forces push through
    std::vector<bool> active(m);
    bool passed = false;
    for (int k = 0; k < m; ++k)
    {
        active[k] = G.col(k).dot(free) < least(k);
        passed = passed || active[k];
    }
    if (!passed)
    {
        v = free.head<3>();
        omega = free.tail<3>();
        return false;
    }
    const Eigen::Matrix<double, 6, Eigen::Dynamic> mobility = solveFor(G);
    Eigen::Matrix<double, 6, 1> x = free;
    bool acting = false;
    for (int pass = 0; pass <= 2*m; ++pass)
    {
        std::vector<int> on;
        for (int k = 0; k < m; ++k)
        {
            if (active[k])
            {
                on.push_back(k);
            }
        }
        const int a = int(on.size());
        Eigen::MatrixXd S(a, a);
        Eigen::VectorXd rhs(a);
        for (int i = 0; i < a; ++i)
        {
            for (int j = 0; j < a; ++j)
            {
                S(i, j) = G.col(on[i]).dot(mobility.col(on[j]));
            }
            rhs(i) = least(on[i]) - G.col(on[i]).dot(free);
        }
        const Eigen::VectorXd f =
            a ? Eigen::VectorXd(S.fullPivLu().solve(rhs)) : Eigen::VectorXd();
        int pulling = -1;
        for (int i = 0; i < a; ++i)
        {
            if (f(i) < 0 && (pulling < 0 || f(i) < f(pulling)))
            {
                pulling = i;
            }
        }
        if (pulling >= 0)
        {
            active[on[pulling]] = false;
            continue;
        }
        x = free;
        for (int i = 0; i < a; ++i)
        {
            x += f(i)*mobility.col(on[i]);
        }
        acting = a > 0;
        bool added = false;
        for (int k = 0; k < m; ++k)
        {
            if (!active[k] && G.col(k).dot(x) < least(k) - 1e-12*std::abs(
                least(k)))
            {
                active[k] = added = true;
            }
        }
        if (!added)
        {
            break;
        }
    }
    v = x.head<3>();
    omega = x.tail<3>();
    return acting;
}


fiberCore::tensor3 fiberCore::fiberMotionSystem::heldDrag
(
    const tensor3& drag
) const
{
    // A uniform change du of the fluid velocity adds drag*du to the force
    // rows; the fiber answers with dv = (A^-1)_vv drag du
    Eigen::Matrix<double, 6, 3> rhs;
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
