// The magnetic pole sum the cloud runs (periodicPoleSum): the third law,
// shift invariance, the walls' pull, and its periodic copies, cut-off and
// wall reflections against an independent converged sum of the charges

#include "periodicPoleSum.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

using Eigen::Vector3d;
using namespace fiberCore;

namespace
{

const double l = 1e-4, D = 1e-5, M = 1e5;
const double k = magneticCharges::mu0/(4*M_PI);
const Vector3d ez(0, 0, 1);

poleSumSettings settings
(
    const int shells,
    const bool wallImages = false,
    const int reflections = 1,
    const double cutoff = 0,
    const bool cutoffEachImage = false
)
{
    return poleSumSettings
    {
        M, ez, shells, wallImages, reflections, cutoff, cutoffEachImage
    };
}

// The charges +-q, q = M pi D^2/4 (z.e_z), at the ends c +- l/2 z
struct charge
{
    Vector3d x;
    double q;
};

std::vector<charge> chargesOf(const magneticFiber& f)
{
    const double q = M*M_PI*D*D/4*f.axis.dot(ez);
    return {{f.centre + 0.5*l*f.axis, q}, {f.centre - 0.5*l*f.axis, -q}};
}

// n fibers at random in the box, their poles (and their periodic copies')
// at least 2 D apart and 2 D from the walls, so that Coulomb's law holds
// between every pair of charges and images
std::vector<magneticFiber> randomFibers
(
    const int n,
    const Vector3d& L,
    const unsigned seed,
    const bool alongField
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<magneticFiber> fibers;
    while (int(fibers.size()) < n)
    {
        const Vector3d z(u(gen) - 0.5, u(gen) - 0.5, u(gen));
        const magneticFiber f
        {
            int(fibers.size()),
            Vector3d(u(gen)*L(0), u(gen)*L(1), (0.1 + 0.8*u(gen))*L(2)),
            alongField ? ez : Vector3d(z.normalized()), l, D
        };
        bool apart = true;
        for (const charge& a : chargesOf(f))
        {
            apart = apart && a.x(2) > 2*D && a.x(2) < L(2) - 2*D;
        }
        for (const magneticFiber& g : fibers)
        {
            for (const charge& a : chargesOf(f))
            {
                for (const charge& b : chargesOf(g))
                {
                    Vector3d r = a.x - b.x;
                    for (int c = 0; c < 2; ++c)
                    {
                        r(c) -= L(c)*std::round(r(c)/L(c));
                    }
                    apart = apart && r.norm() > 2*D;
                }
            }
        }
        if (apart)
        {
            fibers.push_back(f);
        }
    }
    return fibers;
}

poleAction productionAction
(
    const std::vector<magneticFiber>& fibers,
    const int i,
    const Vector3d& L,
    const poleSumSettings& s
)
{
    periodicPoleSum sum(s, Vector3d::Zero(), L);
    sum.setFibers(fibers);
    return sum.actionOn(fibers[i], {0, s.cutoff});
}

// Independent reference: Coulomb's law written out between the point
// charges, summed over the (2N + 1)^2 copies of every fiber around fiber
// i (its own uncopied charges excluded), with the images of the walls
// z = 0 and L_z up to order 'images' (-q at 2nH - z, +q at z + 2nH)
void squareSum
(
    const std::vector<magneticFiber>& fibers,
    const int i,
    const Vector3d& L,
    const int N,
    const int images,
    Vector3d& F,
    Vector3d& T
)
{
    F.setZero();
    T.setZero();
    const double H = L(2);
    for (const magneticFiber& g : fibers)
    {
        Vector3d d = g.centre - fibers[i].centre;
        for (int c = 0; c < 2; ++c)
        {
            d(c) -= L(c)*std::round(d(c)/L(c));
        }
        // g's charges at its minimum image (real), then their images
        std::vector<charge> sources;
        for (const charge& b : chargesOf(g))
        {
            sources.push_back({b.x - g.centre + fibers[i].centre + d, b.q});
        }
        for (int m = 0; m < 2 && images >= 0; ++m)
        {
            const charge b(sources[m]);
            for (int n = -images; n <= images; ++n)
            {
                if (n != 0)
                {
                    sources.push_back
                    (
                        {Vector3d(b.x(0), b.x(1), b.x(2) + 2*n*H), b.q}
                    );
                }
                sources.push_back
                (
                    {Vector3d(b.x(0), b.x(1), 2*n*H - b.x(2)), -b.q}
                );
            }
        }
        for (int nx = -N; nx <= N; ++nx)
        {
            for (int ny = -N; ny <= N; ++ny)
            {
                const Vector3d shift(nx*L(0), ny*L(1), 0);
                const bool self = g.id == fibers[i].id && nx == 0 && ny == 0;
                for (const charge& a : chargesOf(fibers[i]))
                {
                    for (std::size_t m = self ? 2 : 0; m < sources.size(); ++m)
                    {
                        const charge& b = sources[m];
                        const Vector3d r(a.x - b.x - shift);
                        const Vector3d Fab(k*a.q*b.q*r/std::pow(r.norm(), 3));
                        F += Fab;
                        T += (a.x - fibers[i].centre).cross(Fab);
                    }
                }
            }
        }
    }
}

// The converged sum without walls: square sums of 64 and 128 copies per
// side extrapolated by their tails, 1/N^3 for the force and 1/N for the
// torque (a dipole in the field of a truncated sheet of dipoles, whose rim
// leaves 1/N)
void convergedSum
(
    const std::vector<magneticFiber>& fibers,
    const int i,
    const Vector3d& L,
    Vector3d& F,
    Vector3d& T
)
{
    Vector3d F1, T1, F2, T2;
    squareSum(fibers, i, L, 64, -1, F1, T1);
    squareSum(fibers, i, L, 128, -1, F2, T2);
    F = (8*F2 - F1)/7;
    T = 2*T2 - T1;
}

// Configurations each test runs through
const std::vector<unsigned> seeds{1, 2, 3, 4, 5, 6, 7, 8};

// Over the seeds, per setting: the largest error and the median one
void tabulate
(
    const char* title,
    const std::vector<double>& settings,
    const std::vector<std::vector<double>>& errors,
    std::vector<double>& largest,
    std::vector<double>& median
)
{
    std::printf("%s | largest over %zu configurations | median\n", title,
        errors.size());
    for (std::size_t k = 0; k < settings.size(); ++k)
    {
        std::vector<double> e;
        for (const std::vector<double>& seed : errors)
        {
            e.push_back(seed[k]);
        }
        std::sort(e.begin(), e.end());
        largest.push_back(e.back());
        median.push_back(0.5*(e[(e.size() - 1)/2] + e[e.size()/2]));
        std::printf("%g | %.2e | %.2e\n", settings[k], largest.back(),
            median.back());
    }
}

// For each seed, n random fibers along the field: per value of a setting,
// the largest force error against the reference over the configuration's
// largest reference force
std::vector<std::vector<double>> forceErrorsOverSeeds
(
    const int n,
    const Vector3d& L,
    const std::vector<double>& values,
    const std::function<Vector3d(const std::vector<magneticFiber>&, int)>&
        reference,
    const std::function<poleSumSettings(double)>& settingsOf
)
{
    std::vector<std::vector<double>> errors;
    for (const unsigned seed : seeds)
    {
        const std::vector<magneticFiber> fibers =
            randomFibers(n, L, seed, true);
        std::vector<double> e(values.size(), 0);
        double largest = 0;
        for (int i = 0; i < n; ++i)
        {
            const Vector3d F(reference(fibers, i));
            largest = std::max(largest, F.norm());
            for (std::size_t k = 0; k < values.size(); ++k)
            {
                const poleAction a
                (
                    productionAction(fibers, i, L, settingsOf(values[k]))
                );
                e[k] = std::max(e[k], (a.force - F).norm());
            }
        }
        for (double& x : e)
        {
            x /= largest;
        }
        errors.push_back(e);
    }
    return errors;
}

} // End anonymous namespace


TEST(periodicPoleSum, thirdLawOverRealAndPeriodicPairs)
{
    const Vector3d L(1e-3, 8e-4, 1e-3);
    const std::vector<magneticFiber> fibers = randomFibers(20, L, 9, false);
    Vector3d total = Vector3d::Zero();
    double scale = 0;
    for (int i = 0; i < 20; ++i)
    {
        const Vector3d F(productionAction(fibers, i, L, settings(2)).force);
        total += F;
        scale = std::max(scale, F.norm());
    }
    EXPECT_LT(total.norm(), 1e-12*scale);
}

TEST(periodicPoleSum, nearAndHeldPairsAddUpToTheWholeSum)
{
    // The cloud's multiple time stepping: the pairs nearer than r from a
    // sum whose cell list is r wide, and the rest from the whole sum, make
    // the whole action (force, torque, stress, wall forces, evaluations),
    // with and without a cut-off, with periodic copies and wall images
    // (with their fibers, or each by its own centre)
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const std::vector<magneticFiber> fibers = randomFibers(40, L, 5, false);
    const double r = 2.5*l;
    for (const bool each : {false, true})
    for (const double cutoff : {0.0, 4e-4})
    {
        const poleSumSettings s(settings(1, true, 1, cutoff, each));
        poleSumSettings nearSettings(s);
        nearSettings.cutoff = r;
        periodicPoleSum whole(s, Vector3d::Zero(), L);
        periodicPoleSum near(nearSettings, Vector3d::Zero(), L);
        whole.setFibers(fibers);
        near.setFibers(fibers);
        long held = 0, nearby = 0;
        for (const magneticFiber& f : fibers)
        {
            const poleAction all(whole.actionOn(f, {0, cutoff}));
            const poleAction far(whole.actionOn(f, {r, cutoff}));
            poleAction split(near.actionOn(f, {0, r}));
            // (Every fiber's own images lie near it, unless each image
            // counts by its own centre)
            EXPECT_TRUE(each || split.evaluations > 0);
            nearby += split.evaluations;
            held += far.evaluations;
            split += far;
            const double F = all.force.norm(), T = all.torque.norm();
            EXPECT_LT((split.force - all.force).norm(), 1e-12*F);
            EXPECT_LT((split.torque - all.torque).norm(), 1e-12*T);
            EXPECT_LT((split.stress - all.stress).norm(), 1e-12*F*l);
            EXPECT_LT
            (
                (split.wallForces[1] - all.wallForces[1]).norm(), 1e-12*F
            );
            EXPECT_EQ(split.evaluations, all.evaluations);
            EXPECT_NEAR(split.stiffness, all.stiffness, 1e-12*all.stiffness);
        }
        EXPECT_GT(held, 0) << cutoff;
        EXPECT_GT(nearby, 0) << cutoff;
    }
}

// The same action to 1e-12: force, torque, stress, wall forces, stiffness
void expectSameAction(const poleAction& a, const poleAction& b)
{
    const double F = a.force.norm(), T = a.torque.norm();
    EXPECT_LE((a.force - b.force).norm(), 1e-12*F);
    EXPECT_LE((a.torque - b.torque).norm(), 1e-12*T);
    EXPECT_LE((a.stress - b.stress).norm(), 1e-12*F*l);
    for (int w = 0; w < 2; ++w)
    {
        EXPECT_LE((a.wallForces[w] - b.wallForces[w]).norm(), 1e-12*F);
    }
    EXPECT_NEAR(a.stiffness, b.stiffness, 1e-12*a.stiffness);
}

TEST(periodicPoleSum, eachPairOnceGivesEveryFibersAction)
{
    // One evaluation per pair gives both fibers' actions: the reaction of
    // a partner's translated images from the other wall, of its mirrored
    // images reflected; with and without a range's inner bound, for all
    // fibers, two thirds and a fifth of them, at 1 and 2 reflections, the
    // images with their fibers or each by its own centre
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const std::vector<magneticFiber> fibers = randomFibers(60, L, 7, false);
    for (const bool each : {false, true})
    for (const int reflections : {1, 2})
    {
        const poleSumSettings s(settings(0, true, reflections, 3e-4, each));
        periodicPoleSum sum(s, Vector3d::Zero(), L);
        sum.setFibers(fibers);
        for (const pairRange range : {pairRange{0, 3e-4}, {1.5e-4, 3e-4}})
        {
            for (const int every : {1, 3, 5})
            {
                std::vector<int> ids;
                for (const magneticFiber& f : fibers)
                {
                    if
                    (
                        every == 1
                     || (every == 3 && f.id % 3 != 0)
                     || (every == 5 && f.id % 5 == 0)
                    )
                    {
                        ids.push_back(f.id);
                    }
                }
                const std::vector<poleAction> once(sum.actionsOn(ids, range));
                long evaluations = 0, fiberByFiber = 0;
                for (std::size_t k = 0; k < ids.size(); ++k)
                {
                    const poleAction a(sum.actionOn(fibers[ids[k]], range));
                    const poleAction& b = once[k];
                    expectSameAction(a, b);
                    evaluations += b.evaluations;
                    fiberByFiber += a.evaluations;
                }
                // Half the pair evaluations, where every fiber is asked
                // for; fewer for a subset, whose pairs are summed once too
                EXPECT_LT(evaluations, (every == 1 ? 0.6 : 1)*fiberByFiber);
            }
        }
    }

    // A fiber asked for twice is refused, not summed twice
    periodicPoleSum sum(settings(0, true, 1, 3e-4), Vector3d::Zero(), L);
    sum.setFibers(fibers);
    EXPECT_THROW
    (
        sum.actionsOn({3, 3, 5}, pairRange{0, 3e-4}), std::invalid_argument
    );
    // as is a fiber it does not hold; either leaves the sum as it was
    EXPECT_THROW
    (
        sum.actionsOn({3, 5, 9999}, pairRange{0, 3e-4}), std::invalid_argument
    );
    const std::vector<poleAction> after
    (
        sum.actionsOn({5, 3}, pairRange{0, 3e-4})
    );
    expectSameAction(sum.actionOn(fibers[5], pairRange{0, 3e-4}), after[0]);
    expectSameAction(sum.actionOn(fibers[3], pairRange{0, 3e-4}), after[1]);
}

TEST(periodicPoleSum, pairsAcrossProcessorsAreEvaluatedOnce)
{
    // Fibers spread over three processors (thirds in x), each holding
    // every fiber: a processor's actions plus the reactions the others
    // send it give the whole sum, each pair evaluated once over all
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const std::vector<magneticFiber> fibers = randomFibers(60, L, 7, false);
    std::vector<int> processors;
    for (const magneticFiber& f : fibers)
    {
        processors.push_back(std::min(int(3*f.centre(0)/L(0)), 2));
    }
    for (const bool each : {false, true})
    for (const pairRange range : {pairRange{0, 3e-4}, {1.5e-4, 3e-4}})
    {
        const poleSumSettings s(settings(0, true, 1, 3e-4, each));
        periodicPoleSum whole(s, Vector3d::Zero(), L);
        whole.setFibers(fibers);
        std::vector<int> all;
        for (const magneticFiber& f : fibers)
        {
            all.push_back(f.id);
        }
        const std::vector<poleAction> expected(whole.actionsOn(all, range));

        std::vector<poleAction> shared(fibers.size(), poleAction::zero());
        long evaluations = 0, reactions = 0;
        for (int me = 0; me < 3; ++me)
        {
            periodicPoleSum part(s, Vector3d::Zero(), L);
            part.setFibers(fibers, processors, me);
            std::vector<int> mine;
            for (const magneticFiber& f : fibers)
            {
                if (processors[f.id] == me)
                {
                    mine.push_back(f.id);
                }
            }
            std::vector<poleReaction> sent;
            const std::vector<poleAction> own
            (
                part.actionsOn(mine, range, sent)
            );
            for (std::size_t k = 0; k < mine.size(); ++k)
            {
                shared[mine[k]] += own[k];
                evaluations += own[k].evaluations;
            }
            for (const poleReaction& r : sent)
            {
                EXPECT_NE(r.processor, me);
                EXPECT_EQ(r.processor, processors[r.id]);
                EXPECT_EQ(r.action.evaluations, 0);
                shared[r.id] += r.action;
                ++reactions;
            }
            // Only for all of this processor's fibers
            mine.pop_back();
            EXPECT_THROW
            (
                part.actionsOn(mine, range, sent), std::invalid_argument
            );
        }
        EXPECT_GT(reactions, 0);
        long serial = 0;
        for (std::size_t k = 0; k < fibers.size(); ++k)
        {
            expectSameAction(expected[k], shared[k]);
            serial += expected[k].evaluations;
        }
        EXPECT_EQ(evaluations, serial);
    }
}

TEST(periodicPoleSum, shiftedFibersFeelTheSameForces)
{
    // Images chosen relative to each fiber: a common shift, wrapped across
    // the cyclic faces, changes nothing
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const std::vector<magneticFiber> fibers = randomFibers(8, L, 4, false);
    std::vector<magneticFiber> shifted(fibers);
    for (magneticFiber& f : shifted)
    {
        f.centre += Vector3d(0.37e-3, 0.81e-3, 0);
        for (int d = 0; d < 2; ++d)
        {
            f.centre(d) -= L(d)*std::floor(f.centre(d)/L(d));
        }
    }
    for (int i = 0; i < 8; ++i)
    {
        const poleAction a(productionAction(fibers, i, L, settings(3)));
        const poleAction b(productionAction(shifted, i, L, settings(3)));
        EXPECT_LT((a.force - b.force).norm(), 1e-9*a.force.norm());
        EXPECT_LT((a.torque - b.torque).norm(), 1e-9*a.torque.norm());
    }
}

TEST(periodicPoleSum, wallImagesPullFibersToTheWalls)
{
    // Two fibers along the field, one 0.05 mm above the bottom wall: it is
    // pulled down; the pairs cancel, so the total force is the images'
    const Vector3d L(1e-3, 1e-3, 1e-3);
    const std::vector<magneticFiber> fibers
    {
        {0, Vector3d(2e-4, 5e-4, 1e-4), ez, l, D},
        {1, Vector3d(6e-4, 5e-4, 5e-4), ez, l, D}
    };
    for (const int reflections : {0, 1, 3})
    {
        const poleSumSettings s(settings(0, true, reflections));
        Vector3d total = Vector3d::Zero(), images = Vector3d::Zero();
        for (int i = 0; i < 2; ++i)
        {
            const poleAction a(productionAction(fibers, i, L, s));
            if (i == 0)
            {
                EXPECT_LT(a.wallForces[0](2), 0) << reflections;
                EXPECT_LT(a.force(2), 0) << reflections;
            }
            total += a.force;
            images += a.wallForces[0] + a.wallForces[1];
        }
        EXPECT_LT((total - images).norm(), 1e-12*images.norm());
    }
}

// periodicShells against the converged sum, for random axes (errors over
// the largest force and torque of the configuration): the shell sum is
// the independent square sum of as many copies, and its error falls as
// 1/S^3 for the force and 1/S for the torque
TEST(periodicPoleSum, shellsConvergeToTheIndependentSum)
{
    const Vector3d L(5e-4, 5e-4, 1e-3);
    const std::vector<double> shells{1, 2, 4, 8, 16};
    std::vector<std::vector<double>> forceErrors, torqueErrors;
    for (const unsigned seed : seeds)
    {
        const std::vector<magneticFiber> fibers =
            randomFibers(6, L, seed, false);
        std::vector<double> Fe(shells.size(), 0), Te(shells.size(), 0);
        double largestF = 0, largestT = 0;
        for (int i = 0; i < 6; ++i)
        {
            Vector3d F, T;
            convergedSum(fibers, i, L, F, T);
            largestF = std::max(largestF, F.norm());
            largestT = std::max(largestT, T.norm());
            for (std::size_t s = 0; s < shells.size(); ++s)
            {
                const poleAction a
                (
                    productionAction(fibers, i, L, settings(int(shells[s])))
                );
                Fe[s] = std::max(Fe[s], (a.force - F).norm());
                Te[s] = std::max(Te[s], (a.torque - T).norm());
                if (shells[s] == 4)
                {
                    Vector3d F4, T4;
                    squareSum(fibers, i, L, 4, -1, F4, T4);
                    EXPECT_LT((a.force - F4).norm(), 1e-12*F4.norm());
                    EXPECT_LT((a.torque - T4).norm(), 1e-12*T4.norm());
                }
            }
        }
        for (std::size_t s = 0; s < shells.size(); ++s)
        {
            Fe[s] /= largestF;
            Te[s] /= largestT;
        }
        // Third order for the force, first for the torque, on each
        EXPECT_GT(std::log2(Fe[3]/Fe[4]), 2.5) << "seed " << seed;
        EXPECT_GT(std::log2(Te[3]/Te[4]), 0.9) << "seed " << seed;
        forceErrors.push_back(Fe);
        torqueErrors.push_back(Te);
    }
    std::vector<double> Fmax, Fmed, Tmax, Tmed;
    tabulate("periodicShells, force", shells, forceErrors, Fmax, Fmed);
    tabulate("periodicShells, torque", shells, torqueErrors, Tmax, Tmed);
    for (std::size_t s = 1; s < shells.size(); ++s)
    {
        EXPECT_LT(Fmax[s], Fmax[s - 1]);
        EXPECT_LT(Tmax[s], Tmax[s - 1]);
    }
    EXPECT_LT(Fmax[4], 1e-4);
    EXPECT_LT(Tmax[4], 5e-2);
}

// The cut-off against the converged sum (errors over the largest force
// of the configuration): the copies within the radius, among the minimum
// images (cell list) below half the box and among 8 shells above it
TEST(periodicPoleSum, cutoffConvergesToTheIndependentSum)
{
    const Vector3d L(5e-4, 5e-4, 1e-3);
    const std::vector<double> radii{1.2, 1.5, 2, 2.4, 3, 4, 8};
    const std::vector<std::vector<double>> errors = forceErrorsOverSeeds
    (
        10, L, radii,
        [&](const std::vector<magneticFiber>& fibers, const int i)
        {
            Vector3d F, T;
            convergedSum(fibers, i, L, F, T);
            return F;
        },
        [](const double r) { return settings(8, false, 1, r*l); }
    );
    std::vector<double> largest, median;
    tabulate("cutoff/l", radii, errors, largest, median);
    for (std::size_t r = 1; r < radii.size(); ++r)
    {
        EXPECT_LE(median[r], median[r - 1]);
    }
    EXPECT_LT(largest.back(), 0.1*largest.front());
    EXPECT_LT(largest.back(), 0.05);
}

// Wall reflections against the independent image sum (81 orders), with
// the fibers' minimum images (errors over the largest force of the
// configuration): the error falls with every reflection
TEST(periodicPoleSum, reflectionsConvergeToTheIndependentSum)
{
    const Vector3d L(5e-4, 5e-4, 5e-4);
    const std::vector<double> reflections{0, 1, 2, 4, 8};
    const std::vector<std::vector<double>> errors = forceErrorsOverSeeds
    (
        6, L, reflections,
        [&](const std::vector<magneticFiber>& fibers, const int i)
        {
            Vector3d F, T;
            squareSum(fibers, i, L, 0, 40, F, T);
            return F;
        },
        [](const double k) { return settings(0, true, int(k)); }
    );
    for (const std::vector<double>& e : errors)
    {
        for (std::size_t r = 1; r < reflections.size(); ++r)
        {
            EXPECT_LT(e[r], e[r - 1]);
        }
    }
    std::vector<double> largest, median;
    tabulate("reflections", reflections, errors, largest, median);
    EXPECT_LT(largest[1], 1e-3);
    EXPECT_LT(largest.back(), 1e-6);
}

// Each wall image by its own centre (cutoffEachImage): against the whole
// sum over the minimum images and their images (errors over the largest
// force of the configuration), the error falls with the radius, and a
// radius beyond every image gives the whole sum; the images far from
// the walls drop out, and with them most evaluations (the errors of the
// images with their fibers printed beside)
TEST(periodicPoleSum, eachImageCutoffConvergesToTheWholeSum)
{
    const Vector3d L(5e-4, 5e-4, 5e-4);
    const std::vector<double> radii{1.2, 1.5, 2, 2.4, 30};
    const auto whole = [&](const std::vector<magneticFiber>& fibers, int i)
    {
        return productionAction(fibers, i, L, settings(0, true, 1)).force;
    };
    const auto byRule = [](const bool each)
    {
        return [each](const double r)
        {
            return settings(0, true, 1, r*l, each);
        };
    };
    const std::vector<std::vector<double>> errors =
        forceErrorsOverSeeds(10, L, radii, whole, byRule(true));
    const std::vector<std::vector<double>> withFiberErrors =
        forceErrorsOverSeeds(10, L, radii, whole, byRule(false));

    // Fewer evaluations below every image's reach, all of them beyond
    for (const unsigned seed : seeds)
    {
        const std::vector<magneticFiber> fibers =
            randomFibers(10, L, seed, true);
        for (int i = 0; i < 10; ++i)
        {
            const long all =
                productionAction(fibers, i, L, settings(0, true, 1))
               .evaluations;
            for (std::size_t k = 0; k < radii.size(); ++k)
            {
                const long each =
                    productionAction(fibers, i, L, byRule(true)(radii[k]))
                   .evaluations;
                if (k + 1 < radii.size())
                {
                    EXPECT_LT
                    (
                        each,
                        productionAction
                        (
                            fibers, i, L, byRule(false)(radii[k])
                        ).evaluations
                    );
                }
                else
                {
                    EXPECT_EQ(each, all);
                }
            }
        }
    }

    std::vector<double> largest, median, withFiberLargest, withFiberMedian;
    tabulate
    (
        "cutoff/l, images with their fiber", radii, withFiberErrors,
        withFiberLargest, withFiberMedian
    );
    tabulate("cutoff/l, each image", radii, errors, largest, median);
    for (std::size_t r = 1; r < radii.size(); ++r)
    {
        EXPECT_LE(median[r], median[r - 1]);
    }
    EXPECT_LT(largest.back(), 1e-12);
}


// ************************************************************************* //
