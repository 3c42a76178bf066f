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
    nodes of a boxGrid, with the seven-point Laplacian of gridOperators.

    The periodic x and y directions are diagonalised by fast Fourier
    transforms (Eigen's FFT module): a mode exp(2 pi i (m x/L_x + n y/L_y))
    turns the periodic second differences into the exact eigenvalue
    -(4/h_x^2 sin^2(pi m/n_x) + 4/h_y^2 sin^2(pi n/n_y)), which leaves one
    tridiagonal system in z per mode, solved by Thomas' algorithm. The cost
    is O(N log N) for N nodes, and the result is the exact solution of the
    discrete equations (no iteration, no tolerance), so the operator's
    truncation error is the only error.

    Wall conditions:
      - Dirichlet: psi given (uniform) on each wall, w used at the interior
        nodes; the uniform values are a linear profile added afterwards.
      - Neumann: d(psi)/dz = 0 on both walls (by the mirror ghost node),
        w used on every node; the mean of each layer, which this leaves
        undetermined, is set to zero (the gauge).

SourceFiles
    poissonSolver.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_poissonSolver_H
#define vorticityPotential_poissonSolver_H

#include "boxGrid.H"

#include <complex>
#include <vector>

namespace vorticityPotential
{

class poissonSolver
{
public:

    using spectrum = std::vector<std::complex<double>>;


private:

    // Private data

        const boxGrid& grid_;

        //- Eigenvalue of minus the horizontal second differences, per mode
        Eigen::ArrayXd horizontalEigenvalue_;


    // Private member functions

        //- Two-dimensional transform of every node layer
        spectrum forward(const scalarGrid& f) const;
        scalarGrid inverse(spectrum& s) const;

        //- Solve the z-systems of every mode in place (the spectrum holds
        //  the right-hand side on entry); neumann chooses the wall rows
        void solveColumns(spectrum& s, const bool neumann) const;


public:

    // Constructors

        explicit poissonSolver(const boxGrid& grid);


    // Member functions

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
