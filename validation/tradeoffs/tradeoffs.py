#!/usr/bin/python3
"""Validation tradeoffs: what each knob that trades speed for accuracy costs
and buys, on one reference scene.

The scene is the magnetorheology tutorial's at 200 fibers: iron fibers
(l/D = 10, phi = 0.5 %) in oil sheared at 1 1/s in a 0.68 mm box (4^3
cells, l/dx = 0.59), H0 = 1000 A/m along the gradient, rough contacts,
two-way with the stresslets, from the same random start for 0.5 s: the
fibers turn to the field (<p_z^2> 0.33 -> 0.9) and the first chains form.
The reference run takes the accurate end of every knob: dt = 1.25 ms,
sub-steps at half the stated limits, the magnetic sum to 3 l, two wall
reflections. Each row changes one knob and reads what users read, as
errors against the reference:

  orientation  |d<p_z^2>|/<p_z^2> at the end
  chains       |d share|, the share of the fibers in chains over the last
               three frames (0.4 to 0.5 s), as a fraction of all fibers
  stress       |d sigma_xz|/|sigma_xz| of the particle stress, its mean
               over 0.25 to 0.5 s
  tracer       the fibers' rms distance from their reference positions at
               0.1 s, over l

and the cost: CPU seconds per simulated second (two runs share the two
cores), and its ratio to the reference's. The error of a row is its
largest. For each target (1, 5, 20 %) the recommended setting of each knob
is its cheapest value within the target that saves a tenth of the cost or
more; the script runs the recommended settings together and checks that
their error is within the target.

Writes tradeoffs.md (the tables the README quotes) and tradeoffs.png
(cost against error, every knob). Usage: tradeoffs.py [--short] [--keep]
[--reuse] (--reuse keeps the finished runs of the same settings that an
earlier --keep left).
--short (the suite's version) runs the reference and the time step rows
over 0.1 s, and checks that the time step's error falls as the step does,
and that the sub-step fraction beyond the stated limits costs less.
"""

import argparse
import os
import re
import shutil
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402
from fiberfoam.chains import chain_statistics, read_frames  # noqa: E402
from fiberfoam.rheology import read_stress  # noqa: E402
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "tutorials/fiberFoam/magnetorheology")
RUNS = os.path.join(HERE, "runs")
P = "constant/fiberCloudProperties"
C = "system/controlDict"
SIDE, L, D = 6.8e-4, 1e-4, 1e-5
FRAME = 0.05    # s between recorded frames
TARGETS = (0.01, 0.05, 0.2)


def step(dt, end):
    """The fluid step dt, the run's end, a frame every FRAME."""
    return [(C, "deltaT", dt), (C, "endTime", end), (C, "writeInterval", end),
            (P, "history/interval", int(round(FRAME / dt)))]


def reference(end):
    return [("system/caseParameters", k, SIDE)
            for k in ("Lx", "Ly", "Lz", "Uwall")] + [
        (P, "initialFibers/number", 200), (P, "maxSubCycles", 4000),
        (P, "subStepFraction", 0.5), (P, "magnetic/cutoff", 3 * L),
        (P, "magnetic/reflections", 2)] + step(1.25e-3, end)


def cells(n):
    return [("system/caseParameters", k, n) for k in ("nx", "ny", "nz")]


def knobs(end):
    """Each knob: its name, the reference's value, and the other values
    with the entries that set them."""
    return [
        ("time step", "1.25 ms", [(f"{dt * 1e3:g} ms", step(dt, end))
                                  for dt in (2.5e-3, 5e-3, 1e-2, 2.5e-2)]),
        ("sub-step fraction", "0.5",
         [(f"{f:g}", [(P, "subStepFraction", f)]) for f in (1, 1.5, 2)]),
        ("roughness", "0.05 D", [(f"{r:g} D", [(P, "contact/roughness",
                                                r * D)]) for r in (0.1, 0.2)]),
        ("mesh", "4^3, l/dx 0.59",
         [(f"{n}^3, l/dx {L * n / SIDE:.2g}", cells(n)) for n in (3, 6, 8)]),
        ("magnetic cutoff", "3 l",
         [(f"{c:g} l", [(P, "magnetic/cutoff", c * L)])
          for c in (2, 1.5, 1.2)]),
        # the direct sum over the nearest images, and over one shell of
        # copies too, which costs so much that it runs 0.1 s, for its cost
        ("periodicShells (direct sum)", "cut-off 3 l",
         [("0", [(P, "magnetic/cutoff", 0)]),
          ("1", [(P, "magnetic/cutoff", 0), (P, "magnetic/periodicShells", 1),
                 (C, "endTime", 2 * FRAME)])]),
        ("wall reflections", "2",
         [(f"{k}", [(P, "magnetic/reflections", k)]) for k in (1, 0)]),
        ("lubrication", "reynolds, outerGap 0.2 D",
         [("outerGap 0.1 D", [(P, "contact/outerGap", 0.1 * D)]),
          ("paper", [(P, "contact/lubrication", "paper")]),
          ("none", [(P, "contact/lubrication", "none")])]),
        ("sampling", "lattice",
         [("interpolation cellPoint", [(P, "sampling",
                                         "{ type interpolation; U cellPoint;"
                                         " gradU cellPoint; }")])]),
        ("orientation scheme", "midpoint",
         [("Euler", [(P, "orientationScheme", "Euler")])]),
        ("coupling", "two-way, stresslets",
         [("two-way, no stresslets", [(P, "coupling/stresslet", "false")]),
          ("one-way", [(P, "coupling/type", "oneWay")])]),
        ("particle inertia", "on",
         [("off", [(P, "particleInertia", "false")])]),
    ]


def run(name, entries, reuse=False):
    """The run of the reference scene with entries; with reuse, a finished
    run of the same entries is kept."""
    case = os.path.join(RUNS, re.sub(r"[^A-Za-z0-9.]+", "_", name))
    record = os.path.join(case, "entries")
    if reuse and os.path.exists(record) and \
            open(record).read() == repr(entries) and not stopped(case):
        return case
    make_case(TEMPLATE, case, entries,
              skip=("fieldOn", "fieldOff", "*.png", "*.py", "__pycache__"))
    with open(record, "w") as f:
        f.write(repr(entries))
    try:
        run_solver(case)
    except RuntimeError:
        pass    # a stop is a row of the table: stopped() reads it
    return case


def stopped(case):
    """The fatal error that ended a run, on one line, or None."""
    log = open(os.path.join(case, "log.fiberFoam")).read()
    match = re.search(r"--> FOAM FATAL (?:IO )?ERROR.*?\n(.*?)\n\s*\n",
                      log, re.S)
    if match:
        return " ".join(match.group(1).split())
    return None if re.search(r"^End$", log, re.M) else "did not finish"


def cpu_seconds(case):
    log = open(os.path.join(case, "log.fiberFoam")).read()
    return float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log)[-1])


def term_shares(case):
    """The start-up's estimates of each term's share, as it prints them."""
    log = open(os.path.join(case, "log.fiberFoam")).read()
    block = re.search(r"^Terms against.*?\n((?:    .*\n)+)", log, re.M)
    return [line.strip() for line in block.group(1).splitlines()]


def measures(case):
    """What users read, from a run: the frames, <p_z^2> and the chained
    share at the end, the particle stress's mean over the second half."""
    times, centres, axes = read_frames(os.path.join(
        case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    end = times[-1]
    last = [k for k, t in enumerate(times) if t > end - 2.5 * FRAME]
    share = np.mean([chain_statistics(centres[k], axes[k], L, D,
                                      np.array([SIDE, SIDE]))["share"]
                     for k in last])
    stress, _ = read_stress(case)
    window = stress["t"] > 0.5 * end + 1e-12
    return {"times": times, "centres": centres,
            "orientation": float(np.mean(axes[-1][:, 2]**2)),
            "chains": float(share),
            "stress": float(np.mean(stress["total_xz"][window])),
            "cost": cpu_seconds(case) / end}


def errors(m, ref, horizon):
    """The row's errors against the reference's measures."""
    def frame(x, t):
        return x["centres"][int(np.argmin(np.abs(x["times"] - t)))]
    d = frame(m, horizon) - frame(ref, horizon)
    d[:, :2] -= SIDE * np.round(d[:, :2] / SIDE)
    e = {k: abs(m[k] - ref[k]) / abs(ref[k]) for k in ("orientation",
                                                       "stress")}
    e["chains"] = abs(m["chains"] - ref["chains"])
    e["tracer"] = float(np.sqrt(np.mean(np.sum(d**2, axis=1))) / L)
    return e


QUANTITIES = ("orientation", "chains", "stress", "tracer")


def row_text(knob, value, e, cost, ref_cost):
    return (f"| {knob} | {value} | {cost:.0f} | {cost / ref_cost:.2f} | "
            + " | ".join(f"{e[q]:.2g}" for q in QUANTITIES)
            + f" | {max(e.values()):.2g} |")


def recommended(rows, target, ref_cost):
    """For each knob the cheapest value within target that saves a tenth
    of the reference's cost or more (the reference's value where none
    does: the costs scatter by a few per cent), and the entries that set
    them together."""
    choice, entries = {}, []
    for knob, ref_value, values in rows:
        within = [(cost, value, ent) for value, ent, err, cost in values
                  if err <= target and cost <= 0.9 * ref_cost]
        _, value, ent = min(within, key=lambda x: x[0]) if within else (
            None, ref_value, [])
        choice[knob] = value
        entries += ent
    return choice, entries


def plot(results, combined, ref_cost, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5.5))
    markers = "osD^v<>phX*P"
    for k, (knob, _, values) in enumerate(results):
        values = [v for v in values if np.isfinite(v[2])]
        err = [max(v[2], 1e-4) for v in values]
        cost = [v[3] / ref_cost for v in values]
        ax.plot(err, cost, markers[k % len(markers)], label=knob, ms=7)
        for (value, _, _, _), x, y in zip(values, err, cost):
            ax.annotate(value, (x, y), fontsize=6, xytext=(3, 2),
                        textcoords="offset points")
    for target, err, cost in combined:
        ax.plot(max(err, 1e-4), cost / ref_cost, "k*", ms=14, mfc="none")
        ax.annotate(f"recommended for {target:g}", (err, cost / ref_cost),
                    fontsize=7, xytext=(5, -9), textcoords="offset points")
    for t in TARGETS:
        ax.axvline(t, color="grey", lw=0.6, ls="--")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("error against the reference (largest of orientation, "
                  "chains, stress, tracer)")
    ax.set_ylabel("cost / reference's")
    ax.set_title("What each knob costs and buys: 200 fibers, phi 0.5 %, "
                 "field along the gradient")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--short", action="store_true",
                        help="the suite's version: the time step and the "
                        "sub-step fraction over 0.1 s")
    parser.add_argument("--keep", action="store_true",
                        help="keep the runs")
    parser.add_argument("--reuse", action="store_true",
                        help="keep the finished runs of the same settings "
                             "that --keep left")
    args = parser.parse_args()
    end = 0.1 if args.short else 0.5
    horizon = 0.05 if args.short else 0.1
    base = reference(end)
    rows = knobs(end)
    if args.short:
        rows = [("time step", "1.25 ms", [
            (f"{dt * 1e3:g} ms", step(dt, end)) for dt in (2.5e-3, 5e-3)]),
            ("sub-step fraction", "0.5", [("2", [(P, "subStepFraction",
                                                  2)])])]

    jobs = [("reference", base)] + [
        (f"{knob} {value}", base + entries)
        for knob, _, values in rows for value, entries in values]
    with ThreadPoolExecutor(max_workers=2) as pool:
        cases = dict(zip([n for n, _ in jobs],
                         pool.map(lambda j: run(*j, args.reuse), jobs)))
    stop = stopped(cases["reference"])
    if stop:
        # Every row is measured against the reference: a reference cut
        # short would make the rows' errors meaningless, so no verdict
        # may pass on it
        print(f"reference: {stop}")
        verdict = Verdict("tradeoffs")
        verdict.check("reference run stopped", 1, 0, False)
        return verdict.finish()
    ref = measures(cases["reference"])
    print(f"reference: <p_z^2> {ref['orientation']:.4f}, chained "
          f"{ref['chains']:.3f}, sigma_xz {ref['stress']:.4g} Pa, "
          f"{ref['cost']:.0f} CPU s per simulated s")

    head = ("| knob | value | CPU s per s | cost ratio | "
            + " | ".join(QUANTITIES) + " | error |\n|" + " --- |" * 9)
    lines = [head, row_text("reference", "", dict.fromkeys(QUANTITIES, 0),
                            ref["cost"], ref["cost"])]
    results = []
    for knob, ref_value, values in rows:
        measured = []
        for value, entries in values:
            case = cases[f"{knob} {value}"]
            message = stopped(case)
            if message:
                measured.append((value, entries, np.inf, np.inf))
                lines.append(f"| {knob} | {value} | stopped: {message} |"
                             + " |" * 7)
                continue
            m = measures(case)
            if m["times"][-1] < ref["times"][-1] - 1e-9:
                measured.append((value, entries, np.nan, m["cost"]))
                lines.append(f"| {knob} | {value} | {m['cost']:.0f} | "
                             f"{m['cost'] / ref['cost']:.2f} | cost only: "
                             f"run to {m['times'][-1]:g} s |" + " |" * 4)
                continue
            e = errors(m, ref, horizon)
            measured.append((value, entries, max(e.values()), m["cost"]))
            lines.append(row_text(knob, value, e, m["cost"], ref["cost"]))
        results.append((knob, ref_value, measured))
    shares = term_shares(cases["reference"])
    lines += ["", "The reference's start-up estimates of the terms' shares:",
              ""] + ["- " + line for line in shares]
    print("\n".join(lines))

    verdict = Verdict("tradeoffs")
    if args.short:
        steps = results[0][2]
        verdict.check("time step error at 2.5 ms over its error at 5 ms",
                      steps[0][2] / steps[1][2], 1, steps[0][2] < steps[1][2])
        fraction = results[1][2][0]
        verdict.check("cost of sub-steps at twice the limits over the "
                      "reference's", fraction[3] / ref["cost"], 1,
                      fraction[3] < ref["cost"])
    else:
        lines += ["", "| target | recommended settings (the rest as the "
                  "reference) | CPU s per s | cost ratio | error |",
                  "| --- | --- | --- | --- | --- |"]
        combined = []
        for target in TARGETS:
            choice, entries = recommended(results, target, ref["cost"])
            name = f"recommended {target:g}"
            case = run(name, base + entries, args.reuse)
            m = measures(case)
            err = max(errors(m, ref, horizon).values())
            text = ", ".join(f"{k} {v}" for (k, ref_value, _), v in zip(
                results, choice.values()) if v != ref_value)
            lines.append(f"| {target:g} | {text} | {m['cost']:.0f} | "
                         f"{m['cost'] / ref['cost']:.2f} | {err:.2g} |")
            print(lines[-1])
            combined.append((target, err, m["cost"]))
            verdict.check(f"the {target:g} settings' error over the target",
                          err / target, 1, err <= target)
        with open(os.path.join(HERE, "tradeoffs.md"), "w") as f:
            f.write("\n".join(lines) + "\n")
        plot(results, combined, ref["cost"],
             os.path.join(HERE, "tradeoffs.png"))
    if not args.keep:
        shutil.rmtree(RUNS, ignore_errors=True)
    return verdict.finish()


if __name__ == "__main__":
    sys.exit(main())
