#!/usr/bin/python3
"""Benchmark: cost per time step of fiberFoam and vorticityPotentialFoam.

Both solvers on the same cases: the unit shear box of
validation/fluidCrossCheck (Re = 10) on n^3 meshes, from Couette flow with
a smooth Gaussian body force, a fixed controlDict step (default 1e-3) for a
number of steps. fiberFoam solves PISO (two pressure correctors, GAMG to
1e-10, no relative tolerance); vorticityPotentialFoam sub-steps its explicit
Runge-Kutta scheme within diffusion number 0.5 and Courant 0.5.

Printed per mesh: seconds per controlDict step of each (from the solvers'
ExecutionTime, first step excluded), vorticityPotentialFoam's sub-steps and
cost per sub-step, and the ratio vorticityPotentialFoam/fiberFoam per step.
Then the cost per unit of simulated time when each runs at its own largest
stable step: fiberFoam run again at Courant 0.375 (PISO on this box was
measured unstable at 0.75; its solver iterations grow with the step),
vorticityPotentialFoam at its explicit limit (a sub-step costs the same
at any size), whose diffusive part falls like h^2.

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


def run(solver, n, steps, delta_t):
    """Seconds per step (first excluded) and sub-steps per step."""
    name = f"{solver}-{n}-{delta_t:g}"
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name),
                     [("caseParameters", "nx", n),
                      ("caseParameters", "ny", n),
                      ("caseParameters", "nz", n),
                      ("controlDict", "deltaT", delta_t),
                      ("controlDict", "endTime", steps * delta_t),
                      ("controlDict", "writeInterval", 1000)])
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
    print(f"{'mesh':>6} {'fiberFoam':>11} {'vortPot':>11} {'sub-steps':>10} "
          f"{'per sub':>10} {'ratio':>7}")
    rows = []
    for n in args.meshes:
        fv, _ = run("fiberFoam", n, args.steps, args.deltaT)
        vp, sub = run("vorticityPotentialFoam", n, args.steps, args.deltaT)
        rows.append((n, fv, vp / sub))
        print(f"{n:6d} {fv:11.4f} {vp:11.4f} {sub:10d} {vp / sub:10.4f} "
              f"{vp / fv:7.3f}")

    print(f"\nat each solver's largest stable step (fiberFoam Courant "
          f"{FIBERFOAM_COURANT} at U = 1; vorticityPotentialFoam diffusion "
          f"number 0.5, Courant 0.5): seconds per unit simulated time")
    print(f"{'mesh':>6} {'dt fv':>10} {'dt vp':>10} {'fiberFoam':>11} "
          f"{'vortPot':>11} {'ratio':>7}")
    for n, _, vp_sub in rows:
        h = 1.0 / n
        dt_fv = FIBERFOAM_COURANT * h
        dt_vp = min(0.5 * h**2 / (3 * NU), 0.5 * h)
        fv, _ = run("fiberFoam", n, args.steps, dt_fv)
        print(f"{n:6d} {dt_fv:10.3g} {dt_vp:10.3g} {fv / dt_fv:11.2f} "
              f"{vp_sub / dt_vp:11.2f} {vp_sub / dt_vp / (fv / dt_fv):7.3f}")


if __name__ == "__main__":
    sys.exit(main())
