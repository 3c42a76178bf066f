/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    vorticityPotential::layerTransform

Description
    The horizontal Fourier transform of a boxGrid field: each node layer by
    fast Fourier transforms in x and y (Eigen's FFT module, forward
    unscaled, inverse scaled by 1/(n_x n_y)). Mode (m, n) sits where node
    (m, n) of the layer does. For each mode it gives what the central
    differences of gridOperators become: the eigenvalue of minus the
    periodic second differences,
        4/h_x^2 sin^2(pi m/n_x) + 4/h_y^2 sin^2(pi n/n_y),
    and the factors of the first differences, i sin(2 pi m/n_x)/h_x and
    i sin(2 pi n/n_y)/h_y.

    Also the solver of the tridiagonal systems in z that each mode leaves:
    -x(k-1) + d x(k) - x(k+1) = b(k), with Dirichlet rows (the wall values
    zero) or Neumann rows (mirror ghost: off-diagonal -2 on the walls).

SourceFiles
    layerTransform.C

\*---------------------------------------------------------------------------*/

#ifndef vorticityPotential_layerTransform_H
#define vorticityPotential_layerTransform_H

#include "boxGrid.H"

#include <unsupported/Eigen/FFT>

#include <complex>
#include <vector>

namespace vorticityPotential
{

class layerTransform
{
public:

    using complex = std::complex<double>;
    using spectrum = std::vector<complex>;


private:

    // Private data

        const boxGrid& grid_;

        //- The transform, with its plans for the two lengths
        mutable Eigen::FFT<double> fft_;

        Eigen::ArrayXd eigenvalue_;
        Eigen::ArrayXd xFactor_;
        Eigen::ArrayXd yFactor_;


public:

    // Constructors

        explicit layerTransform(const boxGrid& grid);


    // Member functions

        //- Transform of every node layer, and back (real part)
        spectrum forward(const scalarGrid& f) const;
        scalarGrid inverse(spectrum s) const;

        //- Eigenvalue of minus the horizontal second differences of a mode
        double eigenvalue(const int mode) const { return eigenvalue_[mode]; }

        //- d/dx and d/dy of a mode: i times these
        double xFactor(const int mode) const { return xFactor_[mode]; }
        double yFactor(const int mode) const { return yFactor_[mode]; }

        //- Solve one mode's column of s (stride: the layer size) in place,
        //  b = scale s, for the interior rows (Dirichlet: the wall entries
        //  are set to zero) or for all rows (Neumann)
        void solveColumn
        (
            spectrum& s,
            const int mode,
            const double diagonal,
            const bool neumann,
            const double scale
        ) const;
};


} // End namespace vorticityPotential

#endif

// ************************************************************************* //
