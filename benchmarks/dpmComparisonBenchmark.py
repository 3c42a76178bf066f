#!/usr/bin/python3
"""Benchmark: fiberFoam's cloud against OpenFOAM's DPMFoam, side by side.

DPMFoam: the Goldschmidt tutorial from the OpenFOAM source set-up
unpacked (24 750 parcels, 5 400 cells, pairCollision), as shipped and with
collisionModel none, so that the collisions' share is their difference.
fiberFoam: the same number of fibers (l = 20 um, l/D = 10, volume
fraction 0.5 %, 16^3 cells, dt = 5 ms, two-way), four scenes: hydrodynamics
only, + roughContact, + magnetic charges with a cut-off of 50 um, and of
0.1 mm. The runs interleave round by round; each figure is the median over
the rounds of the wall-clock time per step (its mean over the steps after
the first) over the particle count, in us per particle-step, and per
particle and sub-step (DPMFoam's move-collide sub-cycles, the cloud's
sub-steps) for the collisions and the contacts; for
fiberFoam also the cloud's own breakdown by component (its "fiberCloud:
times" line) and the ratios to DPMFoam's parcel-step.

A benchmark, not a test: it prints figures and passes no verdict. The
machine's other load moves the times; the ratios, measured in the same
rounds, move less.

Usage: benchmarks/dpmComparisonBenchmark.py [--rounds 2] [--steps 4]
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

GOLDSCHMIDT = os.path.join(os.environ.get("WM_PROJECT_DIR", ""),
                           "tutorials/lagrangian/DPMFoam/Goldschmidt")
LENGTH, VOLUME_FRACTION = 2e-5, 0.005
MAGNETIC = ("{{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation {{ type saturating; susceptibility 1000; "
            "saturation 1.7e6; }} fieldTorque true; periodicShells 0; "
            "wallImages true; reflections 1; cutoff {cutoff}; }}")
SCENES = {
    "hydrodynamics": ("{ type none; }", None),
    "+ roughContact": (CONTACT, None),
    "+ magnetic, cut-off 50 um": (CONTACT, 5e-5),
    "+ magnetic, cut-off 0.1 mm": (CONTACT, 1e-4),
}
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


def fiber_run(name, scene, steps, number):
    """A fiberFoam scene: seconds per step, sub-steps per step (median),
    and the cloud's seconds per step by component (means over the steps
    after the first)."""
    contact, cutoff = SCENES[scene]
    side = (number * np.pi * (LENGTH / 10)**2 * LENGTH / 4
            / VOLUME_FRACTION) ** (1 / 3)
    extra = [(PROPERTIES, "fibers/length", LENGTH),
             (PROPERTIES, "fibers/diameter", LENGTH / 10),
             ("caseParameters", "Uwall", side)]
    if cutoff:
        extra.append((PROPERTIES, "magnetic",
                      MAGNETIC.format(cutoff=cutoff)))
    run(name, 16, steps, number, "twoWay", contact, side, extra)
    with open(os.path.join(HERE, "runs", name, "log.fiberFoam")) as f:
        log = f.read()
    sub = [int(n) for n in re.findall(r"fiberCloud: (\d+) sub-steps", log)]
    parts = {c: np.mean([float(v) for v in re.findall(
        r"fiberCloud: times .*?" + c + r" ([0-9.eE+-]+)", log)][1:])
        for c in COMPONENTS}
    return np.mean(step_times(log)), np.median(sub) if sub else 1, parts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--steps", type=int, default=4,
                        help="fiberFoam steps per scene")
    parser.add_argument("--dpm-steps", type=int, default=30)
    parser.add_argument("--fibers", type=int, default=24750)
    args = parser.parse_args()
    if not os.path.isdir(GOLDSCHMIDT):
        print(f"no DPMFoam Goldschmidt tutorial at {GOLDSCHMIDT}")
        return 1

    dpm, dpm_free, fibers = [], [], {s: [] for s in SCENES}
    parcels = cycles = 0
    for r in range(args.rounds):
        t, parcels, cycles = dpm_run("dpmGoldschmidt", args.dpm_steps, True)
        dpm.append(t)
        dpm_free.append(dpm_run("dpmNoCollisions", args.dpm_steps,
                                False)[0])
        for k, scene in enumerate(SCENES):
            fibers[scene].append(fiber_run(f"dpmScene{k}", scene,
                                           args.steps, args.fibers))
        print(f"round {r + 1} of {args.rounds} done", flush=True)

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
          "DPMFoam's parcel-step")
    print(f"{'scene':>28} {'step':>9} {'sub':>5} "
          + " ".join(f"{c:>12}" for c in COMPONENTS)
          + f" {'/ DPMFoam':>10} {'contacts/sub-step / collision':>30}")
    for scene, rows in fibers.items():
        t = np.median([r[0] for r in rows]) / args.fibers
        sub = np.median([r[1] for r in rows])
        parts = {c: np.median([r[2][c] for r in rows]) / args.fibers
                 for c in COMPONENTS}
        contact_ratio = parts["contacts"] / sub / (collide / cycles)
        print(f"{scene:>28} {us * t:9.2f} {sub:5.0f} "
              + " ".join(f"{us * parts[c]:12.2f}" for c in COMPONENTS)
              + f" {t / step:10.2f} {contact_ratio:30.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
