/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::boxGrid

Description
    The non-staggered grid of the shear box for the vorticity-vector-
    potential solver: n_x by n_y by n_z cells of a box of lengths L,
    periodic in x and y, walls at z = 0 and z = L_z. Nodes sit above the
    cell centres in x and y, (i + 1/2) h_x and (j + 1/2) h_y, and on the cell
    faces in z, k h_z for k = 0 ... n_z, so that the first and last node
    layers lie on the walls. All grid fields are flat arrays indexed
    i + n_x (j + n_y k), nodes with k = 0 ... n_z, cells with k < n_z.

SourceFiles
    boxGrid.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_boxGrid_H
#define vorticityPotential_boxGrid_H

#include <Eigen/Dense>

#include <array>

namespace vorticityPotential
{

//- A scalar on every node (or cell) of the grid
using scalarGrid = Eigen::ArrayXd;

//- The three Cartesian components of a vector on the grid
using vectorGrid = std::array<scalarGrid, 3>;


class boxGrid
{
    // Private data

        std::array<int, 3> n_;
        Eigen::Vector3d L_;
        Eigen::Vector3d h_;


public:

    // Constructors

        //- A box of lengths L with n cells per direction; needs L > 0, at
        //  least one cell in x and y and two across the gap
        boxGrid(const Eigen::Vector3d& L, const std::array<int, 3>& n);


    // Member functions

        int nx() const { return n_[0]; }
        int ny() const { return n_[1]; }
        int nz() const { return n_[2]; }
        const Eigen::Vector3d& L() const { return L_; }
        const Eigen::Vector3d& h() const { return h_; }

        //- Points of one horizontal layer
        int layerSize() const { return n_[0]*n_[1]; }

        int nNodes() const { return layerSize()*(n_[2] + 1); }
        int nCells() const { return layerSize()*n_[2]; }

        //- Flat index of node or cell (i, j, k)
        int index(const int i, const int j, const int k) const
        {
            return i + n_[0]*(j + n_[1]*k);
        }

        //- Periodic neighbour index in x or y: i + offset wrapped
        int wrapX(const int i) const { return (i + n_[0]) % n_[0]; }
        int wrapY(const int j) const { return (j + n_[1]) % n_[1]; }

        //- Position of node (i, j, k) from the lower corner
        Eigen::Vector3d node(const int i, const int j, const int k) const;

        //- Position of the centre of cell (i, j, k) from the lower corner
        Eigen::Vector3d cellCentre(const int i, const int j, const int k)
            const;

        //- A zero vector on the nodes, or on the cells
        vectorGrid nodeVectors() const;
        vectorGrid cellVectors() const;
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
