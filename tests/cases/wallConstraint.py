#!/usr/bin/python3
"""Test: without wall contacts, the walls stop the fibers geometrically.

tests/cases/fiberBox with contact none, one-way, inertia-free: three fibers
(nearly upright, at 45 degrees, nearly flat) settle under gravity onto the
bottom wall while the shear turns them, and a magnetised pair with wall
images (field along the gradient) is pulled onto the top wall. At every
step each fiber's ends must keep D/2 from the walls (to 1e-9 D), no fiber
may move by more than its settling or rotation carries it (a jump to
mid-gap was what round-off in the constraint once did to a fiber pressed
onto a wall), and every fiber ends at rest on its wall (its nearest end
within 1e-6 D of D/2).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, write_fiber_positions)
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
L, D, LZ = 1e-4, 1e-5, 1e-3


def clearances(history):
    """Each row's smallest distance of a fiber end's axis point from the
    walls, over D/2."""
    reach = 0.5 * L * np.abs(history["axis_z"])
    low = history["z"] - reach
    high = LZ - history["z"] - reach
    return np.minimum(low, high) / (0.5 * D)


def check(name, case, fibers):
    h = read_history(os.path.join(
        case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    ok = True
    worst, jump, rest = np.inf, 0.0, 0.0
    for fiber in range(fibers):
        rows = h["fiberId"] == fiber
        c = clearances({k: v[rows] for k, v in h.items()})
        z = h["z"][rows]
        worst = min(worst, c.min() - 1)
        jump = max(jump, np.abs(np.diff(z)).max() / L)
        rest = max(rest, abs(c[-1] - 1))
    ok = worst > -1e-9 * 2 and jump < 0.2 and rest < 1e-6 * 2
    print(f"{name}: ends below D/2 by at most {max(-worst, 0):.1e} D/2, "
          f"largest move in a step {jump:.1e} l, final end gap to D/2 "
          f"{rest:.1e} D/2 (tolerances 2e-9, 0.2, 2e-6): "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def main():
    common = [(PROPERTIES, "contact", "{ type none; }"),
              (PROPERTIES, "particleInertia", "false"),
              (PROPERTIES, "history/interval", 1),
              ("controlDict", "endTime", 0.5),
              ("controlDict", "writeInterval", 0.5)]
    settling = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs",
                                                     "wallSettling"),
        common + [(PROPERTIES, "bodyForce/g", "(0 0 -400)")])
    write_fiber_positions(settling, [
        ((0.2e-3, 0.5e-3, 0.08e-3), (0.06, 0.2, 0.98)),
        ((0.5e-3, 0.5e-3, 0.06e-3), (0.7, 0, 0.7)),
        ((0.8e-3, 0.5e-3, 0.03e-3), (1, 0.1, 0.05))])
    run_solver(settling)

    magnetic = ("{ type magneticCharges; H0 1000; direction (0 0 1); "
                "magnetisation { type constant; M 1e5; } fieldTorque true; "
                "periodicShells 0; wallImages true; reflections 1; }")
    pulled = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs",
                                                     "wallPulled"),
        common + [(PROPERTIES, "bodyForce", "{ type none; }"),
                  (PROPERTIES, "magnetic", magnetic)])
    write_fiber_positions(pulled, [
        ((0.3e-3, 0.5e-3, 0.94e-3), (0.1, 0, 1)),
        ((0.7e-3, 0.5e-3, 0.935e-3), (0, 0.3, 1))])
    run_solver(pulled)

    passed = (int(check("settling onto the bottom wall", settling, 3))
              + int(check("pulled onto the top wall by the images", pulled,
                          2)))
    print(f"{passed} passed, {2 - passed} failed")
    return 0 if passed == 2 else 1


if __name__ == "__main__":
    sys.exit(main())
