/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::boxKernel

Description
    Cell weights for putting a point force onto the cells of a uniform box
    grid (n_d cells of size h_d, origin o; each direction periodic or
    bounded by walls). Cloud-in-cell: in each direction the two cell centres
    around the point, weights linear in the distance; their product over the
    three directions gives 8 cells.

    The weights sum to one and reproduce linear fields (their first moments
    are the point itself), so a deposited force keeps its total and its
    moment about any origin. Between the last cell centre and a wall the
    stencil's missing ghost cell is folded back by linear extrapolation from
    the two cells next to the wall, which keeps both moments (one weight is
    then negative; positiveWeights() holds the point between the outer
    centres instead, for rates that must stay positive). Across periodic
    faces the cells are wrapped, and their unwrapped centres are returned
    for moments.

SourceFiles
    boxKernel.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_boxKernel_H
#define fiberCore_boxKernel_H

#include <Eigen/Dense>

#include <array>

namespace fiberCore
{

struct kernelWeight
{
    //- Cell indices, wrapped into the box
    std::array<int, 3> ijk;

    double weight;

    //- Cell centre next to the point (unwrapped across periodic faces)
    Eigen::Vector3d centre;
};


class boxKernel
{
    // Private data

        Eigen::Vector3d origin_;
        Eigen::Vector3d spacing_;
        std::array<int, 3> n_;
        std::array<bool, 3> periodic_;


    // Private member functions

        //- The stencil of p: extrapolated beyond the outer cell centres
        //  along walls, or with p held between them
        std::array<kernelWeight, 8> stencilAt
        (
            const Eigen::Vector3d& p,
            bool extrapolate
        ) const;


public:

    using stencil = std::array<kernelWeight, 8>;


    // Constructors

        //- A box of lengths L from origin, n cells per direction; a bounded
        //  direction needs at least two cells
        boxKernel
        (
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& L,
            const std::array<int, 3>& n,
            const std::array<bool, 3>& periodic
        );


    // Member functions

        const std::array<int, 3>& n() const { return n_; }

        //- Weights of the cells for a point p
        stencil weights(const Eigen::Vector3d& p) const;

        //- The same cells, in the same order, with p held between the
        //  outer cell centres along walls: weights in [0, 1] summing to
        //  one, for a rate that must stay positive (a drag rate), whose
        //  moment does not matter
        stencil positiveWeights(const Eigen::Vector3d& p) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
