#!/usr/bin/python3
"""Test: a run stopped and restarted from a written time reaches the same
state as an uninterrupted one, bit for bit.

tests/cases/fiberBox, two-way coupled with gravity, backward time scheme:
run A goes 0 -> 0.2 s; run B goes 0 -> 0.1 s, stops, and is restarted from
0.1 s to 0.2 s. The files at 0.2 s (fluid U, p, phi, the old-time levels
U_0 and phi_0 the next step uses, every lagrangian fiber field) must be
identical. The deepest levels (U_0_0, phi_0_0) are written only so that a
restart rebuilds the chain of old times; their values are replaced before
use, so they are not compared.
"""

import filecmp
import os
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def prepared(name):
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [("constant/fiberCloudProperties", "coupling/type", "twoWay")])
    set_linear_couette(case)
    return case


def main():
    whole = run_solver(prepared("restartWhole"))

    halves = prepared("restartHalves")
    set_entry(halves, "controlDict", "endTime", 0.1)
    run_solver(halves)
    set_entry(halves, "controlDict", "endTime", 0.2)
    set_entry(halves, "controlDict", "startFrom", "latestTime")
    run_solver(halves)

    compared, different = 0, []
    for root, _, files in os.walk(os.path.join(whole, "0.2")):
        for name in files:
            if name.endswith("_0_0"):
                continue
            a = os.path.join(root, name)
            b = os.path.join(halves, os.path.relpath(a, whole))
            compared += 1
            if not os.path.exists(b) or not filecmp.cmp(a, b, shallow=False):
                different.append(os.path.relpath(a, whole))
    old_times = [f for f in os.listdir(os.path.join(whole, "0.2"))
                 if f.endswith("_0")]
    ok = not different and compared > 10 and "U_0" in old_times
    print(f"restart: {compared} files at t = 0.2 compared (old-time levels "
          f"{sorted(old_times)}); different: {different or 'none'}: "
          f"{'PASS' if ok else 'FAIL'}")
    print(f"{int(ok)} passed, {int(not ok)} failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
