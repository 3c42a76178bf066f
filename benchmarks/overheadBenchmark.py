#!/usr/bin/python3
"""Benchmark: fiberFoam without fibers against pimpleFoam.

The shear box (tests/cases/fiberBox's fluid, default 32^3 cells, linear
Couette start) run by pimpleFoam, by fiberFoam without a cloud (no
constant/fiberCloudProperties: the same algorithm) and by fiberFoam with
a cloud of no fibers (initialFibers none: the cloud's per-step work on an
empty cloud), interleaved round by round. Prints each one's wall-clock
seconds per step (its mean over the steps after the first; the median
over the rounds) and the ratios to pimpleFoam.

Wall-clock rounds spread by more than the differences on this machine.
With --instructions the three run under valgrind's callgrind instead,
which counts the instructions executed (to within 0.1 % from run to
run, whatever else the machine does). Each runs N and 2 N steps (N = 3
unless --steps says otherwise); the difference over N is the
instructions per step, without the start-up. fiberFoam without a cloud
and with a cloud of no fibers are the same binary, so their difference
is the cloud's own work.

A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/overheadBenchmark.py [--cells 32] [--steps 30]
           [--rounds 3] [--instructions]
"""

import argparse
import os
import re
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberCloudBenchmark import step_times  # noqa: E402
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import run  # noqa: E402

TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"], "tests/cases/fiberBox")
RUNS = {
    "pimpleFoam": ("pimpleFoam", True),
    "fiberFoam, no cloud": ("fiberFoam", True),
    "fiberFoam, cloud of no fibers": ("fiberFoam", False),
}


def prepared_case(name, without_cloud, cells, steps):
    """The shear box of cells^3 for steps steps, with a cloud of no fibers
    or without a cloud."""
    entries = [("caseParameters", n, cells) for n in ("nx", "ny", "nz")] \
        + [("controlDict", "endTime", steps * 0.005),
           ("controlDict", "writeInterval", 1000)]
    if not without_cloud:
        entries.append(("constant/fiberCloudProperties", "initialFibers",
                        "{ type none; }"))
    case = make_case(
        TEMPLATE, os.path.join(HERE, "runs", name), entries,
        skip=("fiberCloudProperties", "fiberPositions")
        if without_cloud else ())
    set_linear_couette(case)
    return case


def seconds_per_step(name, solver, without_cloud, cells, steps):
    case = prepared_case(name, without_cloud, cells, steps)
    run_solver(case, solver)
    with open(os.path.join(case, "log." + solver)) as f:
        return np.mean(step_times(f.read()))


def instructions(name, solver, without_cloud, cells, steps):
    """The instructions the solver executes over steps steps (callgrind)."""
    case = prepared_case(name, without_cloud, cells, steps)
    run(case, "valgrind", "--tool=callgrind",
        "--callgrind-out-file=callgrind.out", solver, log="log." + solver)
    with open(os.path.join(case, "log." + solver)) as f:
        return int(re.search(r"== Collected : (\d+)", f.read()).group(1))


def count_instructions(cells, steps):
    """Instructions per step of each run (2 N steps less N steps)."""
    if shutil.which("valgrind") is None:
        sys.exit("overheadBenchmark: --instructions needs valgrind "
                 "(Debian package valgrind)")
    per_step = {}
    for k, (name, (solver, without_cloud)) in enumerate(RUNS.items()):
        counts = [instructions(f"overhead{k}", solver, without_cloud, cells,
                               n) for n in (steps, 2 * steps)]
        per_step[name] = (counts[1] - counts[0]) / steps
    reference = per_step["pimpleFoam"]
    print(f"{cells}^3 cells, instructions per step ({2 * steps} steps less "
          f"{steps})")
    print(f"{'run':>30} {'instructions':>14} {'/ pimpleFoam':>13}")
    for name, count in per_step.items():
        print(f"{name:>30} {count:14.6g} {count / reference:13.4f}")
    cloud = per_step["fiberFoam, cloud of no fibers"] \
        - per_step["fiberFoam, no cloud"]
    print(f"the cloud of no fibers: {cloud:.6g} instructions per step, "
          f"{cloud / per_step['fiberFoam, no cloud']:.2e} of the step "
          "without it")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cells", type=int, default=32)
    parser.add_argument("--steps", type=int,
                        help="steps per run (30; 3 with --instructions)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--instructions", action="store_true",
                        help="count instructions under callgrind")
    args = parser.parse_args()
    if args.instructions:
        count_instructions(args.cells, args.steps or 3)
        return 0
    args.steps = args.steps or 30
    times = {name: [] for name in RUNS}
    for _ in range(args.rounds):
        for k, (name, (solver, without_cloud)) in enumerate(RUNS.items()):
            times[name].append(seconds_per_step(
                f"overhead{k}", solver, without_cloud, args.cells,
                args.steps))
    reference = np.median(times["pimpleFoam"])
    print(f"{args.cells}^3 cells, {args.steps} steps, {args.rounds} rounds")
    print(f"{'run':>30} {'s/step':>9} {'/ pimpleFoam':>13} {'rounds':>24}")
    for name, values in times.items():
        print(f"{name:>30} {np.median(values):9.4f} "
              f"{np.median(values) / reference:13.3f} "
              + " ".join(f"{v:.4f}" for v in values))
    return 0


if __name__ == "__main__":
    sys.exit(main())
