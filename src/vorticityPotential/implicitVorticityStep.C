/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "implicitVorticityStep.H"

#include <utility>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void vorticityPotential::implicitVorticityStep::influence(const double shift)
{
    // Unit vorticity on the bottom wall of every mode: it enters the
    // Helmholtz equation of the first interior node as +1/dz^2
    const int m = grid_.layerSize();
    const int nz = grid_.nz();
    const double dz = grid_.h().z();
    poissonSolver::spectrum g(grid_.nNodes(), 0.0);
    for (int mode = 0; mode < m; ++mode)
    {
        g[mode + m] = 1/(dz*dz);
    }
    poisson_.solve(g, false, shift);
    poisson_.solve(g, false);
    for (int mode = 0; mode < m; ++mode)
    {
        sameWall_[mode] = g[mode + m].real();
        otherWall_[mode] = g[mode + (nz - 1)*m].real();
    }
    shift_ = shift;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::implicitVorticityStep::implicitVorticityStep
(
    const boxGrid& grid,
    const poissonSolver& poisson,
    const std::array<Eigen::Vector2d, 2>& wallVelocity
)
:
    grid_(grid),
    poisson_(poisson),
    wallVelocity_(wallVelocity),
    shift_(0),
    sameWall_(grid.layerSize()),
    otherWall_(grid.layerSize())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void vorticityPotential::implicitVorticityStep::solve
(
    const vectorGrid& r,
    const double shift,
    const Eigen::Vector2d& p0,
    const double p1,
    vectorGrid& vorticity,
    vectorGrid& potential
)
{
    using complex = layerTransform::complex;
    const layerTransform& transform = poisson_.transform();
    const int m = grid_.layerSize();
    const int nz = grid_.nz();
    const int top = nz*m;
    const double dz = grid_.h().z();
    const double c = 2/(dz*dz);
    const complex i(0, 1);

    if (shift != shift_)
    {
        influence(shift);
    }

    // w_z: zero on uniformly moving walls; then psi_z (Neumann, gauge)
    poissonSolver::spectrum wz = transform.forward(r[2]);
    poisson_.solve(wz, false, shift);
    poissonSolver::spectrum psiZ = wz;
    poisson_.solve(psiZ, true);
    vorticity[2] = transform.inverse(std::move(wz));
    potential[2] = transform.inverse(psiZ);

    for (int d = 0; d < 2; ++d)
    {
        // The particular solution: zero wall vorticity
        poissonSolver::spectrum w = transform.forward(r[d]);
        poissonSolver::spectrum psi = w;
        poisson_.solve(psi, false, shift);
        poisson_.solve(psi, false);

        std::vector<complex> bottomWall(m), topWall(m);
        for (int mode = 0; mode < m; ++mode)
        {
            // No-slip: dpsi_x/dz = v + dpsi_z/dx, dpsi_y/dz = dpsi_z/dy - u
            const double factor = d == 0
                ? transform.xFactor(mode)
                : transform.yFactor(mode);
            const double sign = d == 0 ? 1 : -1;
            const bool mean = mode == 0;
            const complex slope0 = i*factor*psiZ[mode]
              + (mean ? sign*m*wallVelocity_[0][1 - d] : 0.0);
            const complex slopeN = i*factor*psiZ[mode + top]
              + (mean ? sign*m*wallVelocity_[1][1 - d] : 0.0);
            const double P0 = mean ? m*p0[d] : 0;
            const double P1 = mean ? p1 : 0;

            // Thom on both walls, the top potential p0 + p1 (wN - w0)
            const double diagonal = 1 + c*(sameWall_[mode] - P1/nz);
            const double offDiagonal = c*(otherWall_[mode] + P1/nz);
            const complex b0 =
                -c*(psi[mode + m] + P0/nz - dz*slope0);
            const complex bN =
                -c*(psi[mode + top - m] - P0/nz + dz*slopeN);
            const double det =
                diagonal*diagonal - offDiagonal*offDiagonal;
            bottomWall[mode] = (diagonal*b0 - offDiagonal*bN)/det;
            topWall[mode] = (diagonal*bN - offDiagonal*b0)/det;

            // The wall values' terms on the first and last interior nodes
            w[mode + m] += bottomWall[mode]/(dz*dz);
            w[mode + top - m] += topWall[mode]/(dz*dz);
        }

        poisson_.solve(w, false, shift);
        for (int mode = 0; mode < m; ++mode)
        {
            w[mode] = bottomWall[mode];
            w[mode + top] = topWall[mode];
        }
        psi = w;
        poisson_.solve(psi, false);
        vorticity[d] = transform.inverse(std::move(w));
        potential[d] = transform.inverse(std::move(psi));

        // The mean mode's top value: a linear profile
        const double jump =
            vorticity[d].tail(m).mean() - vorticity[d].head(m).mean();
        const double psiTop = p0[d] + p1*jump;
        for (int k = 0; k <= nz; ++k)
        {
            potential[d].segment(k*m, m) += psiTop*k/nz;
        }
    }
}


// ************************************************************************* //
