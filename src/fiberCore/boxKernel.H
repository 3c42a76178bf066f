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
    then negative, and the weights' squares sum to more than one). Across
    periodic faces the cells are wrapped, and their unwrapped centres are
    returned for moments.

    A point that samples the cells' velocity through the weights w and puts
    a drag back through them couples the cells by the rank-one operator
    w w^T. dominatingWeights() gives the rates d_c = |w_c| sum|w| on the
    same cells: diag(d) - w w^T is positive semi-definite (diagonally
    dominant), so a drag rate spread by them holds the whole exchange
    implicitly, next to walls too, and stays positive. Away from walls
    d = w.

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

        //- The same cells, in the same order, with the rates |w_c| sum|w|
        //  that dominate the exchange w w^T (a drag rate's weights)
        stencil dominatingWeights(const Eigen::Vector3d& p) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
