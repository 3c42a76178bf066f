/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::gapProfile

Description
    A velocity profile across the gap between two walls: piecewise linear
    in z through the walls' velocities and n layer values at the centres of
    n equal layers (the plane averages of a uniform grid's cells), constant
    beyond the walls. Its Lipschitz constant, the largest slope |du/dz| of
    its pieces, bounds the profile's |u(z_a) - u(z_b)| <= slope |z_a - z_b|
    for any two heights (the profile's, not the flow's within a plane):
    two bodies with slips s = |v - u(z)| from it close on each other no
    faster than s_a + s_b + slope r at centre distance r. In
    Couette flow it is the walls' profile and its slope their shear rate;
    in a flow starting up from rest it follows the fluid where the walls'
    profile does not. slope(z0, z1) is the largest slope of the pieces
    that overlap [z0, z1]: the fluid's shear across a body there (near a
    wall that starts moving, far above the walls' shear rate).

SourceFiles
    gapProfile.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_gapProfile_H
#define fiberCore_gapProfile_H

#include <Eigen/Dense>
#include <vector>

namespace fiberCore
{

class gapProfile
{
    // Private data

        //- The nodes' heights and velocities, walls included
        std::vector<double> z_;
        std::vector<Eigen::Vector3d> u_;

        //- The largest slope of the pieces
        double slope_;


    // Private member functions

        //- The piece holding height z: between nodes k - 1 and k (the
        //  first or the last beyond the walls)
        std::size_t piece(double z) const;


public:

    // Constructors

        //- The walls at zMin and zMin + height, their velocities, and the
        //  layers' values from the bottom up (at least one layer)
        gapProfile
        (
            double zMin,
            double height,
            const Eigen::Vector3d& bottom,
            const std::vector<Eigen::Vector3d>& layers,
            const Eigen::Vector3d& top
        );


    // Member functions

        //- The velocity at height z
        Eigen::Vector3d operator()(double z) const;

        //- The largest |du/dz|
        double slope() const { return slope_; }

        //- The largest |du/dz| of the pieces overlapping [z0, z1]
        double slope(double z0, double z1) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
