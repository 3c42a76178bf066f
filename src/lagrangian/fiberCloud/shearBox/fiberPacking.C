/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberPacking.H"
#include "eigenConversion.H"
#include "segmentDistance.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberPacking::fiberPacking
(
    const shearBox& box,
    const scalar length,
    const scalar diameter
)
:
    box_(box),
    length_(length),
    diameter_(diameter),
    bins_
    (
        toEigen(box.origin()),
        toEigen(box.L()),
        length + diameter,
        {true, true, false}
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fiberPacking::wallClearance(const fiberPlacement& p) const
{
    return box_.wallClearance
    (
        p.first(), p.second()/mag(p.second()), length_, diameter_
    );
}


Foam::label Foam::fiberPacking::overlapping(const fiberPlacement& p) const
{
    const Eigen::Vector3d c(toEigen(p.first()));
    const Eigen::Vector3d z(toEigen(p.second()/mag(p.second())));

    for (const int j : bins_.neighbours(c))
    {
        const Eigen::Vector3d cj
        (
            c + bins_.minimumImage(toEigen(placed_[j].first()) - c)
        );
        const Eigen::Vector3d zj
        (
            toEigen(placed_[j].second()/mag(placed_[j].second()))
        );
        const fiberCore::closestPoints cp =
            fiberCore::segmentDistance(c, z, length_, cj, zj, length_);
        if (cp.g.norm() < diameter_)
        {
            return j;
        }
    }
    return -1;
}


void Foam::fiberPacking::add(const fiberPlacement& p)
{
    bins_.insert(placed_.size(), toEigen(p.first()));
    placed_.append(p);
}


// ************************************************************************* //
