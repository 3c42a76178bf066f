// Contact laws and their assembly: continuity, third law, friction bound,
// lubrication asymptotes, and collisions that stay within the roughness

#include "fiberContact.H"
#include "fiberStep.H"
#include "spheroidDrag.H"
#include "spheroidStresslet.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace fiberCore;

namespace
{

const double eta = 0.1;
const double roughness = 0.5e-6;

contactParameters parameters(const double Fc)
{
    return contactParameters
    {
        roughness, Fc, 0.3, contactLaws::friction::coulomb, 1e-6, 1e-3,
        contactLaws::lubrication::reynolds, eta, 5e-6
    };
}

bodyState fiber(const vector3& c, const vector3& z)
{
    return bodyState
    {
        c, z.normalized(), vector3::Zero(), vector3::Zero(), 1e-4, 1e-5
    };
}

// A fiber's laws in still fluid: its spheroid drag, an explicit force,
// and its contacts with partners (their states of the step before), each
// along its normal of the step before
struct stillFluidLaws
:
    public fiberLaws
{
    const spheroidDrag& drag;
    const bodyState& self;
    vector3 F;
    contactParameters p;
    std::vector<std::pair<const bodyState*, vector3>> partners;
    mutable std::vector<contactRecord> records;

    stillFluidLaws
    (
        const spheroidDrag& d,
        const bodyState& i,
        const vector3& f,
        const contactParameters& c
    )
    :
        drag(d), self(i), F(f), p(c)
    {}

    void addTo
    (
        fiberMotionSystem& system,
        const vector3& zLaw,
        const axisLinearisation&,
        double frictionScale
    ) const override
    {
        const localFlow still
        {
            vector3::Zero(), vector3::Zero(), tensor3::Zero()
        };
        drag.addTo(system, zLaw, still);
        system.addForce(F);
        contactParameters scaled(p);
        scaled.frictionScale = frictionScale;
        records.clear();
        for (const auto& partner : partners)
        {
            records.push_back
            (
                addFiberContact
                (
                    system, self, *partner.first, partner.second, scaled
                )
            );
        }
    }

    double frictionRatio(const vector3& v, const vector3& omega) const
        override
    {
        return fiberCore::frictionRatio(records, p.friction, v, omega);
    }
};

// The fiber's state after the cloud's step (fiberStep, midpoint)
bodyState stepped
(
    const bodyState& f,
    const stillFluidLaws& laws,
    const bool inertia,
    const double dt
)
{
    const fiberShape shape(f.length, f.diameter, 7800);
    const fiberStepResult r = fiberStep(orientationScheme::midpoint, inertia)
       .take(shape, {f.centre, f.axis, f.v, f.omega}, laws, dt);
    bodyState next(f);
    next.centre += dt*r.v;
    next.axis = r.axis;
    next.v = r.v;
    next.omega = r.omega;
    return next;
}

} // End anonymous namespace


TEST(contactLaws, normalForceIsContinuousAndMonotonic)
{
    const double Fc = 1e-6, d0 = 2.5e-6, eps = 1e-15;
    EXPECT_NEAR(contactLaws::normalForce(-roughness - eps, Fc, roughness, d0),
                contactLaws::normalForce(-roughness + eps, Fc, roughness, d0),
                1e-8*Fc);
    EXPECT_NEAR(contactLaws::normalForce(-roughness, Fc, roughness, d0), Fc,
                1e-15);
    EXPECT_NEAR(contactLaws::normalForce(roughness - eps, Fc, roughness, d0),
                0, 1e-8*Fc);
    EXPECT_EQ(contactLaws::normalForce(2*roughness, Fc, roughness, d0), 0);
    double last = 0;
    for (double d = 2*roughness; d > -5*d0; d -= 1e-8)
    {
        const double F = contactLaws::normalForce(d, Fc, roughness, d0);
        EXPECT_GE(F, last);
        last = F;
    }
}

TEST(contactLaws, lubricationMatchesReynoldsAsymptotes)
{
    const double a = 5e-6;
    for (const double h : {1e-9, 1e-8})
    {
        // Crossed at right angles, long facing length: 6 pi eta a^2/h
        const double crossed = contactLaws::lubricationResistance
        (
            contactLaws::lubrication::reynolds, eta, h, a, a, 1, 1e-3
        );
        EXPECT_NEAR(crossed/(6*M_PI*eta*a*a/h), 1, 1e-12);

        // Parallel: (3 pi/2) eta (a/h)^(3/2) per length, as h/a -> 0
        const double L = 1e-4;
        const double parallel = contactLaws::lubricationResistance
        (
            contactLaws::lubrication::reynolds, eta, h, a, a, 0, L
        );
        EXPECT_NEAR
        (
            parallel/(L*1.5*M_PI*eta*std::pow(a/h, 1.5)), 1, 20*h/a
        );

        // The paper's literal prefactors: twice, and 1/(2 sqrt 2) times
        EXPECT_NEAR
        (
            contactLaws::lubricationResistance
            (
                contactLaws::lubrication::paper, eta, h, a, a, 1, 1e-3
            )/crossed,
            2, 1e-12
        );
        EXPECT_NEAR
        (
            contactLaws::lubricationResistance
            (
                contactLaws::lubrication::paper, eta, h, a, a, 0, L
            )/parallel,
            1/(2*std::sqrt(2.0)), 20*h/a
        );
    }
}

TEST(fiberContact, normalForcesObeyTheThirdLaw)
{
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    int active = 0;
    for (int pair = 0; pair < 2000; ++pair)
    {
        const bodyState i =
            fiber(vector3::Zero(), vector3(u(gen), u(gen), u(gen)));
        const bodyState j = fiber
        (
            vector3(6e-5*u(gen), 6e-5*u(gen), 6e-5*u(gen)),
            vector3(u(gen), u(gen), u(gen))
        );
        fiberMotionSystem si, sj;
        const contactRecord ri =
            addFiberContact(si, i, j, vector3(1, 0, 0), parameters(1e-6));
        const contactRecord rj =
            addFiberContact(sj, j, i, vector3(-1, 0, 0), parameters(1e-6));
        ASSERT_EQ(ri.active, rj.active);
        EXPECT_LT((ri.normalForce + rj.normalForce).norm(), 1e-18);
        active += ri.normalForce.norm() > 0;
    }
    EXPECT_GT(active, 20);
}

TEST(fiberContact, frictionOpposesSlidingWithinTheCoulombLimit)
{
    // i slides along j's axis while pressed onto it (gap -delta/2)
    const double Fc = 1e-6;
    bodyState i = fiber(vector3(0, 0, 1e-5 - 0.5*roughness), vector3(1, 0, 0));
    const bodyState j = fiber(vector3::Zero(), vector3(0, 1, 0));
    const fiberShape shape(1e-4, 1e-5, 7800);
    for (const double speed : {1e-7, 1e-6, 1e-4})
    {
        i.v = vector3(speed, 0, 0);
        fiberMotionSystem system;
        system.addInertia(shape, i.axis, i.v, i.omega, 1e-5);
        contactParameters p = parameters(Fc);
        p.outerGap = 0;     // friction and normal force only
        const contactRecord r =
            addFiberContact(system, i, j, vector3(0, 0, -1), p);
        vector3 v, omega;
        system.solve(v, omega);
        const tensor3 P = tensor3::Identity() - r.normal*r.normal.transpose();
        const vector3 slip = P*(v + omega.cross(r.lever));
        const vector3 Ff = frictionForce(r, v, omega);
        EXPECT_LT
        (
            (Ff + r.frictionResistance*slip).norm(),
            1e-12*r.frictionResistance*i.v.norm()
        );
        // Against the imposed sliding (the fiber ends up rolling)
        EXPECT_LT(Ff.dot(i.v), 0) << "speed " << speed;
        EXPECT_LE(Ff.norm(), p.friction*r.normalForce.norm()*(1 + 1e-12))
            << "speed " << speed;
    }
}

TEST(fiberContact, wallFrictionActsOnTheFiberSurface)
{
    // A fiber lying along y on either wall, touching it (gap -delta/2) at
    // both ends, and rolling along x without slip (v = U e_x, omega = +-U/a
    // e_y): the contact points lie on its surface, a below (above) the
    // axis, so friction vanishes and the implicit solve keeps the rolling
    const fiberShape shape(1e-4, 1e-5, 7800);
    const double a = 0.5e-5, U = 1e-4, zMin = 0, zMax = 1e-3;
    contactParameters p = parameters(1e-6);
    p.outerGap = 0;
    for (const double side : {-1.0, 1.0})
    {
        const double wall = side < 0 ? zMin : zMax;
        bodyState i = fiber
        (
            vector3(0, 0, wall - side*(a - 0.5*roughness)), vector3(0, 1, 0)
        );
        i.v = vector3(U, 0, 0);
        i.omega = vector3(0, -side*U/a, 0);
        fiberMotionSystem system;
        system.addInertia(shape, i.axis, i.v, i.omega, 1e-5);
        std::vector<contactRecord> records;
        addWallContacts
        (
            system, i, {zMin, zMax, vector3::Zero(), vector3::Zero()}, p,
            records
        );
        int touching = 0;
        for (const contactRecord& r : records)
        {
            if (r.normal.z() != side || r.normalForce.norm() == 0)
            {
                continue;
            }
            ++touching;
            EXPECT_GT(r.frictionResistance, 0);
            // The lever's part across the axis: the radius, towards the
            // wall
            const vector3 across = r.lever - r.lever.dot(i.axis)*i.axis;
            EXPECT_NEAR((across - vector3(0, 0, side*a)).norm(), 0,
                        1e-15*a);
            EXPECT_NEAR(frictionForce(r, i.v, i.omega).norm(), 0,
                        1e-12*p.friction*r.normalForce.norm());
        }
        EXPECT_EQ(touching, 2) << "wall " << side;
        vector3 v, omega;
        system.solve(v, omega);
        // (round-off grows with the friction resistance over m/dt, 4e4)
        std::cout << "wall " << side << ": rolling kept to "
                  << v.x()/U - 1 << ", " << -omega.y()*a/(side*U) - 1
                  << std::endl;
        EXPECT_NEAR(v.x()/U, 1, 1e-10) << "wall " << side;
        EXPECT_NEAR(-omega.y()*a/(side*U), 1, 1e-10) << "wall " << side;
    }
}

TEST(fiberContact, paperFrictionIsScaledByTheMeanSlip)
{
    // i pressed onto j (gap -delta/2), sliding along x at multiples of the
    // mean slip w*: F_f = -mu |F_n| (I - nn).dv/w*, whatever the previous
    // slip and the Coulomb law's floor
    const bodyState j = fiber(vector3::Zero(), vector3(0, 1, 0));
    contactParameters p = parameters(1e-6);
    p.frictionLaw = contactLaws::friction::paper;
    p.outerGap = 0;
    const double wStar = 2e-4;
    p.meanSlip = wStar;
    for (const double floor : {1e-9, 1e-6})
    {
        p.slipFloor = floor;
        for (const double ratio : {0.1, 1.0, 10.0})
        {
            bodyState i =
                fiber(vector3(0, 0, 1e-5 - 0.5*roughness), vector3(1, 0, 0));
            i.v = vector3(ratio*wStar, 0, 0);
            fiberMotionSystem system;
            const contactRecord r =
                addFiberContact(system, i, j, vector3(0, 0, -1), p);
            const double limit = p.friction*r.normalForce.norm();
            ASSERT_GT(limit, 0);
            EXPECT_NEAR(r.frictionResistance*wStar/limit, 1, 1e-14);
            const vector3 Ff = frictionForce(r, i.v, i.omega);
            EXPECT_NEAR(Ff.x()/limit, -ratio, 1e-14*ratio);
            EXPECT_NEAR(Ff.y(), 0, 1e-14*limit);
            EXPECT_NEAR(Ff.z(), 0, 1e-14*limit);
        }
    }
}

namespace
{

// Two fibers in still fluid (spheroid drag, inertia), pushed together by
// opposite forces that alone would give each the speed w; returns the
// smallest gap over the run
double collide
(
    const vector3& zj, const double w, const double dtFactor = 0,
    const int steps = 4000
)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    const localFlow still{vector3::Zero(), vector3::Zero(), tensor3::Zero()};
    bodyState f[2] =
    {
        fiber(vector3::Zero(), vector3(1, 0, 0)),
        fiber(vector3(0, 0, 2e-5), zj)
    };
    // Transverse drag at speed w, pushing i up and j down
    const double push =
        6*M_PI*eta*shape.a()*shape.resistance().YA()*w;
    // Force scale from the approach speed (the paper's viscous and
    // inertial terms with w* = w)
    const double Fc =
        contactLaws::forceScale(eta, 960, 1e-4, 1e-5, w, w, 0, 0);
    // The lone contact's step limit (roughContact's floor)
    const double dtContact =
        loneContactStepLimit(shape, eta, Fc/(2*roughness), true);
    const double dt = dtFactor > 0 ? dtFactor*dtContact : 0.05*roughness/w;
    double minGap = 1;
    vector3 lastNormal[2] = {vector3(0, 0, 1), vector3(0, 0, -1)};
    for (int step = 0; step < steps; ++step)
    {
        bodyState next[2];
        for (int k = 0; k < 2; ++k)
        {
            stillFluidLaws laws
            (
                drag, f[k], vector3(0, 0, k == 0 ? push : -push),
                parameters(Fc)
            );
            laws.partners.push_back({&f[1 - k], lastNormal[k]});
            next[k] = stepped(f[k], laws, true, dt);
            lastNormal[k] = laws.records[0].normal;
            minGap = std::min(minGap, laws.records[0].gap);
        }
        f[0] = next[0];
        f[1] = next[1];
    }
    return minGap;
}

} // End anonymous namespace


TEST(fiberContact, headOnAndCrossingCollisionsStayWithinTheRoughness)
{
    for (const double w : {1e-4, 1e-3, 1e-2})
    {
        // Side by side (parallel) and crossing at right angles: they
        // touch (gap below the roughness) but do not interpenetrate deeper
        for (const vector3& zj : {vector3(1, 0, 0), vector3(0, 1, 0)})
        {
            const double gap = collide(zj, w);
            std::cout << "w " << w << " axis " << zj.transpose()
                      << ": smallest gap " << gap << std::endl;
            EXPECT_GT(gap, -roughness);
            EXPECT_LT(gap, roughness);
        }
    }
}

TEST(fiberContact, measuredStableStepAgainstTheContactStiffness)
{
    // Two pressed fibers settle (gap within the roughness) for steps up to
    // the lone contact's limit; the explicit normal force with implicit
    // drag oscillates without bound above a few times it
    const double w = 1e-3;
    double largestStable = 0;
    for (const double factor : {0.5, 1.0, 1.5, 2.1, 3.0, 4.0, 6.0})
    {
        const double gap = collide(vector3(1, 0, 0), w, factor, 3000);
        const bool stable = std::isfinite(gap) && gap > -roughness;
        std::cout << "dt = " << factor << " of the limit: smallest gap "
                  << gap/roughness << " roughness, "
                  << (stable ? "stable" : "unstable") << std::endl;
        if (stable && factor > largestStable)
        {
            largestStable = factor;
        }
        if (factor <= 1)
        {
            EXPECT_TRUE(stable) << "dt = " << factor << " of the limit";
        }
    }
    std::cout << "largest stable step measured: " << largestStable
              << " of the limit" << std::endl;
    EXPECT_GE(largestStable, 1.0);
    EXPECT_LT(largestStable, 6.0);
}

namespace
{

// A row of n inertia-free fibers end to end along x in still fluid, the
// first pushed forward and the last back by F_c/2, stepped at dt with
// each fiber's contacts taking its neighbours' last state; returns the
// mean speed over the last quarter of the steps (zero once at rest)
double chainSpeed(const int n, const double dt, const int steps)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    const localFlow still{vector3::Zero(), vector3::Zero(), tensor3::Zero()};
    const double Fc = 1e-8;
    contactParameters p(parameters(Fc));
    p.friction = 0;
    p.outerGap = -1;
    std::vector<bodyState> f;
    for (int k = 0; k < n; ++k)
    {
        f.push_back(fiber(vector3(k*1.1e-4, 0, 0), vector3(1, 0, 0)));
    }
    double speed = 0;
    for (int step = 0; step < steps; ++step)
    {
        std::vector<bodyState> next(f);
        for (int k = 0; k < n; ++k)
        {
            stillFluidLaws laws
            (
                drag, f[k], vector3((k == 0) - (k == n - 1), 0, 0)*0.5*Fc, p
            );
            for (const int m : {k - 1, k + 1})
            {
                if (m >= 0 && m < n)
                {
                    laws.partners.push_back
                    (
                        {&f[m], vector3(m > k ? 1 : -1, 0, 0)}
                    );
                }
            }
            next[k] = stepped(f[k], laws, false, dt);
        }
        f = next;
        if (4*step >= 3*steps)
        {
            for (const bodyState& b : f)
            {
                speed += b.v.norm()/(n*(steps - 3*steps/4));
            }
        }
    }
    return speed;
}

} // End anonymous namespace


TEST(fiberContact, chainsSettleAtTheirContactsStepLimit)
{
    // A middle fiber of a row touches two others end to end: its limit is
    // half the row end's, and the row settles at it; at twice it the
    // explicit springs ring from step to step (they did at the lone
    // contact's limit in a sheared chained suspension)
    const fiberShape shape(1e-4, 1e-5, 7800);
    const double k = 1e-8/(2*roughness);
    const vector3 x(1, 0, 0);
    const std::vector<contactPoint> middle
    {
        {vector3(0.5e-4 + 0.5e-5, 0, 0), x},
        {vector3(-0.5e-4 - 0.5e-5, 0, 0), -x}
    };
    const double dt = contactStepLimit(shape, x, eta, k, middle, false);
    const double end =
        contactStepLimit(shape, x, eta, k, {middle[0]}, false);
    const double lone = loneContactStepLimit(shape, eta, k, false);
    std::cout << "step limit: middle of a row " << dt << " s, its end "
              << end << " s, a lone contact anywhere " << lone << " s"
              << std::endl;
    EXPECT_NEAR(dt, 0.5*end, 1e-12*dt);
    EXPECT_LE(lone, end);
    // Two end-to-end contacts along the axis: the bound 4 k/zeta_axial
    const double zeta = 6*M_PI*eta*shape.a()*shape.resistance().XA();
    EXPECT_NEAR(dt, 1.5*zeta/(4*k), 1e-12*dt);
    const double push = 0.5e-8/zeta;
    for (const int n : {3, 6, 12})
    {
        const double settled = chainSpeed(n, dt, 4000);
        const double ringing = chainSpeed(n, 2*dt, 4000);
        std::cout << n << " fibers: mean speed/push speed at the limit "
                  << settled/push << ", at twice it " << ringing/push
                  << std::endl;
        EXPECT_LT(settled, 1e-9*push);
        if (n > 3)
        {
            EXPECT_GT(ringing, 1e-2*push);
        }
    }
}

TEST(fiberContact, stepLimitBoundsTheStiffestModeOfRandomContacts)
{
    // One fiber (drag only) pressed by up to six fixed bodies at random
    // points and normals: the springs' stiffest mode, the largest
    // eigenvalue of M K with the 6x6 mobility M = diag(T^-1, R^-1) and
    // K = k sum_c g_c g_c^T, g_c = (n_c, r_c x n_c), is at most half the
    // bound (a fixed partner takes no share), so dt lambda_max <= 0.75
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    const double k = 1e-8/(2*roughness);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> uniform(-1, 1);
    double tightest = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        const vector3 axis
        (
            vector3(uniform(random), uniform(random), uniform(random))
           .normalized()
        );
        std::vector<contactPoint> contacts;
        Eigen::Matrix<double, 6, 6> K(Eigen::Matrix<double, 6, 6>::Zero());
        const int n = 1 + trial % 6;
        for (int c = 0; c < n; ++c)
        {
            const vector3 normal
            (
                vector3(uniform(random), uniform(random), uniform(random))
               .normalized()
            );
            const vector3 lever
            (
                0.5e-4*uniform(random)*axis + 0.5e-5*normal
            );
            contacts.push_back({lever, normal});
            Eigen::Matrix<double, 6, 1> g;
            g << normal, lever.cross(normal);
            K += k*g*g.transpose();
        }
        Eigen::Matrix<double, 6, 6> M(Eigen::Matrix<double, 6, 6>::Zero());
        M.topLeftCorner<3, 3>() = drag.translation(axis).inverse();
        M.bottomRightCorner<3, 3>() = drag.rotation(axis).inverse();
        const double largest =
            (M*K).eigenvalues().real().maxCoeff();
        const double dt =
            contactStepLimit(shape, axis, eta, k, contacts, false);
        EXPECT_LE(dt*largest, 0.75*(1 + 1e-9)) << n << " contacts";
        tightest = std::max(tightest, dt*largest);
    }
    std::cout << "largest dt lambda_max over 200 random contact sets: "
              << tightest << " (bound 0.75)" << std::endl;
    // Not absurdly loose: some set comes within a factor 3 of it
    EXPECT_GT(tightest, 0.25);
}

TEST(fiberContact, pairStressIsTheVirialOverTheCentres)
{
    // Two crossed fibers pressed together, one sliding: their two shares
    // (virial over half the centres' separation, couple of the torque
    // about each centre) add up to -F r^T over the centres and the couples
    // of the two torques, whatever the lever arms
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    int tested = 0;
    for (int pair = 0; pair < 500 && tested < 50; ++pair)
    {
        bodyState i = fiber(vector3::Zero(), vector3(u(gen), u(gen), u(gen)));
        const bodyState j = fiber
        (
            vector3(4e-5*u(gen), 4e-5*u(gen), 1e-5*u(gen)),
            vector3(u(gen), u(gen), u(gen))
        );
        i.v = vector3(1e-4*u(gen), 1e-4*u(gen), 1e-4*u(gen));
        fiberMotionSystem si, sj;
        const contactRecord ri =
            addFiberContact(si, i, j, vector3(1, 0, 0), parameters(1e-6));
        const contactRecord rj =
            addFiberContact(sj, j, i, vector3(-1, 0, 0), parameters(1e-6));
        if (!ri.active || ri.normalForce.norm() == 0)
        {
            continue;
        }
        ++tested;
        const vector3 Fi = contactForce(ri, i.v, i.omega);
        const vector3 Fj = contactForce(rj, j.v, j.omega);
        const tensor3 sum =
            contactStress(ri, i.v, i.omega) + contactStress(rj, j.v, j.omega);
        const tensor3 expected =
            -0.5*(Fi - Fj)*(i.centre - j.centre).transpose()
          + coupleStress(ri.lever.cross(Fi) + rj.lever.cross(Fj));
        EXPECT_LT((sum - expected).norm(), 1e-12*Fi.norm()*1e-4);
    }
    EXPECT_GE(tested, 20);

    // Parallel fibers side by side: a pressure -F_z dz on Sigma_zz alone
    const double dz = 1e-5 - 0.5*roughness;
    const bodyState i = fiber(vector3::Zero(), vector3(1, 0, 0));
    const bodyState j = fiber(vector3(0, 0, dz), vector3(1, 0, 0));
    contactParameters p = parameters(1e-6);
    p.outerGap = 0;
    fiberMotionSystem si, sj;
    const contactRecord ri = addFiberContact(si, i, j, vector3(0, 0, 1), p);
    const contactRecord rj = addFiberContact(sj, j, i, vector3(0, 0, -1), p);
    tensor3 S = contactStress(ri, i.v, i.omega)
      + contactStress(rj, j.v, j.omega);
    const double Fz = contactForce(rj, j.v, j.omega).z();
    EXPECT_GT(Fz, 0);
    EXPECT_NEAR(S(2, 2), -Fz*dz, 1e-12*Fz*dz);
    S(2, 2) = 0;
    EXPECT_LT(S.norm(), 1e-12*Fz*dz);
}

TEST(fiberContact, wallStressIsTheForceMomentAboutTheContactPoint)
{
    // A fiber pressed on the bottom wall: the wall's normal force F at the
    // contact point y contributes -F (x - y)^T + 1/2 eps.((y - x) x F), the
    // symmetric part of F (y - x)^T: a pressure -F_z a on Sigma_zz
    const double a = 0.5e-5;
    const bodyState i = fiber
    (
        vector3(0, 0, a - 0.5*roughness), vector3(0, 1, 0)
    );
    contactParameters p = parameters(1e-6);
    p.outerGap = 0;
    fiberMotionSystem system;
    std::vector<contactRecord> records;
    addWallContacts
    (
        system, i, {0, 1e-3, vector3::Zero(), vector3::Zero()}, p, records
    );
    tensor3 S = tensor3::Zero();
    double Fz = 0;
    for (const contactRecord& r : records)
    {
        S += contactStress(r, i.v, i.omega);
        Fz += contactForce(r, i.v, i.omega).z();
    }
    EXPECT_GT(Fz, 0);
    EXPECT_NEAR(S(2, 2), -Fz*a, 1e-12*Fz*a);
    EXPECT_LT((S - S.transpose()).norm(), 1e-12*Fz*a);
    S(2, 2) = 0;
    EXPECT_LT(S.norm(), 1e-12*Fz*a);
}

TEST(fiberContact, aMovingWallDragsByItsOwnVelocity)
{
    // A fiber pressed on the top wall, which moves at U e_x: moving with
    // the wall it feels no friction, at rest it is dragged along +x (and
    // on a still bottom wall, at rest, it is not)
    const double a = 0.5e-5, U = 1e-3, zMax = 1e-3;
    contactParameters p = parameters(1e-6);
    p.outerGap = 0;
    const wallPair walls{0, zMax, vector3::Zero(), vector3(U, 0, 0)};
    bodyState i = fiber
    (
        vector3(0, 0, zMax - (a - 0.5*roughness)), vector3(0, 1, 0)
    );
    for (const double speed : {U, 0.0})
    {
        i.v = vector3(speed, 0, 0);
        fiberMotionSystem system;
        std::vector<contactRecord> records;
        addWallContacts(system, i, walls, p, records);
        vector3 F = vector3::Zero();
        int top = 0;
        for (const contactRecord& r : records)
        {
            F += contactForce(r, i.v, i.omega);
            top += r.wall == 1 && r.normalForce.norm() > 0;
        }
        EXPECT_EQ(top, 2);
        if (speed == U)
        {
            EXPECT_NEAR(F.x(), 0, 1e-12*F.norm());
        }
        else
        {
            EXPECT_GT(F.x(), 0.1*F.norm());
        }
    }
}
