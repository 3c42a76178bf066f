/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "gridOperators.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::gridOperators::gridOperators(const boxGrid& grid)
:
    grid_(grid)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vorticityPotential::scalarGrid
vorticityPotential::gridOperators::periodicDerivative
(
    const scalarGrid& f,
    const direction d
) const
{
    const boxGrid& g = grid_;
    const int layers = f.size()/g.layerSize();
    const double c = 0.5/g.h()[d];
    scalarGrid df(f.size());
    for (int k = 0; k < layers; ++k)
    {
        for (int j = 0; j < g.ny(); ++j)
        {
            for (int i = 0; i < g.nx(); ++i)
            {
                const int up = d == x
                    ? g.index(g.wrapX(i + 1), j, k)
                    : g.index(i, g.wrapY(j + 1), k);
                const int down = d == x
                    ? g.index(g.wrapX(i - 1), j, k)
                    : g.index(i, g.wrapY(j - 1), k);
                df[g.index(i, j, k)] = c*(f[up] - f[down]);
            }
        }
    }
    return df;
}


vorticityPotential::scalarGrid vorticityPotential::gridOperators::ddz
(
    const scalarGrid& f
) const
{
    const int m = grid_.layerSize();
    const double c = 0.5/grid_.h().z();
    scalarGrid d = scalarGrid::Zero(f.size());
    const int interior = (grid_.nz() - 1)*m;
    d.segment(m, interior) =
        c*(f.segment(2*m, interior) - f.segment(0, interior));
    return d;
}


vorticityPotential::vectorGrid vorticityPotential::gridOperators::curl
(
    const vectorGrid& a
) const
{
    vectorGrid c
    {
        ddy(a[2]) - ddz(a[1]),
        ddz(a[0]) - ddx(a[2]),
        ddx(a[1]) - ddy(a[0])
    };
    const int m = grid_.layerSize();
    const int top = grid_.nz()*m;
    for (scalarGrid& ci : c)
    {
        ci.head(m).setZero();
        ci.segment(top, m).setZero();
    }
    return c;
}


vorticityPotential::scalarGrid vorticityPotential::gridOperators::laplacian
(
    const scalarGrid& f
) const
{
    const boxGrid& g = grid_;
    const Eigen::Vector3d w = g.h().cwiseProduct(g.h()).cwiseInverse();
    scalarGrid d = scalarGrid::Zero(f.size());
    for (int k = 1; k < g.nz(); ++k)
    {
        for (int j = 0; j < g.ny(); ++j)
        {
            for (int i = 0; i < g.nx(); ++i)
            {
                const double fc = f[g.index(i, j, k)];
                d[g.index(i, j, k)] =
                    w.x()*(f[g.index(g.wrapX(i + 1), j, k)] - 2*fc
                         + f[g.index(g.wrapX(i - 1), j, k)])
                  + w.y()*(f[g.index(i, g.wrapY(j + 1), k)] - 2*fc
                         + f[g.index(i, g.wrapY(j - 1), k)])
                  + w.z()*(f[g.index(i, j, k + 1)] - 2*fc
                         + f[g.index(i, j, k - 1)]);
            }
        }
    }
    return d;
}


vorticityPotential::vectorGrid vorticityPotential::gridOperators::cellCurl
(
    const vectorGrid& f
) const
{
    // Interior node k lies between cells k - 1 and k
    const int m = grid_.layerSize();
    const int interior = (grid_.nz() - 1)*m;
    const double c = 1/grid_.h().z();

    const auto zDerivative = [&](const scalarGrid& fc)
    {
        scalarGrid d = scalarGrid::Zero(grid_.nNodes());
        d.segment(m, interior) =
            c*(fc.segment(m, interior) - fc.segment(0, interior));
        return d;
    };
    const auto zMean = [&](const scalarGrid& fc)
    {
        scalarGrid d = scalarGrid::Zero(grid_.nNodes());
        d.segment(m, interior) =
            0.5*(fc.segment(m, interior) + fc.segment(0, interior));
        return d;
    };

    return
    {
        ddy(zMean(f[2])) - zDerivative(f[1]),
        zDerivative(f[0]) - ddx(zMean(f[2])),
        ddx(zMean(f[1])) - ddy(zMean(f[0]))
    };
}


vorticityPotential::scalarGrid
vorticityPotential::gridOperators::nodesToCells(const scalarGrid& f) const
{
    const int n = grid_.nCells();
    const int m = grid_.layerSize();
    return 0.5*(f.segment(0, n) + f.segment(m, n));
}


vorticityPotential::vectorGrid
vorticityPotential::gridOperators::nodesToCells(const vectorGrid& a) const
{
    return {nodesToCells(a[0]), nodesToCells(a[1]), nodesToCells(a[2])};
}


vorticityPotential::scalarGrid vorticityPotential::gridOperators::cellsToNodes
(
    const scalarGrid& f
) const
{
    const int m = grid_.layerSize();
    const int interior = (grid_.nz() - 1)*m;
    const int last = grid_.nCells() - m;
    scalarGrid d(grid_.nNodes());
    d.head(m) = 1.5*f.head(m) - 0.5*f.segment(m, m);
    d.tail(m) = 1.5*f.segment(last, m) - 0.5*f.segment(last - m, m);
    d.segment(m, interior) =
        0.5*(f.segment(m, interior) + f.segment(0, interior));
    return d;
}


Eigen::ArrayXd vorticityPotential::gridOperators::layerMeans
(
    const scalarGrid& f
) const
{
    const int m = grid_.layerSize();
    const int layers = f.size()/m;
    Eigen::ArrayXd means(layers);
    for (int k = 0; k < layers; ++k)
    {
        means[k] = f.segment(k*m, m).mean();
    }
    return means;
}


// ************************************************************************* //
