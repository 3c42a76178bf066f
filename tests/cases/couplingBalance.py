#!/usr/bin/python3
"""Test: two-way coupling conserves momentum to round-off.

tests/cases/fiberBox, two-way coupled, with gravity and fiber inertia so
that forces and torques are not small; the fibers sit next to both walls
and across the cyclic faces. Every step the cloud logs the total force and
torque (about the origin) on the fibers and what the fluid received (the
force as the source field's integral, the torque from the kernel's
unwrapped cell centres): their sums must vanish to 1e-12 of their size,
serial and on two processors.
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_parallel, run_solver, set_linear_couette)

HERE = os.path.dirname(os.path.abspath(__file__))
VECTOR = r"\(([^)]*)\)"
LINE = re.compile(r"force, torque on fibers " + VECTOR + " " + VECTOR
                  + "; to fluid " + VECTOR + " " + VECTOR)


def imbalance(log):
    """Largest relative force and torque imbalance over all steps."""
    with open(log) as f:
        rows = [[np.array(g.split(), dtype=float) for g in m.groups()]
                for m in LINE.finditer(f.read())]
    F = max(np.linalg.norm(r[0]) for r in rows)
    T = max(np.linalg.norm(r[1]) for r in rows)
    force = max(np.linalg.norm(r[0] + r[2]) for r in rows) / F
    torque = max(np.linalg.norm(r[1] + r[3]) for r in rows) / T
    return len(rows), F, T, force, torque


def main():
    failures = 0
    for parallel in (False, True):
        name = "balance" + ("Parallel" if parallel else "Serial")
        case = make_case(
            os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
            [("constant/fiberCloudProperties", "coupling/type", "twoWay")])
        set_linear_couette(case)
        if parallel:
            run_parallel(case, 2)
        else:
            run_solver(case)
        steps, F, T, force, torque = imbalance(
            os.path.join(case, "log.fiberFoam"))
        ok = steps > 0 and force < 1e-12 and torque < 1e-12
        failures += not ok
        print(f"{name}: {steps} steps, |F| up to {F:.3e} N, |T| up to "
              f"{T:.3e} N m; relative imbalance force {force:.2e}, torque "
              f"{torque:.2e} (tolerance 1e-12): {'PASS' if ok else 'FAIL'}")
    print(f"{2 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
