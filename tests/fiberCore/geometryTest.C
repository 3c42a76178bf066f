// Geometric kernels: closest points of two fiber axes, and the deposition
// kernel's moments on the box grid

#include "boxKernel.H"
#include "mortonOrder.H"
#include "periodicBins.H"
#include "reachSearch.H"
#include "segmentDistance.H"
#include "torquePair.H"
#include "stressletDipoles.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

using Eigen::Vector3d;
using namespace fiberCore;

namespace
{

// Brute force: the smallest distance over a fine grid of s, refined once
double bruteForceDistance
(
    const Vector3d& ci, const Vector3d& zi, double li,
    const Vector3d& cj, const Vector3d& zj, double lj
)
{
    auto distanceTo = [&](const double s)
    {
        // Closest point on j to a point on i is a clamped projection
        const Vector3d p = ci + s*zi;
        const double t =
            std::min(std::max((p - cj).dot(zj), -0.5*lj), 0.5*lj);
        return (cj + t*zj - p).norm();
    };
    const int n = 2000;
    double best = 1e300, sBest = 0;
    for (int k = 0; k <= n; ++k)
    {
        const double s = li*(double(k)/n - 0.5);
        if (distanceTo(s) < best)
        {
            best = distanceTo(s);
            sBest = s;
        }
    }
    for (int k = -100; k <= 100; ++k)
    {
        const double s = std::min
        (
            std::max(sBest + k*li/n/100, -0.5*li), 0.5*li
        );
        best = std::min(best, distanceTo(s));
    }
    return best;
}

} // End anonymous namespace


TEST(segmentDistance, matchesBruteForceOnRandomPairs)
{
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    auto randomUnit = [&]()
    {
        Vector3d z(u(gen), u(gen), u(gen));
        return Vector3d(z.normalized());
    };
    double worst = 0;
    for (int pair = 0; pair < 10000; ++pair)
    {
        const Vector3d ci(u(gen), u(gen), u(gen));
        const Vector3d cj(u(gen), u(gen), u(gen));
        const Vector3d zi = randomUnit(), zj = randomUnit();
        const double li = 0.2 + 1.8*(u(gen) + 1)/2;
        const double lj = 0.2 + 1.8*(u(gen) + 1)/2;
        const closestPoints p = segmentDistance(ci, zi, li, cj, zj, lj);
        const double brute = bruteForceDistance(ci, zi, li, cj, zj, lj);
        // Never worse than brute force, and consistent with s_ij, s_ji
        EXPECT_LE(p.g.norm(), brute + 1e-12);
        EXPECT_LE(std::abs(p.si), 0.5*li + 1e-15);
        EXPECT_LE(std::abs(p.sj), 0.5*lj + 1e-15);
        EXPECT_NEAR
        (
            (p.g - ((cj + p.sj*zj) - (ci + p.si*zi))).norm(), 0, 1e-14
        );
        worst = std::max(worst, brute - p.g.norm());
    }
    EXPECT_LT(worst, 1e-6);
}

TEST(segmentDistance, parallelOverlapTakesMiddle)
{
    const Vector3d z(1, 0, 0);
    // j shifted by 0.4 along the axis and 0.1 across: overlap [-0.1, 0.5]
    const closestPoints p = segmentDistance
    (
        Vector3d::Zero(), z, 1.0, Vector3d(0.4, 0.1, 0), z, 1.0
    );
    EXPECT_NEAR(p.si, 0.2, 1e-14);
    EXPECT_NEAR(p.sj, -0.2, 1e-14);
    EXPECT_NEAR((p.g - Vector3d(0, 0.1, 0)).norm(), 0, 1e-14);

    // Antiparallel, end to end without overlap: the two near ends
    const closestPoints q = segmentDistance
    (
        Vector3d::Zero(), z, 1.0, Vector3d(1.5, 0, 0), -z, 1.0
    );
    EXPECT_NEAR(q.si, 0.5, 1e-14);
    EXPECT_NEAR(q.sj, 0.5, 1e-14);
    EXPECT_NEAR(q.g.norm(), 0.5, 1e-14);
}

TEST(segmentDistance, crossingAndSymmetry)
{
    const closestPoints p = segmentDistance
    (
        Vector3d::Zero(), Vector3d(1, 0, 0), 2.0,
        Vector3d(0.3, 0, 0.2), Vector3d(0, 1, 0), 2.0
    );
    EXPECT_NEAR(p.si, 0.3, 1e-14);
    EXPECT_NEAR(p.sj, 0, 1e-14);
    EXPECT_NEAR((p.g - Vector3d(0, 0, 0.2)).norm(), 0, 1e-14);
    const closestPoints q = segmentDistance
    (
        Vector3d(0.3, 0, 0.2), Vector3d(0, 1, 0), 2.0,
        Vector3d::Zero(), Vector3d(1, 0, 0), 2.0
    );
    EXPECT_NEAR((q.g + p.g).norm(), 0, 1e-14);
}

TEST(boxKernel, momentsEverywhereIncludingWallsAndCyclicFaces)
{
    const Vector3d L(1.0, 0.5, 0.8);
    const boxKernel kernel
    (
        Vector3d::Zero(), L, {8, 4, 10}, {true, true, false}
    );
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int sample = 0; sample < 2000; ++sample)
    {
        // Also points just outside the periodic faces (force pairs)
        const Vector3d p
        (
            -0.05 + 1.1*u(gen)*L(0), -0.05 + 1.1*u(gen)*L(1), u(gen)*L(2)
        );
        double sum = 0;
        Vector3d moment = Vector3d::Zero();
        for (const kernelWeight& c : kernel.weights(p))
        {
            sum += c.weight;
            moment += c.weight*c.centre;
            for (int d = 0; d < 3; ++d)
            {
                ASSERT_GE(c.ijk[d], 0);
                ASSERT_LT(c.ijk[d], kernel.n()[d]);
            }
        }
        EXPECT_NEAR(sum, 1, 1e-13);
        EXPECT_NEAR((moment - p).norm(), 0, 1e-13);
    }
}

TEST(boxKernel, interiorWeightsArePositiveTrilinear)
{
    const boxKernel kernel
    (
        Vector3d::Zero(), Vector3d(1, 1, 1), {4, 4, 4}, {true, true, false}
    );
    // Midway between four cell centres in x-y, on a centre in z
    for (const kernelWeight& c : kernel.weights(Vector3d(0.25, 0.25, 0.375)))
    {
        EXPECT_GE(c.weight, 0);
        if (c.weight > 0)
        {
            EXPECT_NEAR(c.weight, 0.25, 1e-14);
            EXPECT_EQ(c.ijk[2], 1);
        }
    }
}

TEST(boxKernel, dominatingWeightsHoldTheExchangeNextToWalls)
{
    // Between a wall and the last cell centre the force's weights fold the
    // missing cell back (one negative, their squares summing to more than
    // one); the drag rate's weights, on the same cells in the same order,
    // stay positive, equal the force's wherever no folding is needed, and
    // diag(d) - w w^T is positive semi-definite
    const Vector3d L(1.0, 0.5, 0.8);
    const boxKernel kernel
    (
        Vector3d::Zero(), L, {8, 4, 10}, {true, true, false}
    );
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(0, 1);
    int folded = 0;
    for (int sample = 0; sample < 2000; ++sample)
    {
        const Vector3d p(u(gen)*L(0), u(gen)*L(1), u(gen)*L(2));
        const boxKernel::stencil force(kernel.weights(p));
        const boxKernel::stencil rate(kernel.dominatingWeights(p));
        const bool nearWall = p(2) < 0.04 || p(2) > L(2) - 0.04;
        Eigen::Matrix<double, 8, 1> w, d;
        for (std::size_t k = 0; k < force.size(); ++k)
        {
            EXPECT_EQ(rate[k].ijk, force[k].ijk);
            EXPECT_GE(rate[k].weight, 0);
            if (!nearWall)
            {
                EXPECT_NEAR(rate[k].weight, force[k].weight, 1e-15);
            }
            w(k) = force[k].weight;
            d(k) = rate[k].weight;
        }
        const Eigen::Matrix<double, 8, 8> held
        (
            Eigen::Matrix<double, 8, 8>(d.asDiagonal()) - w*w.transpose()
        );
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>> eigen(held);
        EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-13);
        folded += nearWall && w.minCoeff() < 0;
    }
    EXPECT_GT(folded, 100);
}

TEST(periodicBins, findsEveryPointWithinTheBinSizeAcrossPeriodicFaces)
{
    const Vector3d L(1.0, 0.6, 0.5);
    const double range = 0.13;
    periodicBins bins(Vector3d::Zero(), L, range, {true, true, false});
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vector3d> points;
    for (int i = 0; i < 3000; ++i)
    {
        points.emplace_back(u(gen)*L(0), u(gen)*L(1), u(gen)*L(2));
        bins.insert(i, points.back());
    }
    for (int i = 0; i < 200; ++i)
    {
        std::vector<int> found = bins.neighbours(points[i]);
        std::sort(found.begin(), found.end());
        // No point is listed twice
        EXPECT_TRUE(std::adjacent_find(found.begin(), found.end())
                 == found.end());
        for (int j = 0; j < int(points.size()); ++j)
        {
            const double r =
                bins.minimumImage(points[j] - points[i]).norm();
            if (r < range)
            {
                EXPECT_TRUE(std::binary_search(found.begin(), found.end(), j))
                    << "point " << j << " at " << r << " from " << i;
            }
        }
    }
}

// Points with their own reaches, a tenth of them reaching 1.5 to 6 times
// as far as the rest, and a few wanted: every pair within
// max(floor, base + e_i + e_j) is listed for each wanted point once, and
// the far-reaching points leave the typical points' lists as short as
// without them
TEST(reachSearch, findsEveryPairWithinItsOwnReachOnce)
{
    const Vector3d L(1.0, 0.8, 0.5);
    const double floor = 0.06, base = 0.04;
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vector3d> points;
    std::vector<double> reaches, typicalOnly;
    std::vector<bool> wanted;
    for (int i = 0; i < 4000; ++i)
    {
        points.emplace_back(u(gen)*L(0), u(gen)*L(1), u(gen)*L(2));
        typicalOnly.push_back(0.01*u(gen));
        reaches.push_back
        (
            i % 10 == 3 ? 0.015 + 0.045*u(gen) : typicalOnly.back()
        );
        wanted.push_back(i % 3 == 0);
    }
    const reachSearch search
    (
        Vector3d::Zero(), L, {true, true, false}, floor, base, points,
        reaches, wanted
    );
    const reachSearch typical
    (
        Vector3d::Zero(), L, {true, true, false}, floor, base, points,
        typicalOnly, wanted
    );
    std::size_t listed = 0, listedTypical = 0, farPairs = 0;
    for (int i = 0; i < int(points.size()); ++i)
    {
        if (!wanted[i])
        {
            continue;
        }
        std::vector<int> found = search.candidates(i);
        listed += found.size();
        listedTypical += typical.candidates(i).size();
        std::sort(found.begin(), found.end());
        EXPECT_TRUE(std::adjacent_find(found.begin(), found.end())
                 == found.end()) << "a point listed twice for " << i;
        EXPECT_FALSE(std::binary_search(found.begin(), found.end(), i));
        for (int j = 0; j < int(points.size()); ++j)
        {
            const double r =
                search.minimumImage(points[j] - points[i]).norm();
            if (j != i && r < std::max(floor, base + reaches[i] + reaches[j]))
            {
                EXPECT_TRUE(std::binary_search(found.begin(), found.end(), j))
                    << "point " << j << " at " << r << " from " << i;
                farPairs += search.far(i) || search.far(j);
            }
        }
    }
    EXPECT_GT(farPairs, 100u);
    // The bins are those of the typical reaches: the lists grow by about
    // the pairs with a far-reaching point, not by the (6 times as wide)
    // farthest reach
    EXPECT_LT(listed, listedTypical + 2*farPairs);
}

// A search run again with other points, as many reaching as far (the
// same bins), more of them reaching farther (other bins), or fewer, lists
// what a new search lists
TEST(reachSearch, aSearchAgainListsAsANewOne)
{
    const Vector3d L(1.0, 0.8, 0.5);
    std::mt19937 gen(9);
    std::uniform_real_distribution<double> u(0, 1);
    auto scene = [&](const int n, const double reach)
    {
        std::tuple<std::vector<Vector3d>, std::vector<double>,
            std::vector<bool>> s;
        for (int i = 0; i < n; ++i)
        {
            std::get<0>(s).emplace_back(u(gen)*L(0), u(gen)*L(1), u(gen)*L(2));
            std::get<1>(s).push_back(reach*u(gen)*(i % 10 == 3 ? 4 : 1));
            std::get<2>(s).push_back(i % 2 == 0);
        }
        return s;
    };
    const auto first = scene(1500, 0.01);
    reachSearch again
    (
        Vector3d::Zero(), L, {true, true, false}, 0.06, 0.04,
        std::get<0>(first), std::get<1>(first), std::get<2>(first)
    );
    // The same bins emptied and filled again, other bins, the first again
    for
    (
        const auto& next
      : {scene(1200, 0.008), scene(3000, 0.03), scene(700, 0.005)}
    )
    {
        const auto& points = std::get<0>(next);
        again.search
        (
            0.06, 0.04, points, std::get<1>(next), std::get<2>(next)
        );
        const reachSearch fresh
        (
            Vector3d::Zero(), L, {true, true, false}, 0.06, 0.04, points,
            std::get<1>(next), std::get<2>(next)
        );
        std::vector<int> listed;
        for (int i = 0; i < int(points.size()); i += 2)
        {
            again.candidates(i, listed);
            std::vector<int> expected(fresh.candidates(i));
            std::sort(listed.begin(), listed.end());
            std::sort(expected.begin(), expected.end());
            EXPECT_EQ(listed, expected) << "point " << i;
            EXPECT_EQ(again.far(i), fresh.far(i));
        }
    }
}

// A box whose wall gap holds a single bin, narrower than the bins asked
// for, and one point reaching far: its search covers the others without
// more layers than the bins allow
TEST(reachSearch, aSingleBinAcrossTheWallsLimitsNoSearch)
{
    const Vector3d L(10, 10, 1.1);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vector3d> points;
    std::vector<double> reaches;
    for (int i = 0; i < 400; ++i)
    {
        points.emplace_back(u(gen)*L(0), u(gen)*L(1), u(gen)*L(2));
        reaches.push_back(i == 0 ? 2.5 : 0.1*u(gen));
    }
    const reachSearch search
    (
        Vector3d::Zero(), L, {true, true, false}, 1, 1, points, reaches,
        std::vector<bool>(points.size(), true)
    );
    std::vector<int> found = search.candidates(0);
    std::sort(found.begin(), found.end());
    for (int j = 1; j < int(points.size()); ++j)
    {
        const double r = search.minimumImage(points[j] - points[0]).norm();
        if (r < 1 + reaches[0] + reaches[j])
        {
            EXPECT_TRUE(std::binary_search(found.begin(), found.end(), j))
                << "point " << j << " at " << r;
        }
    }
}

TEST(periodicBins, minimumImage)
{
    const periodicBins bins
    (
        Vector3d::Zero(), Vector3d(1, 2, 3), 0.5, {true, true, false}
    );
    const Vector3d d = bins.minimumImage(Vector3d(0.9, -1.5, 2.5));
    EXPECT_NEAR((d - Vector3d(-0.1, 0.5, 2.5)).norm(), 0, 1e-15);
}

TEST(torquePairs, aPureCoupleOfTheTorque)
{
    // Sum zero, moment T, first moment sum f x^T antisymmetric (no
    // stresslet), all four forces at D/2 from the centre normal to T
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const double D = 1e-5;
    for (int sample = 0; sample < 1000; ++sample)
    {
        const Vector3d T(u(gen)*1e-12, u(gen)*1e-12, u(gen)*1e-12);
        // Every fourth: torque along the axis (spin), the fallback branch
        const Vector3d z = sample % 4
            ? Vector3d(u(gen), u(gen), u(gen)).normalized()
            : Vector3d(T.normalized());
        Vector3d moment = Vector3d::Zero(), sum = Vector3d::Zero();
        Eigen::Matrix3d first = Eigen::Matrix3d::Zero();
        for (const pointForce& p : torquePairs(T, z, D))
        {
            moment += p.offset.cross(p.force);
            sum += p.force;
            first += p.force*p.offset.transpose();
            EXPECT_NEAR(p.offset.norm(), 0.5*D, 1e-18);
            EXPECT_NEAR(p.offset.dot(T), 0, 1e-12*T.norm()*D);
        }
        EXPECT_LT((moment - T).norm(), 1e-14*T.norm());
        EXPECT_LT(sum.norm(), 1e-14*T.norm()/D);
        EXPECT_LT((first + first.transpose()).norm(), 1e-14*T.norm());
    }
}

TEST(stressletDipoles, firstMomentIsMinusTheStressletOnTheCellsToo)
{
    // Sum and moment zero, first moment sum f x^T = -S of the point
    // forces, and of the cells' forces once spread by the kernel (also at
    // the walls and across cyclic faces)
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const boxKernel kernel
    (
        Vector3d::Zero(), L, {8, 8, 8}, {true, true, false}
    );
    std::mt19937 gen(13);
    std::uniform_real_distribution<double> u(-1, 1);
    const double d = 1e-5;
    for (int sample = 0; sample < 500; ++sample)
    {
        Eigen::Matrix3d A;
        for (int k = 0; k < 9; ++k)
        {
            A(k/3, k%3) = 1e-12*u(gen);
        }
        const Eigen::Matrix3d S =
            0.5*(A + A.transpose()) - (A.trace()/3)*Eigen::Matrix3d::Identity();
        const Vector3d c
        (
            L(0)*(0.5 + 0.55*u(gen)), L(1)*(0.5 + 0.5*u(gen)),
            L(2)*(0.5 + 0.49*u(gen))
        );
        Vector3d sum = Vector3d::Zero(), moment = Vector3d::Zero();
        Eigen::Matrix3d first = Eigen::Matrix3d::Zero();
        Eigen::Matrix3d cells = Eigen::Matrix3d::Zero();
        for (const pointForce& p : stressletDipoles(S, d))
        {
            sum += p.force;
            moment += p.offset.cross(p.force);
            first += p.force*p.offset.transpose();
            for (const kernelWeight& w : kernel.weights(c + p.offset))
            {
                cells += w.weight*p.force*(w.centre - c).transpose();
            }
        }
        const double scale = S.norm();
        EXPECT_LT(sum.norm(), 1e-14*scale/d);
        EXPECT_LT(moment.norm(), 1e-14*scale);
        EXPECT_LT((first + S).norm(), 1e-14*scale);
        EXPECT_LT((cells + S).norm(), 1e-9*scale);
    }
}

// The Morton order of a 16^3 lattice of cell centres: each octant before
// the next, and every run of 64 consecutive cells a 4^3 block
TEST(mortonOrder, fillsTheBoxBlockByBlock)
{
    const Vector3d origin(-1, 0, 2), L(2, 1, 0.5);
    const int n = 16;
    std::vector<std::pair<std::uint64_t, Eigen::Vector3i>> cells;
    for (int k = 0; k < n; ++k)
    {
        for (int j = 0; j < n; ++j)
        {
            for (int i = 0; i < n; ++i)
            {
                const Vector3d p =
                    origin
                  + (Vector3d(i, j, k) + Vector3d::Constant(0.5))
                   .cwiseProduct(L)/n;
                cells.emplace_back
                (
                    mortonKey(p, origin, L), Eigen::Vector3i(i, j, k)
                );
            }
        }
    }
    std::sort
    (
        cells.begin(), cells.end(),
        [](const std::pair<std::uint64_t, Eigen::Vector3i>& a,
           const std::pair<std::uint64_t, Eigen::Vector3i>& b)
        {
            return a.first < b.first;
        }
    );
    for (std::size_t run = 0; run < cells.size(); run += 64)
    {
        Eigen::Vector3i lo(cells[run].second), hi(lo);
        for (std::size_t m = run; m < run + 64; ++m)
        {
            lo = lo.cwiseMin(cells[m].second);
            hi = hi.cwiseMax(cells[m].second);
        }
        EXPECT_EQ(hi - lo, Eigen::Vector3i::Constant(3)) << "run " << run;
    }
    // The first eighth is the lowest octant, the last the highest
    EXPECT_EQ(cells[n*n*n/8 - 1].second, Eigen::Vector3i::Constant(7));
    EXPECT_EQ(cells[7*n*n*n/8].second, Eigen::Vector3i::Constant(8));
    // Outside the box: the nearest face's key
    EXPECT_EQ(mortonKey(Vector3d(-5, -5, -5), origin, L), 0u);
}
