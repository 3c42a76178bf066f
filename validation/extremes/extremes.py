#!/usr/bin/python3
"""Validation extremes: every scene at the extremes either runs with its
invariants kept or stops with a message that names the setting to change.

Each row changes one or two settings of the reference scene in case/ (the
magnetorheology tutorial's: 80 iron fibers, l/D = 10, phi = 0.5 %, shear
1 1/s, rough contacts, two-way with the stresslets) and runs 50 steps:
aspect ratio 3 to 200; density ratio 1e-2 to 1e3 with gravity; K/K_c 1 to
1e4; phi 5 and 10 %; the time step from 0.1 to 100 times each stiff time
scale (a lone contact's stable step, the fibers' drag relaxation, the field
torque's 2/K, the fluid's cell-crossing time); one-way; a fiber on a wall;
fibers near half the box side and near the gap. A row is

  stable   exit 0 and every invariant kept: the fiber count; no overlap
           beyond the roughness (with contacts); the fibers' speed within
           10 times U_ref = U_wall + V_g + V_m (V_g the settling speed,
           V_m the speed the pull of touching poles gives, each over the
           smallest drag 2 pi eta l/ln(l/D)) and their spin within 10 times
           gamma_dot + K + 2 (V_g + V_m)/l; the fluid within twice the
           wall speed or the fastest fiber, and at the end within twice
           U_ref or the fastest fiber then; its kinetic energy at the end
           within 1.5 times that of Couette flow plus the fibers' largest
           mean over the run (what the walls and the fibers can have put
           in);
  stopped  exit non-zero with a fatal error that names a setting;
  FAIL     anything else: exit 0 with an invariant broken, a crash without
           a fatal error, a hang (timeout).

Usage: extremes.py [--rows NAME,...] [--keep]. The whole catalogue (about
a minute, in the suite) writes extremes.md, the table the README
quotes; --rows runs some rows only.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, write_fiber_positions  # noqa: E402
from fiberfoam.foamFields import (  # noqa: E402
    read_dictionary_scalars, read_internal_field, time_directories)
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, critical_field_rate, magnetisation_for, read_history)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "case")
RUNS = os.path.join(HERE, "runs")
P = "constant/fiberCloudProperties"
MU0 = 4e-7 * np.pi
ETA, RHO, GAMMA_DOT, L, D, H0 = 0.096, 960.0, 1.0, 1e-4, 1e-5, 1e4
STEPS = 50
TIMEOUT = 600

# A stop names a setting: one of these as a word, after advice to change it
KNOBS = ("deltaT", "maxSubCycles", "roughness", "nCorrectors", "H0", "M",
         "length", "diameter", "number", "volumeFraction", "cutoff",
         "contacts", "Lx", "Ly", "Lz", "nx", "ny", "nz", "fibers")
ADVICE = re.compile(r"\b(lower|raise|set|shorten|enlarge|switch|use)\b")


def names_a_setting(message):
    advice = ADVICE.search(message or "")
    return bool(advice) and any(
        re.search(r"\b" + re.escape(k) + r"\b", message[advice.start():])
        for k in KNOBS)


def field(ratio):
    """The field along the gradient at H0 = 10 kA/m, M giving K/K_c =
    ratio (K ~ M H0; 1.07 MA/m, below iron's saturation, for 1e4)."""
    M = magnetisation_for(ratio, GAMMA_DOT, L, D, ETA, H0)
    return [(P, "magnetic/type", "magneticCharges"), (P, "magnetic/H0", H0),
            (P, "magnetic/magnetisation/M", M)]


def box(side, gap=None, cells=4, cells_z=None):
    """A box of the given side (gap along z), the wall speed for shear
    1 1/s; 'cells' along x and y, 'cells_z' along z."""
    gap = gap or side
    return [("caseParameters", "Lx", side), ("caseParameters", "Ly", side),
            ("caseParameters", "Lz", gap), ("caseParameters", "Uwall", gap),
            ("caseParameters", "nx", cells), ("caseParameters", "ny", cells),
            ("caseParameters", "nz", cells_z or cells)]


def step(dt):
    return [("controlDict", "deltaT", dt), ("controlDict", "endTime",
                                            STEPS * dt),
            ("controlDict", "writeInterval", STEPS * dt)]


def thin(ratio):
    """Fibers of aspect ratio 'ratio' at l = 0.1 mm, roughness 0.05 D."""
    d = L / ratio
    return [(P, "fibers/diameter", d), (P, "contact/roughness", 0.05 * d),
            (P, "contact/outerGap", 0.2 * d)]


def gravity(ratio):
    return [(P, "bodyForce", "{ type buoyantGravity; g (0 0 -9.81); }"),
            (P, "fibers/density", ratio * RHO)]


ONE_AT_WALL = [(P, "initialFibers",
                "{ type fromFile; file \"constant/fiberPositions\"; }")]
NO_CONTACT = [(P, "contact", "{ type none; }")]


def reference_scales():
    """The reference scene's stiff time scales, from one step of it: the
    lone contact's stable step and the fibers' drag relaxation (the Stokes
    number over the shear rate), as its start-up prints them; the field
    torque's 2/K at K/K_c = 1e4; the cell-crossing time dx/U_wall."""
    case = make_case(CASE, os.path.join(RUNS, "scales"), step(5e-3)[:1] + [
        ("controlDict", "endTime", 5e-3)])
    log = subprocess.run(["fiberFoam"], cwd=case, capture_output=True,
                         text=True, check=True).stdout
    number = r"([-+0-9.eE]+)"
    prm = read_dictionary_scalars(os.path.join(case, "system/caseParameters"))
    shutil.rmtree(case)
    return {
        "contact": float(re.search(r"lone contact " + number, log).group(1)),
        "drag": float(re.search(r"Stokes gammaDot tau_p\s+" + number,
                                log).group(1)) / GAMMA_DOT,
        "field": 2 / (1e4 * critical_field_rate(GAMMA_DOT,
                                                cox_aspect_ratio(L / D))),
        "crossing": prm["Lz"] / prm["nz"] / prm["Uwall"],
    }


def catalogue(scales):
    """The rows: name and entries; the time step rows scale the
    reference scene's stiff time scales."""
    contact, drag = scales["contact"], scales["drag"]
    field_step, crossing = scales["field"], scales["crossing"]
    return [
        ("reference", []),
        ("one-way", [(P, "coupling/type", "oneWay")]),
        ("l/D 3", thin(3)),
        ("l/D 100", thin(100)),
        ("l/D 200", thin(200)),
        ("rho_p/rho 1e-2", gravity(1e-2)),
        ("rho_p/rho 1", gravity(1)),
        ("rho_p/rho 1e3", gravity(1e3)),
        ("rho_p/rho 1e3 one-way",
         gravity(1e3) + [(P, "coupling/type", "oneWay")]),
        ("K/K_c 1", field(1)),
        ("K/K_c 100", field(100)),
        ("K/K_c 1e4", field(1e4)),
        ("K/K_c 1e4 contact none", field(1e4) + NO_CONTACT),
        ("phi 5 %",
         box(3e-4) + [(P, "initialFibers/number", 172)]),
        ("phi 10 %",
         box(3e-4) + [(P, "initialFibers/number", 344)]),
        ("dt 0.1 x contact", step(0.1 * contact)),
        ("dt 100 x contact", step(100 * contact)),
        ("dt 0.1 x drag", step(0.1 * drag)),
        ("dt 100 x drag", step(100 * drag)),
        ("dt 0.1 x field at K/K_c 1e4",
         field(1e4) + NO_CONTACT + step(0.1 * field_step)),
        ("dt 100 x field at K/K_c 1e4",
         field(1e4) + NO_CONTACT + step(100 * field_step)),
        ("dt 0.1 x crossing", step(0.1 * crossing)),
        ("dt 100 x crossing", step(100 * crossing)),
        ("dt 100 x crossing contact none",
         NO_CONTACT + step(100 * crossing)),
        ("fiber on a wall 8^3", ONE_AT_WALL + box(5e-4, cells=8)),
        ("l 0.45 L",
         [(P, "fibers/length", 2.25e-4), (P, "fibers/diameter", 2.25e-5),
          (P, "initialFibers/number", 8), (P, "contact/roughness", 1.1e-6)]),
        ("l 0.55 L",
         [(P, "fibers/length", 2.75e-4), (P, "fibers/diameter", 2.75e-5),
          (P, "initialFibers/number", 4), (P, "contact/roughness", 1.4e-6)]),
        ("l 0.9 Lz contact none",
         box(1e-3, gap=2.5e-4, cells=8, cells_z=2) + NO_CONTACT
         + [(P, "fibers/length", 2.25e-4), (P, "initialFibers/number", 10),
            ("caseParameters", "Uwall", 2.5e-4)]),
    ]


def fatal_message(output):
    """The text of the first fatal error, on one line, or None."""
    match = re.search(r"--> FOAM FATAL (?:IO )?ERROR.*?\n(.*?)\n\s*\n",
                      output, re.S)
    if not match:
        return None
    return " ".join(match.group(1).split())


def log_values(log, pattern):
    """Every match of pattern's group in the log, as floats (nan kept)."""
    return np.array([float(v) for v in re.findall(pattern, log)])


def fluid_speeds(case):
    """The fluid's largest cell speed at each step (fieldMinMax's max)."""
    path = os.path.join(case, "postProcessing/fluidSpeed/0/fieldMinMax.dat")
    rows = [line.split("\t") for line in open(path)
            if not line.startswith("#")]
    return np.array([float(r[4]) for r in rows])


def invariants(case, log):
    """The invariants' measured values and bounds: (name, value, bound)."""
    prm = read_dictionary_scalars(os.path.join(case, "system/caseParameters"))
    u_wall = prm["Uwall"]
    number = r"([-+]?(?:[0-9.]+(?:[eE][-+]?[0-9]+)?|nan|inf))"
    length = float(re.search(r"l, D, l/D\s+" + number, log).group(1))
    diameter = float(re.search(r"l, D, l/D\s+\S+ m, " + number,
                               log).group(1))
    props = open(os.path.join(case, P)).read()
    density = float(re.search(r"density\s+" + number, props).group(1))
    zeta = 2 * np.pi * ETA * length / np.log(length / diameter)
    volume = np.pi / 4 * diameter**2 * length
    gravity = "buoyantGravity" in props
    v_g = abs(density - RHO) * volume * 9.81 / zeta if gravity else 0
    # Without a field (or its torque) these lines are absent and V_m, K
    # are 0: a missing line can only tighten the bounds, not pass a row
    magnetised = re.search(r"magnetisation M = " + number, log)
    M = float(magnetised.group(1)) if magnetised else 0
    v_m = 2 * MU0 / (4 * np.pi) * (M * np.pi * diameter**2 / 4)**2 \
        / diameter**2 / zeta
    field_step = re.search(r"largest monotone dt 2/K " + number, log)
    K = 2 / float(field_step.group(1)) if field_step else 0
    u_ref = u_wall + v_g + v_m
    w_ref = GAMMA_DOT + K + 2 * (v_g + v_m) / length

    h = read_history(os.path.join(
        case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    if not h["t"].size:
        raise ValueError("no fiber recorded")
    speed = np.sqrt(h["U_x"]**2 + h["U_y"]**2 + h["U_z"]**2)
    spin = np.sqrt(h["omega_x"]**2 + h["omega_y"]**2 + h["omega_z"]**2)
    counts = set(int(n) for n in re.findall(r"fiberCloud: (\d+) fibers",
                                            log))
    if not counts:
        raise ValueError("no 'fiberCloud: N fibers' line in the log")
    fluid = fluid_speeds(case).max()
    last = time_directories(case)[-1]
    U = read_internal_field(os.path.join(case, last, "U"))
    final = np.sqrt(np.sum(U**2, axis=1)).max() / max(
        u_ref, speed[h["t"] == h["t"][-1]].max())
    rows = [("fiber counts", len(counts), 1),
            ("fiber speed/U_ref", speed.max() / u_ref, 10),
            ("fiber spin/omega_ref", spin.max() / w_ref, 10),
            ("fluid speed/max(U_wall, fibers)",
             fluid / max(u_wall, speed.max()), 2),
            ("final fluid speed/max(U_ref, fibers)", final, 2)]
    gaps = log_values(log, r"smallest gap/D " + number)
    rough = re.search(r"roughness/D " + number, log)
    contact = re.search(r"^\s+contact: (\S+)$", log, re.M)
    if contact is None:
        raise ValueError("no 'contact: <type>' line in the log")
    # Without contacts fibers pass through each other by design: no
    # overlap bound then; with them the report must be there
    if contact.group(1) != "none" and not (gaps.size and rough):
        raise ValueError(f"contact {contact.group(1)} without its "
                         "'smallest gap/D ... (roughness/D ...)' lines")
    if gaps.size and rough:
        rows.append(("overlap/roughness",
                     max(-gaps.min(), 0) / float(rough.group(1)), 1))
    mean_square = max(np.mean(speed[h["t"] == t]**2)
                      for t in np.unique(h["t"]))
    couette = u_wall**2 / 3 + mean_square
    rows.append(("fluid energy/(Couette + fibers)",
                 np.mean(np.sum(U**2, axis=1)) / couette, 1.5))
    return rows


def run_row(name, entries, keep):
    case = os.path.join(RUNS, re.sub(r"[^A-Za-z0-9.]+", "_", name))
    make_case(CASE, case, entries)
    if name.startswith("fiber on a wall"):
        # One fiber along the flow, its surface 0.1 D above the bottom wall
        write_fiber_positions(case, [((2.5e-4, 2.5e-4, 0.6 * D), (1, 0, 0))])
    start = time.time()
    with open(os.path.join(case, "log.fiberFoam"), "w") as log:
        try:
            status = subprocess.run(["fiberFoam"], cwd=case, stdout=log,
                                    stderr=subprocess.STDOUT,
                                    timeout=TIMEOUT).returncode
        except subprocess.TimeoutExpired:
            status = None
    seconds = time.time() - start
    with open(os.path.join(case, "log.fiberFoam")) as log:
        output = log.read()
    steps = len(re.findall(r"^Time = ", output, re.M))
    message = fatal_message(output)
    ratios = {}
    if status is None:
        outcome, detail, ok = "FAIL", f"hung (timeout {TIMEOUT} s)", False
    elif status != 0:
        named = names_a_setting(message)
        outcome = "stopped" if named else "FAIL"
        detail = message or f"exit {status} without a fatal error: " + \
            " ".join(output.splitlines()[-3:])
        ok = bool(named)
    else:
        try:
            checks = invariants(case, output)
        except (ValueError, AttributeError, IndexError) as e:
            checks = [("readable results", np.nan, 0)]
            output += f"\nunreadable results: {e}"
        ratios = {n: v / b for n, v, b in checks[1:]}
        # not (v <= b): a NaN breaks the bound
        broken = [f"{n} {v:.3g} > {b:g}" for n, v, b in checks
                  if not v <= b]
        ok = not broken and steps >= STEPS
        outcome = "stable" if ok else "FAIL"
        detail = "; ".join(broken) if broken else ", ".join(
            f"{n} {v:.2g}" for n, v, b in checks[1:])
    substeps = log_values(output, r"fiberCloud: (\d+) sub-steps")
    if not keep and ok:
        shutil.rmtree(case, ignore_errors=True)
    return {"name": name, "outcome": outcome, "detail": detail, "ok": ok,
            "ratios": ratios, "message": message,
            "steps": steps, "seconds": seconds,
            "substeps": int(substeps.max()) if substeps.size else 1}


def write_table(results):
    """extremes.md: each stable row's invariants as fractions of their
    bounds (the console prints value and bound), each stop's advice."""
    names = ["fiber speed/U_ref", "fiber spin/omega_ref",
             "fluid speed/max(U_wall, fibers)",
             "final fluid speed/max(U_ref, fibers)", "overlap/roughness",
             "fluid energy/(Couette + fibers)"]
    heads = ["speed", "spin", "fluid", "final fluid", "overlap", "energy"]
    columns = (["row", "outcome", "sub-steps", "speed (of bound)"] + heads[1:]
               + ["the stop's advice"])
    with open(os.path.join(HERE, "extremes.md"), "w") as f:
        f.write("| " + " | ".join(columns) + " |\n|"
                + " --- |" * len(columns) + "\n")
        for r in results:
            cells = [f"{r['ratios'][n]:.2g}" if n in r["ratios"] else ""
                     for n in names]
            advice = ""
            if r["outcome"] != "stable":
                advice = (r["message"] or r["detail"]).split(": ")[-1]
            f.write(f"| {r['name']} | {r['outcome']} | {r['substeps']} | "
                    + " | ".join(cells) + f" | {advice} |\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", help="comma-separated row names")
    parser.add_argument("--keep", action="store_true",
                        help="keep the cases of rows that passed")
    args = parser.parse_args()
    scales = reference_scales()
    print("the reference scene's time scales [s]: " + ", ".join(
        f"{k} {v:.3g}" for k, v in scales.items()))
    rows = catalogue(scales)
    names = [n for n, _ in rows]
    if args.rows:
        chosen = args.rows.split(",")
        unknown = [n for n in chosen if n not in names]
        if unknown:
            parser.error(f"unknown rows {unknown}; known: {names}")
    else:
        chosen = names

    verdict = Verdict("extremes")
    results = []
    print(f"{'row':30} {'outcome':8} {'steps':>5} {'sub':>4} {'s':>6}  "
          "invariants or message")
    for name, entries in rows:
        if name not in chosen:
            continue
        r = run_row(name, entries, args.keep)
        results.append(r)
        print(f"{name:30} {r['outcome']:8} {r['steps']:5d} "
              f"{r['substeps']:4d} {r['seconds']:6.1f}  {r['detail']}")
        sys.stdout.flush()
    failed = [r["name"] for r in results if not r["ok"]]
    verdict.check("rows neither stable nor stopped by name",
                  len(failed), 0, not failed)
    if failed:
        print("failed rows: " + ", ".join(failed))
    if not args.rows:
        write_table(results)
    return verdict.finish()


if __name__ == "__main__":
    sys.exit(main())
