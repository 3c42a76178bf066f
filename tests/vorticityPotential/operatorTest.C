/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    The discrete operators of the vorticity-vector-potential solver against
    manufactured solutions: curl, Laplacian and the cell curl converge at
    second order; the FFT Poisson solves converge at second order with
    Dirichlet and Neumann walls, and the Dirichlet Poisson and Helmholtz
    solves satisfy their discrete equations to round-off.

\*---------------------------------------------------------------------------*/

#include "gridOperators.H"
#include "poissonSolver.H"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace vorticityPotential;

namespace
{

const Eigen::Vector3d boxL(2.0, 1.5, 1.0);
const double kx = 2*M_PI/boxL.x();
const double ky = 2*M_PI/boxL.y();
const double kz = M_PI/boxL.z();

using function3 = std::function<double(const Eigen::Vector3d&)>;

boxGrid grid(const int n)
{
    return boxGrid(boxL, {2*n, n + n/2, n});
}

scalarGrid onNodes(const boxGrid& g, const function3& f)
{
    scalarGrid v(g.nNodes());
    for (int k = 0; k <= g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
            for (int i = 0; i < g.nx(); ++i)
                v[g.index(i, j, k)] = f(g.node(i, j, k));
    return v;
}

scalarGrid onCells(const boxGrid& g, const function3& f)
{
    scalarGrid v(g.nCells());
    for (int k = 0; k < g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
            for (int i = 0; i < g.nx(); ++i)
                v[g.index(i, j, k)] = f(g.cellCentre(i, j, k));
    return v;
}

// Largest difference over the interior nodes
double interiorError
(
    const boxGrid& g,
    const scalarGrid& a,
    const scalarGrid& b
)
{
    const int m = g.layerSize();
    const int n = (g.nz() - 1)*m;
    return (a.segment(m, n) - b.segment(m, n)).abs().maxCoeff();
}

double order(const double coarse, const double fine)
{
    return std::log2(coarse/fine);
}

// A smooth periodic field and its derivatives
double phi(const Eigen::Vector3d& p)
{
    return std::sin(kx*p.x())*std::cos(ky*p.y())*std::exp(p.z());
}

// Largest interior error of a computed curl of (phi, 0, phi), whose exact
// value is (dphi/dy, dphi/dz - dphi/dx, -dphi/dy)
double curlError(const boxGrid& g, const vectorGrid& c)
{
    const scalarGrid dy = onNodes(g, [](const Eigen::Vector3d& p)
    {
        return -ky*std::sin(kx*p.x())*std::sin(ky*p.y())*std::exp(p.z());
    });
    const scalarGrid dzMinusDx = onNodes(g, [](const Eigen::Vector3d& p)
    {
        return phi(p)
          - kx*std::cos(kx*p.x())*std::cos(ky*p.y())*std::exp(p.z());
    });
    return std::max
    ({
        interiorError(g, c[0], dy),
        interiorError(g, c[1], dzMinusDx),
        interiorError(g, c[2], -dy)
    });
}

} // End anonymous namespace


TEST(gridOperators, curlAndLaplacianSecondOrder)
{
    std::vector<double> curlErrors, laplacianErrors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g = grid(n);
        const gridOperators ops(g);
        const scalarGrid f = onNodes(g, phi);
        curlErrors.push_back
        (
            curlError(g, ops.curl({f, scalarGrid::Zero(g.nNodes()), f}))
        );

        const scalarGrid lap = onNodes(g, [](const Eigen::Vector3d& p)
        {
            return (1 - kx*kx - ky*ky)*phi(p);
        });
        laplacianErrors.push_back(interiorError(g, ops.laplacian(f), lap));
    }
    // Second order, approached from below on the coarse pair
    for (int r = 0; r < 2; ++r)
    {
        EXPECT_GT(order(curlErrors[r], curlErrors[r + 1]), 1.8 + 0.1*r);
        EXPECT_GT
        (
            order(laplacianErrors[r], laplacianErrors[r + 1]),
            1.8 + 0.1*r
        );
    }
}


TEST(gridOperators, cellCurlSecondOrder)
{
    // (phi, 0, phi) on the cells, its curl at the nodes
    std::vector<double> errors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g = grid(n);
        const gridOperators ops(g);
        const scalarGrid f = onCells(g, phi);
        errors.push_back
        (
            curlError(g, ops.cellCurl({f, scalarGrid::Zero(g.nCells()), f}))
        );
    }
    EXPECT_GT(order(errors[0], errors[1]), 1.8);
    EXPECT_GT(order(errors[1], errors[2]), 1.9);
}


TEST(gridOperators, nodeCellAveragesKeepLinearFields)
{
    const boxGrid g = grid(8);
    const gridOperators ops(g);
    const auto linear = [](const Eigen::Vector3d& p) { return 3 - 2*p.z(); };
    const scalarGrid nodes = onNodes(g, linear);
    const scalarGrid cells = onCells(g, linear);
    EXPECT_LT((ops.nodesToCells(nodes) - cells).abs().maxCoeff(), 1e-14);
    EXPECT_LT
    (
        (ops.cellsToNodes(cells) - nodes).abs().maxCoeff(),
        1e-14
    );
}


TEST(poissonSolver, dirichletExactDiscreteSolveAndSecondOrder)
{
    // psi = sin(kx x) cos(ky y) sin(kz z) + 0.3 + 0.7 z/L_z
    const auto psi = [](const Eigen::Vector3d& p)
    {
        return std::sin(kx*p.x())*std::cos(ky*p.y())*std::sin(kz*p.z())
          + 0.3 + 0.7*p.z()/boxL.z();
    };
    const auto w = [](const Eigen::Vector3d& p)
    {
        return (kx*kx + ky*ky + kz*kz)
           *std::sin(kx*p.x())*std::cos(ky*p.y())*std::sin(kz*p.z());
    };
    std::vector<double> errors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g = grid(n);
        const gridOperators ops(g);
        const scalarGrid rhs = onNodes(g, w);
        const scalarGrid solution =
            poissonSolver(g).solveDirichlet(rhs, 0.3, 1.0);

        // The discrete equations hold to round-off, walls exactly
        EXPECT_LT
        (
            interiorError(g, -ops.laplacian(solution), rhs),
            1e-10*rhs.abs().maxCoeff()
        );
        EXPECT_DOUBLE_EQ(solution[0], 0.3);
        EXPECT_DOUBLE_EQ(solution[g.nNodes() - 1], 1.0);

        // The Helmholtz equation of implicit diffusion, (sigma - Lap) w = r
        const double sigma = 7.5;
        const poissonSolver solver(g);
        poissonSolver::spectrum s = solver.transform().forward(rhs);
        solver.solve(s, false, sigma);
        const scalarGrid w = solver.transform().inverse(s);
        EXPECT_LT
        (
            interiorError(g, sigma*w - ops.laplacian(w), rhs),
            1e-10*rhs.abs().maxCoeff()
        );

        errors.push_back((solution - onNodes(g, psi)).abs().maxCoeff());
    }
    EXPECT_GT(order(errors[0], errors[1]), 1.95);
    EXPECT_GT(order(errors[1], errors[2]), 1.95);
}


TEST(poissonSolver, neumannGaugeAndSecondOrder)
{
    // psi = cos(kx x) sin(ky y) cos(kz z); the right-hand side also has a
    // layer-mean part, 4 kz^2 cos(2 kz z), which only moves the layer means
    // that the gauge sets to zero
    const auto psi = [](const Eigen::Vector3d& p)
    {
        return std::cos(kx*p.x())*std::sin(ky*p.y())*std::cos(kz*p.z());
    };
    const auto w = [](const Eigen::Vector3d& p)
    {
        return (kx*kx + ky*ky + kz*kz)*std::cos(kx*p.x())*std::sin(ky*p.y())
           *std::cos(kz*p.z())
          + 4*kz*kz*std::cos(2*kz*p.z());
    };
    std::vector<double> errors;
    for (const int n : {8, 16, 32})
    {
        const boxGrid g = grid(n);
        const gridOperators ops(g);
        const scalarGrid solution =
            poissonSolver(g).solveNeumann(onNodes(g, w));
        const Eigen::ArrayXd means = ops.layerMeans(solution);
        EXPECT_LT(means.abs().maxCoeff(), 1e-13);
        errors.push_back((solution - onNodes(g, psi)).abs().maxCoeff());
    }
    EXPECT_GT(order(errors[0], errors[1]), 1.95);
    EXPECT_GT(order(errors[1], errors[2]), 1.95);
}


TEST(boxGrid, refusesTooFewCells)
{
    EXPECT_THROW(boxGrid(boxL, {4, 4, 1}), std::invalid_argument);
    EXPECT_THROW(boxGrid(Eigen::Vector3d(1, -1, 1), {4, 4, 4}),
                 std::invalid_argument);
}


// ************************************************************************* //
