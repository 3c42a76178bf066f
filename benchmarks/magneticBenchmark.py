#!/usr/bin/python3
"""Benchmark: cost and accuracy of the magnetic sums.

N random fibers (l = 20 um, l/D = 10, M = 1e4 A/m, field along z) in the
1 mm shear box, periodic shells 1, no wall images: the cloud's time per step
(its own timing, magnetic model on, minus the same case without it) for the
direct sum and for cut-off radii with the cell list, and the cut-off's force
error against the direct sum of the same image set (checkCutoff: the largest
force difference over the largest force), printed as one table, so that a
radius can be picked for an accuracy. A benchmark, not a test.

Usage: benchmarks/magneticBenchmark.py [--numbers 100 300 1000]
           [--radii 1e-4 2e-4 4e-4] [--steps 4]
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"], "tests/cases/fiberBox")
PROPERTIES = "constant/fiberCloudProperties"
MAGNETIC = ("{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation { type constant; M 1e4; } fieldTorque true; "
            "periodicShells 1; wallImages false; reflections 0; "
            "cutoff %g; checkCutoff %s; }")


def run(name, number, steps, magnetic):
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name), [
        (PROPERTIES, "fibers/length", 2e-5),
        (PROPERTIES, "fibers/diameter", 2e-6),
        (PROPERTIES, "initialFibers",
         f"{{ type random; number {number}; seed 5; }}"),
        (PROPERTIES, "bodyForce/type", "none"),
        (PROPERTIES, "history/fibers", "(0)"),
        (PROPERTIES, "magnetic", magnetic),
        ("controlDict", "endTime", steps * 0.005),
        ("controlDict", "writeInterval", 1000)])
    run_solver(case)
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    took = [float(t) for t in re.findall(r"took ([0-9.eE+-]+) s", log)]
    errors = [float(e) for e in re.findall(r"force error ([0-9.eE+-]+)", log)]
    # The first step pays the set-up; the others are timed
    return np.mean(took[1:]), (max(errors) if errors else None)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--numbers", type=int, nargs="+",
                        default=(100, 300, 1000))
    parser.add_argument("--radii", type=float, nargs="+",
                        default=(1e-4, 2e-4, 4e-4))
    parser.add_argument("--steps", type=int, default=4)
    args = parser.parse_args()

    print(f"{'fibers':>7} {'sum':>12} {'ms/step':>9} {'force error':>12}")
    for number in args.numbers:
        base, _ = run(f"M{number}_none", number, args.steps,
                      "{ type none; }")
        direct, _ = run(f"M{number}_direct", number, args.steps,
                        MAGNETIC % (0, "false"))
        print(f"{number:7d} {'direct':>12} {1e3 * (direct - base):9.2f} "
              f"{'0':>12}")
        for radius in args.radii:
            cut, _ = run(f"M{number}_r{radius:g}", number, args.steps,
                         MAGNETIC % (radius, "false"))
            _, error = run(f"M{number}_r{radius:g}_check", number, 2,
                           MAGNETIC % (radius, "true"))
            print(f"{number:7d} {f'r = {1e3 * radius:g} mm':>12} "
                  f"{1e3 * (cut - base):9.2f} {error:12.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
