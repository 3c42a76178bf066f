// Magnetic charges: Coulomb's law, coaxial rods, wall images,
// magnetisation laws, and a magnetised fiber in shear against the analytic
// rotation period and locked angle (the periodic sums: poleSumTest.C)

#include "magneticCharges.H"
#include "spheroidDrag.H"
#include "fiberStep.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using Eigen::Vector3d;
using namespace fiberCore;

namespace
{

const double k = magneticCharges::mu0/(4*M_PI);
const Vector3d ez(0, 0, 1);

} // End anonymous namespace


TEST(magneticCharges, coulombsLaw)
{
    const magneticPole a{Vector3d(0, 0, 0), 2e-9};
    const magneticPole b{Vector3d(3e-6, 4e-6, 0), -1e-9};
    const Vector3d F = magneticCharges::coulomb(a, b, 2e-6);
    EXPECT_NEAR(F.norm()/(k*2e-18/25e-12), 1, 1e-14);
    EXPECT_GT(F.dot(b.position - a.position), 0);    // unlike: attract
    const Vector3d reaction = magneticCharges::coulomb(b, a, 2e-6);
    EXPECT_LT((F + reaction).norm(), 1e-14*F.norm());
}

TEST(magneticCharges, meetingPolesPullAsOverlappingBalls)
{
    // Two unlike poles on the x axis, each a ball of radius R: the force is
    // Coulomb's from 2R on, minus the gradient of the balls' interaction
    // energy within it, continuous with its slope at 2R, finite and zero
    // where they coincide; the stiffness bound holds everywhere
    const double R = 5e-6, qa = 2e-9, qb = -3e-9;
    const double c = k*qa*qb;
    auto force = [&](const double d)
    {
        return magneticCharges::coulomb
        (
            {Vector3d(d, 0, 0), qa}, {Vector3d::Zero(), qb}, R
        )(0);
    };
    auto energy = [&](const double d)
    {
        const double x = d/R;
        return d >= 2*R ? c/d
          : c/R*(1.2 - x*x/2 + 3*x*x*x/16 - std::pow(x, 5)/160);
    };
    for (const double x : {0.1, 0.5, 1.0, 1.5, 1.9, 2.5, 4.0})
    {
        const double d = x*R, h = 1e-6*R;
        const double dUdr = (energy(d + h) - energy(d - h))/(2*h);
        EXPECT_NEAR(force(d)/(-dUdr), 1, 1e-8) << "x " << x;
        const double slope = std::abs(force(d + h) - force(d - h))/(2*h);
        const double bound = magneticCharges::pairStiffness
        (
            {Vector3d(d, 0, 0), qa}, {Vector3d::Zero(), qb}, R
        );
        EXPECT_LE(slope, bound*(1 + 1e-6)) << "x " << x;
        EXPECT_LE(std::abs(force(d))/d, bound*(1 + 1e-12)) << "x " << x;
    }
    EXPECT_NEAR(force(2*R)/(c/(4*R*R)), 1, 1e-14);
    EXPECT_NEAR(force(2*R*(1 - 1e-9))/force(2*R*(1 + 1e-9)), 1, 1e-8);
    // The bound is Coulomb's 2|c|/d^3 capped at the largest slope |c|/R^3:
    // continuous where the balls meet (a step limit that jumped there
    // would turn on round-off), above every slope of the overlap
    auto bound = [&](const double d)
    {
        return magneticCharges::pairStiffness
        (
            {Vector3d(d, 0, 0), qa}, {Vector3d::Zero(), qb}, R
        );
    };
    EXPECT_NEAR(bound(2*R*(1 - 1e-12))/bound(2*R*(1 + 1e-12)), 1, 1e-9);
    EXPECT_NEAR(bound(0)/(std::abs(c)/(R*R*R)), 1, 1e-14);
    for (const double x : {0.3, 1.2, 1.3, 1.8, 2.5})
    {
        const double d = x*R;
        EXPECT_NEAR
        (
            bound(d), std::abs(c)*std::min(2/(d*d*d), 1/(R*R*R)),
            1e-14*bound(d)
        ) << "x " << x;
    }
    EXPECT_NEAR(force(3*R)/(c/(9*R*R)), 1, 1e-14);
    EXPECT_EQ(force(0), 0);
    double largest = 0;
    for (int n = 1; n < 400; ++n)
    {
        largest = std::max(largest, std::abs(force(n*0.01*R)));
    }
    EXPECT_NEAR(largest/std::abs(c/(R*R)), 15.0/32, 1e-3);
}

TEST(magneticCharges, coaxialRodsAttractAsTheFourTermSum)
{
    const double l = 1e-4, D = 1e-5, M = 1e5;
    const double q = M*M_PI*D*D/4;
    for (const double s : {1.1e-4, 1.5e-4, 3e-4, 1e-2})
    {
        Vector3d F = Vector3d::Zero(), T = Vector3d::Zero();
        const auto pj = magneticCharges::poles(s*ez, ez, l, D, M, ez);
        for (const magneticPole& a :
             magneticCharges::poles(Vector3d::Zero(), ez, l, D, M, ez))
        {
            for (const magneticPole& b : pj)
            {
                const Vector3d Fab(magneticCharges::coulomb(a, b, 0.5*D));
                F += Fab;
                T += a.position.cross(Fab);
            }
        }
        const double expected = k*q*q
           *(-2/(s*s) + 1/((s - l)*(s - l)) + 1/((s + l)*(s + l)));
        EXPECT_NEAR(F(2)/expected, 1, 1e-9) << "s " << s;
        EXPECT_GT(F(2), 0) << "s " << s;          // towards j: chains
        EXPECT_LT(T.norm(), 1e-25);
        if (s > 1e-3)
        {
            // Far field: two dipoles m = q l, F = 6 k m^2/s^4
            EXPECT_NEAR(F(2)/(6*k*q*q*l*l/std::pow(s, 4)), 1, 1e-3);
        }
    }
}

TEST(magneticCharges, wallImagesAlternateAndRepeat)
{
    std::vector<magneticPole> images;
    magneticCharges::addWallImages
    (
        {Vector3d(0, 0, 0.3), 1.0}, 0, 1, 1, images
    );
    // Orders 1 and 3: -q at -0.3, 1.7 (first), +q at 2.3, -1.7 (second),
    // -q at -2.3, 3.7 (third)
    std::vector<std::pair<double, double>> expected
    {
        {-0.3, -1}, {1.7, -1}, {2.3, 1}, {-1.7, 1}, {-2.3, -1}, {3.7, -1}
    };
    EXPECT_EQ(images.size(), expected.size());
    for (const auto& e : expected)
    {
        int found = 0;
        for (const magneticPole& p : images)
        {
            found += std::abs(p.position(2) - e.first) < 1e-14
                && p.charge == e.second;
        }
        EXPECT_EQ(found, 1) << "image at " << e.first;
    }
}

TEST(magneticCharges, demagnetisationAndMagnetisationLaws)
{
    EXPECT_NEAR(magneticCharges::demagnetisationFactor(1), 1.0/3, 1e-15);
    // Series and closed form agree across their switch
    const double r = 1/std::sqrt(1 - 1e-2);
    EXPECT_NEAR
    (
        magneticCharges::demagnetisationFactor(r*(1 + 1e-12)),
        magneticCharges::demagnetisationFactor(r*(1 - 1e-12)),
        1e-11
    );
    // Long rods: N ~ (ln(2r) - 1)/r^2
    const double rl = 1000;
    EXPECT_NEAR
    (
        magneticCharges::demagnetisationFactor(rl)
       /((std::log(2*rl) - 1)/(rl*rl)),
        1, 1e-3
    );
    // chi -> infinity: M -> H0/N; the cap holds; no field, no magnetisation
    EXPECT_NEAR
    (
        magneticCharges::linearMagnetisation(1e12, 1e3, 10, 0)
       *magneticCharges::demagnetisationFactor(10)/1e3,
        1, 1e-6
    );
    EXPECT_EQ
    (
        magneticCharges::linearMagnetisation(1e9, 1e5, 10, 1.7e6), 1.7e6
    );
    EXPECT_EQ(magneticCharges::linearMagnetisation(100, 0, 10, 1.7e6), 0);
}

namespace
{

// One fiber in the flow-gradient plane of simple shear with the field
// along the gradient, for a given K/K_c: the period of its rotation (0
// when it locks) and its final angle from the flow direction
void magnetisedFiberInShear
(
    const double KoverKc, double& period, double& theta
)
{
    const double eta = 0.1, gammaDot = 10, l = 1e-4, D = 1e-5, H0 = 1e3;
    const fiberShape shape(l, D, 1e-3);
    const spheroidDrag drag(shape, eta);
    const double re = shape.spheroidAspectRatio();
    const double a = shape.a();
    const double YC = shape.resistance().YC();
    const double Kc = 2*gammaDot*re/(re*re + 1);
    // K = mu0 M S l H0/(8 pi eta a^3 Y_C)
    const double M = KoverKc*Kc*8*M_PI*eta*a*a*a*YC
       /(magneticCharges::mu0*M_PI*D*D/4*l*H0);
    localFlow flow
    {
        Vector3d::Zero(), Vector3d(0, 0.5*gammaDot, 0),
        Eigen::Matrix3d::Zero()
    };
    flow.E(0, 2) = flow.E(2, 0) = 0.5*gammaDot;
    // The cloud's laws for it: drag and the field torque, implicit in the
    // turn
    struct dragAndFieldTorque
    :
        public fiberLaws
    {
        const spheroidDrag& drag;
        const localFlow& flow;
        double l, D, M, H0;

        dragAndFieldTorque
        (
            const spheroidDrag& d, const localFlow& u, double l, double D,
            double M, double H0
        )
        :
            drag(d), flow(u), l(l), D(D), M(M), H0(H0)
        {}

        void addTo
        (
            fiberMotionSystem& system,
            const Vector3d& zLaw,
            const axisLinearisation& axisMotion,
            double
        ) const override
        {
            drag.addTo(system, zLaw, flow);
            magneticCharges::addFieldTorque
            (
                system, zLaw, axisMotion, l, D, M, H0, ez
            );
        }

        double frictionRatio(const Vector3d&, const Vector3d&) const override
        {
            return 0;
        }
    };
    const dragAndFieldTorque laws(drag, flow, l, D, M, H0);
    const fiberStep stepper(orientationScheme::midpoint, true);
    fiberState s{Vector3d::Zero(), Vector3d(1, 0, 0), Vector3d::Zero(),
        Vector3d::Zero()};
    const double dt = 1e-3;
    std::vector<double> crossings;
    double t = 0;
    for (int step = 0; step < 100000 && crossings.size() < 3; ++step)
    {
        const double z0 = s.axis(2)*s.axis(0);
        const fiberStepResult r = stepper.take(shape, s, laws, dt);
        s = {s.centre, r.axis, r.v, r.omega};
        t += dt;
        const double z1 = s.axis(2)*s.axis(0);
        if (z0 > 0 && z1 <= 0 && std::abs(s.axis(0)) > 0.5)
        {
            crossings.push_back(t - dt*z1/(z1 - z0));
        }
    }
    // Crossings of the flow direction come every half turn
    period = crossings.size() >= 3 ? 2*(crossings[2] - crossings[1]) : 0;
    theta = std::atan2(s.axis(2), s.axis(0));
}

} // End anonymous namespace


TEST(magneticCharges, fiberInShearRotatesOrLocksAsTheAnalyticModel)
{
    const double gammaDot = 10;
    const fiberShape shape(1e-4, 1e-5, 1e-3);
    const double re = shape.spheroidAspectRatio();
    const double A = gammaDot*re*re/(re*re + 1), B = gammaDot/(re*re + 1);
    const double Kc = 2*gammaDot*re/(re*re + 1);
    for (const double KoverKc : {0.0, 0.5, 0.8})
    {
        double period, theta;
        magnetisedFiberInShear(KoverKc, period, theta);
        const double K = KoverKc*Kc;
        const double expected = 2*M_PI/std::sqrt(A*B - 0.25*K*K);
        EXPECT_NEAR(period/expected, 1, 1e-3) << "K/Kc " << KoverKc;
    }
    for (const double KoverKc : {1.5, 3.0})
    {
        double period, theta;
        magnetisedFiberInShear(KoverKc, period, theta);
        const double K = KoverKc*Kc;
        const double s = re*re + 1;
        const double tanStar =
            (K*s + std::sqrt(K*K*s*s - 4*gammaDot*gammaDot*re*re))
           /(2*gammaDot*re*re);
        EXPECT_EQ(period, 0) << "K/Kc " << KoverKc;
        // The fiber's line, modulo pi
        const double line = std::fmod(theta + 2*M_PI, M_PI);
        EXPECT_NEAR(line/std::atan(tanStar), 1, 1e-3) << "K/Kc " << KoverKc;
    }
}

// The field torque's axis gradient against central differences, and the
// linearised torque it gives the motion system: exact at omega = omegaRef,
// and the torque at the moved axis to second order in the turn
TEST(magneticCharges, fieldTorqueLinearisation)
{
    const double l = 1e-4, D = 1e-5, M = 3e4, H0 = 1e3;
    const Vector3d eH(Vector3d(0.2, -0.3, 1).normalized());
    const Vector3d z(Vector3d(1, 0.4, 0.3).normalized());
    const Eigen::Matrix3d J =
        magneticCharges::fieldTorqueGradient(z, l, D, M, H0, eH);
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k)
    {
        Vector3d dz(Vector3d::Zero());
        dz(k) = h;
        const Vector3d dT =
        (
            magneticCharges::fieldTorque(z + dz, l, D, M, H0, eH)
          - magneticCharges::fieldTorque(z - dz, l, D, M, H0, eH)
        )/(2*h);
        EXPECT_LT((dT - J.col(k)).norm(), 1e-7*J.norm());
    }

    // With a rotational resistance r the solved omega satisfies
    // r (omega - omegaTry) = T(zLaw) - Kw (omega - omegaRef): the torque at
    // the axis turned by lever (omega - omegaRef), to second order
    const double r = J.norm();
    const Vector3d omegaRef(0.3, -1, 2), omegaTry(1, 2, -1);
    const double lever = 1e-3;
    fiberMotionSystem system;
    system.addLinearForce
    (
        Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero(),
        Vector3d::Zero()
    );
    system.addLinearTorque
    (
        Eigen::Matrix3d::Zero(), r*Eigen::Matrix3d::Identity(), r*omegaTry
    );
    magneticCharges::addFieldTorque
    (
        system, z, {z, lever, omegaRef}, l, D, M, H0, eH
    );
    Vector3d v, omega;
    system.solve(v, omega);
    const Vector3d turn = lever*(omega - omegaRef);
    const Vector3d T = magneticCharges::fieldTorque
    (
        z + turn.cross(z), l, D, M, H0, eH
    );
    const double residual = (r*(omega - omegaTry) - T).norm();
    EXPECT_LT(residual, 2*turn.squaredNorm()*J.norm());
    EXPECT_GT(residual, 0.01*turn.squaredNorm()*J.norm());
}
