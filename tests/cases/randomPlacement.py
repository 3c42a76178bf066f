#!/usr/bin/python3
"""Test: initialFibers random with its axis setting.

tests/cases/fiberBox with fibers that do not move (no hydrodynamics, no
body force, at rest): one step, the axes recorded in the history.

  1. axis (1 0 0), as the README documents: every placed fiber lies along
     x exactly.
  2. axis isotropic: unit axes, mean |z.e| = 1/2 along each direction
     (within 4 standard errors).
  3. Anything else (a word other than isotropic, a list that is not a
     vector, the zero vector) stops with the keyword and the allowed
     values named.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import check_refused, make_case, run_solver  # noqa: E402
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
NUMBER = 200


def case_with(name, axis):
    return make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "initialFibers",
          f"{{ type random; number {NUMBER}; seed 3; axis {axis}; }}"),
         (PROPERTIES, "hydrodynamics/type", "none"),
         (PROPERTIES, "bodyForce/type", "none"),
         ("controlDict", "endTime", 0.005)])


def axes(name, axis):
    case = run_solver(case_with(name, axis))
    h = read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    return np.column_stack([h["axis_x"], h["axis_y"], h["axis_z"]])


def main():
    failures = 0

    z = axes("randomAlongX", "(1 0 0)")
    deviation = np.abs(z - [1, 0, 0]).max()
    ok = len(z) == NUMBER and deviation == 0
    print(f"axis (1 0 0): {len(z)} fibers, largest deviation of an axis "
          f"from (1 0 0) {deviation:.3g}: {'PASS' if ok else 'FAIL'}")
    failures += not ok

    z = axes("randomIsotropic", "isotropic")
    unit = np.abs(np.linalg.norm(z, axis=1) - 1).max()
    means = np.abs(z).mean(axis=0)
    tolerance = 4 / np.sqrt(12 * NUMBER)
    ok = (len(z) == NUMBER and unit < 1e-14
          and np.abs(means - 0.5).max() < tolerance)
    print(f"axis isotropic: {len(z)} fibers, mean |z.e_x|, |z.e_y|, "
          f"|z.e_z| {np.round(means, 3)} (1/2 within {tolerance:.3f}), "
          f"largest ||z| - 1| {unit:.2g}: {'PASS' if ok else 'FAIL'}")
    failures += not ok

    for index, (axis, words) in enumerate([
            ("diagonal", ["axis", "diagonal", "isotropic", "(1 0 0)"]),
            ("(1 1)", ["axis", "isotropic", "(1 0 0)"]),
            ("(0 0 0)", ["axis", "isotropic", "non-zero vector"])]):
        case = case_with(f"randomBadAxis{index}", axis)
        failures += not check_refused(f"axis {axis}", case, words)

    print(f"{5 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
