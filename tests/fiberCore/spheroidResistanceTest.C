// Resistance functions of a prolate spheroid and Cox's equivalence

#include "spheroidResistance.H"
#include "coxEquivalence.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

using fiberCore::coxEquivalence;
using fiberCore::spheroidResistance;

TEST(spheroidResistance, sphereLimit)
{
    for (const double e : {0.0, 1e-6, 1e-3})
    {
        const spheroidResistance r(e);
        EXPECT_NEAR(r.XA(), 1, 1e-5);
        EXPECT_NEAR(r.YA(), 1, 1e-5);
        EXPECT_NEAR(r.XC(), 1, 1e-5);
        EXPECT_NEAR(r.YC(), 1, 1e-5);
    }
    // Y_H ~ e^2/2
    EXPECT_NEAR(spheroidResistance(1e-3).YH()/(0.5e-6), 1, 1e-5);
    EXPECT_EQ(spheroidResistance(0).YH(), 0);
}

TEST(spheroidResistance, seriesMatchesClosedFormAtSwitch)
{
    const double e0 = spheroidResistance::seriesBelow;
    const spheroidResistance below(e0*(1 - 1e-12));
    const spheroidResistance above(e0);
    // The closed forms lose about eps/e^2 to cancellation there
    const double tol = 2e-11;
    EXPECT_NEAR(below.XA()/above.XA(), 1, tol);
    EXPECT_NEAR(below.YA()/above.YA(), 1, tol);
    EXPECT_NEAR(below.XC()/above.XC(), 1, tol);
    EXPECT_NEAR(below.YC()/above.YC(), 1, tol);
    EXPECT_NEAR(below.YH()/above.YH(), 1, tol);
}

TEST(spheroidResistance, jefferyShapeFactor)
{
    for (const double re : {1.01, 1.5, 3.0, 8.0, 30.0, 200.0})
    {
        const double expected = (re*re - 1)/(re*re + 1);
        EXPECT_NEAR
        (
            spheroidResistance::fromAspectRatio(re).shapeFactor(),
            expected,
            1e-12
        ) << "re = " << re;
    }
}

TEST(spheroidResistance, slenderBodyLimit)
{
    // Slender-body theory, l = 2a: F_par = 2 pi eta l U/(ln(2re) - 1/2),
    // F_perp = 4 pi eta l U/(ln(2re) + 1/2),
    // T_perp = pi eta l^3 w/(3 (ln(2re) - 1/2))
    const double re = 1e3;
    const double lnr = std::log(2*re);
    const spheroidResistance r = spheroidResistance::fromAspectRatio(re);
    EXPECT_NEAR(r.XA()*(lnr - 0.5)/(2.0/3.0), 1, 1e-5);
    EXPECT_NEAR(r.YA()*(lnr + 0.5)/(4.0/3.0), 1, 1e-5);
    EXPECT_NEAR(r.YC()*(lnr - 0.5)/(1.0/3.0), 1, 1e-5);
    // Rotation about the axis: local torque 4 pi eta r(x)^2 per length,
    // integrated over the spheroid, 16/3 pi eta a b^2: X_C -> (2/3)/re^2
    EXPECT_NEAR(r.XC()*re*re/(2.0/3.0), 1, 1e-5);
}

TEST(spheroidResistance, refusesBadInput)
{
    EXPECT_THROW(spheroidResistance(1.0), std::domain_error);
    EXPECT_THROW(spheroidResistance(-0.1), std::domain_error);
    EXPECT_THROW(spheroidResistance::fromAspectRatio(0.5), std::domain_error);
}

TEST(coxEquivalence, valuesAndRange)
{
    EXPECT_NEAR
    (
        coxEquivalence::spheroidAspectRatio(10),
        12.4/std::sqrt(std::log(10.0)),
        1e-14
    );
    // Increasing above the accepted minimum
    EXPECT_LT
    (
        coxEquivalence::spheroidAspectRatio(3),
        coxEquivalence::spheroidAspectRatio(3.5)
    );
    EXPECT_THROW(coxEquivalence::spheroidAspectRatio(2.9), std::domain_error);
    EXPECT_THROW(coxEquivalence::spheroidAspectRatio(1.65), std::domain_error);
}

// What Cox's equivalence costs in drag: the equivalent spheroid (semi-
// axis a = l/2, aspect ratio from coxEquivalence) against a cylinder of
// the same length and aspect ratio p = l/D, from Tirado and Garcia de la
// Torre's fits for cylinders (2 <= p <= 30): F_par = 2 pi eta l v/(ln p
// + nu_par), F_perp = 4 pi eta l v/(ln p + nu_perp), T = pi eta l^3
// omega/(3 (ln p + delta)) about an axis across the cylinder
TEST(coxEquivalence, dragAgainstACylinder)
{
    // The README's table: along, across, rotation at each l/D
    const std::map<double, std::array<double, 3>> quoted
    {
        {3, {0.769, 0.818, 0.508}}, {5, {0.863, 0.894, 0.637}},
        {10, {0.943, 0.959, 0.756}}, {20, {0.989, 0.997, 0.834}},
        {30, {1.007, 1.012, 0.866}}
    };
    const double l = 1;
    double lastRotation = 0;
    std::printf("l/D | translation along | across | rotation across "
        "(spheroid over cylinder)\n");
    for (const double p : {3.0, 5.0, 10.0, 20.0, 30.0})
    {
        const double re = coxEquivalence::spheroidAspectRatio(p);
        const spheroidResistance r(spheroidResistance::fromAspectRatio(re));
        const double a = 0.5*l, lp = std::log(p);
        const double nuPar = -0.207 + 0.980/p - 0.133/(p*p);
        const double nuPerp = 0.839 + 0.185/p + 0.233/(p*p);
        const double delta = -0.662 + 0.917/p - 0.050/(p*p);
        const double par = 6*M_PI*a*r.XA()/(2*M_PI*l/(lp + nuPar));
        const double perp = 6*M_PI*a*r.YA()/(4*M_PI*l/(lp + nuPerp));
        const double rot =
            8*M_PI*a*a*a*r.YC()/(M_PI*l*l*l/(3*(lp + delta)));
        std::printf("%g | %.3f | %.3f | %.3f\n", p, par, perp, rot);
        const std::array<double, 3>& q = quoted.at(p);
        EXPECT_NEAR(par, q[0], 6e-4) << "l/D " << p;
        EXPECT_NEAR(perp, q[1], 6e-4) << "l/D " << p;
        EXPECT_NEAR(rot, q[2], 6e-4) << "l/D " << p;
        // The spheroid turns more easily than the cylinder, less so the
        // longer it is
        EXPECT_LT(rot, 1);
        EXPECT_GT(rot, lastRotation);
        lastRotation = rot;
    }
}
