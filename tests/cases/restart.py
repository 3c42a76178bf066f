#!/usr/bin/python3
"""Test: a run stopped and restarted from a written time reaches the same
state as an uninterrupted one, bit for bit.

tests/cases/fiberBox, two-way coupled, backward time scheme: run A goes
0 -> 0.2 s; run B goes 0 -> 0.1 s, stops, and is restarted from 0.1 s to
0.2 s. The files at 0.2 s (fluid U, p, phi, the old-time levels U_0 and
phi_0 the next step uses, every lagrangian fiber field, the cloud's state
in uniform/) must be identical. The deepest levels (U_0_0, phi_0_0) are
written only so that a restart rebuilds the chain of old times; their
values are replaced before use, so they are not compared.

  1. The six fibers under gravity.
  2. A random pack in shear with rough contacts and magnetic charges, the
     contact force scale F_c (and so the sub-step count) set by the mean
     fiber-fluid slip of the last step (the reference velocity below it),
     which the restart must read back.
"""

import filecmp
import os
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


PROPERTIES = "constant/fiberCloudProperties"

CONTACTS = [
    ("caseParameters", "Lx", 2.5e-4), ("caseParameters", "Ly", 2.5e-4),
    ("caseParameters", "Lz", 2.5e-4), ("caseParameters", "Uwall", 2.5e-3),
    ("caseParameters", "nx", 4), ("caseParameters", "ny", 4),
    ("caseParameters", "nz", 4),
    (PROPERTIES, "fibers/length", 5e-5),
    (PROPERTIES, "fibers/diameter", 5e-6),
    (PROPERTIES, "initialFibers",
     "{ type random; number 200; seed 3; }"),
    (PROPERTIES, "contact",
     "{ type roughContact; roughness 2.5e-7; friction 0.3; "
     "lubrication reynolds; outerGap 1e-6; referenceVelocity 1e-7; "
     "forceScaleFactor 4; }"),
    (PROPERTIES, "magnetic",
     "{ type magneticCharges; H0 500; direction (0 0 1); "
     "magnetisation { type saturating; susceptibility 1000; "
     "saturation 1.7e6; } fieldTorque true; periodicShells 0; "
     "wallImages false; reflections 0; cutoff 6e-5; }"),
    (PROPERTIES, "bodyForce/type", "none"),
    (PROPERTIES, "history/interval", 10)]


def prepared(name, entries):
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "coupling/type", "twoWay")] + entries)
    set_linear_couette(case)
    return case


def restarted(name, entries):
    """Whether the files at 0.2 s of a run restarted at 0.1 s equal the
    uninterrupted run's; prints the comparison."""
    whole = run_solver(prepared(name + "Whole", entries))

    halves = prepared(name + "Halves", entries)
    set_entry(halves, "controlDict", "endTime", 0.1)
    run_solver(halves)
    set_entry(halves, "controlDict", "endTime", 0.2)
    set_entry(halves, "controlDict", "startFrom", "latestTime")
    run_solver(halves)

    compared, different = 0, []
    for root, _, files in os.walk(os.path.join(whole, "0.2")):
        for file in files:
            if file.endswith("_0_0"):
                continue
            a = os.path.join(root, file)
            b = os.path.join(halves, os.path.relpath(a, whole))
            compared += 1
            if not os.path.exists(b) or not filecmp.cmp(a, b, shallow=False):
                different.append(os.path.relpath(a, whole))
    old_times = [f for f in os.listdir(os.path.join(whole, "0.2"))
                 if f.endswith("_0")]
    ok = not different and compared > 10 and "U_0" in old_times
    print(f"restart, {name}: {compared} files at t = 0.2 compared (old-time "
          f"levels {sorted(old_times)}); different: {different or 'none'}: "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def main():
    results = [restarted("restart", []),
               restarted("restartContacts", CONTACTS)]
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
