#!/usr/bin/python3
"""Test: the magneticChains tutorial forms chains along the field without
overlaps.

Runs tutorials/fiberFoam/magneticChains in a copy and requires: the mean
|z.e_H| rises from about 1/2 to above 0.95; at least five end-to-end chains
form; no contact gap (fiber-fiber or wall) goes deeper than the roughness;
the fiber count stays 40. Then the first 0.5 s on two processors: every
fiber's trajectory equal to the serial one's to 1e-10 (magnetic forces
from all fibers, contacts through the halo). Then the same 0.5 s with the
pairs two lengths or more apart held over the sub-steps (nearRadius): the
logged force error of the holding below 1e-2, the trajectories within
1e-3 of the exact path's.
"""

import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_parallel, run_solver  # noqa: E402
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TUTORIAL = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "tutorials/fiberFoam/magneticChains")
PROPERTIES = "constant/fiberCloudProperties"


def relative_difference(a, b):
    """Largest difference of the positions and axes over their largest."""
    return max(np.abs(a[c] - b[c]).max() / np.abs(a[c]).max()
               for c in ("x", "y", "z", "axis_x", "axis_y", "axis_z"))


def main():
    case = run_solver(make_case(TUTORIAL, os.path.join(HERE, "runs",
                                                       "magneticChains")))
    summary = subprocess.run(
        [os.environ["FIBERFOAM_PYTHON"], "chainSummary.py"], cwd=case,
        capture_output=True, text=True, check=True).stdout
    rows = [line.split() for line in summary.splitlines()
            if re.match(r"\s*[0-9.]+\s+[0-9.]+\s+\d+\s+\d+\s+\d+%", line)]
    first, last = rows[0], rows[-1]
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    gaps = np.array([float(g) for g in
                     re.findall(r"smallest gap/D ([-0-9.eE+]+)", log)])
    counts = set(re.findall(r"fiberCloud: (\d+) fibers", log))
    ok = (float(first[1]) < 0.6 and float(last[1]) > 0.95
          and int(last[2]) >= 5 and gaps.min() > -0.05 and counts == {"40"})
    print(f"magneticChains: alignment {first[1]} -> {last[1]}, chains "
          f"{last[2]} (largest {last[3]}, {last[4]} of fibers), smallest "
          f"gap/D {gaps.min():.4f} (roughness 0.05), fibers {counts}: "
          f"{'PASS' if ok else 'FAIL'}")

    # Serial against parallel over the first 0.5 s
    histories = []
    for name, parallel in (("chainsSerial", False), ("chainsParallel", True)):
        short = make_case(TUTORIAL, os.path.join(HERE, "runs", name),
                          [("controlDict", "endTime", 0.5)])
        (run_parallel(short, 2) if parallel else run_solver(short))
        histories.append(read_history(os.path.join(
            short, "postProcessing/fiberCloud/0/fiberHistory.dat")))
    serial, parallel = histories
    difference = relative_difference(serial, parallel)
    ok_parallel = difference < 1e-10 and serial["t"].size == \
        parallel["t"].size
    print(f"magneticChains on two processors, 0.5 s: max relative "
          f"difference {difference:.2e} (tolerance 1e-10): "
          f"{'PASS' if ok_parallel else 'FAIL'}")

    # The pairs two lengths or more apart held over the sub-steps: the
    # holding's logged force error and the trajectories' departure
    held = make_case(TUTORIAL, os.path.join(HERE, "runs", "chainsHeld"),
                     [("controlDict", "endTime", 0.5),
                      (PROPERTIES, "magnetic/nearRadius", 2e-4),
                      (PROPERTIES, "magnetic/checkHeldPairs", "true")])
    run_solver(held)
    with open(os.path.join(held, "log.fiberFoam")) as f:
        errors = [float(e) for e in re.findall(
            r"held pairs' force error ([0-9.eE+-]+)", f.read())]
    departure = relative_difference(serial, read_history(os.path.join(
        held, "postProcessing/fiberCloud/0/fiberHistory.dat")))
    ok_held = bool(errors) and max(errors) < 1e-2 and departure < 1e-3
    print(f"magneticChains, pairs beyond 2 l held over the sub-steps, "
          f"0.5 s: largest force error "
          f"{max(errors) if errors else float('nan'):.2e} (tolerance "
          f"1e-2), trajectories' largest relative departure "
          f"{departure:.2e} (tolerance 1e-3): "
          f"{'PASS' if ok_held else 'FAIL'}")
    passed = int(ok) + int(ok_parallel) + int(ok_held)
    print(f"{passed} passed, {3 - passed} failed")
    return 0 if passed == 3 else 1


if __name__ == "__main__":
    sys.exit(main())
