#!/usr/bin/python3
"""The magnetorheology scene's flow curve: viscosity against Mason number
for a field along the gradient (z, ferromagnetic walls), the flow (x) and
the vorticity axis (y) (walls without images: a field along them is not
the images' field), and without a field.

Each run is the tutorial's case (80 fibers, phi = 0.5 %, H0 = 1000 A/m)
at the shear rate gammaDot (Uwall = gammaDot Lz), 6 s, two runs at a time
on the two cores, in flowCurve/<name>. The Mason number is
Mn = eta gammaDot/(mu0 M^2) (M = 4.7e4 A/m at this H0). Prints per run
eta_eff/eta (bulk and walls, error bars), N1, N2 over eta gammaDot, <pp>'s
diagonal and the chains (number, mean length in fibers); per field
direction the exponent Delta of the shear stress Sigma = eta_eff gammaDot
~ gammaDot^(1 - Delta), fitted over the shear rates; writes flowCurve.png.
A script whose output the README quotes, not a test (about 8 minutes).

Usage: ./flowCurve.py [--rates 0.3 1 3] [--endTime 6]
"""

import argparse
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.chains import chain_statistics, read_frames  # noqa: E402
from fiberfoam.foamFields import set_entry  # noqa: E402
from fiberfoam.rheology import read_stress, steady_viscosity  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
MU0, M, L, LENGTH, D = 4e-7 * np.pi, 46979.5, 5e-4, 1e-4, 1e-5
FIELDS = {"gradient": "(0 0 1)", "flow": "(1 0 0)", "vorticity": "(0 1 0)",
          "none": None}


def prepare(name, field, rate, end):
    case = os.path.join(HERE, "flowCurve", name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(HERE, d), os.path.join(case, d))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    set_entry(case, "caseParameters", "Uwall", rate * L)
    set_entry(case, "controlDict", "endTime", end)
    set_entry(case, "controlDict", "writeInterval", end)
    if FIELDS[field] is None:
        set_entry(case, PROPERTIES, "magnetic/type", "none")
    else:
        set_entry(case, PROPERTIES, "magnetic/direction", FIELDS[field])
        set_entry(case, PROPERTIES, "magnetic/wallImages",
                  "true" if field == "gradient" else "false")
    return case


def start(case):
    log = open(os.path.join(case, "log.fiberFoam"), "w")
    subprocess.run(["blockMesh"], cwd=case, capture_output=True, check=True)
    return subprocess.Popen(["fiberFoam"], cwd=case, stdout=log,
                            stderr=subprocess.STDOUT)


def measure(case, end):
    r = steady_viscosity(case, start=0.5 * end)
    c, _ = read_stress(case)
    steady = c["t"] >= 0.5 * end
    pp = [c[f"pp_{k}"][steady].mean() for k in ("xx", "yy", "zz")]
    t, centres, axes = read_frames(os.path.join(
        case, "postProcessing", "fiberCloud", "0", "fiberHistory.dat"))
    stats = [chain_statistics(ci, ai, LENGTH, D, np.array([L, L]))
             for ti, ci, ai in zip(t, centres, axes) if ti >= 0.5 * end]
    return r, pp, np.mean([s["chains"] for s in stats]), \
        np.mean([s["mean"] for s in stats])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rates", type=float, nargs="+",
                        default=(0.3, 1.0, 3.0))
    parser.add_argument("--endTime", type=float, default=6.0)
    args = parser.parse_args()

    runs = [(f"{field}_{rate:g}", field, rate) for field in FIELDS
            for rate in (args.rates if FIELDS[field] else args.rates[1:2])]
    cases = {name: prepare(name, field, rate, args.endTime)
             for name, field, rate in runs}
    pending = list(cases)
    running = []
    while pending or running:
        while pending and len(running) < 2:
            name = pending.pop(0)
            running.append((name, start(cases[name])))
        name, process = running.pop(0)
        if process.wait() != 0:
            sys.exit(f"flowCurve: {name} failed, see "
                     f"{cases[name]}/log.fiberFoam")

    print(f"{'field':>10} {'gammaDot':>8} {'Mn':>9} {'bulk':>16} "
          f"{'still wall':>16} {'moving wall':>16} {'N1':>7} {'N2':>7} "
          f"{'ppxx':>5} {'ppyy':>5} {'ppzz':>5} {'chains':>6} {'length':>6}")
    curves = {}
    for name, field, rate in runs:
        r, pp, chains, length = measure(cases[name], args.endTime)
        mn = 0.096 * rate / (MU0 * M**2) if FIELDS[field] else np.inf
        curves.setdefault(field, []).append((rate, mn, r["bulk"]))
        cell = lambda key: f"{r[key][0]:8.4f} +-{r[key][1]:6.4f}"  # noqa
        print(f"{field:>10} {rate:8g} {mn:9.2e} {cell('bulk')} "
              f"{cell('wallBottom')} {cell('wallTop')} {r['N1'][0]:7.3f} "
              f"{r['N2'][0]:7.3f} {pp[0]:5.2f} {pp[1]:5.2f} {pp[2]:5.2f} "
              f"{chains:6.1f} {length:6.2f}")
    for field, rows in curves.items():
        if len(rows) > 1:
            rate = np.array([row[0] for row in rows])
            stress = np.array([row[2][0] * row[0] for row in rows])
            slope = np.polyfit(np.log(rate), np.log(stress), 1)[0]
            print(f"{field}: Sigma ~ gammaDot^{slope:.3f}, Delta = "
                  f"{1 - slope:.3f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for field, rows in curves.items():
        if FIELDS[field] is None:
            ax.axhline(rows[0][2][0], color="k", lw=1, ls="--",
                       label="no field")
            continue
        mn = [row[1] for row in rows]
        ax.errorbar(mn, [row[2][0] for row in rows],
                    [2 * row[2][1] for row in rows], marker="o", capsize=3,
                    label=f"field along the {field}")
    ax.set_xscale("log")
    ax.set_xlabel("Mn = eta gammaDot/(mu0 M^2)")
    ax.set_ylabel("eta_eff/eta (bulk)")
    ax.set_title("magnetorheology: phi = 0.5 %, l/D = 10")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "flowCurve.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'flowCurve.png')}")


if __name__ == "__main__":
    sys.exit(main())
