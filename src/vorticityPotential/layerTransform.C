/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "layerTransform.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using spectrum = vorticityPotential::layerTransform::spectrum;

// Transform (forward or inverse) count lines of length n of s, the first
// at offset, points stride apart, lines step apart
void transformLines
(
    Eigen::FFT<double>& fft,
    spectrum& s,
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
    spectrum line(n), result(n);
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


// Both directions of every layer
void transformLayers
(
    Eigen::FFT<double>& fft,
    const vorticityPotential::boxGrid& g,
    spectrum& s,
    const bool inverse
)
{
    for (int k = 0; k <= g.nz(); ++k)
    {
        const int offset = k*g.layerSize();
        transformLines(fft, s, offset, g.nx(), 1, g.ny(), g.nx(), inverse);
        transformLines(fft, s, offset, g.ny(), g.nx(), g.nx(), 1, inverse);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::layerTransform::layerTransform(const boxGrid& grid)
:
    grid_(grid),
    eigenvalue_(grid.layerSize()),
    xFactor_(grid.layerSize()),
    yFactor_(grid.layerSize())
{
    const Eigen::Vector3d& h = grid.h();
    for (int j = 0; j < grid.ny(); ++j)
    {
        for (int i = 0; i < grid.nx(); ++i)
        {
            const int mode = grid.index(i, j, 0);
            const double sx = std::sin(M_PI*i/grid.nx());
            const double sy = std::sin(M_PI*j/grid.ny());
            eigenvalue_[mode] =
                4*sx*sx/(h.x()*h.x()) + 4*sy*sy/(h.y()*h.y());
            xFactor_[mode] = std::sin(2*M_PI*i/grid.nx())/h.x();
            yFactor_[mode] = std::sin(2*M_PI*j/grid.ny())/h.y();
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vorticityPotential::layerTransform::spectrum
vorticityPotential::layerTransform::forward(const scalarGrid& f) const
{
    spectrum s(f.data(), f.data() + f.size());
    transformLayers(fft_, grid_, s, false);
    return s;
}


vorticityPotential::scalarGrid
vorticityPotential::layerTransform::inverse(spectrum s) const
{
    transformLayers(fft_, grid_, s, true);
    scalarGrid f(s.size());
    for (std::size_t p = 0; p < s.size(); ++p)
    {
        f[p] = s[p].real();
    }
    return f;
}


void vorticityPotential::layerTransform::solveColumn
(
    spectrum& s,
    const int mode,
    const double diagonal,
    const bool neumann,
    const double scale
) const
{
    const int m = grid_.layerSize();
    const int nz = grid_.nz();
    const int first = neumann ? 0 : 1;
    const int last = neumann ? nz : nz - 1;
    std::vector<double> upper(nz + 1);
    spectrum x(nz + 1);

    // Thomas' algorithm: elimination, then back substitution
    upper[first] = (neumann ? -2 : -1)/diagonal;
    x[first] = scale*s[mode + first*m]/diagonal;
    for (int k = first + 1; k <= last; ++k)
    {
        const double lower = (neumann && k == nz) ? -2 : -1;
        const double pivot = diagonal - lower*upper[k - 1];
        upper[k] = -1/pivot;
        x[k] = (scale*s[mode + k*m] - lower*x[k - 1])/pivot;
    }
    s[mode + last*m] = x[last];
    for (int k = last - 1; k >= first; --k)
    {
        x[k] -= upper[k]*x[k + 1];
        s[mode + k*m] = x[k];
    }
    if (!neumann)
    {
        s[mode] = 0;
        s[mode + nz*m] = 0;
    }
}


// ************************************************************************* //
