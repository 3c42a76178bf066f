#!/usr/bin/python3
"""Test: the drift of a three-dimensional Jeffery orbit, split into the
integrator's part and the particle inertia's.

One fiber (l/D = 10, the jefferyOrbit tutorial on 4^3 cells, one-way,
gamma_dot = 10) on a 3D orbit, two periods. Its orbit constant
C = tan(theta) sqrt(re^2 sin^2 phi + cos^2 phi)/re (theta from the
vorticity axis, phi in the flow-gradient plane) is kept by Jeffery's
equations; per period it drifts by

  - the integrator: without particle inertia the drift must fall with the
    step at second order or faster (measured: about third, 8x per halving);
  - the Euler orientation scheme (laws at the old axis, the field torque
    linearised to the new one; first order):
    without inertia its drift must fall at first order (0.8 to 1.3), far
    above the midpoint's;
  - particle inertia, a physical drift towards tumbling (C grows): the
    difference between the runs with and without inertia must be the same
    at both steps (within 10%: it does not come from the integrator) and
    positive. The fiber is 10x denser than iron here, so that the inertial
    drift stands well above the integrator's at these steps.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402
from fiberfoam.cases import (  # noqa: E402
    set_linear_couette, write_fiber_positions)
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, jeffery_period, read_history)

HERE = os.path.dirname(os.path.abspath(__file__))
TUTORIAL = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "tutorials/fiberFoam/jefferyOrbit")
PROPERTIES = "constant/fiberCloudProperties"
RE = cox_aspect_ratio(10)
PERIOD = jeffery_period(10.0, RE)


def drift_per_period(inertia, dt, scheme="midpoint"):
    name = f"orbitDrift_{'inertia' if inertia else 'noInertia'}_{dt:g}" \
        f"_{scheme}"
    end = round(2 * PERIOD / dt) * dt
    case = make_case(
        TUTORIAL, os.path.join(HERE, "runs", name),
        [(PROPERTIES, "particleInertia", "true" if inertia else "false"),
         (PROPERTIES, "orientationScheme", scheme),
         (PROPERTIES, "fibers/density", 78000),
         ("caseParameters", "nx", 4), ("caseParameters", "ny", 4),
         ("caseParameters", "nz", 4),
         ("controlDict", "deltaT", dt),
         ("controlDict", "endTime", end),
         ("controlDict", "writeInterval", end)])
    write_fiber_positions(case, [((5e-4, 5e-4, 5e-4), (0.5, 0.6, 0.3))])
    set_linear_couette(case)
    run_solver(case)
    h = read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    theta = np.arccos(np.abs(h["axis_y"]))
    phi = np.arctan2(h["axis_z"], h["axis_x"])
    C = np.tan(theta) * np.sqrt(RE**2 * np.sin(phi)**2
                                + np.cos(phi)**2) / RE
    # Period means, so that the orbit's own oscillation of the discrete C
    # cancels
    n = int(round(PERIOD / dt))
    first, second = C[1:n + 1].mean(), C[n + 1:2 * n + 1].mean()
    return (second - first) / first


def main():
    steps = (0.01, 0.005)
    free = [drift_per_period(False, dt) for dt in steps]
    heavy = [drift_per_period(True, dt) for dt in steps]
    euler = [drift_per_period(False, dt, "Euler") for dt in steps]
    order = np.log2(abs(free[0] / free[1]))
    inertial = [h - f for h, f in zip(heavy, free)]
    spread = abs(inertial[0] / inertial[1] - 1)
    checks = []
    ok = order >= 1.8 and inertial[1] > 0 and spread < 0.1
    checks.append(ok)
    print(f"orbit drift per period without inertia {free[0]:.3e}, "
          f"{free[1]:.3e} at dt = {steps[0]}, {steps[1]} s: order "
          f"{order:.2f} (>= 1.8); inertial part {inertial[0]:.3e}, "
          f"{inertial[1]:.3e} (the same within {spread:.1%}, tolerance "
          f"10%, positive): {'PASS' if ok else 'FAIL'}")
    order = np.log2(abs(euler[0] / euler[1]))
    ok = 0.8 <= order <= 1.3 and abs(euler[1]) > 10 * abs(free[1])
    checks.append(ok)
    print(f"Euler orientation scheme, drift per period {euler[0]:.3e}, "
          f"{euler[1]:.3e}: order {order:.2f} (0.8 to 1.3), "
          f"{abs(euler[1] / free[1]):.0f} times the midpoint's (> 10): "
          f"{'PASS' if ok else 'FAIL'}")
    print(f"{sum(checks)} passed, {len(checks) - sum(checks)} failed")
    return 0 if all(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
