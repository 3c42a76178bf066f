#!/usr/bin/python3
"""Test: fiber trajectories in parallel equal the serial ones.

Six fibers (tests/cases/fiberBox) in the settled Couette flow cross the
processor boundary of a (2 1 1) decomposition and the cyclic faces. Serial
and 'mpirun -np 2' histories of every fiber and step are compared:
one-way coupled to 1e-12 relative, two-way coupled (solver tolerances
1e-12) to 1e-8, and one-way with magnetic charges whose far pairs are held
over the field torque's sub-steps (nearRadius) to 1e-12, the wall images
with their fibers or, within a cut-off, each by its own centre
(cutoffEachImage).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_parallel, run_solver, set_linear_couette)
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"


# Magnetic charges whose field torque asks for sub-steps, and whose pairs
# 0.2 mm or more apart are held over them: fibers that cross to the other
# processor within a step take their held pairs along
HELD_MAGNETIC = ("{ type magneticCharges; H0 3000; direction (0 0 1); "
                 "magnetisation { type saturating; susceptibility 1000; "
                 "saturation 1.7e6; } fieldTorque true; periodicShells 1; "
                 "wallImages true; nearRadius 2e-4; }")
EACH_IMAGE = HELD_MAGNETIC[:-1] + "cutoff 4e-4; cutoffEachImage true; }"
SCENES = {"oneWay": ("oneWay", 1e-12, []),
          "twoWay": ("twoWay", 1e-8, []),
          "oneWay, magnetic pairs held over sub-steps":
          ("oneWay", 1e-12, [(PROPERTIES, "magnetic", HELD_MAGNETIC)]),
          "oneWay, held, each wall image by its own centre":
          ("oneWay", 1e-12, [(PROPERTIES, "magnetic", EACH_IMAGE)])}


def history(scene, parallel):
    coupling, _, extra = SCENES[scene]
    name = (f"scene{list(SCENES).index(scene)}_"
            f"{'parallel' if parallel else 'serial'}")
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "coupling/type", coupling),
         ("fvSolution", "solvers/p/tolerance", 1e-12)] + extra)
    set_linear_couette(case)
    if parallel:
        run_parallel(case, 2)
    else:
        run_solver(case)
    return read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))


def relative_difference(a, b, columns):
    x = np.column_stack([a[c] for c in columns])
    y = np.column_stack([b[c] for c in columns])
    return np.abs(x - y).max() / np.abs(x).max()


def main():
    failures = 0
    for coupling, (_, tolerance, _) in SCENES.items():
        serial, parallel = history(coupling, False), history(coupling, True)
        if serial["t"].size != parallel["t"].size or np.any(
                serial["fiberId"] != parallel["fiberId"]):
            print(f"{coupling}: the histories hold different rows")
            failures += 1
            continue
        # Unwrap the periodic x so that a cyclic crossing counts as motion
        x = serial["x"].reshape(-1, 6)
        crossed_cyclic = np.any(np.abs(np.diff(x, axis=0)) > 0.5e-3)
        crossed_processor = np.any((x.min(axis=0) < 0.5e-3)
                                   & (x.max(axis=0) > 0.5e-3))
        worst = 0
        for group in (("x", "y", "z"), ("axis_x", "axis_y", "axis_z"),
                      ("U_x", "U_y", "U_z"),
                      ("omega_x", "omega_y", "omega_z")):
            worst = max(worst, relative_difference(serial, parallel, group))
        ok = worst <= tolerance and crossed_cyclic and crossed_processor
        failures += not ok
        print(f"{coupling}: max relative difference serial/parallel "
              f"{worst:.3e} (tolerance {tolerance:g}); crossed cyclic "
              f"{crossed_cyclic}, processor {crossed_processor}: "
              f"{'PASS' if ok else 'FAIL'}")
    print(f"{len(SCENES) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
