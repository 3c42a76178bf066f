#!/usr/bin/python3
"""Benchmark: cost of the fiber cloud against the fluid solve.

The shear box on a fixed mesh (default 16^3 cells, 1 mm) with N random
fibers (l = 20 um, l/D = 10), for N = 1e3, 1e4, 1e5, one-way (hydrodynamics
only) and two-way coupled, and the same case without fibers as the
reference run. For each: fiber-steps per second of the cloud (its own
timing, 'fiberCloud: ... took', summed over the steps), the cloud's share of
the whole step, and the whole step's cost relative to the fluid-only run.
A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/fiberCloudBenchmark.py [--cells 16] [--steps 20]
           [--numbers 1000 10000 100000]
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"], "tests/cases/fiberBox")
PROPERTIES = "constant/fiberCloudProperties"


def run(name, cells, steps, number, coupling):
    entries = [
        ("caseParameters", "nx", cells), ("caseParameters", "ny", cells),
        ("caseParameters", "nz", cells),
        ("controlDict", "endTime", steps * 0.005),
        ("controlDict", "writeInterval", 1000),
        (PROPERTIES, "fibers/length", 2e-5),
        (PROPERTIES, "fibers/diameter", 2e-6),
        (PROPERTIES, "coupling/type", coupling),
        (PROPERTIES, "bodyForce/type", "none"),
        (PROPERTIES, "history/fibers", "(0)"),
        (PROPERTIES, "initialFibers",
         f"{{ type {'random' if number else 'none'}; number {number}; "
         "seed 1; }")]
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name), entries)
    run_solver(case)
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    cloud = sum(float(t) for t in re.findall(r"took ([0-9.eE+-]+) s", log))
    clock = [float(t) for t in re.findall(r"ExecutionTime = ([0-9.eE+-]+)",
                                          log)]
    # Time stepping only: from the first step's end to the last's
    total = clock[-1] - clock[0]
    return cloud * (steps - 1) / steps, total


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cells", type=int, default=16)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--numbers", type=int, nargs="+",
                        default=(1000, 10000, 100000))
    args = parser.parse_args()

    _, fluid = run("fluidOnly", args.cells, args.steps, 0, "oneWay")
    per_step_fluid = fluid / (args.steps - 1)
    print(f"mesh {args.cells}^3, {args.steps} steps; fluid-only step "
          f"{1e3 * per_step_fluid:.2f} ms (reference)")
    print(f"{'fibers':>8} {'coupling':>9} {'fiber-steps/s':>14} "
          f"{'cloud share':>12} {'step / fluid-only':>18}")
    for number in args.numbers:
        for coupling in ("oneWay", "twoWay"):
            cloud, total = run(f"N{number}_{coupling}", args.cells,
                               args.steps, number, coupling)
            rate = number * (args.steps - 1) / max(cloud, 1e-12)
            print(f"{number:8d} {coupling:>9} {rate:14.3e} "
                  f"{cloud / total:12.1%} {total / fluid:18.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
