#!/usr/bin/python3
"""Benchmark: cost per time step of fiberFoam and vorticityPotentialFoam.

Both solvers on the same cases: the unit shear box of
validation/fluidCrossCheck (Re = 10) on n^3 meshes, from Couette flow with
a smooth Gaussian body force, a fixed controlDict step (default 1e-3) for a
number of steps. fiberFoam solves PISO (two pressure correctors, GAMG to
1e-10, no relative tolerance); vorticityPotentialFoam runs both its time
schemes: RK4 sub-stepped within diffusion number 0.5 and Courant 0.5, and
SBDF2 (implicit diffusion) within Courant 0.5.

Printed per mesh: seconds per controlDict step of each (from the solvers'
ExecutionTime, first step excluded), RK4's sub-steps, and the ratios to
fiberFoam. Then the cost per unit of simulated time when each runs at its
own largest stable step: fiberFoam run again at Courant 0.375 (PISO on this
box was measured unstable at 0.75; its solver iterations grow with the
step), RK4 at its explicit limit (a sub-step costs the same at any size),
whose diffusive part falls like h^2, and SBDF2 run again at fiberFoam's
step (sub-stepped where its Courant limit 0.5 asks).

A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/fluidSolverBenchmark.py [--meshes 16 32 48] [--steps 20]
           [--deltaT 1e-3]
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, set_internal_field)

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "validation/fluidCrossCheck/case")
SOLVERS = ("fiberFoam", "vorticityPotentialFoam")
NU = 0.1
FIBERFOAM_COURANT = 0.375


def gaussian_force(centres):
    """A force along x of width 0.15 at the box centre."""
    f = np.zeros_like(centres)
    r2 = ((centres - 0.5)**2).sum(1)
    f[:, 0] = 6 * np.exp(-r2 / (2 * 0.15**2))
    return f


def run(solver, n, steps, delta_t, scheme="RK4"):
    """Seconds per step (first excluded) and sub-steps per step."""
    name = f"{solver}-{scheme}-{n}-{delta_t:g}"
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name),
                     [("caseParameters", "nx", n),
                      ("caseParameters", "ny", n),
                      ("caseParameters", "nz", n),
                      ("controlDict", "deltaT", delta_t),
                      ("controlDict", "endTime", steps * delta_t),
                      ("controlDict", "writeInterval", 1000),
                      ("vorticityPotentialDict", "timeScheme", scheme)])
    set_linear_couette(case)
    set_internal_field(os.path.join(case, "0", "bodyForce"),
                       gaussian_force(cell_centres(case)))
    run_solver(case, solver)
    with open(os.path.join(case, f"log.{solver}")) as f:
        log = f.read()
    clock = [float(t) for t in re.findall(r"ExecutionTime = ([0-9.eE+-]+)",
                                          log)]
    sub = re.findall(r"(\d+) sub-steps", log)
    return (clock[-1] - clock[0]) / (len(clock) - 1), \
        int(sub[-1]) if sub else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--meshes", type=int, nargs="+", default=(16, 32, 48))
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--deltaT", type=float, default=1e-3)
    args = parser.parse_args()

    print(f"{args.steps} steps of {args.deltaT}; seconds per step")
    print(f"{'mesh':>6} {'fiberFoam':>10} {'RK4':>10} {'(sub-steps)':>11} "
          f"{'SBDF2':>10} {'RK4/fv':>7} {'SBDF2/fv':>9}")
    rows = []
    for n in args.meshes:
        fv, _ = run("fiberFoam", n, args.steps, args.deltaT)
        rk4, sub = run("vorticityPotentialFoam", n, args.steps, args.deltaT)
        sbdf2, _ = run("vorticityPotentialFoam", n, args.steps, args.deltaT,
                       "SBDF2")
        rows.append((n, rk4 / sub))
        print(f"{n:6d} {fv:10.4f} {rk4:10.4f} {sub:11d} {sbdf2:10.4f} "
              f"{rk4 / fv:7.3f} {sbdf2 / fv:9.3f}")

    print(f"\nat each one's largest stable step (fiberFoam and SBDF2 at "
          f"Courant {FIBERFOAM_COURANT}, U = 1; RK4 at diffusion number "
          f"0.5, Courant 0.5): seconds per unit simulated time")
    print(f"{'mesh':>6} {'dt':>9} {'dt RK4':>9} {'fiberFoam':>10} "
          f"{'RK4':>10} {'SBDF2':>10} {'RK4/fv':>7} {'SBDF2/fv':>9}")
    for n, rk4_sub in rows:
        h = 1.0 / n
        dt = FIBERFOAM_COURANT * h
        dt_rk4 = min(0.5 * h**2 / (3 * NU), 0.5 * h)
        fv, _ = run("fiberFoam", n, args.steps, dt)
        sbdf2, _ = run("vorticityPotentialFoam", n, args.steps, dt, "SBDF2")
        per_time = (fv / dt, rk4_sub / dt_rk4, sbdf2 / dt)
        print(f"{n:6d} {dt:9.3g} {dt_rk4:9.3g} {per_time[0]:10.2f} "
              f"{per_time[1]:10.2f} {per_time[2]:10.2f} "
              f"{per_time[1] / per_time[0]:7.3f} "
              f"{per_time[2] / per_time[0]:9.3f}")


if __name__ == "__main__":
    sys.exit(main())
