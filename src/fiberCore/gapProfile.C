/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "gapProfile.H"

#include <algorithm>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

fiberCore::gapProfile::gapProfile
(
    const double zMin,
    const double height,
    const Eigen::Vector3d& bottom,
    const std::vector<Eigen::Vector3d>& layers,
    const Eigen::Vector3d& top
)
:
    slope_(0)
{
    if (!(height > 0) || layers.empty())
    {
        throw std::domain_error
        (
            "gapProfile: the gap needs a positive height and a layer"
        );
    }
    const double h = height/layers.size();
    z_.push_back(zMin);
    u_.push_back(bottom);
    for (std::size_t k = 0; k < layers.size(); ++k)
    {
        z_.push_back(zMin + (k + 0.5)*h);
        u_.push_back(layers[k]);
    }
    z_.push_back(zMin + height);
    u_.push_back(top);
    slope_ = slope(z_.front(), z_.back());
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::size_t fiberCore::gapProfile::piece(const double z) const
{
    const std::size_t k =
        std::upper_bound(z_.begin(), z_.end(), z) - z_.begin();
    return std::min(std::max<std::size_t>(k, 1), z_.size() - 1);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Eigen::Vector3d fiberCore::gapProfile::operator()(const double z) const
{
    if (z <= z_.front())
    {
        return u_.front();
    }
    if (z >= z_.back())
    {
        return u_.back();
    }
    const std::size_t k = piece(z);
    const double w = (z - z_[k - 1])/(z_[k] - z_[k - 1]);
    return (1 - w)*u_[k - 1] + w*u_[k];
}


double fiberCore::gapProfile::slope(const double z0, const double z1) const
{
    double steepest = 0;
    for (std::size_t k = piece(z0); k <= piece(z1); ++k)
    {
        steepest = std::max
        (
            steepest, (u_[k] - u_[k - 1]).norm()/(z_[k] - z_[k - 1])
        );
    }
    return steepest;
}


// ************************************************************************* //
