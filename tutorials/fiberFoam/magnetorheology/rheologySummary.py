#!/usr/bin/python3
"""Summary of the magnetorheology tutorial: the field's effect on the
suspension's viscosity.

For the runs fieldOn/ and fieldOff/ (postProcessing/fiberCloud/0/):
  - eta_eff/eta in the steady state (t >= 3 s) from the bulk stress and
    from each wall, with error bars from block averages, and the particle
    normal-stress differences (bin/fiberRheology does this for any case);
  - the Mason number Mn = eta gammaDot/(mu0 M^2) and the fibers' K/K_c;
  - the alignment <p_z^2> and the chains (fibers whose nearest ends are
    closer than 1.5 D, grouped): their number, mean length in fibers and
    the share of fibers in chains, averaged over the steady state.
Writes magnetorheology.png (eta_eff/eta against time, the chains) and
rods.png (the fibers at the end, seen along the vorticity axis: ParaView's
bin/fiberSnapshot when pvbatch and xvfb-run are installed, matplotlib
otherwise).

--check: exit non-zero unless the field on forms chains (a quarter of the
fibers or more), thickens the suspension beyond both error bars, and in
both runs both walls measure the bulk's viscosity within twice their
combined error bars and the shift the contacts' pair imbalance gives them
(printed: a pair's forces use each partner's velocity of the step before,
so they are not exactly opposite, and the walls miss their net force).
A log without the contacts' net pair force after t = 3 s, though its
contact reports show touching pairs (or show no report at all), is an
error naming the log, not an imbalance of zero.
"""

import os
import re
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.chains import chain_statistics, read_frames  # noqa: E402
from fiberfoam.foamFields import read_dictionary_scalars  # noqa: E402
from fiberfoam.jeffery import cox_aspect_ratio, resistance  # noqa: E402
from fiberfoam.rheology import (  # noqa: E402
    MU0, log_magnetisation, mason_number, read_stress, steady_viscosity)

START = 3.0
HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = ("fieldOn", "fieldOff")


def scene(case, eta, gamma_dot):
    """Mason number and K/K_c of the run."""
    fibers = read_dictionary_scalars(
        os.path.join(case, "constant", "fiberCloudProperties"))
    l, D = fibers["length"], fibers["diameter"]
    M, H0 = log_magnetisation(case)
    if M == 0:
        return np.inf, 0.0
    re_ = cox_aspect_ratio(l / D)
    _, _, YC = resistance(re_)
    K = MU0 * M * np.pi * D**2 / 4 * l * H0 / (
        8 * np.pi * eta * (l / 2)**3 * YC)
    Kc = 2 * gamma_dot * re_ / (re_**2 + 1)
    return mason_number(eta, gamma_dot, M), K / Kc


def chains(case):
    """Chain statistics of every recorded frame: times and a dict of
    arrays."""
    box = read_dictionary_scalars(os.path.join(case, "system",
                                               "caseParameters"))
    fibers = read_dictionary_scalars(
        os.path.join(case, "constant", "fiberCloudProperties"))
    times, centres, axes = read_frames(os.path.join(
        case, "postProcessing", "fiberCloud", "0", "fiberHistory.dat"))
    L = np.array([box["Lx"], box["Ly"]])
    rows = [chain_statistics(c, a, fibers["length"], fibers["diameter"], L)
            for c, a in zip(centres, axes)]
    return times, {k: np.array([r[k] for r in rows]) for k in rows[0]}, \
        (centres[-1], axes[-1], fibers["length"], L, box["Lz"])


def pair_imbalance(case, eta, gamma_dot, area):
    """The mean net x-force of the fibers' pair contacts after START, over
    eta gammaDot A: momentum the suspension gains from no wall (the
    contacts take the partner's velocity of the step before, so a pair's
    forces are not exactly opposite), which shifts the walls' measures.
    The contacts log the net force at every step where pair forces act
    and report their touching pairs every step: no net force line after
    START is an error unless the reports there show no touching pair."""
    path = os.path.join(case, "log.fiberFoam")
    t, forces, reports, touching = 0.0, [], 0, 0
    with open(path) as f:
        for line in f:
            if line.startswith("Time = "):
                t = float(line.split()[2])
            elif t < START:
                continue
            elif line.startswith("contact: net pair force ("):
                forces.append(float(line.split("(")[1].split()[0]))
            elif line.startswith("contact: F_c "):
                found = re.search(r" N, (\d+) touching pairs", line)
                if not found:
                    raise ValueError(f"{path}: a contact report without "
                                     f"its touching pairs: {line.strip()}")
                reports += 1
                touching += int(found.group(1))
    if not forces:
        if reports and not touching:
            # No pair touched after START: no pair force to be imbalanced
            return 0.0
        raise ValueError(
            f"{path}: no 'contact: net pair force' line after t = "
            f"{START:g} s, " + (f"though the contact reports count "
                                f"{touching} touching pairs" if reports
                                else "nor any 'contact: F_c' report"))
    return abs(np.mean(forces)) / (eta * gamma_dot * area)


def agree(a, b, systematic=0):
    """Two (mean, error) agree within twice their combined error and a
    systematic error."""
    return abs(a[0] - b[0]) <= 2 * np.hypot(a[1], b[1]) + systematic


def rods_png(last):
    """rods.png: ParaView's snapshot of fieldOn if it can, else the rods
    of both runs projected on the flow-gradient plane."""
    out = os.path.join(HERE, "rods.png")
    if shutil.which("pvbatch") and shutil.which("xvfb-run"):
        done = subprocess.run(
            [os.path.join(os.environ["FIBERFOAM_DIR"], "bin",
                          "fiberSnapshot"),
             os.path.join(HERE, "fieldOn"), "latest", out],
            capture_output=True)
        if done.returncode == 0:
            return out
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
    for ax, name in zip(axes, RUNS):
        c, a, l, L, Lz = last[name]
        for ci, ai in zip(c, a):
            ends = np.array([ci - 0.5 * l * ai, ci + 0.5 * l * ai])
            ax.plot(ends[:, 0] * 1e3, ends[:, 2] * 1e3, lw=2.5,
                    color="tab:red" if name == "fieldOn" else "tab:blue")
        ax.set_xlim(0, L[0] * 1e3)
        ax.set_ylim(0, Lz * 1e3)
        ax.set_aspect("equal")
        ax.set_xlabel("x (flow) [mm]")
        ax.set_ylabel("z (gradient, field) [mm]")
        ax.set_title(name)
    fig.suptitle("magnetorheology: the fibers at the end (periodic in x)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return out


def main():
    check = "--check" in sys.argv[1:]
    results, histories, last = {}, {}, {}
    print(f"magnetorheology: steady state t >= {START:g} s")
    print(f"{'run':>9} {'Mn':>9} {'K/K_c':>6} {'bulk':>16} "
          f"{'still wall':>16} {'moving wall':>16} {'N1':>8} {'N2':>8} "
          f"{'<pz^2>':>7} {'chains':>7} {'length':>7} {'chained':>8}")
    for name in RUNS:
        case = os.path.join(HERE, name)
        c, eta = read_stress(case)
        gamma_dot = c["gammaDot"][-1]
        r = steady_viscosity(case, start=START)
        mn, ratio = scene(case, eta, gamma_dot)
        box = read_dictionary_scalars(os.path.join(case, "system",
                                                   "caseParameters"))
        imbalance = pair_imbalance(case, eta, gamma_dot,
                                   box["Lx"] * box["Ly"])
        t, stats, last[name] = chains(case)
        steady = t >= START
        mean = {k: v[steady].mean() for k, v in stats.items()}
        pzz = c["pp_zz"][c["t"] >= START].mean()
        results[name] = (r, mean, imbalance)
        histories[name] = (c, eta, t, stats)
        cell = lambda key: f"{r[key][0]:8.4f} +-{r[key][1]:6.4f}"  # noqa
        print(f"{name:>9} {mn:9.2e} {ratio:6.2f} {cell('bulk')} "
              f"{cell('wallBottom')} {cell('wallTop')} {r['N1'][0]:8.3f} "
              f"{r['N2'][0]:8.3f} {pzz:7.3f} {mean['chains']:7.1f} "
              f"{mean['mean']:7.2f} {mean['share']:8.0%}")
    for name in RUNS:
        print(f"{name}: the pair contacts' net force shifts the walls by up "
              f"to {results[name][2]:.3g} (its mean over eta gammaDot A)")
        r = results[name][0]
        window = (r["t"][1] - r["t"][0]) / r["tau"]
        if window < 30:
            print(f"{name}: the window holds {window:.3g} correlation times "
                  "(fewer than 30): its error bars are rough")
    on, off = results["fieldOn"][0], results["fieldOff"][0]
    print(f"the field raises eta_eff/eta by {on['bulk'][0] - off['bulk'][0]:.4f}"
          f" (bulk), {on['wallTop'][0] - off['wallTop'][0]:.4f} (moving "
          f"wall); correlation times {on['tau']:.2g} s (on), "
          f"{off['tau']:.2g} s (off)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, colour in zip(RUNS, ("tab:red", "tab:blue")):
        c, eta, t, stats = histories[name]
        scale = eta * c["gammaDot"]
        width = max(1, int(0.25 / np.median(np.diff(c["t"]))))

        def smooth(x):
            return np.convolve(x, np.ones(width) / width, "valid")
        tm = smooth(c["t"])
        left.plot(tm, smooth(1 + c["total_xz"] / scale), color=colour,
                  label=f"{name}: bulk")
        left.plot(tm, smooth(c["wallTop_xz"] / scale), "--",
                  color=colour, lw=1, label=f"{name}: moving wall")
        if name == "fieldOn":
            right.plot(t, stats["chains"], label="chains")
            right.plot(t, stats["share"] * 100, label="% of fibers in chains")
            right.plot(t, stats["mean"], label="mean chain length")
    left.axvline(START, color="k", lw=0.5, ls=":")
    left.set_xlabel("t [s]")
    left.set_ylabel("eta_eff/eta (0.25 s running mean)")
    left.set_ylim(0.9, None)
    left.legend(fontsize=8)
    right.set_xlabel("t [s]")
    right.set_title("fieldOn: chains")
    right.legend(fontsize=8)
    fig.suptitle("magnetorheology: phi = 0.5 %, field along the gradient")
    fig.tight_layout()
    png = os.path.join(HERE, "magnetorheology.png")
    fig.savefig(png, dpi=110)
    print(f"pictures: {png}, {rods_png(last)}")

    if not check:
        return 0
    checks = [
        ("the field chains a quarter of the fibers or more",
         results["fieldOn"][1]["share"] >= 0.25),
        ("the field thickens the suspension (bulk, beyond the error bars)",
         on["bulk"][0] - off["bulk"][0] > 2 * np.hypot(on["bulk"][1],
                                                       off["bulk"][1])),
    ]
    for name in RUNS:
        r, _, imbalance = results[name]
        for wall in ("wallBottom", "wallTop"):
            checks.append((f"{name}: {wall} measures the bulk viscosity "
                           "(error bars and the pair imbalance)",
                           agree(r[wall], r["bulk"], imbalance)))
    failed = 0
    for text, ok in checks:
        print(f"check: {text}: {'PASS' if ok else 'FAIL'}")
        failed += not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
