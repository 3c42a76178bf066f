#!/usr/bin/python3
"""Test: vorticityPotentialFoam restarts exactly, runs in parallel as it does
serially, and refuses what it cannot solve with a message that says why.

The forced shear box of validation/fluidCrossCheck on 12^3 cells:

  - restart, with each time scheme: run A goes 0 -> 0.02, run B goes
    0 -> 0.01, stops, and is restarted from 0.01; U, vorticity and the
    saved state at 0.02 must be identical (the state is the scheme's own:
    node vorticity and fluxes, and for SBDF2 the last step's as well);
  - parallel: the same run on 2 processes (decomposePar, mpirun,
    reconstructPar) must give U at 0.02 equal to the serial one, value for
    value;
  - bad input: a graded mesh, a wall moving out of its plane, a
    non-Newtonian fluid, a negative step limit, an unknown time scheme,
    and a saved state from another mesh each stop the solver, naming the
    cause; a misspelled key of system/vorticityPotentialDict draws a
    warning that names it, and the run goes on.
"""

import filecmp
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    check_refused, make_case, run_parallel, run_solver, set_linear_couette)
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, read_internal_field, run, set_entry, set_internal_field)

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "validation/fluidCrossCheck/case")
SOLVER = "vorticityPotentialFoam"


def prepared(name, cells=12):
    """The forced box from Couette flow, 10 steps per 0.01, without the
    fiber cloud (whose coupling refreshes the flow every step)."""
    case = make_case(TEMPLATE, os.path.join(HERE, "runs", name),
                     [("caseParameters", "nx", cells),
                      ("caseParameters", "ny", cells),
                      ("caseParameters", "nz", cells),
                      ("controlDict", "endTime", 0.02),
                      ("controlDict", "writeInterval", 0.01)])
    os.remove(os.path.join(case, "constant", "fiberCloudProperties"))
    set_linear_couette(case)
    centres = cell_centres(case)
    force = np.zeros_like(centres)
    force[:, 1] = 5 * np.exp(-((centres - 0.5)**2).sum(1) / 0.045)
    set_internal_field(os.path.join(case, "0", "bodyForce"), force)
    return case


def restart(scheme):
    cases = []
    for name in ("Whole", "Halves"):
        case = prepared(f"vpRestart{scheme}{name}")
        set_entry(case, "vorticityPotentialDict", "timeScheme", scheme)
        cases.append(case)
    whole, halves = cases
    run_solver(whole, SOLVER)
    set_entry(halves, "controlDict", "endTime", 0.01)
    run_solver(halves, SOLVER)
    set_entry(halves, "controlDict", "endTime", 0.02)
    set_entry(halves, "controlDict", "startFrom", "latestTime")
    run_solver(halves, SOLVER)

    files = ["U", "vorticity", "uniform/vorticityPotentialState"]
    different = [f for f in files if not filecmp.cmp(
        os.path.join(whole, "0.02", f), os.path.join(halves, "0.02", f),
        shallow=False)]
    ok = not different
    print(f"restart, {scheme}: {files} at t = 0.02 compared; different: "
          f"{different or 'none'}: {'PASS' if ok else 'FAIL'}")
    return ok


def parallel():
    serial = run_solver(prepared("vpSerial"), SOLVER)
    decomposed = prepared("vpParallel")
    set_entry(decomposed, "decomposeParDict", "numberOfSubdomains", 2)
    run_parallel(decomposed, 2, SOLVER)
    run(decomposed, "reconstructPar", "-latestTime")
    a, b = (read_internal_field(os.path.join(case, "0.02", "U"))
            for case in (serial, decomposed))
    difference = np.abs(a - b).max()
    ok = difference == 0
    print(f"parallel: 2 processes against serial, max |dU| = {difference:.3g}"
          f": {'PASS' if ok else 'FAIL'}")
    return ok


def graded(case):
    path = os.path.join(case, "system", "blockMeshDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("simpleGrading (1 1 1)", "simpleGrading (1 1 2)"))
    run(case, "blockMesh")


def wall_out_of_plane(case):
    set_entry(case, "0/U", "boundaryField/top/value", "uniform (1 0 0.1)")


def foreign_state(case):
    """The saved state of a 10^3 run placed in the 12^3 case's 0/."""
    other = run_solver(prepared("vpForeignState", cells=10), SOLVER)
    shutil.copytree(os.path.join(other, "0.01", "uniform"),
                    os.path.join(case, "0", "uniform"))


CASES = [
    ("graded mesh", graded, ["uniform"], None),
    ("wall moving out of its plane", wall_out_of_plane,
     ["top", "in their plane"], None),
    ("non-Newtonian fluid",
     lambda case: set_entry(case, "constant/transportProperties",
                            "transportModel", "CrossPowerLaw"),
     ["transportModel", "CrossPowerLaw", "Newtonian"], None),
    ("negative Courant limit",
     lambda case: set_entry(case, "vorticityPotentialDict", "maxCourant",
                            -1),
     ["maxCourant = -1", "must be positive"], None),
    ("unknown time scheme",
     lambda case: set_entry(case, "vorticityPotentialDict", "timeScheme",
                            "CrankNicolson"),
     ["timeScheme CrankNicolson", "RK4", "SBDF2"], None),
    ("saved state of another mesh", foreign_state,
     ["vorticity has 1100 node values", "1872"], None),
]


def misspelled():
    case = prepared("vpMisspelled")
    set_entry(case, "vorticityPotentialDict", "maxCourrant", 0.4)
    done = subprocess.run([SOLVER], cwd=case, capture_output=True, text=True)
    ok = done.returncode == 0 and \
        "keyword maxCourrant is unknown here" in done.stdout + done.stderr
    print(f"misspelled maxCourrant warned, the run goes on: "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def main():
    schemes = ("RK4", "SBDF2")
    failures = sum(not restart(scheme) for scheme in schemes)
    failures += not parallel()
    failures += not misspelled()
    for index, (name, change, words, command) in enumerate(CASES):
        case = prepared(f"vpBadInput{index}")
        change(case)
        failures += not check_refused(name, case, words, SOLVER, command)
    total = len(CASES) + len(schemes) + 2
    print(f"{total - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
