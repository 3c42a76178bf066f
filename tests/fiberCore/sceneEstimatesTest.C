// The start-up estimates of each term's share against the shear's force and
// torque: the field's share is K/gamma_dot, the others scale as their forces

#include "sceneEstimates.H"
#include "magneticCharges.H"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace fiberCore;

TEST(sceneEstimates, fieldShareIsTheFieldRateOverTheShearRate)
{
    // K = mu0 M S l H0/(8 pi eta a^3 Y_C), the relaxation rate of the field
    // torque; its largest torque is half of mu0 M S l H0
    const fiberShape shape(1e-4, 1e-5, 7800);
    const double eta = 0.096, gammaDot = 2, M = 5e4, H0 = 1e3;
    const double c =
        magneticCharges::fieldTorqueScale(1e-4, 1e-5, M, H0);
    const double a = shape.a();
    const double K = c/(8*M_PI*eta*a*a*a*shape.resistance().YC());
    const sceneEstimates s(shape, eta, gammaDot, 1e12, 0, 0.5*c, M);
    EXPECT_NEAR(s.fieldTorque/(K/gammaDot), 1, 1e-12);
}

TEST(sceneEstimates, sharesScaleAsTheirForces)
{
    const double eta = 0.096, gammaDot = 1, n = 6.4e11, W = 1e-9;
    const fiberShape iron(1e-4, 1e-5, 7800), heavier(1e-4, 1e-5, 15600);
    const sceneEstimates s(iron, eta, gammaDot, n, W, 0, 1e5);
    const sceneEstimates h(heavier, eta, 2*gammaDot, 8*n, 2*W, 0, 1e5);

    // Stokes number: linear in the density and the shear rate
    EXPECT_NEAR(h.inertia/s.inertia, 4, 1e-12);
    // Against a drag twice as large: the body force's share is unchanged,
    // the pairs' (spacing halved) doubles
    EXPECT_NEAR(h.bodyForce/s.bodyForce, 1, 1e-12);
    EXPECT_NEAR(h.magneticPairs/s.magneticPairs, 2, 1e-12);
    // Poles a diameter apart against the mean spacing n^(-1/3)
    EXPECT_NEAR
    (
        s.touchingPoles/s.magneticPairs,
        std::pow(std::cbrt(1/n)/1e-5, 2), 1e-9
    );
    EXPECT_NEAR(s.contacts, n*1e-12, 1e-15);
    EXPECT_NEAR(h.contacts/s.contacts, 8, 1e-12);

    // The body force against F_s = 6 pi eta a Y_A gamma_dot a
    const double a = iron.a();
    EXPECT_NEAR
    (
        s.bodyForce*6*M_PI*eta*a*iron.resistance().YA()*gammaDot*a, W,
        1e-12*W
    );

    // Nothing on: no shares
    const sceneEstimates none(iron, eta, gammaDot, 0, 0, 0, 0);
    EXPECT_EQ(none.bodyForce + none.fieldTorque + none.magneticPairs
      + none.touchingPoles + none.contacts, 0);
}

TEST(sceneEstimates, refusesAStillFluid)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    EXPECT_THROW
    (
        sceneEstimates(shape, 0.096, 0, 1e12, 0, 0, 0), std::domain_error
    );
}

