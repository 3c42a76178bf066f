// Fiber dynamics kernels: implicit motion system, spheroid drag, axis
// rotation; Jeffery orbits, settling velocities and conservation laws

#include "spheroidDrag.H"
#include "fiberStep.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

using namespace fiberCore;

namespace
{

const double eta = 0.1;
const double gammaDot = 10;

// Simple shear u = gammaDot z e_x: flow x, gradient z, vorticity -y
localFlow simpleShear()
{
    localFlow flow;
    flow.u = vector3::Zero();
    flow.Omega = vector3(0, 0.5*gammaDot, 0);
    flow.E = tensor3::Zero();
    flow.E(0, 2) = flow.E(2, 0) = 0.5*gammaDot;
    return flow;
}

// The laws of a fiber in a uniform linear flow: its spheroid drag (if
// any), an explicit force, and a friction-like resistance F = -s k v
// whose Coulomb limit is limit (k = 0: none), s the step's friction scale
struct testLaws
:
    public fiberLaws
{
    const spheroidDrag* drag = nullptr;
    localFlow flow = simpleShear();
    vector3 F = vector3::Zero();
    double k = 0;
    double limit = 0;
    mutable double scale = 1;

    void addTo
    (
        fiberMotionSystem& system,
        const vector3& zLaw,
        const axisLinearisation&,
        double frictionScale
    ) const override
    {
        if (drag)
        {
            drag->addTo(system, zLaw, flow);
        }
        system.addForce(F);
        scale = frictionScale;
        system.addLinearForce
        (
            scale*k*tensor3::Identity(), tensor3::Zero(), vector3::Zero()
        );
    }

    double frictionRatio(const vector3& v, const vector3&) const override
    {
        return k > 0 ? scale*k*v.norm()/limit : 0;
    }
};

// One fiber's state in a uniform linear flow, stepped by the step the
// cloud takes (fiberStep, with particle inertia)
struct fiberIntegrator
{
    fiberShape shape;
    spheroidDrag drag;
    localFlow flow;
    vector3 z, v, omega;

    fiberIntegrator(double l, double D, double rhop, const vector3& z0)
    :
        shape(l, D, rhop),
        drag(shape, eta),
        flow(simpleShear()),
        z(z0.normalized()),
        v(vector3::Zero()),
        omega(vector3::Zero())
    {}

    //- The orientationScheme: Euler, or midpoint
    bool midpoint = false;

    void step(const double dt, const vector3& F = vector3::Zero())
    {
        const fiberStep stepper
        (
            midpoint ? orientationScheme::midpoint : orientationScheme::Euler,
            true
        );
        testLaws laws;
        laws.drag = &drag;
        laws.flow = flow;
        laws.F = F;
        const fiberStepResult r = stepper.take
        (
            shape, {vector3::Zero(), z, v, omega}, laws, dt
        );
        v = r.v;
        omega = r.omega;
        z = r.axis;
    }
};

double jefferyPeriod(const double re)
{
    return 2*M_PI/gammaDot*(re + 1/re);
}

// Period from the times at which the axis crosses z_z = 0 downwards
// (flow direction passed in the sense of the rotation): full 2 pi turns
double measuredPeriod(fiberIntegrator& f, const double dt, const int turns)
{
    std::vector<double> crossings;
    double t = 0;
    while (crossings.size() < std::size_t(turns + 1))
    {
        const double zz0 = f.z(2)*f.z(0);
        f.step(dt);
        t += dt;
        const double zz1 = f.z(2)*f.z(0);
        // Through the flow direction (z_x z_z changes sign from + to -)
        if (zz0 > 0 && zz1 <= 0 && std::abs(f.z(0)) > 0.5)
        {
            crossings.push_back(t - dt*zz1/(zz1 - zz0));
        }
    }
    return (crossings.back() - crossings[1])/(turns - 1)*2;
}

} // End anonymous namespace


TEST(fiberShape, massInertiaAndInput)
{
    const fiberShape s(1e-3, 1e-4, 7800);
    EXPECT_NEAR(s.mass(), 7800*M_PI*1e-8*1e-3/4, 1e-20);
    EXPECT_NEAR(s.inertiaParallel(), s.mass()*1e-8/8, 1e-25);
    const vector3 z(0, 0, 1);
    EXPECT_NEAR((s.inertia(z)*z).dot(z), s.inertiaParallel(), 1e-25);
    EXPECT_THROW(fiberShape(-1e-3, 1e-4, 7800), std::domain_error);
    EXPECT_THROW(fiberShape(1e-3, 0, 7800), std::domain_error);
    EXPECT_THROW(fiberShape(2e-4, 1e-4, 7800), std::domain_error);
}

TEST(fiberMotion, torqueFreeFiberFollowsJefferyEquation)
{
    // Negligible inertia: omega x z must equal Jeffery's zdot
    const vector3 z0 = vector3(0.6, 0.3, 0.74).normalized();
    fiberIntegrator f(1e-3, 1e-4, 1e-6, z0);
    f.step(1e-4);
    const double re = f.shape.spheroidAspectRatio();
    const double lambda = (re*re - 1)/(re*re + 1);
    const vector3 Ez = f.flow.E*z0;
    const vector3 zDot =
        f.flow.Omega.cross(z0) + lambda*(Ez - z0.dot(Ez)*z0);
    EXPECT_LT((f.omega.cross(z0) - zDot).norm(), 1e-8*zDot.norm());
}

TEST(fiberMotion, dwellsNearFlowDirection)
{
    // Jeffery: tan(theta) = tan(phi)/re with phi uniform in time, so the
    // fraction of time with |z_x| > |z_z| is (2/pi) atan(re)
    fiberIntegrator f(1e-3, 1e-4, 1e-6, vector3(1, 0, 0));
    const double re = f.shape.spheroidAspectRatio();
    const double period = jefferyPeriod(re);
    const int steps = 20000;
    const double dt = period/steps;
    int nearFlow = 0;
    for (int i = 0; i < steps; ++i)
    {
        f.step(dt);
        nearFlow += std::abs(f.z(0)) > std::abs(f.z(2));
    }
    EXPECT_NEAR(double(nearFlow)/steps, 2/M_PI*std::atan(re), 2e-3);
}

// The step is first order, but its O(dt) phase errors cancel between the
// two symmetric halves of an orbit: the period converges at second order
TEST(fiberMotion, jefferyPeriodConvergesSecondOrder)
{
    std::vector<double> errors;
    double re = 0;
    for (const int stepsPerPeriod : {200, 400, 800})
    {
        fiberIntegrator f(1e-3, 1e-4, 1e-6, vector3(1, 0, 0.2));
        re = f.shape.spheroidAspectRatio();
        const double T = jefferyPeriod(re);
        errors.push_back
        (
            std::abs(measuredPeriod(f, T/stepsPerPeriod, 3)/T - 1)
        );
    }
    const double order1 = std::log2(errors[0]/errors[1]);
    const double order2 = std::log2(errors[1]/errors[2]);
    RecordProperty("periodErrorFinest", std::to_string(errors[2]));
    EXPECT_NEAR(order1, 2, 0.15);
    EXPECT_NEAR(order2, 2, 0.15);
    EXPECT_LT(errors[2], 1e-4);
}

TEST(fiberMotion, axisStaysUnit)
{
    fiberIntegrator f(1e-3, 1e-4, 1e-6, vector3(0.3, 0.5, 0.2));
    for (int i = 0; i < 100000; ++i)
    {
        f.step(2e-3);
    }
    EXPECT_NEAR(f.z.norm(), 1, 1e-14);
}

double orbitConstantDrift(const bool midpoint, const int stepsPerPeriod)
{
    // C = tan(theta) sqrt(re^2 sin^2 phi + cos^2 phi)/re, theta from the
    // vorticity axis y, phi in the flow (x) - gradient (z) plane from x
    auto orbitConstant = [](const vector3& z, const double re)
    {
        const double theta = std::acos(std::abs(z(1)));
        const double phi = std::atan2(z(2), z(0));
        return std::tan(theta)
           *std::sqrt(re*re*std::sin(phi)*std::sin(phi)
                    + std::cos(phi)*std::cos(phi))/re;
    };
    fiberIntegrator f(1e-3, 1e-4, 1e-6, vector3(0.5, 0.6, 0.3));
    f.midpoint = midpoint;
    const double re = f.shape.spheroidAspectRatio();
    const double C0 = orbitConstant(f.z, re);
    const double dt = jefferyPeriod(re)/stepsPerPeriod;
    for (int i = 0; i < 5*stepsPerPeriod; ++i)
    {
        f.step(dt);
    }
    return std::abs(orbitConstant(f.z, re)/C0 - 1);
}

TEST(fiberMotion, orbitConstantDriftEulerFirstOrder)
{
    // Over five periods; Euler drifts towards the vorticity axis
    const double coarse = orbitConstantDrift(false, 2000);
    const double fine = orbitConstantDrift(false, 4000);
    std::cout << "Euler orbit-constant drift " << coarse << " " << fine
              << std::endl;
    EXPECT_NEAR(std::log2(coarse/fine), 1, 0.15);
    EXPECT_LT(fine, 0.2);
}

TEST(fiberMotion, orbitConstantDriftMidpointSecondOrder)
{
    const double coarse = orbitConstantDrift(true, 500);
    const double fine = orbitConstantDrift(true, 1000);
    std::cout << "midpoint orbit-constant drift " << coarse << " " << fine
              << std::endl;
    EXPECT_GT(std::log2(coarse/fine), 1.8);
    EXPECT_LT(fine, 1e-3);
}

TEST(fiberMotion, settlingVelocityParallelAndPerpendicular)
{
    const vector3 F(0, 0, -1e-6);
    for (const vector3& axis : {vector3(0, 0, 1), vector3(1, 0, 0)})
    {
        fiberIntegrator f(1e-3, 1e-4, 7800, axis);
        f.flow.Omega.setZero();
        f.flow.E.setZero();
        for (int i = 0; i < 200; ++i)
        {
            f.step(1e-3, F);
        }
        const spheroidResistance& r = f.shape.resistance();
        const double coefficient = axis(2) == 1 ? r.XA() : r.YA();
        const double expected = F(2)/(6*M_PI*eta*f.shape.a()*coefficient);
        EXPECT_NEAR(f.v(2)/expected, 1, 1e-10);
        EXPECT_NEAR(f.v(0), 0, 1e-14);
    }
}

TEST(fiberMotion, freeRotationConservesAngularMomentum)
{
    // No fluid: a tumbling fiber keeps L = I(z) omega; the inertia-rate
    // term makes the error first order in dt (without it, it is O(1))
    std::vector<double> errors;
    for (const double dt : {1e-3, 5e-4, 2.5e-4})
    {
        const fiberShape shape(1e-3, 1e-4, 7800);
        vector3 z = vector3(1, 0, 0);
        vector3 v = vector3::Zero();
        vector3 omega(5, 0, 1);
        const vector3 L0 = shape.inertia(z)*omega;
        const fiberStep stepper(orientationScheme::Euler, true);
        for (int i = 0; i < int(std::round(1/dt)); ++i)
        {
            const fiberStepResult r = stepper.take
            (
                shape, {vector3::Zero(), z, v, omega}, testLaws(), dt
            );
            v = r.v;
            omega = r.omega;
            z = r.axis;
        }
        errors.push_back((shape.inertia(z)*omega - L0).norm()/L0.norm());
    }
    std::cout << "angular momentum error " << errors[0] << " " << errors[1]
              << " " << errors[2] << std::endl;
    EXPECT_LT(errors[2], 5e-3);
    EXPECT_NEAR(std::log2(errors[0]/errors[1]), 1, 0.2);
    EXPECT_NEAR(std::log2(errors[1]/errors[2]), 1, 0.2);
}

TEST(fiberMotion, singularSystemIsRefused)
{
    fiberMotionSystem system;
    vector3 v, omega;
    EXPECT_THROW(system.solve(v, omega), std::runtime_error);
}

// A system of rank 3 whose diagonal is all there (the torques resisting
// omega as c^2 t and coupled to v by c, the forces resisting v + c omega:
// singular at t = 1, for any scale c of the couplings) is refused; one a
// little off it is solved
TEST(fiberMotion, rankDeficientSystemIsRefused)
{
    const tensor3 I(tensor3::Identity());
    const vector3 F(1, 2, 3);
    auto forceResidual = [&](const double t, const double c)
    {
        fiberMotionSystem system;
        system.addLinearForce(I, c*I, F);
        system.addLinearTorque(c*I, t*c*c*I, vector3(3, 2, 1));
        vector3 v, omega;
        system.solve(v, omega);
        return (v + c*omega - F).norm()/F.norm();
    };
    for (const double c : {1.0, 1e4, 1e-4})
    {
        EXPECT_THROW(forceResidual(1, c), std::runtime_error) << c;
        EXPECT_LT(forceResidual(1 + 1e-6, c), 1e-8) << c;
        EXPECT_LT(forceResidual(2, c), 1e-12) << c;
    }
}

// The held drag (the exchange stiffness the two-way coupling takes
// implicitly) against its three limits, and against a finite difference
// of the solved drag force in the fluid velocity
TEST(fiberMotion, heldDragLimits)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    const vector3 z(vector3(1, 2, 3).normalized());
    const tensor3 R = drag.translation(z);
    const double dt = 1e-6;
    const vector3 v0(1e-4, 0, 0), omega0(0, 1, 0);
    localFlow flow(simpleShear());
    flow.u = vector3(1e-3, -2e-3, 5e-4);

    auto solvedSystem = [&](bool inertia, double held)
    {
        fiberMotionSystem system;
        if (inertia)
        {
            system.addInertia(shape, z, v0, omega0, dt);
        }
        drag.addTo(system, z, flow);
        system.addLinearForce
        (
            held*tensor3::Identity(), tensor3::Zero(), vector3::Zero()
        );
        return system;
    };

    // Free and inertia-free: it moves with the fluid and holds nothing
    const tensor3 free = solvedSystem(false, 0).heldDrag(R);
    EXPECT_LT(free.norm(), 1e-12*R.norm());

    // Held by a resistance far above its drag: it holds the whole drag
    const tensor3 held = solvedSystem(false, 1e6*R.norm()).heldDrag(R);
    EXPECT_LT((held - R).norm(), 1e-5*R.norm());

    // Free with inertia: along each principal direction of the drag,
    // r m/dt/(r + m/dt)
    const double mdt = shape.mass()/dt;
    const tensor3 inertial = solvedSystem(true, 0).heldDrag(R);
    Eigen::SelfAdjointEigenSolver<tensor3> principal(R);
    for (int k = 0; k < 3; ++k)
    {
        const vector3 e = principal.eigenvectors().col(k);
        const double r = principal.eigenvalues()(k);
        EXPECT_NEAR(e.dot(inertial*e), r*mdt/(r + mdt), 1e-9*r);
    }
    EXPECT_NEAR
    (
        largestSymmetricEigenvalue(inertial),
        principal.eigenvalues().maxCoeff()*mdt
       /(principal.eigenvalues().maxCoeff() + mdt),
        1e-9*R.norm()
    );

    // The solved drag force's change with the fluid velocity
    const fiberMotionSystem system = solvedSystem(true, 0.7*R.norm());
    const tensor3 K = system.heldDrag(R);
    const double du = 1e-7;
    for (int k = 0; k < 3; ++k)
    {
        auto solvedDrag = [&](double shift)
        {
            localFlow shifted(flow);
            shifted.u(k) += shift;
            fiberMotionSystem s;
            s.addInertia(shape, z, v0, omega0, dt);
            drag.addTo(s, z, shifted);
            s.addLinearForce
            (
                0.7*R.norm()*tensor3::Identity(), tensor3::Zero(),
                vector3::Zero()
            );
            vector3 v, omega;
            s.solve(v, omega);
            return drag.force(z, shifted, v);
        };
        const vector3 dF = (solvedDrag(du) - solvedDrag(-du))/(2*du);
        EXPECT_LT((dF - K.col(k)).norm(), 1e-6*R.norm());
    }
}

// A wall that stops a fiber's ends: the stops push only where the free
// motion would pass them, and then hold exactly their least speed
TEST(fiberMotion, wallStopsPushButNeverPull)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    localFlow still;
    still.u.setZero();
    still.E.setZero();
    still.Omega.setZero();
    const vector3 up(0, 0, 1);
    auto settling = [&](const vector3& z, const vector3& weight)
    {
        fiberMotionSystem system;
        drag.addTo(system, z, still);
        system.addForce(weight);
        return system;
    };
    auto endStops = [&](const vector3& z)
    {
        return std::vector<pointStop>
        {
            {-0.5*shape.length()*z, up, 0}, {0.5*shape.length()*z, up, 0}
        };
    };
    auto endSpeed = [](const pointStop& s, const vector3& v, const vector3& w)
    {
        return s.normal.dot(v + w.cross(s.lever));
    };

    // Flat on the wall under its weight: both ends held, at rest
    const vector3 flat(1, 0, 0);
    vector3 v, omega;
    EXPECT_TRUE
    (
        settling(flat, -1e-7*up).solveWithStops(endStops(flat), v, omega)
    );
    EXPECT_LT(v.norm(), 1e-15);
    EXPECT_LT(omega.norm(), 1e-12);

    // Tilted, one end on the wall: that end is held, the fiber pivots on
    // it and the other end comes down
    const vector3 tilted(vector3(1, 0, 0.3).normalized());
    const std::vector<pointStop> stops
    {
        {-0.5*shape.length()*tilted, up, 0}
    };
    EXPECT_TRUE(settling(tilted, -1e-7*up).solveWithStops(stops, v, omega));
    EXPECT_NEAR(endSpeed(stops[0], v, omega), 0, 1e-15);
    EXPECT_LT(endSpeed({0.5*shape.length()*tilted, up, 0}, v, omega), 0);

    // Pulled off the wall: no stop acts, the motion is the free one
    vector3 vFree, omegaFree;
    const fiberMotionSystem lifted(settling(flat, 1e-7*up));
    lifted.solve(vFree, omegaFree);
    EXPECT_FALSE(lifted.solveWithStops(endStops(flat), v, omega));
    EXPECT_EQ(v, vFree);
    EXPECT_EQ(omega, omegaFree);
}

// Friction beyond its Coulomb limit is scaled down to the limit: with a
// resistance s k against a force F on a fiber with inertia from rest,
// v(s) = F/(m/dt + s k), and s k v = limit at limit = s k F/(m/dt + s k);
// the scale is found to 1e-6
TEST(fiberStep, frictionScaledToItsLimit)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const double dt = 1e-4, F = 1e-8, k = 1e-6, s = 0.3;
    const double md = shape.mass()/dt;
    testLaws laws;
    laws.F = vector3(F, 0, 0);
    laws.k = k;
    laws.limit = s*k*F/(md + s*k);
    const fiberStep stepper(orientationScheme::midpoint, true);
    const vector3 zero(vector3::Zero());
    const fiberStepResult r =
        stepper.take(shape, {zero, vector3(0, 0, 1), zero, zero}, laws, dt);
    EXPECT_LE(r.frictionRatio, 1);
    EXPECT_NEAR(r.frictionRatio, 1, 1e-5);
    EXPECT_NEAR(r.v(0)/(F/(md + s*k)), 1, 1e-5);

    // Within the limit it is left whole
    laws.limit = 10*F;
    const fiberStepResult whole =
        stepper.take(shape, {zero, vector3(0, 0, 1), zero, zero}, laws, dt);
    EXPECT_NEAR(whole.v(0)/(F/(md + k)), 1, 1e-12);
    EXPECT_LT(whole.frictionRatio, 1);
}

// Without contacts the walls stop a fiber's ends: a heavy fiber settling
// at an angle comes to lie flat on the bottom wall, its centre D/2 above
// it, held (its whole drag held), and one rising from the wall is free
TEST(fiberStep, wallsStopTheEndsAndHoldTheCentreClear)
{
    const fiberShape shape(1e-4, 1e-5, 7800);
    const spheroidDrag drag(shape, eta);
    testLaws laws;
    laws.drag = &drag;
    laws.flow.Omega.setZero();
    laws.flow.E.setZero();
    laws.F = vector3(0, 0, -100*shape.mass()*9.81);
    const stoppingWalls walls{0, 4e-4};
    const fiberStep stepper(orientationScheme::midpoint, true);
    fiberState s{vector3(0, 0, 1e-4), vector3(1, 0, 1).normalized(),
        vector3::Zero(), vector3::Zero()};
    fiberStepResult r;
    for (int i = 0; i < 4000; ++i)
    {
        r = stepper.take(shape, s, laws, 1e-4, &walls);
        s = {s.centre + 1e-4*r.v, r.axis, r.v, r.omega};
    }
    EXPECT_TRUE(r.heldByWall);
    EXPECT_LT(std::abs(s.axis(2)), 1e-6);
    EXPECT_NEAR(s.centre(2)/(0.5*shape.diameter()), 1, 1e-6);
    EXPECT_GE(s.centre(2) - 0.5*shape.length()*std::abs(s.axis(2)), 0);
    const tensor3 R = drag.translation(s.axis);
    EXPECT_EQ(r.heldDrag(R), R);

    laws.F = -laws.F;
    const fiberStepResult up = stepper.take(shape, s, laws, 1e-4, &walls);
    EXPECT_FALSE(up.heldByWall);
    EXPECT_GT(up.v(2), 0);
    // Beyond a wall: held its reach below it; too long to fit: mid-gap
    EXPECT_NEAR(walls.heightClear(1, vector3(0, 0, 1), 1e-4, 1e-5),
        4e-4 - 0.55e-4, 1e-18);
    EXPECT_EQ(walls.heightClear(1, vector3(0, 0, 1), 1e-3, 1e-5), 2e-4);
}
