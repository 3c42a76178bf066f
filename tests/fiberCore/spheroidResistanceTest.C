// Resistance functions of a prolate spheroid and Cox's equivalence

#include "spheroidResistance.H"
#include "coxEquivalence.H"

#include <gtest/gtest.h>

#include <cmath>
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
