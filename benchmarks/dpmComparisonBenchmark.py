#!/usr/bin/python3
"""Benchmark: fiberFoam's cloud against OpenFOAM's DPMFoam, side by side.

DPMFoam: the Goldschmidt tutorial from the OpenFOAM source set-up
unpacked (24 750 parcels, 5 400 cells, pairCollision), as shipped and with
collisionModel none, so that the collisions' share is their difference.
fiberFoam: the same number of fibers (l = 20 um, l/D = 10, volume
fraction 0.5 %, 16^3 cells, dt = 5 ms, two-way): hydrodynamics only,
+ roughContact, + magnetic charges with a cut-off of 50 um and of 0.1 mm,
the last also with the pairs 40 um (2 l) or more apart held over the
sub-steps (nearRadius); each contact scene with the sub-steps taken by
the fibers that need them (subStepFibers needing, the default) and, for
reference, by every fiber (all, with every pole pair at every sub-step:
the exact path). The runs interleave round by round; each figure is the
median over the rounds of the wall-clock time per step (its mean over the
steps after the first) over the particle count, in us per particle-step,
and per particle and sub-step (DPMFoam's move-collide sub-cycles, the
cloud's sub-steps) for the collisions and the contacts; for fiberFoam
also the cloud's own breakdown by component (its "fiberCloud: times"
line) and the ratios to DPMFoam's parcel-step.

The magnetic update against the Coulomb evaluations it must do: the
cloud logs the pole-pole evaluations of each step; benchmarks/coulombRate
times one bare evaluation (magneticCharges::coulomb over a flat array),
compiled here as the library is (-O3); the update's time over its
evaluations is printed as a multiple of that.

What the approximations cost: every fiber's position and axis after the
steps against the exact path's (subStepFibers all, nearRadius 0, the
wall images with their fibers), as the largest |x - x_exact|/l and
|z - z_exact|, beside the mean speed times the run's time over l (the
histories record the last step alone, which the timings leave out); and
the held pairs' largest force error of a step against the exact
per-sub-step sum (checkHeldPairs, in runs of their own, by image rule).
The cut-off's own force error against the direct sum over every pair
(checkCutoff) at 3 000 fibers, with each wall image cut off with its
fiber and by its own centre (cutoffEachImage, the scenes "each image").

A benchmark, not a test: it prints figures and passes no verdict. The
machine's other load moves the times; the ratios, measured in the same
rounds, move less.

Usage: benchmarks/dpmComparisonBenchmark.py [--rounds 2] [--steps 5]
           [--dpm-steps 30] [--fibers 24750]
"""

import argparse
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberCloudBenchmark import (  # noqa: E402
    CONTACT, PROPERTIES, run, step_times)
from fiberfoam.foamFields import set_entry  # noqa: E402
from fiberfoam.jeffery import read_history  # noqa: E402

GOLDSCHMIDT = os.path.join(os.environ.get("WM_PROJECT_DIR", ""),
                           "tutorials/lagrangian/DPMFoam/Goldschmidt")
LENGTH, VOLUME_FRACTION = 2e-5, 0.005
MAGNETIC = ("{{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation {{ type saturating; susceptibility 1000; "
            "saturation 1.7e6; }} fieldTorque true; periodicShells 0; "
            "wallImages true; reflections 1; cutoff {cutoff}; "
            "cutoffEachImage {each}; checkCutoff {checkCutoff}; "
            "nearRadius {near}; checkHeldPairs {check}; }}")
NEAR = 2 * LENGTH
# Scene: contact, magnetic cut-off, nearRadius, subStepFibers, the scene
# whose path is exact for it, and whether each wall image is cut off by
# its own centre
SCENES = {
    "hydrodynamics": ("{ type none; }", None, 0, "needing", None, False),
    "+ roughContact": (CONTACT, None, 0, "needing", "+ roughContact, all",
                       False),
    "+ roughContact, all": (CONTACT, None, 0, "all", None, False),
    "+ magnetic 50 um": (CONTACT, 5e-5, 0, "needing", None, False),
    "+ magnetic 0.1 mm": (CONTACT, 1e-4, 0, "needing",
                          "+ magnetic 0.1 mm, all", False),
    "+ magnetic 0.1 mm, held": (CONTACT, 1e-4, NEAR, "needing",
                                "+ magnetic 0.1 mm, all", False),
    "+ magnetic 0.1 mm, all": (CONTACT, 1e-4, 0, "all", None, False),
    "0.1 mm, each image": (CONTACT, 1e-4, 0, "needing",
                           "+ magnetic 0.1 mm, all", True),
    "0.1 mm, held, each image": (CONTACT, 1e-4, NEAR, "needing",
                                 "+ magnetic 0.1 mm, all", True),
}
# The cut-off's force error against the direct sum, by image rule, at a
# fiber count whose direct sum is affordable
CUTOFF_CHECK_FIBERS = 3000
COMPONENTS = ("magnetic", "contacts", "fiber solves", "tracking",
              "coupling and output")


def dpm_run(name, steps, collisions):
    """Goldschmidt for the given steps: seconds per step (mean over the
    steps after the first), parcels, and the move-collide sub-cycles
    (median)."""
    case = os.path.join(HERE, "runs", name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(GOLDSCHMIDT, case)
    set_entry(case, "controlDict", "endTime", steps * 2e-5)
    set_entry(case, "controlDict", "writeInterval", 1000)
    properties = "constant/kinematicCloudProperties"
    if not collisions:
        set_entry(case, properties, "subModels/collisionModel", "none")
    subprocess.run(["blockMesh"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    with open(os.path.join(case, "log.DPMFoam"), "w") as log:
        subprocess.run(["DPMFoam"], cwd=case, check=True, stdout=log,
                       stderr=subprocess.STDOUT)
    with open(os.path.join(case, "log.DPMFoam")) as f:
        log = f.read()
    parcels = [int(n) for n in re.findall(
        r"Current number of parcels\s*=\s*(\d+)", log)]
    if not parcels:
        raise ValueError(f"{case}: no 'Current number of parcels' line")
    cycles = [int(n) for n in re.findall(r"(\d+) move-collide subCycles",
                                         log)]
    return np.mean(step_times(log)), parcels[-1], \
        np.median(cycles) if cycles else 1


def case_dir(name):
    return os.path.join(HERE, "runs", name)


def box_side(number):
    """The cube that holds the fibers at the volume fraction."""
    return (number * np.pi * (LENGTH / 10)**2 * LENGTH / 4
            / VOLUME_FRACTION) ** (1 / 3)


def fiber_run(name, scene, steps, number, check=False, layout=None,
              check_cutoff=False):
    """A fiberFoam scene (on the processors of layout, if given): seconds
    per step, sub-steps per step (median), the cloud's seconds per step by
    component (means over the steps after the first), the pole-pole
    evaluations of the last step, and the held pairs' largest force error
    (with check) or the cut-off's against the direct sum (with
    check_cutoff)."""
    contact, cutoff, near, fibers, _, each = SCENES[scene]
    side = box_side(number)
    extra = [(PROPERTIES, "fibers/length", LENGTH),
             (PROPERTIES, "fibers/diameter", LENGTH / 10),
             (PROPERTIES, "subStepFibers", fibers),
             (PROPERTIES, "history/fibers", "all"),
             (PROPERTIES, "history/interval", steps),
             ("caseParameters", "Uwall", side)]
    if cutoff:
        extra.append((PROPERTIES, "magnetic", MAGNETIC.format(
            cutoff=cutoff, near=near, check=str(check).lower(),
            each=str(each).lower(),
            checkCutoff=str(check_cutoff).lower())))
    run(name, 16, steps, number, "twoWay", contact, side, extra,
        layout=layout)
    with open(os.path.join(case_dir(name), "log.fiberFoam")) as f:
        log = f.read()
    sub = [int(n) for n in re.findall(r"fiberCloud: (\d+) sub-steps", log)]
    parts = {c: np.mean([float(v) for v in re.findall(
        r"fiberCloud: times .*?" + c + r" ([0-9.eE+-]+)", log)][1:-1])
        for c in COMPONENTS}
    counts = re.findall(r"magnetic: ([0-9.eE+-]+) pole-pole evaluations"
                        r"[^,\n]*(?:, and ([0-9.eE+-]+) of the pairs)?", log)
    evaluations = sum(float(c or 0) for c in counts[-1]) if counts else 0
    errors = [float(e) for e in re.findall(
        r"held pairs' force error ([0-9.eE+-]+)"
        if check else r"cut-off \S+ m, force error ([0-9.eE+-]+)", log)]
    # The last step records every fiber's history: left out of the timing
    return (np.mean(step_times(log)[:-1]), np.median(sub) if sub else 1,
            parts, evaluations, max(errors) if errors else None)


def departure(name, exact, side):
    """Largest |x - x_exact|/l and |z - z_exact| of every fiber at the last
    step (the histories record it alone)."""
    a, b = (read_history(os.path.join(
        case_dir(n), "postProcessing/fiberCloud/0/fiberHistory.dat"))
        for n in (name, exact))
    order = [np.argsort(h["fiberId"]) for h in (a, b)]

    def at(h, k, columns):
        return np.column_stack([h[c] for c in columns])[k]

    position = ("x", "y", "z")
    axis = ("axis_x", "axis_y", "axis_z")
    dx = at(a, order[0], position) - at(b, order[1], position)
    dz = at(a, order[0], axis) - at(b, order[1], axis)
    # Across the cyclic faces to the nearest
    dx[:, :2] -= side * np.round(dx[:, :2] / side)
    return (np.linalg.norm(dx, axis=1).max() / LENGTH,
            np.linalg.norm(dz, axis=1).max())


def travel(name, steps):
    """The mean fiber speed (the log's last mean |U|) times the run's
    time, over l: the scale of the departures."""
    with open(os.path.join(case_dir(name), "log.fiberFoam")) as f:
        speeds = re.findall(r"fibers, mean \|U\| ([0-9.eE+-]+)", f.read())
    return float(speeds[-1]) * steps * 0.005 / LENGTH


def coulomb_rate():
    """ns per bare pole-pole evaluation (benchmarks/coulombRate)."""
    source = os.path.join(HERE, "coulombRate", "coulombRate.C")
    binary = os.path.join(HERE, "runs", "coulombRate")
    os.makedirs(os.path.dirname(binary), exist_ok=True)
    subprocess.run(["g++", "-std=c++14", "-O3", "-I/usr/include/eigen3",
                    "-I" + os.path.join(os.environ["FIBERFOAM_DIR"],
                                        "src/fiberCore"),
                    source, "-o", binary], check=True)
    out = subprocess.run([binary], capture_output=True, text=True,
                         check=True).stdout
    return float(out.split()[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--steps", type=int, default=5,
                        help="fiberFoam steps per scene (at least 3)")
    parser.add_argument("--dpm-steps", type=int, default=30)
    parser.add_argument("--fibers", type=int, default=24750)
    args = parser.parse_args()
    if not os.path.isdir(GOLDSCHMIDT):
        print(f"no DPMFoam Goldschmidt tutorial at {GOLDSCHMIDT}")
        return 1
    bare = coulomb_rate()

    dpm, dpm_free, fibers = [], [], {s: [] for s in SCENES}
    parcels = cycles = 0
    names = {scene: f"dpmScene{k}" for k, scene in enumerate(SCENES)}
    for r in range(args.rounds):
        t, parcels, cycles = dpm_run("dpmGoldschmidt", args.dpm_steps, True)
        dpm.append(t)
        dpm_free.append(dpm_run("dpmNoCollisions", args.dpm_steps,
                                False)[0])
        for scene in SCENES:
            fibers[scene].append(fiber_run(names[scene], scene, args.steps,
                                           args.fibers))
        print(f"round {r + 1} of {args.rounds} done", flush=True)
    held = {scene: fiber_run(f"dpmHeldCheck{k}", scene, 3, args.fibers,
                             check=True)[4]
            for k, scene in enumerate(("+ magnetic 0.1 mm, held",
                                       "0.1 mm, held, each image"))}
    cutoff_checks = {scene: fiber_run(f"dpmCutoffCheck{k}", scene, 3,
                                      CUTOFF_CHECK_FIBERS, check_cutoff=True)
                     for k, scene in enumerate(("+ magnetic 0.1 mm",
                                                "0.1 mm, each image"))}

    us = 1e6
    step = np.median(dpm) / parcels
    collide = (np.median(dpm) - np.median(dpm_free)) / parcels
    print(f"\nDPMFoam Goldschmidt, {parcels} parcels: "
          f"{us * step:.2f} us per parcel-step; collisions "
          f"{us * collide:.2f} per parcel-step, "
          f"{us * collide / cycles:.2f} per parcel and sub-cycle "
          f"({cycles:g} sub-cycles)")
    print(f"\nfiberFoam, {args.fibers} fibers, two-way; us per fiber-step "
          "(whole step, then the cloud's components), sub-steps, ratio to "
          "DPMFoam's parcel-step, contacts per fiber and sub-step over "
          "DPMFoam's collisions per parcel and sub-cycle")
    print(f"{'scene':>26} {'step':>8} {'sub':>4} "
          + " ".join(f"{c:>12}" for c in COMPONENTS)
          + f" {'/ DPMFoam':>9} {'contacts / collisions':>22}")
    for scene, rows in fibers.items():
        t = np.median([r[0] for r in rows]) / args.fibers
        sub = np.median([r[1] for r in rows])
        parts = {c: np.median([r[2][c] for r in rows]) / args.fibers
                 for c in COMPONENTS}
        contact_ratio = parts["contacts"] / sub / (collide / cycles)
        print(f"{scene:>26} {us * t:8.2f} {sub:4.0f} "
              + " ".join(f"{us * parts[c]:12.2f}" for c in COMPONENTS)
              + f" {t / step:9.2f} {contact_ratio:22.2f}")

    print(f"\nmagnetic update against its Coulomb evaluations (bare: "
          f"{bare:.2f} ns each)")
    print(f"{'scene':>26} {'evaluations/fiber-step':>23} "
          f"{'ns/evaluation':>14} {'/ bare':>7}")
    for scene, rows in fibers.items():
        if SCENES[scene][1]:
            count = np.median([r[3] for r in rows])
            seconds = np.median([r[2]["magnetic"] for r in rows])
            per = 1e9 * seconds / count
            print(f"{scene:>26} {count / args.fibers:23.0f} {per:14.2f} "
                  f"{per / bare:7.2f}")

    print(f"\nwhat the approximations cost, after {args.steps} steps, "
          "against the exact path")
    print(f"{'scene':>26} {'speed-up':>9} {'max |dx|/l':>11} "
          f"{'max |dz|':>9} {'mean |U| t/l':>13}")
    for scene, (_, _, _, _, exact, _) in SCENES.items():
        if exact:
            dx, dz = departure(names[scene], names[exact],
                               box_side(args.fibers))
            moved = travel(names[exact], args.steps)
            speed = np.median([r[0] for r in fibers[exact]]) / np.median(
                [r[0] for r in fibers[scene]])
            print(f"{scene:>26} {speed:9.2f} {dx:11.2e} {dz:9.2e} "
                  f"{moved:13.3f}")
    for scene, error in held.items():
        print(f"{scene}: held pairs' largest force error of a step, over "
              f"the largest force: {error:.2e}" if error is not None else
              f"{scene}: held pairs' force error not logged")
    print(f"\nthe 0.1 mm cut-off's largest force error against the direct "
          f"sum, over the largest force ({CUTOFF_CHECK_FIBERS} fibers, 3 "
          "steps), and the evaluations of a step")
    for scene, row in cutoff_checks.items():
        rule = ("each image by its own centre" if SCENES[scene][5]
                else "images with their fiber")
        print(f"{rule:>30} {row[4]:.2e} {row[3]:.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
