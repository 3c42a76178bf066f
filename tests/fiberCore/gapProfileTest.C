// The velocity profile across the gap and its slope, the bound on how
// fast two bodies' reference velocities part

#include "gapProfile.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fiberCore;

// In Couette flow the profile is the walls' line, and its slope their
// shear rate
TEST(gapProfile, couetteFlowIsTheWallsLineAndTheirShearRate)
{
    const double zMin = -2e-4, H = 1.5e-3, G = 12;
    const Eigen::Vector3d bottom(-0.5*G*H, 0, 0), top(0.5*G*H, 0, 0);
    const int n = 7;
    std::vector<Eigen::Vector3d> layers;
    for (int k = 0; k < n; ++k)
    {
        layers.push_back(bottom + G*(k + 0.5)*H/n*Eigen::Vector3d::UnitX());
    }
    const gapProfile u(zMin, H, bottom, layers, top);
    EXPECT_NEAR(u.slope(), G, 1e-12*G);
    for (const double s : {0.0, 0.03, 0.31, 0.5, 0.77, 1.0})
    {
        const Eigen::Vector3d expected =
            bottom + G*s*H*Eigen::Vector3d::UnitX();
        EXPECT_LT((u(zMin + s*H) - expected).norm(), 1e-14);
    }
    // Constant beyond the walls
    EXPECT_EQ(u(zMin - H), bottom);
    EXPECT_EQ(u(zMin + 2*H), top);
}


// A start-up profile: the nodes are reproduced, and no two heights' values
// part faster than the slope, which the steepest piece reaches
TEST(gapProfile, slopeBoundsEveryPairAndTheSteepestPieceReachesIt)
{
    std::mt19937 random(5);
    std::uniform_real_distribution<double> uniform(-1, 1);
    const double zMin = 0, H = 2e-3;
    const int n = 16;
    const Eigen::Vector3d bottom(0, 0, 0), top(1.85e-2, 0, 0);
    std::vector<Eigen::Vector3d> layers;
    for (int k = 0; k < n; ++k)
    {
        // Erfc-like from the top wall, with cross-flow noise
        const double depth = (n - k - 0.5)/n;
        layers.push_back
        (
            top*std::exp(-8*depth)
          + 1e-4*Eigen::Vector3d(uniform(random), uniform(random), 0)
        );
    }
    const gapProfile u(zMin, H, bottom, layers, top);
    EXPECT_LT((u(zMin) - bottom).norm(), 1e-15);
    EXPECT_LT((u(zMin + H) - top).norm(), 1e-15);
    for (int k = 0; k < n; ++k)
    {
        EXPECT_LT((u(zMin + (k + 0.5)*H/n) - layers[k]).norm(), 1e-15);
    }
    // The steepest piece is next to the top wall: half a layer down
    const double half = 0.5*H/n;
    EXPECT_NEAR
    (
        u.slope(), (top - layers.back()).norm()/half, 1e-9*u.slope()
    );
    double largest = 0;
    for (int pair = 0; pair < 10000; ++pair)
    {
        const double a = zMin + H*(0.5 + 0.6*uniform(random));
        const double b = zMin + H*(0.5 + 0.6*uniform(random));
        if (a == b)
        {
            continue;
        }
        const double ratio = (u(a) - u(b)).norm()/std::abs(a - b);
        EXPECT_LE(ratio, u.slope()*(1 + 1e-12));
        largest = std::max(largest, ratio);
    }
    EXPECT_GT(largest, 0.5*u.slope());
    // Across a body: the steepest piece it overlaps, the walls' at the top
    EXPECT_EQ(u.slope(zMin + H - half, zMin + 2*H), u.slope());
    EXPECT_EQ(u.slope(zMin - H, zMin + H), u.slope());
    const double middle = u.slope(zMin + 0.45*H, zMin + 0.55*H);
    EXPECT_LT(middle, 0.2*u.slope());
    EXPECT_GT(middle, 0);
    EXPECT_LE(u.slope(zMin + 0.47*H, zMin + 0.53*H), middle);
}


TEST(gapProfile, needsAHeightAndALayer)
{
    const Eigen::Vector3d zero(Eigen::Vector3d::Zero());
    EXPECT_THROW(gapProfile(0, 1, zero, {}, zero), std::domain_error);
    EXPECT_THROW(gapProfile(0, 0, zero, {zero}, zero), std::domain_error);
}
