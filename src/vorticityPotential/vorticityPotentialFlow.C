/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "vorticityPotentialFlow.H"

#include <cmath>
#include <stdexcept>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace vorticityPotential;

// a + c b, component by component
flowState combine(const flowState& a, const double c, const flowState& b)
{
    flowState s;
    for (int d = 0; d < 3; ++d)
    {
        s.vorticity[d] = a.vorticity[d] + c*b.vorticity[d];
    }
    s.flux = a.flux + c*b.flux;
    return s;
}


// a x b on every node
vectorGrid cross(const vectorGrid& a, const vectorGrid& b)
{
    return
    {
        a[1]*b[2] - a[2]*b[1],
        a[2]*b[0] - a[0]*b[2],
        a[0]*b[1] - a[1]*b[0]
    };
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

vorticityPotential::vectorGrid
vorticityPotential::vorticityPotentialFlow::solvePotential
(
    const vectorGrid& vorticity,
    const Eigen::Vector2d& flux
) const
{
    return
    {
        poisson_.solveDirichlet(vorticity[0], 0, flux.y()),
        poisson_.solveDirichlet(vorticity[1], 0, -flux.x()),
        poisson_.solveNeumann(vorticity[2])
    };
}


void vorticityPotential::vorticityPotentialFlow::setWallVorticity
(
    const vectorGrid& potential,
    vectorGrid& vorticity
) const
{
    // Thom: psi(next) = psi(wall) + s dz dpsi/dz + dz^2/2 d2psi/dz2 with
    // s = +1 at the bottom, -1 at the top, and w = -d2psi/dz2 on the wall;
    // dpsi/dz from no-slip: dpsi_x/dz = v + dpsi_z/dx,
    // dpsi_y/dz = dpsi_z/dy - u
    const int m = grid_.layerSize();
    const int nz = grid_.nz();
    const double dz = grid_.h().z();
    const scalarGrid dxPsiZ = operators_.ddx(potential[2]);
    const scalarGrid dyPsiZ = operators_.ddy(potential[2]);

    for (int wall = 0; wall < 2; ++wall)
    {
        const int k = wall ? nz : 0;
        const int next = wall ? nz - 1 : 1;
        const double s = wall ? -1 : 1;
        const Eigen::Vector2d& Uw = wallVelocity_[wall];
        for (int p = 0; p < m; ++p)
        {
            const int w = p + k*m;
            const int n = p + next*m;
            const double dzPsiX = Uw.y() + dxPsiZ[w];
            const double dzPsiY = dyPsiZ[w] - Uw.x();
            vorticity[0][w] =
                -2*(potential[0][n] - potential[0][w] - s*dz*dzPsiX)/(dz*dz);
            vorticity[1][w] =
                -2*(potential[1][n] - potential[1][w] - s*dz*dzPsiY)/(dz*dz);
            vorticity[2][w] = 0;
        }
    }
}


vorticityPotential::vectorGrid
vorticityPotential::vorticityPotentialFlow::velocityOf
(
    const vectorGrid& potential
) const
{
    vectorGrid u = operators_.curl(potential);
    const int m = grid_.layerSize();
    for (int wall = 0; wall < 2; ++wall)
    {
        const int start = wall ? grid_.nz()*m : 0;
        for (int d = 0; d < 2; ++d)
        {
            u[d].segment(start, m).setConstant(wallVelocity_[wall][d]);
        }
    }
    return u;
}


vorticityPotential::flowState vorticityPotential::vorticityPotentialFlow::rate
(
    flowState& s,
    vectorGrid& potential,
    vectorGrid& velocity
) const
{
    potential = solvePotential(s.vorticity, s.flux);
    setWallVorticity(potential, s.vorticity);
    velocity = velocityOf(potential);

    flowState r{convection(s.vorticity, velocity), Eigen::Vector2d::Zero()};
    for (int d = 0; d < 3; ++d)
    {
        r.vorticity[d] += nu_*operators_.laplacian(s.vorticity[d]);
    }

    const int m = grid_.layerSize();
    const int top = grid_.nz()*m;
    const auto wallJump = [&](const scalarGrid& w)
    {
        return w.segment(top, m).mean() - w.head(m).mean();
    };
    r.flux = Eigen::Vector2d
    (
        nu_*wallJump(s.vorticity[1]),
       -nu_*wallJump(s.vorticity[0])
    );

    return r;
}


vorticityPotential::flowState
vorticityPotential::vorticityPotentialFlow::withForce(flowState r) const
{
    for (int d = 0; d < 3; ++d)
    {
        r.vorticity[d] += forceCurl_[d];
    }
    r.flux += forceColumn_;
    return r;
}


vorticityPotential::vectorGrid
vorticityPotential::vorticityPotentialFlow::convection
(
    const vectorGrid& vorticity,
    const vectorGrid& velocity
) const
{
    vectorGrid c = operators_.curl(cross(vorticity, velocity));
    for (scalarGrid& ci : c)
    {
        ci = -ci;
    }
    return c;
}


void vorticityPotential::vorticityPotentialFlow::update()
{
    rate_ = rate(state_, potential_, velocity_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vorticityPotential::vorticityPotentialFlow::vorticityPotentialFlow
(
    const boxGrid& grid,
    const double nu,
    const Eigen::Vector2d& bottomVelocity,
    const Eigen::Vector2d& topVelocity,
    const timeScheme scheme
)
:
    grid_(grid),
    operators_(grid),
    poisson_(grid),
    nu_(nu),
    wallVelocity_{bottomVelocity, topVelocity},
    forceCurl_(grid.nodeVectors()),
    forceColumn_(Eigen::Vector2d::Zero()),
    scheme_(scheme),
    implicitStep_(grid, poisson_, wallVelocity_),
    state_{grid.nodeVectors(), Eigen::Vector2d::Zero()},
    history_{state_, grid.nodeVectors(), Eigen::Vector2d::Zero(), 0}
{
    if (!(nu > 0))
    {
        throw std::invalid_argument
        (
            "vorticityPotentialFlow: the viscosity must be positive, not "
          + std::to_string(nu)
        );
    }
    update();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void vorticityPotential::vorticityPotentialFlow::setBodyForce
(
    const vectorGrid& cellForce
)
{
    forceCurl_ = operators_.cellCurl(cellForce);
    forceColumn_ =
        grid_.L().z()*Eigen::Vector2d(cellForce[0].mean(), cellForce[1].mean());
}


void vorticityPotential::vorticityPotentialFlow::setVelocity
(
    const vectorGrid& cellVelocity
)
{
    // The cells' own wall limit, not the wall velocity, for the curl: a
    // start that breaks no-slip (an impulsive start) becomes the vortex
    // sheet of Thom's formula on the wall, as from rest
    vectorGrid u;
    for (int d = 0; d < 3; ++d)
    {
        u[d] = operators_.cellsToNodes(cellVelocity[d]);
    }
    state_.vorticity = operators_.curl(u);

    // Column integrals of the cell values (the finite-volume fluxes)
    for (int d = 0; d < 2; ++d)
    {
        state_.flux[d] = grid_.L().z()*cellVelocity[d].mean();
    }
    history_.step = 0;
    update();
}


void vorticityPotential::vorticityPotentialFlow::setState
(
    const flowState& state,
    const vectorGrid& potential
)
{
    for (const vectorGrid* a : {&state.vorticity, &potential})
    {
        for (const scalarGrid& c : *a)
        {
            if (c.size() != grid_.nNodes())
            {
                throw std::invalid_argument
                (
                    "vorticityPotentialFlow: a saved field has "
                  + std::to_string(c.size()) + " values, the grid "
                  + std::to_string(grid_.nNodes()) + " nodes"
                );
            }
        }
    }
    state_ = state;
    history_.step = 0;
    if (scheme_ == timeScheme::RK4)
    {
        update();
    }
    else
    {
        potential_ = potential;
        velocity_ = velocityOf(potential_);
    }
}


void vorticityPotential::vorticityPotentialFlow::setHistory
(
    const stepHistory& history
)
{
    history_ = history;
}


void vorticityPotential::vorticityPotentialFlow::advanceRK4(const double dt)
{
    vectorGrid potential, velocity;

    const flowState k1 = withForce(rate_);
    flowState s = combine(state_, 0.5*dt, k1);
    const flowState k2 = withForce(rate(s, potential, velocity));
    s = combine(state_, 0.5*dt, k2);
    const flowState k3 = withForce(rate(s, potential, velocity));
    s = combine(state_, dt, k3);
    const flowState k4 = withForce(rate(s, potential, velocity));

    state_ = combine(state_, dt/6, k1);
    state_ = combine(state_, dt/3, k2);
    state_ = combine(state_, dt/3, k3);
    state_ = combine(state_, dt/6, k4);
    update();
}


void vorticityPotential::vorticityPotentialFlow::advanceSBDF2(const double dt)
{
    // (gamma0 w(n+1) - W)/dt = nu Lap w(n+1) + E: second order from the
    // last two steps of the same size, else first order
    const bool second =
        history_.step > 0 && std::abs(history_.step - dt) < 1e-12*dt;
    const double gamma0 = second ? 1.5 : 1;
    const flowState& previous = history_.state;
    vectorGrid current = convection(state_.vorticity, velocity_);
    for (int d = 0; d < 3; ++d)
    {
        current[d] += forceCurl_[d];
    }

    vectorGrid r;
    for (int d = 0; d < 3; ++d)
    {
        const scalarGrid W = second
            ? scalarGrid(2*state_.vorticity[d] - 0.5*previous.vorticity[d])
            : state_.vorticity[d];
        const scalarGrid E = second
            ? scalarGrid(2*current[d] - history_.explicitTerms[d])
            : current[d];
        r[d] = (W/dt + E)/nu_;
    }
    const Eigen::Vector2d Q = second
        ? Eigen::Vector2d(2*state_.flux - 0.5*previous.flux)
        : state_.flux;
    const Eigen::Vector2d F = second
        ? Eigen::Vector2d(2*forceColumn_ - history_.forceColumn)
        : forceColumn_;

    // Fluxes: gamma0 Q(n+1) = Q + dt (force + wall stresses(n+1)), with
    // psi_x(top) = Q_y and psi_y(top) = -Q_x
    const Eigen::Vector2d Qf = (Q + dt*F)/gamma0;
    const double p1 = -nu_*dt/gamma0;

    history_ = stepHistory{state_, current, forceColumn_, dt};
    implicitStep_.solve
    (
        r,
        gamma0/(nu_*dt),
        Eigen::Vector2d(Qf.y(), -Qf.x()),
        p1,
        state_.vorticity,
        potential_
    );
    const int top = grid_.nz()*grid_.layerSize();
    state_.flux = Eigen::Vector2d(-potential_[1][top], potential_[0][top]);
    velocity_ = velocityOf(potential_);
}


void vorticityPotential::vorticityPotentialFlow::advance(const double dt)
{
    if (scheme_ == timeScheme::RK4)
    {
        advanceRK4(dt);
    }
    else
    {
        advanceSBDF2(dt);
    }
}


double vorticityPotential::vorticityPotentialFlow::diffusionNumber
(
    const double dt
) const
{
    return nu_*dt*grid_.h().cwiseProduct(grid_.h()).cwiseInverse().sum();
}


double vorticityPotential::vorticityPotentialFlow::courantNumber
(
    const double dt
) const
{
    const Eigen::Vector3d& h = grid_.h();
    const scalarGrid c =
        velocity_[0].abs()/h.x() + velocity_[1].abs()/h.y()
      + velocity_[2].abs()/h.z();
    return dt*c.maxCoeff();
}


double vorticityPotential::vorticityPotentialFlow::stableTimeStep
(
    const double maxDiffusionNumber,
    const double maxCourant
) const
{
    const double diffusive = scheme_ == timeScheme::RK4
        ? maxDiffusionNumber/diffusionNumber(1)
        : HUGE_VAL;
    const double perUnitStep = courantNumber(1);
    return perUnitStep > 0
        ? std::min(diffusive, maxCourant/perUnitStep)
        : diffusive;
}


Eigen::Vector2d vorticityPotential::vorticityPotentialFlow::wallShearRate
(
    const int wall
) const
{
    // du/dz = w_y and dv/dz = -w_x on a wall
    const int m = grid_.layerSize();
    const int start = wall ? grid_.nz()*m : 0;
    return Eigen::Vector2d
    (
        state_.vorticity[1].segment(start, m).mean(),
       -state_.vorticity[0].segment(start, m).mean()
    );
}


// ************************************************************************* //
