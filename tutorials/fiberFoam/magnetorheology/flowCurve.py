#!/usr/bin/python3
"""The magnetorheology scene's flow curve: viscosity against Mason number
for a field along the gradient (z, ferromagnetic walls), the flow (x) and
the vorticity axis (y) (walls without images: a field along them is not
the images' field), and without a field.

Each run is the tutorial's case (80 fibers, phi = 0.5 %, H0 = 1000 A/m)
at the shear rate gammaDot (Uwall = gammaDot Lz) over the same strain
(deltaT 5 ms, or 5 ms/gammaDot above 1 1/s), measured over its second part,
two runs at a time on the two cores (--parallel: each on two processes,
one after the other), in flowCurve/<name>. The Mason number is
Mn = eta gammaDot/(mu0 M^2), M from the log (4.7e4 A/m at this H0); the
windows shorter than 30 correlation times are named. Prints per run
eta_eff/eta (bulk and walls, error bars), N1, N2 over eta gammaDot, <pp>'s
diagonal and the chains (number, mean length in fibers); per field
direction the exponent Delta of the fibers' excess stress
(eta_eff - eta_none) gammaDot ~ gammaDot^(1 - Delta), fitted where the
field dominates (excess above 10 times the field-free one); writes
flowCurve.png. A script whose output the README quotes, not a test (about
15 minutes on two cores with the default rates, most of it the lowest
rate; the cost of each run is printed).

Usage: ./flowCurve.py [--gradient 0.3 1 ...] [--flow ...] [--vorticity ...]
                      [--none ...] [--strain 6] [--from 2] [--jobs 2]
                      [--parallel]
"""

import argparse
import os
import shutil
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.chains import chain_statistics, read_frames  # noqa: E402
from fiberfoam.foamFields import set_entry  # noqa: E402
from fiberfoam.rheology import (  # noqa: E402
    log_magnetisation, mason_number, read_stress, steady_viscosity)

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
L, LENGTH, D, DELTA_T = 5e-4, 1e-4, 1e-5, 0.005
FIELDS = {"gradient": "(0 0 1)", "flow": "(1 0 0)", "vorticity": "(0 1 0)",
          "none": None}
RATES = {"gradient": (0.3, 1, 3, 10, 30, 100), "flow": (1, 10),
         "vorticity": (1, 10), "none": (1,)}


def step(rate):
    """The fluid step at a shear rate: 5 ms, or 5 ms/gammaDot above 1."""
    return DELTA_T / max(rate, 1)


def prepare(name, field, rate, strain):
    case = os.path.join(HERE, "flowCurve", name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(HERE, d), os.path.join(case, d))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    set_entry(case, "caseParameters", "Uwall", rate * L)
    end = strain / rate
    set_entry(case, "controlDict", "deltaT", step(rate))
    set_entry(case, "controlDict", "endTime", end)
    set_entry(case, "controlDict", "writeInterval", end)
    if FIELDS[field] is None:
        set_entry(case, PROPERTIES, "magnetic/type", "none")
    else:
        set_entry(case, PROPERTIES, "magnetic/direction", FIELDS[field])
        set_entry(case, PROPERTIES, "magnetic/wallImages",
                  "true" if field == "gradient" else "false")
    return case


def start(case, parallel):
    """Start the run (with parallel: decomposed, on two processes)."""
    log = open(os.path.join(case, "log.fiberFoam"), "w")
    subprocess.run(["blockMesh"], cwd=case, capture_output=True, check=True)
    command = ["fiberFoam"]
    if parallel:
        subprocess.run(["decomposePar"], cwd=case, capture_output=True,
                       check=True)
        command = ["mpirun", "-np", "2", "fiberFoam", "-parallel"]
    return subprocess.Popen(command, cwd=case, stdout=log,
                            stderr=subprocess.STDOUT), time.time()


def measure(case, begin):
    """The steady viscosities, <pp>'s diagonal, the chains (number, mean
    length) from begin on, and the fluid viscosity eta."""
    r = steady_viscosity(case, start=begin)
    c, eta = read_stress(case)
    steady = c["t"] >= begin
    pp = [c[f"pp_{k}"][steady].mean() for k in ("xx", "yy", "zz")]
    t, centres, axes = read_frames(os.path.join(
        case, "postProcessing", "fiberCloud", "0", "fiberHistory.dat"))
    stats = [chain_statistics(ci, ai, LENGTH, D, np.array([L, L]))
             for ti, ci, ai in zip(t, centres, axes) if ti >= begin]
    return r, pp, np.mean([s["chains"] for s in stats]), \
        np.mean([s["mean"] for s in stats]), eta


def fit_delta(rows, none):
    """Delta of the excess stress (eta_eff - eta_none) gammaDot ~
    gammaDot^(1 - Delta) over the rows where the field dominates, and the
    rates it used (None with fewer than two)."""
    dominated = [(rate, eta[0] - none) for rate, _, eta, _ in rows
                 if eta[0] - 1 > 10 * (none - 1)]
    if len(dominated) < 2:
        return None, []
    rate = np.array([d[0] for d in dominated])
    slope = np.polyfit(np.log(rate), np.log(rate * [d[1] for d in dominated]),
                       1)[0]
    return 1 - slope, list(rate)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    for field in FIELDS:
        parser.add_argument(f"--{field}", type=float, nargs="*",
                            default=RATES[field], metavar="RATE",
                            help=f"shear rates [1/s] (default {RATES[field]})")
    parser.add_argument("--strain", type=float, default=6.0,
                        help="strain each run covers (default 6)")
    parser.add_argument("--from", dest="begin", type=float, default=2.0,
                        help="strain where the measure starts (default 2)")
    parser.add_argument("--jobs", type=int, default=2,
                        help="runs at a time (default 2)")
    parser.add_argument("--parallel", action="store_true",
                        help="each run on two processes (mpirun), one at a "
                        "time")
    args = parser.parse_args()
    if args.parallel:
        args.jobs = 1
    if not 0 < args.begin < args.strain or args.jobs < 1 or any(
            not 0 < rate < np.inf
            for field in FIELDS for rate in getattr(args, field)):
        parser.error("need finite shear rates > 0, 0 < --from < --strain, "
                     "--jobs > 0")
    for field in FIELDS:
        rates = getattr(args, field)
        if len(set(rates)) < len(rates):
            parser.error(f"--{field}: a shear rate given twice")
        for rate in rates:
            if (args.strain - args.begin) / rate / step(rate) < 20:
                parser.error(f"--{field} {rate:g}: the window from strain "
                             f"{args.begin:g} to {args.strain:g} holds "
                             "fewer than 20 steps")
    if not args.none:
        parser.error("--none needs a rate: the field-free viscosity is the "
                     "reference of Delta's fit")

    runs = [(f"{field}_{rate:.10g}", field, rate) for field in FIELDS
            for rate in getattr(args, field)]
    cases = {name: prepare(name, field, rate, args.strain)
             for name, field, rate in runs}
    # The slowest (lowest rate) first, so the two cores finish together
    pending = sorted(cases, key=lambda name: dict(
        (n, r) for n, _, r in runs)[name])
    running, cost = [], {}
    while pending or running:
        while pending and len(running) < args.jobs:
            name = pending.pop(0)
            running.append((name, *start(cases[name], args.parallel)))
        time.sleep(1)
        for name, process, begun in list(running):
            if process.poll() is None:
                continue
            if process.returncode != 0:
                sys.exit(f"flowCurve: {name} failed, see "
                         f"{cases[name]}/log.fiberFoam")
            running.remove((name, process, begun))
            cost[name] = time.time() - begun
            print(f"flowCurve: {name} done in {cost[name]:.0f} s",
                  flush=True)

    print(f"{'field':>10} {'gammaDot':>8} {'Mn':>9} {'bulk':>16} "
          f"{'still wall':>16} {'moving wall':>16} {'N1':>7} {'N2':>7} "
          f"{'ppxx':>5} {'ppyy':>5} {'ppzz':>5} {'chains':>6} {'length':>6} "
          f"{'cost s':>6}")
    curves, short = {}, []
    for name, field, rate in runs:
        r, pp, chains, length, eta = measure(cases[name], args.begin / rate)
        mn = mason_number(eta, rate, log_magnetisation(cases[name])[0])
        spans = (r["t"][1] - r["t"][0]) / r["tau"]
        if spans < 30:
            short.append(f"{name} ({spans:.0f})")
        curves.setdefault(field, []).append((rate, mn, r["bulk"], chains))
        cell = lambda key: f"{r[key][0]:8.4f} +-{r[key][1]:6.4f}"  # noqa
        print(f"{field:>10} {rate:8g} {mn:9.2e} {cell('bulk')} "
              f"{cell('wallBottom')} {cell('wallTop')} {r['N1'][0]:7.3f} "
              f"{r['N2'][0]:7.3f} {pp[0]:5.2f} {pp[1]:5.2f} {pp[2]:5.2f} "
              f"{chains:6.1f} {length:6.2f} {cost[name]:6.0f}")
    if short:
        print("windows of fewer than 30 correlation times (rough error "
              "bars): " + ", ".join(short))
    none = np.mean([row[2][0] for row in curves["none"]])
    for field, rows in curves.items():
        if FIELDS[field] is None:
            continue
        delta, used = fit_delta(rows, none)
        print(f"{field}: " + (
            f"(eta_eff - eta_none) gammaDot ~ gammaDot^{1 - delta:.3f}, "
            f"Delta = {delta:.3f} over gammaDot = {used}" if used else
            "the field dominates at fewer than two rates: no Delta"))
    print(f"cost: {sum(cost.values()):.0f} s of runs")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    ax.axhline(none, color="k", lw=1, ls="--", label="no field")
    for field, rows in curves.items():
        if FIELDS[field] is None:
            continue
        mn = [row[1] for row in rows]
        ax.errorbar(mn, [row[2][0] for row in rows],
                    [2 * row[2][1] for row in rows], marker="o", capsize=3,
                    label=f"field along the {field}")
        bx.plot(mn, [row[3] for row in rows], marker="o")
    ax.set_xscale("log")
    ax.set_ylabel("eta_eff/eta (bulk, 2 sigma)")
    ax.set_title("magnetorheology: phi = 0.5 %, l/D = 10, 80 fibers")
    ax.legend()
    bx.set_xlabel("Mn = eta gammaDot/(mu0 M^2)")
    bx.set_ylabel("chains (of 2 or more fibers)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "flowCurve.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'flowCurve.png')}")


if __name__ == "__main__":
    sys.exit(main())
