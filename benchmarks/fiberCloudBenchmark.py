#!/usr/bin/python3
"""Benchmark: cost of the fiber cloud against the fluid solve.

The shear box on a fixed mesh (default 16^3 cells, 1 mm) with N random
fibers (l = 20 um, l/D = 10), for N = 1e3, 1e4, 1e5, one-way (hydrodynamics
only) and two-way coupled, and the same case without fibers as the
reference run. For each: fiber-steps per second of the cloud (its own
timing, 'fiberCloud: ... took', summed over the steps), the cloud's share of
the whole step, and the whole step's cost relative to the fluid-only run.
With --contacts: the cost of roughContact (neighbour search, halo and
laws) against N at a fixed volume fraction of 1% (the box grows with N),
from the cloud's time with contacts minus without, per fiber and cloud
sub-step, and the fitted exponent of cost against N (1 for a cell list).
With --scale: the full physics (hydrodynamics, roughContact, magnetic
charges with wall images, a 50 um cut-off and the pairs 40 um or more
apart held over the sub-steps; one-way, 1 %, the box grown with N, the
fluid in Couette flow from the start, so that every box measures the
developed shear rather than its own start-up from rest), the
cloud's time per fiber-step against N, the sub-stepping fibers' mean
solves in the last step, the fitted exponent, and the memory per fiber:
the solver's peak resident memory over that of the same case without
fibers, over N; with --each-image, each wall image cut off by its own
centre (cutoffEachImage).

A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/fiberCloudBenchmark.py [--cells 16] [--steps 20]
           [--numbers 1000 10000 100000] [--contacts | --scale
           [--each-image]]
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_parallel, run_solver, set_linear_couette)
from fiberfoam.foamFields import run as foam_run  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"], "tests/cases/fiberBox")
PROPERTIES = "constant/fiberCloudProperties"


CONTACT = ("{ type roughContact; roughness 1e-7; friction 0.3; "
           "lubrication reynolds; outerGap 1e-6; }")


def step_times(log):
    """Wall-clock seconds of each step after the first."""
    clock = [float(t) for t in re.findall(
        r"^ExecutionTime = ([0-9.eE+-]+)", log, re.M)]
    return np.diff(clock)


def run(name, cells, steps, number, coupling, contact="{ type none; }",
        side=1e-3, extra=(), peak_memory=False, layout=None,
        developed=False):
    """Run the scene; the cloud's time over the steps after the first, the
    whole time over them, and the last step's sub-steps. With peak_memory
    the solver's peak resident memory [kB] goes to log.peakMemory; with a
    layout (nx, ny, nz) it runs on that many processors; developed starts
    the fluid in Couette flow rather than at rest."""
    entries = [
        ("caseParameters", "Lx", side), ("caseParameters", "Ly", side),
        ("caseParameters", "Lz", side),
        ("caseParameters", "Uwall", 10 * side),
        (PROPERTIES, "contact", contact),
        ("caseParameters", "nx", cells), ("caseParameters", "ny", cells),
        ("caseParameters", "nz", cells),
        ("controlDict", "endTime", steps * 0.005),
        ("controlDict", "writeInterval", 1000),
        (PROPERTIES, "fibers/length", 2e-5),
        (PROPERTIES, "fibers/diameter", 2e-6),
        (PROPERTIES, "coupling/type", coupling),
        (PROPERTIES, "bodyForce/type", "none"),
        (PROPERTIES, "history/fibers", "(0)" if number else "all"),
        (PROPERTIES, "initialFibers",
         f"{{ type {'random' if number else 'none'}; number {number}; "
         "seed 1; }")] + list(extra)
    if layout:
        entries += [("decomposeParDict", "numberOfSubdomains",
                     int(np.prod(layout))),
                    ("decomposeParDict", "coeffs/n",
                     "({} {} {})".format(*layout))]
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name), entries)
    if developed:
        set_linear_couette(case)
    if layout:
        run_parallel(case, int(np.prod(layout)))
    elif peak_memory:
        foam_run(case, "/usr/bin/time", "-f", "%M", "-o", "log.peakMemory",
                 "fiberFoam", log="log.fiberFoam")
    else:
        run_solver(case)
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    cloud = sum(float(t) for t in re.findall(r"took ([0-9.eE+-]+) s", log))
    sub = re.findall(r"(\d+) sub-steps", log)
    sub_steps = int(sub[-1]) if sub else 1
    # Time stepping only: from the first step's end to the last's
    total = step_times(log).sum()
    return cloud * (steps - 1) / steps, total, sub_steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cells", type=int, default=16)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--numbers", type=int, nargs="+",
                        default=(1000, 10000, 100000))

    parser.add_argument("--contacts", action="store_true")
    parser.add_argument("--scale", action="store_true")
    parser.add_argument("--each-image", action="store_true",
                        help="with --scale: cutoffEachImage true")
    args = parser.parse_args()
    if args.contacts:
        return contact_scaling(args)
    if args.scale:
        return full_scaling(args)

    _, fluid, _ = run("fluidOnly", args.cells, args.steps, 0, "oneWay")
    per_step_fluid = fluid / (args.steps - 1)
    print(f"mesh {args.cells}^3, {args.steps} steps; fluid-only step "
          f"{1e3 * per_step_fluid:.2f} ms (reference)")
    print(f"{'fibers':>8} {'coupling':>9} {'fiber-steps/s':>14} "
          f"{'cloud share':>12} {'step / fluid-only':>18}")
    for number in args.numbers:
        for coupling in ("oneWay", "twoWay"):
            cloud, total, _ = run(f"N{number}_{coupling}", args.cells,
                                  args.steps, number, coupling)
            rate = number * (args.steps - 1) / max(cloud, 1e-12)
            print(f"{number:8d} {coupling:>9} {rate:14.3e} "
                  f"{cloud / total:12.1%} {total / fluid:18.2f}")
    return 0


def contact_scaling(args):
    """Contact cost against N at 1% volume fraction."""
    print(f"roughContact at volume fraction 1%, {args.cells}^3 cells, "
          f"{args.steps} steps")
    print(f"{'fibers':>8} {'box [um]':>9} {'sub-steps':>9} "
          f"{'contact us/fiber/sub-step':>26}")
    costs = []
    for number in args.numbers:
        side = (number * np.pi * 2e-6**2 * 2e-5 / 4 / 0.01) ** (1 / 3)
        without, _, _ = run(f"C{number}_none", args.cells, args.steps,
                            number, "oneWay", side=side)
        with_, _, sub = run(f"C{number}_rough", args.cells, args.steps,
                            number, "oneWay", CONTACT, side=side)
        cost = max(with_ - without, 1e-12) / (args.steps - 1)
        costs.append(cost)
        print(f"{number:8d} {1e6 * side:9.0f} {sub:9d} "
              f"{1e6 * cost / (number * sub):26.3f}")
    slope = np.polyfit(np.log(args.numbers), np.log(costs), 1)[0]
    print(f"fitted exponent of contact cost per step against N: {slope:.2f}"
          " (sub-steps included)")
    return 0


MAGNETIC = ("{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation { type saturating; susceptibility 1000; "
            "saturation 1.7e6; } fieldTorque true; periodicShells 0; "
            "wallImages true; reflections 1; cutoff 5e-5; nearRadius 4e-5; }")


def peak_memory(case):
    """The solver's peak resident memory [bytes], from its log."""
    with open(os.path.join(case, "log.peakMemory")) as f:
        return 1024 * int(f.read().split()[-1])


def mean_solves(name):
    """The sub-stepping fibers' mean solves in the run's last step (the
    sub-steps where every fiber solves at each)."""
    with open(os.path.join(HERE, "runs", name, "log.fiberFoam")) as f:
        log = f.read()
    lines = re.findall(r"^.* sub-steps, down to .*$", log, re.M)
    if not lines:
        return 1
    solves = re.search(r"\(solving ([0-9.eE+-]+) times", lines[-1])
    return (float(solves.group(1)) if solves
            else float(re.search(r"(\d+) sub-steps", lines[-1]).group(1)))


def full_scaling(args):
    """Full physics against N at 1 %: time and memory per fiber."""
    magnetic = (MAGNETIC[:-1] + "cutoffEachImage true; }"
                if args.each_image else MAGNETIC)
    print(f"full physics, one-way, volume fraction 1%, {args.cells}^3 "
          f"cells, {args.steps} steps"
          + (", each wall image by its own centre" if args.each_image
             else ""))
    print(f"{'fibers':>8} {'box [um]':>9} {'sub-steps':>9} {'solves':>7} "
          f"{'cloud us/fiber-step':>20} {'us/fiber-sub-step':>18} "
          f"{'memory/fiber [B]':>17}")
    costs, per_sub_step = [], []
    for number in args.numbers:
        side = (number * np.pi * 2e-6**2 * 2e-5 / 4 / 0.01) ** (1 / 3)
        memory = []
        for n in (0, number):
            cloud, _, sub = run(
                f"S{number}_{n}", args.cells, args.steps, n, "oneWay",
                CONTACT, side, [(PROPERTIES, "magnetic", magnetic)],
                peak_memory=True, developed=True)
            memory.append(peak_memory(os.path.join(HERE, "runs",
                                                   f"S{number}_{n}")))
        cost = cloud / (args.steps - 1) / number
        costs.append(cost)
        per_sub_step.append(cost / sub)
        print(f"{number:8d} {1e6 * side:9.0f} {sub:9d} "
              f"{mean_solves(f'S{number}_{number}'):7.1f} {1e6 * cost:20.2f} "
              f"{1e6 * cost / sub:18.2f} "
              f"{(memory[1] - memory[0]) / number:17.0f}", flush=True)
    for name, values in (("step", costs), ("sub-step", per_sub_step)):
        slope = np.polyfit(np.log(args.numbers),
                           np.log(np.array(values) * args.numbers), 1)[0]
        print(f"fitted exponent of the cloud's cost per {name} against N: "
              f"{slope:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
