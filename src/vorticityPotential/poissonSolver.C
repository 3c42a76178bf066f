/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "poissonSolver.H"

#include <utility>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::poissonSolver::poissonSolver(const boxGrid& grid)
:
    grid_(grid),
    transform_(grid)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void vorticityPotential::poissonSolver::solveMode
(
    spectrum& s,
    const int mode,
    const bool neumann,
    const double shift
) const
{
    const int m = grid_.layerSize();
    const double h2 = grid_.h().z()*grid_.h().z();
    if (neumann && mode == 0 && shift == 0)
    {
        // The gauge: zero mean on every layer
        for (int k = 0; k <= grid_.nz(); ++k)
        {
            s[k*m] = 0;
        }
        return;
    }
    transform_.solveColumn
    (
        s, mode, 2 + (transform_.eigenvalue(mode) + shift)*h2, neumann, h2
    );
}


void vorticityPotential::poissonSolver::solve
(
    spectrum& s,
    const bool neumann,
    const double shift
) const
{
    for (int mode = 0; mode < grid_.layerSize(); ++mode)
    {
        solveMode(s, mode, neumann, shift);
    }
}


vorticityPotential::scalarGrid vorticityPotential::poissonSolver::solveDirichlet
(
    const scalarGrid& w,
    const double bottom,
    const double top
) const
{
    spectrum s = transform_.forward(w);
    solve(s, false);
    scalarGrid psi = transform_.inverse(std::move(s));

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
    spectrum s = transform_.forward(w);
    solve(s, true);
    return transform_.inverse(std::move(s));
}


// ************************************************************************* //
