/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "poissonSolver.H"

#include <unsupported/Eigen/FFT>

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using complexVector = std::vector<std::complex<double>>;

// Eigenvalue of minus the periodic second difference for mode m of n
double periodicEigenvalue(const int m, const int n, const double h)
{
    const double s = std::sin(M_PI*m/n);
    return 4*s*s/(h*h);
}


// Transform (forward or inverse) the lines of a layer of s starting at
// offset, count lines of length n with point stride and line step
void transformLines
(
    Eigen::FFT<double>& fft,
    complexVector& s,
    const int offset,
    const int n,
    const int stride,
    const int count,
    const int step,
    const bool inverse
)
{
    if (n == 1)
    {
        return;
    }
    complexVector line(n), result(n);
    for (int l = 0; l < count; ++l)
    {
        const int start = offset + l*step;
        for (int p = 0; p < n; ++p)
        {
            line[p] = s[start + p*stride];
        }
        if (inverse)
        {
            fft.inv(result, line);
        }
        else
        {
            fft.fwd(result, line);
        }
        for (int p = 0; p < n; ++p)
        {
            s[start + p*stride] = result[p];
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

vorticityPotential::poissonSolver::spectrum
vorticityPotential::poissonSolver::forward(const scalarGrid& f) const
{
    const boxGrid& g = grid_;
    spectrum s(f.data(), f.data() + f.size());
    Eigen::FFT<double> fft;
    for (int k = 0; k <= g.nz(); ++k)
    {
        const int offset = k*g.layerSize();
        transformLines(fft, s, offset, g.nx(), 1, g.ny(), g.nx(), false);
        transformLines(fft, s, offset, g.ny(), g.nx(), g.nx(), 1, false);
    }
    return s;
}


vorticityPotential::scalarGrid
vorticityPotential::poissonSolver::inverse(spectrum& s) const
{
    const boxGrid& g = grid_;
    Eigen::FFT<double> fft;
    scalarGrid f(s.size());
    for (int k = 0; k <= g.nz(); ++k)
    {
        const int offset = k*g.layerSize();
        transformLines(fft, s, offset, g.nx(), 1, g.ny(), g.nx(), true);
        transformLines(fft, s, offset, g.ny(), g.nx(), g.nx(), 1, true);
    }
    for (std::size_t p = 0; p < s.size(); ++p)
    {
        f[p] = s[p].real();
    }
    return f;
}


void vorticityPotential::poissonSolver::solveColumns
(
    spectrum& s,
    const bool neumann
) const
{
    const int m = grid_.layerSize();
    const int nz = grid_.nz();
    const double h2 = grid_.h().z()*grid_.h().z();

    // Rows first..last of the system; the mirror ghost doubles the
    // off-diagonal of the wall rows for the Neumann condition
    const int first = neumann ? 0 : 1;
    const int last = neumann ? nz : nz - 1;
    std::vector<double> upper(nz + 1);
    complexVector rhs(nz + 1);

    for (int mode = 0; mode < m; ++mode)
    {
        const double diagonal = 2 + horizontalEigenvalue_[mode]*h2;
        if (neumann && mode == 0)
        {
            // The gauge: zero mean on every layer
            for (int k = 0; k <= nz; ++k)
            {
                s[mode + k*m] = 0;
            }
            continue;
        }

        // Thomas' algorithm: forward elimination, sub-diagonal -1
        for (int k = first; k <= last; ++k)
        {
            const double lower = (neumann && k == nz) ? -2 : -1;
            const double up = (neumann && k == 0) ? -2 : -1;
            const complexVector::value_type d = h2*s[mode + k*m];
            if (k == first)
            {
                upper[k] = up/diagonal;
                rhs[k] = d/diagonal;
            }
            else
            {
                const double pivot = diagonal - lower*upper[k - 1];
                upper[k] = up/pivot;
                rhs[k] = (d - lower*rhs[k - 1])/pivot;
            }
        }
        // Back substitution
        s[mode + last*m] = rhs[last];
        for (int k = last - 1; k >= first; --k)
        {
            rhs[k] -= upper[k]*rhs[k + 1];
            s[mode + k*m] = rhs[k];
        }
        if (!neumann)
        {
            s[mode] = 0;
            s[mode + nz*m] = 0;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::poissonSolver::poissonSolver(const boxGrid& grid)
:
    grid_(grid),
    horizontalEigenvalue_(grid.layerSize())
{
    for (int j = 0; j < grid.ny(); ++j)
    {
        for (int i = 0; i < grid.nx(); ++i)
        {
            horizontalEigenvalue_[grid.index(i, j, 0)] =
                periodicEigenvalue(i, grid.nx(), grid.h().x())
              + periodicEigenvalue(j, grid.ny(), grid.h().y());
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vorticityPotential::scalarGrid vorticityPotential::poissonSolver::solveDirichlet
(
    const scalarGrid& w,
    const double bottom,
    const double top
) const
{
    spectrum s = forward(w);
    solveColumns(s, false);
    scalarGrid psi = inverse(s);

    // The wall values are uniform: a linear profile, harmonic, adds them
    const int m = grid_.layerSize();
    for (int k = 0; k <= grid_.nz(); ++k)
    {
        const double zeta = double(k)/grid_.nz();
        psi.segment(k*m, m) += bottom + zeta*(top - bottom);
    }
    return psi;
}


vorticityPotential::scalarGrid vorticityPotential::poissonSolver::solveNeumann
(
    const scalarGrid& w
) const
{
    spectrum s = forward(w);
    solveColumns(s, true);
    return inverse(s);
}


// ************************************************************************* //
