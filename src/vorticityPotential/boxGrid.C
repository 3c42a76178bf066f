/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "boxGrid.H"

#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::boxGrid::boxGrid
(
    const Eigen::Vector3d& L,
    const std::array<int, 3>& n
)
:
    n_(n),
    L_(L),
    h_(L.x()/n[0], L.y()/n[1], L.z()/n[2])
{
    if (n[0] < 1 || n[1] < 1 || n[2] < 2 || (L.array() <= 0).any())
    {
        throw std::invalid_argument
        (
            "boxGrid: needs positive lengths, at least one cell in x and y"
            " and two across the gap; got L = (" + std::to_string(L.x())
          + " " + std::to_string(L.y()) + " " + std::to_string(L.z())
          + "), n = (" + std::to_string(n[0]) + " " + std::to_string(n[1])
          + " " + std::to_string(n[2]) + ")"
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Eigen::Vector3d vorticityPotential::boxGrid::node
(
    const int i,
    const int j,
    const int k
) const
{
    return Eigen::Vector3d((i + 0.5)*h_.x(), (j + 0.5)*h_.y(), k*h_.z());
}


Eigen::Vector3d vorticityPotential::boxGrid::cellCentre
(
    const int i,
    const int j,
    const int k
) const
{
    return node(i, j, k) + Eigen::Vector3d(0, 0, 0.5*h_.z());
}


vorticityPotential::vectorGrid
vorticityPotential::boxGrid::nodeVectors() const
{
    const scalarGrid zero = scalarGrid::Zero(nNodes());
    return {zero, zero, zero};
}


vorticityPotential::vectorGrid
vorticityPotential::boxGrid::cellVectors() const
{
    const scalarGrid zero = scalarGrid::Zero(nCells());
    return {zero, zero, zero};
}


// ************************************************************************* //
