/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::gridOperators

Description
    Second-order central differences on the nodes of a boxGrid: the
    derivatives, curl and Laplacian of node fields at the interior nodes
    (the wall layers of the result are zero; the caller sets them from the
    boundary conditions), the curl at the nodes of a cell-centred field,
    and the averages between nodes and cells in z. Differences in x and y
    wrap periodically and also apply on the wall layers.

    The curl of a cell-centred field takes its z-derivatives between the
    two cells either side of a node, (f_c+ - f_c-)/h_z, and its x- and
    y-derivatives from the average of those cells, so that a force defined
    on the finite-volume cells enters without being interpolated first.

SourceFiles
    gridOperators.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_gridOperators_H
#define vorticityPotential_gridOperators_H

#include "boxGrid.H"

namespace vorticityPotential
{

class gridOperators
{
public:

    //- The periodic directions
    enum direction { x = 0, y = 1 };


private:

    // Private data

        const boxGrid& grid_;


    // Private member functions

        //- Central derivative along a periodic direction, every layer
        scalarGrid periodicDerivative
        (
            const scalarGrid& f,
            const direction d
        ) const;


public:

    // Constructors

        explicit gridOperators(const boxGrid& grid);


    // Member functions

        //- Central x- and y-derivatives of a node or cell field, every layer
        scalarGrid ddx(const scalarGrid& f) const
        {
            return periodicDerivative(f, x);
        }
        scalarGrid ddy(const scalarGrid& f) const
        {
            return periodicDerivative(f, y);
        }

        //- Central z-derivative of a node field, interior nodes
        scalarGrid ddz(const scalarGrid& f) const;

        //- Curl of a node vector field, interior nodes
        vectorGrid curl(const vectorGrid& a) const;

        //- Seven-point Laplacian of a node field, interior nodes
        scalarGrid laplacian(const scalarGrid& f) const;

        //- Curl at the interior nodes of a cell-centred vector field
        vectorGrid cellCurl(const vectorGrid& f) const;

        //- Cell values as the mean of the nodes below and above
        scalarGrid nodesToCells(const scalarGrid& f) const;
        vectorGrid nodesToCells(const vectorGrid& a) const;

        //- Node values as the mean of the cells below and above; on the
        //  walls, linear extrapolation from the two cells next to them
        scalarGrid cellsToNodes(const scalarGrid& f) const;

        //- Mean over each node layer (n_z + 1 values)
        Eigen::ArrayXd layerMeans(const scalarGrid& f) const;
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
