#!/usr/bin/python3
"""Test: which sampling is right, lattice or interpolation.

1. In linear Couette flow (one-way, tests/cases/fiberBox with its fibers
   next to the walls and across the cyclic faces) both are exact: their
   trajectories agree to 1e-9 of the box.
2. A fiber settling two-way coupled in still fluid, its axis at 45 degrees
   to gravity, at mid-gap: in Stokes flow it does not turn (the box is
   unchanged by the inversion through the fiber's centre, which turns
   the force around but not a rotation, and the flow is linear in the
   force), so any rotation is the fiber sampling the gradient of its own
   disturbance (off mid-gap the walls turn it too). `lattice` samples
   with the deposition's own weights (the adjoint of the force's
   spreading, against which the gradient of the response cancels on a
   uniform periodic lattice); `interpolation` (cellPoint) does not.
   Measured at three places across a cell (two on a vertex plane in z,
   one on a cell-centre plane: 9 cells across the gap), |omega| l/|v|
   must stay below 6e-4 with `lattice` and below 1e-2 with
   `interpolation`; the script prints both (lattice: up to 3.3e-4,
   interpolation: up to 4.3e-3, 3 to 13 times more).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette, write_fiber_positions)
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
SAMPLINGS = {
    "lattice": "{ type lattice; }",
    "interpolation": "{ type interpolation; U cellPoint; gradU cellPoint; }",
}
HISTORY = "postProcessing/fiberCloud/0/fiberHistory.dat"
DX = 1.25e-4            # fiberBox: 1 mm on 8 cells
LENGTH = 1e-4


def couette_trajectories(sampling):
    case = make_case(
        os.path.join(HERE, "fiberBox"),
        os.path.join(HERE, "runs", "samplingCouette_" + sampling),
        [(PROPERTIES, "sampling", SAMPLINGS[sampling]),
         (PROPERTIES, "bodyForce/type", "none")])
    set_linear_couette(case)
    run_solver(case)
    h = read_history(os.path.join(case, HISTORY))
    return np.column_stack([h[k] for k in ("x", "y", "z")])


def self_rotation(sampling, offset):
    """Largest |omega| l/|v| after the first five steps, the fiber at
    mid-gap at the offset (x, y) within its cell, on a cell vertex plane
    in z (8 cells across the gap) or a cell centre plane (9)."""
    x, y, centre_plane = offset
    cells = 9 if centre_plane else 8
    name = f"samplingSettling_{sampling}_{x}"
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "coupling/type", "twoWay"),
         (PROPERTIES, "sampling", SAMPLINGS[sampling]),
         (PROPERTIES, "bodyForce/g", "(0 0 -50)"),
         ("caseParameters", "Uwall", 0),
         ("caseParameters", "nz", cells),
         ("caseParameters", "Lz", cells * DX),
         ("controlDict", "endTime", 0.1),
         ("controlDict", "writeInterval", 0.1)])
    centre = [DX * (4 + x - 0.5), DX * (4 + y - 0.5), 0.5 * cells * DX]
    write_fiber_positions(case, [(centre, (1, 0, 1))])
    run_solver(case)
    h = read_history(os.path.join(case, HISTORY))
    omega = np.sqrt(h["omega_x"]**2 + h["omega_y"]**2 + h["omega_z"]**2)
    speed = np.sqrt(h["U_x"]**2 + h["U_y"]**2 + h["U_z"]**2)
    return (omega[5:] * LENGTH / speed[5:]).max()


def main():
    failures = 0
    difference = np.abs(couette_trajectories("lattice")
                        - couette_trajectories("interpolation")).max()
    ok = difference < 1e-9 * 1e-3
    failures += not ok
    print(f"linear Couette: trajectories differ by {difference:.2e} m "
          f"(tolerance 1e-12 m): {'PASS' if ok else 'FAIL'}")

    # At mid-gap (the walls' part of the rotation vanishes there), at three
    # places across the cell
    offsets = ((0.5, 0.5, False), (0.3, 0.45, False), (0.1, 0.8, True))
    for sampling, tolerance in (("lattice", 6e-4),
                                ("interpolation", 1e-2)):
        rotations = [self_rotation(sampling, o) for o in offsets]
        ok = max(rotations) < tolerance
        failures += not ok
        print(f"settling two-way, {sampling}: |omega| l/|v| up to "
              + ", ".join(f"{r:.1e}" for r in rotations)
              + f" (tolerance {tolerance:g}): {'PASS' if ok else 'FAIL'}")
    print(f"{3 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
