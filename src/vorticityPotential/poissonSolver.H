/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::poissonSolver

Description
    Direct solver of the discrete Poisson equation -Lap(psi) = w on the
    nodes of a boxGrid, with the seven-point Laplacian of gridOperators, and
    of the Helmholtz equation (sigma - Lap) psi = w of implicit diffusion.

    The periodic x and y directions are diagonalised by fast Fourier
    transforms (layerTransform): each mode's periodic second differences
    become an exact eigenvalue, which leaves one tridiagonal system in z per
    mode, solved by Thomas' algorithm. The cost is O(N log N) for N nodes,
    and the result is the exact solution of the discrete equations (no
    iteration, no tolerance), so the operator's truncation error is the
    only error.

    Wall conditions:
      - Dirichlet: psi given (uniform) on each wall, w used at the interior
        nodes; the uniform values are a linear profile added afterwards
        (harmonic, so for the Poisson equation only).
      - Neumann: d(psi)/dz = 0 on both walls (by the mirror ghost node),
        w used on every node; for the Poisson equation the mean of each
        layer, which this leaves undetermined, is set to zero (the gauge).

SourceFiles
    poissonSolver.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_poissonSolver_H
#define vorticityPotential_poissonSolver_H

#include "layerTransform.H"

namespace vorticityPotential
{

class poissonSolver
{
    // Private data

        const boxGrid& grid_;

        const layerTransform transform_;


public:

    using spectrum = layerTransform::spectrum;


private:

    // Private member functions

        //- The column of one mode of solve
        void solveMode
        (
            spectrum& s,
            const int mode,
            const bool neumann,
            const double shift
        ) const;


public:

    // Constructors

        explicit poissonSolver(const boxGrid& grid);


    // Member functions

        const layerTransform& transform() const { return transform_; }

        //- Solve (shift - Lap) psi = w in spectral space, in place: the
        //  spectrum of w on entry, of psi on return, with zero Dirichlet
        //  wall values or Neumann walls
        void solve
        (
            spectrum& s,
            const bool neumann,
            const double shift = 0
        ) const;

        //- psi with -Lap(psi) = w inside, psi = bottom, top on the walls
        scalarGrid solveDirichlet
        (
            const scalarGrid& w,
            const double bottom,
            const double top
        ) const;

        //- psi with -Lap(psi) = w, zero normal derivative on both walls and
        //  zero mean on every layer
        scalarGrid solveNeumann(const scalarGrid& w) const;
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
