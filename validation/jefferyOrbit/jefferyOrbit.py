#!/usr/bin/python3
"""Validation: Jeffery orbits of single fibers in settled Couette flow.

One fiber at mid-height, along the flow, in the shear box (gammaDot =
10 1/s, Stokes number <= 1e-3 for every l/D, centre 0.5 mm from each wall);
its period, measured from the angle history (times of successive half
turns), against T_J = 2 pi/gammaDot (re + 1/re), re from Cox's
equivalence.

  1. l/D in {5, 10, 20, 50}, one-way and two-way coupled, two-way also
     with the fiber's stresslet given to the fluid (twoWay+S):
     |T/T_J - 1| (tolerance 1%; twoWay+S up to l/dx = 0.8, beyond it
     the fiber samples its own stresslet's disturbance, reported and
     checked to grow with l/dx).
  2. Time-step convergence (l/D = 10, one-way, 4^3 mesh): the error for
     three steps, and its orders, each >= 1.8 (the midpoint scheme is
     second order; measured 2.00, 2.00).
  3. The same fibers carried by vorticityPotentialFoam, the vorticity-
     vector-potential solver (SBDF2: implicit diffusion, one step per
     deltaT), one-way and two-way coupled on the same mesh:
     |T/T_J - 1| (tolerance 1%).

Writes jefferyOrbit.png and ends with the verdict line.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402
from fiberfoam.convergence import observed_orders  # noqa: E402
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, flow_gradient_angle, jeffery_angle, jeffery_period,
    measured_period, read_history)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
GAMMA_DOT = 10.0
DIAMETER = 1e-5
# twoWay+S is checked to 1% up to this l/dx (8^3 cells), reported beyond
STRESSLET_REACH = 0.8


def run_fiber(name, aspect, coupling, delta_t, cells=8, solver="fiberFoam",
              stresslet=False):
    """Run one fiber of l/D = aspect (two-way: its stresslet given to the
    fluid too if asked); return (t, angle, T, T_J)."""
    re = cox_aspect_ratio(aspect)
    period = jeffery_period(GAMMA_DOT, re)
    case = make_case(
        os.path.join(HERE, "case"), os.path.join(HERE, "runs", name),
        [("constant/fiberCloudProperties", "fibers/length", aspect * DIAMETER),
         ("constant/fiberCloudProperties", "fibers/diameter", DIAMETER),
         ("constant/fiberCloudProperties", "coupling/type", coupling),
         ("constant/fiberCloudProperties", "coupling/stresslet",
          str(stresslet).lower()),
         ("controlDict", "deltaT", delta_t),
         ("controlDict", "endTime", round(1.15 * period, 3)),
         ("caseParameters", "nx", cells),
         ("caseParameters", "ny", cells),
         ("caseParameters", "nz", cells)])
    run_solver(case, solver)
    history = read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    angle = flow_gradient_angle(history)
    return history["t"], angle, measured_period(history["t"], angle), period


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--aspects", type=float, nargs="+",
                        default=(5, 10, 20, 50))
    parser.add_argument("--deltaT", type=float, default=0.005)
    parser.add_argument("--steps", type=float, nargs=3,
                        default=(0.008, 0.004, 0.002))
    args = parser.parse_args()
    result = Verdict("jefferyOrbit")

    print(f"{'l/D':>6} {'re':>8} {'coupling':>12} {'T [s]':>12} "
          f"{'T_J [s]':>12} {'error':>10}")
    worst = 0
    curves = {}
    self_disturbance = []
    for aspect in args.aspects:
        # twoWay+S: the stresslet given to the fluid too
        for coupling, stresslet in (("oneWay", False), ("twoWay", False),
                                    ("twoWay", True)):
            label = coupling + ("+S" if stresslet else "")
            t, angle, T, TJ = run_fiber(f"lD{aspect:g}_{label}", aspect,
                                        coupling, args.deltaT,
                                        stresslet=stresslet)
            error = abs(T / TJ - 1)
            reach = aspect * DIAMETER / (1e-3 / 8)
            if stresslet:
                self_disturbance.append((reach, error))
            if not stresslet or reach <= STRESSLET_REACH:
                worst = max(worst, error)
            curves.setdefault(aspect, (t, angle))
            print(f"{aspect:6g} {cox_aspect_ratio(aspect):8.3f} "
                  f"{label:>12} {T:12.6f} {TJ:12.6f} {error:10.2e}"
                  + (f"   l/dx {reach:.2g}" if stresslet else ""))
    result.check("max period error", worst, 0.01, worst <= 0.01)
    # Its own stresslet's disturbance, sampled by the fiber, grows with
    # the fiber's length over the cell
    self_disturbance.sort()
    growing = all(b[1] > a[1] for a, b in zip(self_disturbance,
                                              self_disturbance[1:]))
    print("twoWay+S: the fiber samples its own stresslet's disturbance; "
          "period error against l/dx: " + ", ".join(
              f"{e:.2g} at {r:.2g}" for r, e in self_disturbance))
    result.check("twoWay+S error grows with l/dx", int(not growing), 0,
                 growing)

    print("\ntime-step convergence (l/D = 10, one-way, 4^3 cells)")
    print(f"{'deltaT':>8} {'error':>12} {'order':>7}")
    errors = []
    for dt in args.steps:
        _, _, T, TJ = run_fiber(f"dt{dt:g}", 10, "oneWay", dt, cells=4)
        errors.append(abs(T / TJ - 1))
    orders = observed_orders(errors, [1 / dt for dt in args.steps])
    for dt, e, p in zip(args.steps, errors, [None] + orders):
        print(f"{dt:8g} {e:12.3e} {'' if p is None else f'{p:7.2f}'}")
    print(f"observed order of the period error: {orders[-1]:.2f}")
    # np.min: a nan order fails the check, min() would skip it
    order = float(np.min(orders))
    result.check("time-step order of the period error", order, ">= 1.8",
                 order >= 1.8)

    print("\nvorticityPotentialFoam (SBDF2), 8^3 cells")
    worst_vp = 0
    vp_curves = {}
    for aspect in args.aspects:
        for coupling in ("oneWay", "twoWay"):
            t, angle, T, TJ = run_fiber(
                f"vp_lD{aspect:g}_{coupling}", aspect, coupling, args.deltaT,
                solver="vorticityPotentialFoam")
            error = abs(T / TJ - 1)
            worst_vp = max(worst_vp, error)
            vp_curves.setdefault(aspect, (t, angle))
            print(f"{aspect:6g} {coupling:>9} {T:12.6f} {TJ:12.6f} "
                  f"{error:10.2e}")
    result.check("vorticityPotentialFoam max period error", worst_vp, 0.01,
                 worst_vp <= 0.01)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for aspect, (t, angle) in curves.items():
        re = cox_aspect_ratio(aspect)
        TJ = jeffery_period(GAMMA_DOT, re)
        line, = ax.plot(t / TJ, np.degrees(jeffery_angle(t, GAMMA_DOT, re)),
                        lw=3, alpha=0.35)
        ax.plot(t / TJ, np.degrees(angle), "--", lw=1,
                color=line.get_color(), label=f"l/D = {aspect:g}")
        t, angle = vp_curves[aspect]
        ax.plot(t / TJ, np.degrees(angle), ":", lw=1.5,
                color=line.get_color())
    ax.set_xlabel("t / T_J")
    ax.set_ylabel("angle from the flow direction [deg]")
    ax.set_title("Jeffery orbits: fiberFoam (dashed), vorticityPotentialFoam"
                 " (dotted), theory")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "jefferyOrbit.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'jefferyOrbit.png')}")
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
