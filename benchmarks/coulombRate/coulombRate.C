/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    The bare cost of one pole-pole evaluation: the two poles of a fiber
    against a flat array of charges, fiberCore::magneticCharges::coulomb
    and nothing else (no torque, stress, stiffness or search). Prints
    nanoseconds per evaluation, the floor the magnetic update's cost per
    evaluation is measured against (benchmarks/dpmComparisonBenchmark.py).

    Usage: coulombRate [charges per fiber] [repeats]

\*---------------------------------------------------------------------------*/

#include "magneticCharges.H"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int main(int argc, char* argv[])
{
    using fiberCore::magneticPole;
    const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 2000;
    const double radius = 1e-6, q = 1e-6;

    // Charges at random in a 0.2 mm cube, some of them within a ball's
    // reach of the poles, as in a suspension
    std::mt19937 random(1);
    std::uniform_real_distribution<double> x(-1e-4, 1e-4);
    std::vector<magneticPole> charges;
    for (int i = 0; i < n; ++i)
    {
        charges.push_back({{x(random), x(random), x(random)}, i % 2 ? q : -q});
    }
    const magneticPole poles[2] =
    {
        {{0, 0, 1e-5}, q}, {{0, 0, -1e-5}, -q}
    };

    Eigen::Vector3d F(Eigen::Vector3d::Zero());
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k)
    {
        for (const magneticPole& b : charges)
        {
            for (const magneticPole& a : poles)
            {
                F += fiberCore::magneticCharges::coulomb(a, b, radius);
            }
        }
    }
    const double seconds = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start
    ).count();
    std::printf
    (
        "%.3f ns per pole-pole evaluation (%d charges, %d repeats; sum "
        "%.3e)\n", 1e9*seconds/(2.0*n*repeats), n, repeats, F.norm()
    );
    return 0;
}
