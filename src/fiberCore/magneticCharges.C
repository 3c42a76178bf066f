/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "magneticCharges.H"
#include "formatNumber.H"

#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double fiberCore::magneticCharges::demagnetisationFactor(const double r)
{
    if (!(r >= 1))
    {
        throw std::domain_error
        (
            "demagnetisation factor: aspect ratio " + formatNumber(r)
          + " is below 1"
        );
    }
    const double e2 = 1 - 1/(r*r);
    if (e2 < 1e-2)
    {
        // Near the sphere the closed form cancels: its series,
        // N = 1/3 - sum_k 2 e^(2k)/((2k + 1)(2k + 3))
        double N = 1.0/3, power = 1;
        for (int k = 1; k < 12; ++k)
        {
            power *= e2;
            N -= 2*power/((2*k + 1)*(2*k + 3));
        }
        return N;
    }
    const double e = std::sqrt(e2);
    return (1 - e2)/(e2*e)*(0.5*std::log((1 + e)/(1 - e)) - e);
}


double fiberCore::magneticCharges::linearMagnetisation
(
    const double chi,
    const double H0,
    const double aspectRatio,
    const double Ms
)
{
    const double M =
        chi*H0/(1 + demagnetisationFactor(aspectRatio)*chi);
    return Ms > 0 ? std::min(M, Ms) : M;
}


std::array<fiberCore::magneticPole, 2> fiberCore::magneticCharges::poles
(
    const Eigen::Vector3d& c,
    const Eigen::Vector3d& z,
    const double l,
    const double D,
    const double M,
    const Eigen::Vector3d& eH
)
{
    const double q = M*0.25*M_PI*D*D*z.dot(eH);
    return {{{c + 0.5*l*z, q}, {c - 0.5*l*z, -q}}};
}


void fiberCore::magneticCharges::addWallImages
(
    const magneticPole& p,
    const double zMin,
    const double zMax,
    const int reflections,
    std::vector<magneticPole>& images
)
{
    const double H = zMax - zMin;
    const double z = p.position(2);
    for (int n = -reflections - 1; n <= reflections + 1; ++n)
    {
        // Mirrored: -q at 2 zMin - z + 2nH (n = 0: the bottom wall's image,
        // n = 1: the top wall's), then the images of images
        const int order = n > 0 ? 2*n - 1 : 1 - 2*n;
        if (order <= 2*reflections + 1)
        {
            magneticPole image{p.position, -p.charge};
            image.position(2) = 2*zMin - z + 2*n*H;
            images.push_back(image);
        }
        // Translated: +q at z + 2nH (n != 0), reached by two reflections
        if (n != 0 && 2*std::abs(n) <= 2*reflections + 1)
        {
            magneticPole image{p.position, p.charge};
            image.position(2) = z + 2*n*H;
            images.push_back(image);
        }
    }
}


double fiberCore::magneticCharges::fieldTorqueScale
(
    const double l,
    const double D,
    const double M,
    const double H0
)
{
    return mu0*M*0.25*M_PI*D*D*l*H0;
}


Eigen::Vector3d fiberCore::magneticCharges::fieldTorque
(
    const Eigen::Vector3d& z,
    const double l,
    const double D,
    const double M,
    const double H0,
    const Eigen::Vector3d& eH
)
{
    return fieldTorqueScale(l, D, M, H0)*z.dot(eH)*z.cross(eH);
}


Eigen::Matrix3d fiberCore::magneticCharges::fieldTorqueGradient
(
    const Eigen::Vector3d& z,
    const double l,
    const double D,
    const double M,
    const double H0,
    const Eigen::Vector3d& eH
)
{
    // T = c (z.e)(z x e): dT = c [(z x e) e^T - (z.e) [e]x] dz
    return fieldTorqueScale(l, D, M, H0)
       *(z.cross(eH)*eH.transpose() - z.dot(eH)*crossMatrix(eH));
}


void fiberCore::magneticCharges::addFieldTorque
(
    fiberMotionSystem& system,
    const Eigen::Vector3d& zLaw,
    const axisLinearisation& axis,
    const double l,
    const double D,
    const double M,
    const double H0,
    const Eigen::Vector3d& eH
)
{
    // dz = lever (omega - omegaRef) x z0 = -lever [z0]x (omega - omegaRef):
    // T = T(zLaw) - Kw (omega - omegaRef), Kw = lever dT/dz [z0]x
    const Eigen::Matrix3d Kw = axis.lever
       *fieldTorqueGradient(zLaw, l, D, M, H0, eH)*crossMatrix(axis.z0);
    system.addLinearTorque
    (
        Eigen::Matrix3d::Zero(),
        Kw,
        fieldTorque(zLaw, l, D, M, H0, eH) + Kw*axis.omegaRef
    );
}


// ************************************************************************* //
