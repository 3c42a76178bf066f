/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    The vorticity-vector-potential flow against exact solutions: steady
    Couette flow is kept to round-off, start-up Couette flow converges at
    second order to the series, the fluxes follow the momentum balance
    (Poiseuille flow driven by a uniform body force with no pressure
    gradient), a shear wave decays at its rate, and the explicit step is
    stable up to the four-stage Runge-Kutta bound of the Laplacian. The
    semi-implicit SBDF2 scheme keeps Couette and Poiseuille flow exact at
    steps 38 and 114 times the explicit bound, and converges at second
    order in the step to the Runge-Kutta solution. The discrete velocity is
    divergence-free to round-off; the potential's divergence, which the
    scheme does not enforce, vanishes with the mesh.

\*---------------------------------------------------------------------------*/

#include "vorticityPotentialFlow.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace vorticityPotential;

namespace
{

const double nu = 1;
const Eigen::Vector2d still(0, 0);

// Start-up Couette flow, gap 1, top wall speed 1
double startupVelocity(const double z, const double t)
{
    double u = z;
    for (int n = 1; n < 400; ++n)
    {
        u += 2/M_PI*std::pow(-1, n)/n*std::sin(n*M_PI*z)
           *std::exp(-n*n*M_PI*M_PI*nu*t);
    }
    return u;
}

// Advance by a time t with steps of at most diffusion number 0.4
void advanceBy(vorticityPotentialFlow& flow, const double t)
{
    const double dtMax = flow.stableTimeStep(0.4, 0.5);
    const int steps = int(std::ceil(t/dtMax));
    for (int s = 0; s < steps; ++s)
    {
        flow.advance(t/steps);
    }
}

// Largest error of the x-velocity profile against u(z) on the nodes
template<class Profile>
double profileError(const vorticityPotentialFlow& flow, const Profile& u)
{
    const boxGrid& g = flow.grid();
    double e = 0;
    for (int k = 0; k <= g.nz(); ++k)
    {
        for (int p = 0; p < g.layerSize(); ++p)
        {
            const double z = g.node(0, 0, k).z();
            e = std::max
            (
                e, std::abs(flow.velocity()[0][p + k*g.layerSize()] - u(z))
            );
        }
    }
    return e;
}

} // End anonymous namespace


TEST(vorticityPotentialFlow, steadyCouetteIsKept)
{
    const boxGrid g(Eigen::Vector3d(2, 1, 1), {6, 4, 8});
    vorticityPotentialFlow flow(g, nu, still, Eigen::Vector2d(1, 0));
    vectorGrid u = g.cellVectors();
    for (int k = 0; k < g.nz(); ++k)
    {
        u[0].segment(k*g.layerSize(), g.layerSize()) = (k + 0.5)/g.nz();
    }
    flow.setVelocity(u);
    EXPECT_NEAR(flow.flux().x(), 0.5, 1e-14);
    advanceBy(flow, 0.1);

    EXPECT_LT(profileError(flow, [](double z) { return z; }), 1e-12);
    EXPECT_NEAR(flow.flux().x(), 0.5, 1e-12);
    EXPECT_NEAR(flow.flux().y(), 0, 1e-14);
    EXPECT_NEAR(flow.wallShearRate(0).x(), 1, 1e-11);
    EXPECT_NEAR(flow.wallShearRate(1).x(), 1, 1e-11);
}


TEST(vorticityPotentialFlow, startupCouetteSecondOrder)
{
    // From rest, the top wall set moving at t = 0; flux and wall vorticity
    // carry the whole start-up
    std::vector<double> errors;
    for (const int n : {10, 20, 40})
    {
        const boxGrid g(Eigen::Vector3d(1, 1, 1), {1, 1, n});
        vorticityPotentialFlow flow(g, nu, still, Eigen::Vector2d(1, 0));
        advanceBy(flow, 0.02);
        errors.push_back
        (
            profileError
            (
                flow, [](double z) { return startupVelocity(z, 0.02); }
            )
        );
    }
    EXPECT_LT(errors.back(), 2e-3);
    EXPECT_GT(std::log2(errors[0]/errors[1]), 1.9);
    EXPECT_GT(std::log2(errors[1]/errors[2]), 1.9);
}


TEST(vorticityPotentialFlow, bodyForceDrivesPoiseuilleFlux)
{
    // A uniform force f along y between still walls, no pressure gradient:
    // the flux grows at first at the rate f (no wall stress yet) and
    // settles where the wall stresses balance the force, at
    // v = f z (1 - z)/(2 nu), flux f/(12 nu). The scheme is exact for the
    // quadratic profile (cubic potential, Thom's formula included); the
    // flux, the potential's wall value, is second order
    const double f = 3;
    std::vector<double> fluxErrors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g(Eigen::Vector3d(1, 1, 1), {2, 2, n});
        vorticityPotentialFlow flow(g, nu, still, still);
        vectorGrid force = g.cellVectors();
        force[1].setConstant(f);
        flow.setBodyForce(force);

        const double dt = 1e-6;
        flow.advance(dt);
        EXPECT_NEAR(flow.flux().y()/dt, f, 1e-2*f);

        advanceBy(flow, 3);
        EXPECT_NEAR(flow.flux().x(), 0, 1e-14);
        fluxErrors.push_back(std::abs(flow.flux().y() - f/(12*nu)));
        double error = 0;
        for (int k = 0; k <= g.nz(); ++k)
        {
            const double z = g.node(0, 0, k).z();
            error = std::max
            (
                error,
                std::abs(flow.velocity()[1][k*g.layerSize()] - f*z*(1 - z)/2)
            );
        }
        EXPECT_LT(error, 1e-12*f);
    }
    EXPECT_LT(fluxErrors.back(), 3e-3*f/12);
    EXPECT_GT(std::log2(fluxErrors[0]/fluxErrors[1]), 1.9);
    EXPECT_GT(std::log2(fluxErrors[1]/fluxErrors[2]), 1.9);
}


TEST(vorticityPotentialFlow, shearWaveDecaysAtItsRateSecondOrder)
{
    // u = sin(k y) sin(pi z) exp(-nu (k^2 + pi^2) t) e_x solves the
    // Navier-Stokes equations exactly between still walls (u.grad u = 0);
    // it needs the y-dependent potential psi_z and its wall terms
    const double k = 2*M_PI;
    const double exact = nu*(k*k + M_PI*M_PI);
    std::vector<double> errors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g(Eigen::Vector3d(1, 1, 1), {1, n, n});
        vorticityPotentialFlow flow(g, nu, still, still);
        vectorGrid u = g.cellVectors();
        for (int kc = 0; kc < g.nz(); ++kc)
        {
            for (int j = 0; j < g.ny(); ++j)
            {
                const Eigen::Vector3d c = g.cellCentre(0, j, kc);
                u[0][g.index(0, j, kc)] =
                    std::sin(k*c.y())*std::sin(M_PI*c.z());
            }
        }
        flow.setVelocity(u);

        // Rate between two times, from the largest velocity
        advanceBy(flow, 0.01);
        const double a0 = flow.velocity()[0].abs().maxCoeff();
        advanceBy(flow, 0.02);
        const double a1 = flow.velocity()[0].abs().maxCoeff();
        errors.push_back(std::abs(std::log(a0/a1)/0.02 - exact)/exact);

        // The discrete convection is not exactly curl-free for this flow:
        // cross velocities of order h^2
        EXPECT_LT(flow.velocity()[1].abs().maxCoeff(), 1e-4);
        EXPECT_LT(flow.velocity()[2].abs().maxCoeff(), 1e-4);
    }
    EXPECT_LT(errors.back(), 1e-2);
    EXPECT_GT(std::log2(errors[0]/errors[1]), 1.8);
    EXPECT_GT(std::log2(errors[1]/errors[2]), 1.8);
}


TEST(vorticityPotentialFlow, explicitStepStableToRungeKuttaBound)
{
    // Noise on Couette flow: bounded at diffusion number 0.66, unbounded
    // at 0.74, either side of the bound for the seven-point Laplacian,
    // 2.785/4 = 0.696 (Thom's wall vorticity does not lower it: 0.68
    // stable and 0.70 unstable over 1500 steps on 16^3 and 32^3 grids;
    // the margins here keep the test short)
    const boxGrid g(Eigen::Vector3d(1, 1, 1), {8, 8, 8});
    std::vector<double> peaks;
    for (const double d : {0.66, 0.74})
    {
        vorticityPotentialFlow flow(g, nu, still, Eigen::Vector2d(1, 0));
        vectorGrid u = g.cellVectors();
        for (int i = 0; i < g.nCells(); ++i)
        {
            u[0][i] = 1e-2*std::sin(12.9898*i);
            u[1][i] = 1e-2*std::cos(78.233*i);
        }
        flow.setVelocity(u);
        const double dt = d/flow.diffusionNumber(1);
        for (int s = 0; s < 400; ++s)
        {
            flow.advance(dt);
        }
        const double peak = flow.vorticity()[1].abs().maxCoeff();
        peaks.push_back(std::isfinite(peak) ? peak : HUGE_VAL);
    }
    EXPECT_LT(peaks[0], 2);
    EXPECT_GT(peaks[1], 1e3);
}


TEST(vorticityPotentialFlow, semiImplicitExactForCouetteAndPoiseuille)
{
    // Steps of diffusion number 26 and 79: no limit from diffusion
    const boxGrid g(Eigen::Vector3d(1, 1, 1), {2, 2, 16});
    vorticityPotentialFlow couette
    (
        g, nu, still, Eigen::Vector2d(1, 0), timeScheme::SBDF2
    );
    vectorGrid u = g.cellVectors();
    for (int k = 0; k < g.nz(); ++k)
    {
        u[0].segment(k*g.layerSize(), g.layerSize()) = (k + 0.5)/g.nz();
    }
    couette.setVelocity(u);
    for (int s = 0; s < 20; ++s)
    {
        couette.advance(0.1);
    }
    EXPECT_LT(profileError(couette, [](double z) { return z; }), 1e-12);
    EXPECT_NEAR(couette.flux().x(), 0.5, 1e-12);

    const double f = 3;
    vorticityPotentialFlow poiseuille(g, nu, still, still, timeScheme::SBDF2);
    vectorGrid force = g.cellVectors();
    force[1].setConstant(f);
    poiseuille.setBodyForce(force);
    for (int s = 0; s < 100; ++s)
    {
        poiseuille.advance(0.3);
    }
    double error = 0;
    for (int k = 0; k <= g.nz(); ++k)
    {
        const double z = g.node(0, 0, k).z();
        error = std::max
        (
            error,
            std::abs(poiseuille.velocity()[1][k*g.layerSize()] - f*z*(1 - z)/2)
        );
    }
    EXPECT_LT(error, 1e-12*f);
}


TEST(vorticityPotentialFlow, semiImplicitSecondOrderInTime)
{
    // A forced three-dimensional flow (Re of order 1) from Couette flow:
    // SBDF2 at three steps against Runge-Kutta at a small one
    const boxGrid g(Eigen::Vector3d(1, 1, 1), {8, 8, 8});
    vectorGrid force = g.cellVectors();
    vectorGrid u = g.cellVectors();
    for (int k = 0; k < g.nz(); ++k)
    {
        for (int j = 0; j < g.ny(); ++j)
        {
            for (int i = 0; i < g.nx(); ++i)
            {
                const Eigen::Vector3d c = g.cellCentre(i, j, k);
                const int n = g.index(i, j, k);
                const double bump = std::exp
                (
                    -(c - Eigen::Vector3d(0.5, 0.5, 0.5)).squaredNorm()/0.05
                );
                force[0][n] = 20*bump;
                force[1][n] = 20*bump*std::sin(2*M_PI*c.x());
                u[0][n] = c.z();
            }
        }
    }
    const auto run = [&](const timeScheme scheme, const double dt)
    {
        vorticityPotentialFlow flow
        (
            g, nu, still, Eigen::Vector2d(1, 0), scheme
        );
        flow.setVelocity(u);
        flow.setBodyForce(force);
        const int steps = int(std::round(0.1/dt));
        for (int s = 0; s < steps; ++s)
        {
            flow.advance(dt);
        }
        return flow.velocity();
    };
    const vectorGrid reference = run(timeScheme::RK4, 1e-3);
    std::vector<double> errors;
    for (const double dt : {0.02, 0.01, 0.005})
    {
        const vectorGrid v = run(timeScheme::SBDF2, dt);
        double e = 0;
        for (int d = 0; d < 3; ++d)
        {
            e = std::max(e, (v[d] - reference[d]).abs().maxCoeff());
        }
        errors.push_back(e);
    }
    EXPECT_GT(std::log2(errors[0]/errors[1]), 1.8);
    EXPECT_GT(std::log2(errors[1]/errors[2]), 1.8);
}


TEST(vorticityPotentialFlow, divergenceFreeVelocityAndPotential)
{
    // A forced three-dimensional flow: div u = 0 to round-off at every
    // interior node; div psi falls with h (measured order 1.7)
    std::vector<double> potentialDivergence;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g(Eigen::Vector3d(1, 1, 1), {n, n, n});
        vorticityPotentialFlow flow
        (
            g, nu, still, Eigen::Vector2d(1, 0), timeScheme::SBDF2
        );
        vectorGrid force = g.cellVectors();
        for (int k = 0; k < n; ++k)
        {
            for (int j = 0; j < n; ++j)
            {
                for (int i = 0; i < n; ++i)
                {
                    const Eigen::Vector3d c = g.cellCentre(i, j, k);
                    const double bump = 20*std::exp
                    (
                        -(c - Eigen::Vector3d(0.5, 0.5, 0.5)).squaredNorm()
                       /0.05
                    );
                    force[0][g.index(i, j, k)] = bump;
                    force[2][g.index(i, j, k)] = bump*std::cos(2*M_PI*c.y());
                }
            }
        }
        flow.setBodyForce(force);
        for (int s = 0; s < 20; ++s)
        {
            flow.advance(5e-3);
        }

        const gridOperators& ops = flow.operators();
        const auto divergence = [&](const vectorGrid& a)
        {
            const int m = g.layerSize();
            const scalarGrid d = ops.ddx(a[0]) + ops.ddy(a[1]) + ops.ddz(a[2]);
            return d.segment(m, (n - 1)*m).abs().maxCoeff();
        };
        EXPECT_LT(divergence(flow.velocity()), 1e-12);
        potentialDivergence.push_back(divergence(flow.potential()));
    }
    EXPECT_GT(std::log2(potentialDivergence[0]/potentialDivergence[1]), 1.5);
    EXPECT_GT(std::log2(potentialDivergence[1]/potentialDivergence[2]), 1.5);
}


// ************************************************************************* //
