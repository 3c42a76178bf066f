// Stresslet of a prolate spheroid, its resistance functions X_M, Y_M, Z_M,
// and the couple and pair-virial parts of the particle stress

#include "spheroidStresslet.H"
#include "spheroidDrag.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

using fiberCore::fiberShape;
using fiberCore::spheroidDrag;
using fiberCore::spheroidResistance;
using fiberCore::spheroidStresslet;
using fiberCore::tensor3;
using fiberCore::vector3;

namespace
{

const double eta = 0.7;

// Simple shear u = gammaDot z e_x: flow x, gradient z, vorticity -y
tensor3 shearStrain(const double gammaDot)
{
    tensor3 E = tensor3::Zero();
    E(0, 2) = E(2, 0) = 0.5*gammaDot;
    return E;
}

// Omega = curl(u)/2
vector3 shearRotation(const double gammaDot)
{
    return vector3(0, 0.5*gammaDot, 0);
}

tensor3 randomStrain(std::mt19937& gen)
{
    std::uniform_real_distribution<double> u(-1, 1);
    tensor3 A;
    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
        {
            A(i, j) = u(gen);
        }
    }
    const tensor3 E = 0.5*(A + A.transpose());
    return E - (E.trace()/3)*tensor3::Identity();
}

vector3 randomVector(std::mt19937& gen)
{
    std::uniform_real_distribution<double> u(-1, 1);
    return vector3(u(gen), u(gen), u(gen));
}

// Orthonormal frame (e1, e2, p) as columns
tensor3 bodyFrame(const vector3& p)
{
    const vector3 trial =
        std::abs(p.x()) < 0.9 ? vector3(1, 0, 0) : vector3(0, 1, 0);
    const vector3 e1 = (trial - trial.dot(p)*p).normalized();
    tensor3 R;
    R.col(0) = e1;
    R.col(1) = p.cross(e1);
    R.col(2) = p;
    return R;
}

// Kim & Karrila's torque balance of a free spheroid,
//     [X_C pp + Y_C (I - pp)].Delta + Y_H p x (E.p) = 0
vector3 torqueFreeDelta
(
    const spheroidResistance& r,
    const vector3& p,
    const tensor3& E
)
{
    const tensor3 pp = p*p.transpose();
    const tensor3 C = r.XC()*pp + r.YC()*(tensor3::Identity() - pp);
    return -C.inverse()*(r.YH()*p.cross(E*p));
}

// The code's own torque balance: drag's rotation against its strain torque
vector3 torqueFreeDelta
(
    const spheroidDrag& drag,
    const vector3& p,
    const tensor3& E
)
{
    return -drag.rotation(p).inverse()*drag.strainTorque(p, E);
}

double relativeDifference(const tensor3& A, const tensor3& B)
{
    return (A - B).norm()/B.norm();
}

} // End anonymous namespace


TEST(stressletResistance, sphereLimit)
{
    for (const double e : {0.0, 1e-6, 1e-3})
    {
        const spheroidResistance r(e);
        EXPECT_NEAR(r.XM(), 1, 1e-5) << "e = " << e;
        EXPECT_NEAR(r.YM(), 1, 1e-5) << "e = " << e;
        EXPECT_NEAR(r.ZM(), 1, 1e-5) << "e = " << e;
    }
}

TEST(stressletResistance, againstExtendedPrecision)
{
    // Kim & Karrila's closed forms evaluated with 50 digits (mpmath)
    struct reference { double e, XM, YM, ZM; };
    const reference refs[] =
    {
        {0.01, 0.99991428591835604, 0.99990714345578052, 0.99988571544219313},
        {0.2, 0.96574618891920378, 0.9629527965616949, 0.9544718023618391},
        {0.29, 0.92805137281305311, 0.92232920266787214, 0.90471360055110491},
        {0.31, 0.91780609686411661, 0.91131506790134887, 0.89125434103862495},
        {0.6, 0.69331329569225485, 0.67326088558604849, 0.60442303028566226},
        {0.9, 0.30041169693026921, 0.2783364532365903, 0.16253371592072195},
        {
            0.999, 0.057544146286092043, 0.061739563427053302,
            0.0016007761680668047
        }
    };
    double worst = 0;
    for (const reference& ref : refs)
    {
        const spheroidResistance r(ref.e);
        for
        (
            const double err :
            {r.XM()/ref.XM - 1, r.YM()/ref.YM - 1, r.ZM()/ref.ZM - 1}
        )
        {
            EXPECT_NEAR(err, 0, 1e-12) << "e = " << ref.e;
            worst = std::max(worst, std::abs(err));
        }
    }
    std::cout << "X_M, Y_M, Z_M against 50 digits: worst relative error "
        << worst << std::endl;
}

TEST(stressletResistance, seriesMatchesClosedFormAtSwitch)
{
    const double e0 = spheroidResistance::seriesBelow;
    const spheroidResistance below(e0*(1 - 1e-12));
    const spheroidResistance above(e0);
    // The closed forms of X_M, Z_M lose about 10 eps/e^4 to cancellation
    const double tol = 2e-11;
    const double jumps[] =
    {
        below.XM()/above.XM() - 1,
        below.YM()/above.YM() - 1,
        below.ZM()/above.ZM() - 1
    };
    for (const double jump : jumps)
    {
        EXPECT_NEAR(jump, 0, tol);
    }
    std::cout << "jumps at e = " << e0 << ": X_M " << jumps[0] << ", Y_M "
        << jumps[1] << ", Z_M " << jumps[2] << std::endl;
}

TEST(spheroidStresslet, sphereGivesEinstein)
{
    const double a = 1.3;
    const double gammaDot = 2;
    const tensor3 E = shearStrain(gammaDot);
    const tensor3 einstein = (20.0/3.0)*M_PI*eta*a*a*a*E;

    // A sphere's stresslet does not depend on its rotation (Y_H = 0)
    const spheroidStresslet sphere(a, spheroidResistance(0), eta);
    std::mt19937 gen(7);
    for (int n = 0; n < 5; ++n)
    {
        const vector3 p = randomVector(gen).normalized();
        const tensor3 S = sphere.stresslet(p, E, randomVector(gen));
        EXPECT_LT(relativeDifference(S, einstein), 1e-14);
    }

    // Nearly a sphere, torque-free
    const spheroidResistance r(1e-4);
    const vector3 p = vector3(1, 2, 3).normalized();
    const tensor3 S = spheroidStresslet(a, r, eta)
        .stresslet(p, E, torqueFreeDelta(r, p, E));
    EXPECT_LT(relativeDifference(S, einstein), 1e-7);

    // Sigma_xz = eta gammaDot + n S_xz, n = phi/(4/3 pi a^3)
    const double phi = 0.01;
    const double n = phi/((4.0/3.0)*M_PI*a*a*a);
    const double sigmaXZ = eta*gammaDot + n*S(0, 2);
    EXPECT_NEAR(sigmaXZ/(eta*gammaDot), 1 + 2.5*phi, 1e-9);
}

TEST(spheroidStresslet, slenderLimit)
{
    // Slender-body theory, l = 2a, torque-free fiber:
    //     S = pi eta l^3 (pp:E)(pp - I/3)/(6 (ln 2re - 3/2))
    const double a = 0.5;
    const double l = 2*a;
    const tensor3 E = shearStrain(1.5);
    const tensor3 I = tensor3::Identity();
    const vector3 axes[] =
    {
        vector3(1, 0.4, 0.6).normalized(),
        vector3(1, 0, 1).normalized(),
        vector3(0.3, -0.5, 1).normalized()
    };

    std::vector<double> errors;
    for (const double re : {50.0, 100.0, 1000.0})
    {
        const spheroidResistance r = spheroidResistance::fromAspectRatio(re);
        const spheroidStresslet stresslet(a, r, eta);
        double worst = 0;
        for (const vector3& p : axes)
        {
            const tensor3 pp = p*p.transpose();
            const tensor3 slender =
                M_PI*eta*l*l*l*p.dot(E*p)*(pp - I/3)
               /(6*(std::log(2*re) - 1.5));
            const tensor3 S =
                stresslet.stresslet(p, E, torqueFreeDelta(r, p, E));
            worst = std::max(worst, relativeDifference(S, slender));
        }
        errors.push_back(worst);
        std::cout << "re = " << re << ": relative error to slender-body "
            << worst << std::endl;
    }
    EXPECT_LT(errors[1], errors[0]);
    EXPECT_LT(errors[2], errors[1]);
    EXPECT_LT(errors[0], 3e-2);
    EXPECT_LT(errors[2], 1e-4);
}

TEST(spheroidStresslet, symmetricAndTraceless)
{
    std::mt19937 gen(11);
    for (const double re : {1.01, 3.0, 50.0})
    {
        const spheroidStresslet stresslet
        (
            0.8,
            spheroidResistance::fromAspectRatio(re),
            eta
        );
        for (int n = 0; n < 20; ++n)
        {
            const vector3 p = randomVector(gen).normalized();
            const tensor3 E = randomStrain(gen);
            const tensor3 S = stresslet.stresslet(p, E, randomVector(gen));
            EXPECT_LT((S - S.transpose()).norm(), 1e-14*S.norm());
            EXPECT_LT(std::abs(S.trace()), 1e-14*S.norm());

            // Only the symmetric, traceless part of E counts
            tensor3 G = E;
            G(0, 1) += 0.3;
            G(1, 0) -= 0.3;
            G += 0.2*tensor3::Identity();
            EXPECT_LT
            (
                (stresslet.strainPart(p, G) - stresslet.strainPart(p, E))
                   .norm(),
                1e-14*S.norm()
            );
        }
    }
}

TEST(spheroidStresslet, rotationCouplingAdjointToStrainTorque)
{
    // Reciprocity: S(Delta):E = T_strain(E).Delta, and the dissipation
    // S:E + T.Delta of any (E, Delta) is positive
    std::mt19937 gen(3);
    double worst = 0;
    for (const double lOverD : {5.0, 10.0, 40.0})
    {
        const fiberShape shape(1e-3, 1e-3/lOverD, 7800);
        const spheroidDrag drag(shape, eta);
        const spheroidStresslet stresslet(shape, eta);
        for (int n = 0; n < 20; ++n)
        {
            const vector3 p = randomVector(gen).normalized();
            const tensor3 E = randomStrain(gen);
            const vector3 Delta = randomVector(gen);

            const double work =
                (stresslet.rotationPart(p, Delta).array()*E.array()).sum();
            const double torqueWork = drag.strainTorque(p, E).dot(Delta);
            const double err = std::abs(work - torqueWork)
               /(stresslet.rotationPart(p, Delta).norm()*E.norm());
            EXPECT_LT(err, 1e-13);
            worst = std::max(worst, err);

            const double dissipation =
                (stresslet.stresslet(p, E, Delta).array()*E.array()).sum()
              + (drag.rotation(p)*Delta + drag.strainTorque(p, E)).dot(Delta);
            EXPECT_GT(dissipation, 0);
        }
    }
    std::cout << "S(Delta):E against T_strain(E).Delta: worst relative "
        << worst << std::endl;
}

TEST(spheroidStresslet, torqueFreeFiberUsesModifiedYM)
{
    // In the fiber's frame (e1, e2, p), a torque-free fiber's stresslet is
    // X_M E_33 along the axis, Y_M' E_a3 across it, Z_M E_12 and
    // Z_M (E_11 - E_22) in the transverse plane, over (20/3) pi eta a^3,
    // with Y_M' = Y_M - (3/5) Y_H^2/Y_C
    std::mt19937 gen(5);
    for (const double lOverD : {5.0, 20.0})
    {
        const fiberShape shape(2e-3, 2e-3/lOverD, 7800);
        const spheroidResistance& r = shape.resistance();
        const spheroidDrag drag(shape, eta);
        const spheroidStresslet stresslet(shape, eta);
        const double a = shape.a();
        const double M = (20.0/3.0)*M_PI*eta*a*a*a;
        const double YMfree = r.YM() - 0.6*r.YH()*r.YH()/r.YC();

        for (int n = 0; n < 5; ++n)
        {
            const vector3 p = randomVector(gen).normalized();
            const tensor3 E = randomStrain(gen);
            const vector3 Omega = randomVector(gen);
            const vector3 Delta = torqueFreeDelta(drag, p, E);
            const fiberCore::localFlow flow{vector3::Zero(), Omega, E};
            EXPECT_LT(drag.torque(p, flow, Omega - Delta).norm(), 1e-12*M);

            const tensor3 R = bodyFrame(p);
            const tensor3 Eb = R.transpose()*E*R;
            const tensor3 Sb =
                R.transpose()*stresslet.stresslet(p, E, Delta)*R/M;
            const double tol = 1e-12;
            EXPECT_NEAR(Sb(0, 2), YMfree*Eb(0, 2), tol);
            EXPECT_NEAR(Sb(1, 2), YMfree*Eb(1, 2), tol);
            EXPECT_NEAR(Sb(2, 2), r.XM()*Eb(2, 2), tol);
            EXPECT_NEAR(Sb(0, 1), r.ZM()*Eb(0, 1), tol);
            EXPECT_NEAR(Sb(0, 0) - Sb(1, 1), r.ZM()*(Eb(0, 0) - Eb(1, 1)), tol);
        }
        std::cout << "l/D = " << lOverD << ": Y_M = " << r.YM()
            << ", Y_M' = " << YMfree << std::endl;
    }
}

TEST(spheroidStresslet, jefferyOrbitNormalStressesAverageToZero)
{
    // Torque-free fiber in the flow-gradient plane, p = (cos, 0, sin)(theta)
    // with tan(theta) = tan(psi)/re, psi uniform in time:
    // dpsi/dt = -gammaDot/(re + 1/re)
    const double gammaDot = 1;
    const tensor3 E = shearStrain(gammaDot);
    const vector3 Omega = shearRotation(gammaDot);
    for (const double lOverD : {5.0, 30.0})
    {
        const fiberShape shape(1e-3, 1e-3/lOverD, 7800);
        const double re = shape.spheroidAspectRatio();
        const spheroidDrag drag(shape, eta);
        const spheroidStresslet stresslet(shape, eta);
        const double psiDot = -gammaDot/(re + 1/re);

        // Orbit averages at 10, 1000 and 2000 points, the grid offset from the
        // orbit's symmetry so that no pair of points cancels by itself
        double averages[3][3];
        double largestN1 = 0;
        for (int level = 0; level < 3; ++level)
        {
            const int N = level == 0 ? 10 : 1000*level;
            double N1 = 0, N2 = 0, shear = 0;
            for (int k = 0; k < N; ++k)
            {
                const double psi = 0.1234 + 2*M_PI*k/N;
                const double theta =
                    std::atan2(std::sin(psi), re*std::cos(psi));
                const vector3 p(std::cos(theta), 0, std::sin(theta));
                const vector3 Delta = torqueFreeDelta(drag, p, E);
                const tensor3 S = stresslet.stresslet(p, E, Delta);
                N1 += (S(0, 0) - S(2, 2))/N;
                N2 += (S(2, 2) - S(1, 1))/N;
                shear += S(0, 2)/N;
                largestN1 = std::max(largestN1, std::abs(S(0, 0) - S(2, 2)));

                // The angle is the torque-free fiber's: dtheta/dt = -omega_y
                if (level == 1 && k % 100 == 0)
                {
                    const double dThetaDpsi =
                        re/(re*re*std::cos(psi)*std::cos(psi)
                      + std::sin(psi)*std::sin(psi));
                    const double omegaY = (Omega - Delta).y();
                    EXPECT_NEAR(dThetaDpsi*psiDot, -omegaY, 1e-12);
                }
            }
            averages[level][0] = N1;
            averages[level][1] = N2;
            averages[level][2] = shear;
        }
        const double shear = averages[2][2];
        EXPECT_GT(shear, 0);
        EXPECT_LT(std::abs(averages[2][2]/averages[1][2] - 1), 1e-12);
        EXPECT_LT(std::abs(averages[2][0]), 1e-12*shear);
        EXPECT_LT(std::abs(averages[2][1]), 1e-12*shear);
        EXPECT_GT(largestN1, shear);
        std::cout << "re = " << re << ": <S_xz> = " << shear
            << ", <N1>/<S_xz> = " << averages[0][0]/shear << " (10 points), "
            << averages[2][0]/shear << " (2000 points), <N2>/<S_xz> = "
            << averages[2][1]/shear << ", max |N1|/<S_xz> = "
            << largestN1/shear << std::endl;
    }
}

TEST(spheroidStresslet, heldFiberShearSign)
{
    // A fiber held still (omega = 0, Delta = Omega) in simple shear, E_xz > 0
    const double gammaDot = 1;
    const tensor3 E = shearStrain(gammaDot);
    const vector3 Omega = shearRotation(gammaDot);
    const double a = 0.5;
    const vector3 flow(1, 0, 0);
    const vector3 extension = vector3(1, 0, 1).normalized();
    const vector3 compression = vector3(1, 0, -1).normalized();

    std::vector<double> alongFlowErrors;
    for (const double re : {100.0, 1000.0, 10000.0})
    {
        const spheroidResistance r = spheroidResistance::fromAspectRatio(re);
        const spheroidStresslet stresslet(a, r, eta);
        const double b = a/re;

        // Along the extension axis: stretched, S_xz > 0, slender-body
        // S_xz = pi eta l^3 (gammaDot/2)(1/2)/(6 (ln 2re - 3/2))
        const double S45 = stresslet.stresslet(extension, E, Omega)(0, 2);
        const double slender45 =
            M_PI*eta*8*a*a*a*0.25*gammaDot/(6*(std::log(2*re) - 1.5));
        EXPECT_GT(S45, 0);
        EXPECT_NEAR(S45/slender45, 1, 2e-3);

        // Along the compression axis: compressed, S_xz > 0 as well
        const double S135 =
            stresslet.stresslet(compression, E, Omega)(0, 2);
        EXPECT_GT(S135, 0);
        EXPECT_NEAR(S135/slender45, 1, 2e-3);

        // Along the flow the axis sees no velocity: only the thickness
        // counts, each section a rigid cylinder in antiplane shear
        // (stress 2 eta gammaDot per area), S_xz -> (8/3) pi eta gammaDot a b^2
        // with an error of order 1/ln(2 re)
        const double Sflow = stresslet.stresslet(flow, E, Omega)(0, 2);
        const double section = (8.0/3.0)*M_PI*eta*gammaDot*a*b*b;
        EXPECT_GT(Sflow, 0);
        EXPECT_LT(Sflow, 1e-2*S45);
        alongFlowErrors.push_back(std::abs(Sflow/section - 1));

        // The torque that holds it adds -T_y/2 > 0 to Sigma_xz
        const fiberCore::tensor3 A =
            fiberCore::coupleStress(-8*M_PI*eta*a*a*a*(r.YC() - r.YH())*Omega);
        EXPECT_GT(A(0, 2), 0);

        std::cout << "re = " << re << ": held S_xz at 45 deg / slender "
            << S45/slender45 << ", along flow / (8/3) pi eta gammaDot a b^2 "
            << Sflow/section << std::endl;
    }
    EXPECT_LT(alongFlowErrors[1], alongFlowErrors[0]);
    EXPECT_LT(alongFlowErrors[2], alongFlowErrors[1]);
    EXPECT_LT(alongFlowErrors[2], 0.1);
}

TEST(spheroidStresslet, coupleStressConvention)
{
    const vector3 T(1, 2, 3);
    const tensor3 A = fiberCore::coupleStress(T);
    EXPECT_LT((A + A.transpose()).norm(), 1e-15);
    // (1/2 eps.T)_ij = 1/2 eps_ijk T_k: eps_xzy = -1
    EXPECT_DOUBLE_EQ(A(0, 2), -0.5*T.y());
    EXPECT_DOUBLE_EQ(A(0, 1), 0.5*T.z());
    EXPECT_DOUBLE_EQ(A(1, 2), 0.5*T.x());
    // eps_kij A_ij = T_k
    const vector3 axial
    (
        A(1, 2) - A(2, 1),
        A(2, 0) - A(0, 2),
        A(0, 1) - A(1, 0)
    );
    EXPECT_LT((axial - T).norm(), 1e-15);
}

TEST(spheroidStresslet, pairVirialTraction)
{
    // Body i at height h above j. Across a horizontal plane between them the
    // part above (outward normal -e_z) feels the force F_ij on i:
    // t_k = Sigma_kz (-1) = F_k/area, over the fraction h/Lz of the planes:
    // <Sigma_kz> = -F_k h/V
    const double h = 0.3;
    const vector3 rij(0, 0, h);
    for (const vector3& F : {vector3(0, 0, 2), vector3(2, 0, 0)})
    {
        const tensor3 W = fiberCore::pairVirial(rij, F);
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_DOUBLE_EQ(W(k, 2), -F(k)*h);
            EXPECT_DOUBLE_EQ(W(k, 0), 0);
            EXPECT_DOUBLE_EQ(W(k, 1), 0);
        }
        // The same seen from j
        EXPECT_TRUE(fiberCore::pairVirial(-rij, -F) == W);
    }
    // Repulsion is a pressure
    EXPECT_LT(fiberCore::pairVirial(rij, rij).trace(), 0);
}
