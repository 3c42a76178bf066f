#!/usr/bin/python3
"""Test: a serial run continued in parallel and back in serial equals the
uninterrupted serial run; a written time whose cloud files are incomplete
stops the run, naming what is missing.

tests/cases/fiberBox, six fibers, two-way coupled (solver tolerances
1e-12, as in tests/cases/parallel.py):

  1. Continuation: serial 0 -> 0.1 s, 'decomposePar -time 0.1',
     'mpirun -np 2' 0.1 -> 0.2 s, 'reconstructPar -time 0.2', serial
     0.2 -> 0.3 s. Every fiber's history (position, axis, velocities, each
     step) and the fluid U at 0.3 s must equal the uninterrupted serial
     0 -> 0.3 s run's within 1e-10 relative; each continuation reads its
     six fibers, none is placed again.
  2. Refusals: from a serial run written at 0.1 s, restarts with the
     cloud's coordinates deleted or empty, the whole lagrangian/ missing,
     one fiber field missing, the cloud's state (the fiber count) missing,
     and, decomposed, one processor's lagrangian/ missing, must each exit
     non-zero naming what is missing; fibers given at the start of a case
     (0/lagrangian) are read, not placed again.
"""

import os
import re
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    check_refused, make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import (  # noqa: E402
    read_internal_field, run, set_entry)
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = os.path.join(HERE, "runs")
PROPERTIES = "constant/fiberCloudProperties"
CLOUD = "lagrangian/fiberCloud"
TOLERANCE = 1e-10
MPIRUN = ["mpirun", "-np", "2", "fiberFoam", "-parallel"]


def prepared(name, end_time):
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(RUNS, name),
        [(PROPERTIES, "coupling/type", "twoWay"),
         ("fvSolution", "solvers/p/tolerance", 1e-12),
         ("controlDict", "endTime", end_time)])
    set_linear_couette(case)
    return case


def continue_to(case, end_time, command, log):
    set_entry(case, "controlDict", "endTime", end_time)
    run(case, *command, log=log)
    with open(os.path.join(case, log)) as f:
        return f.read()


def histories(case):
    """The fiber histories of every segment of a run, in time order, sorted
    by time and fiber."""
    root = os.path.join(case, "postProcessing", "fiberCloud")
    parts = [read_history(os.path.join(root, t, "fiberHistory.dat"))
             for t in sorted(os.listdir(root), key=float)]
    rows = {name: np.concatenate([p[name] for p in parts])
            for name in parts[0]}
    order = np.lexsort((rows["fiberId"], rows["t"]))
    return {name: column[order] for name, column in rows.items()}


def relative_difference(a, b, columns):
    x = np.column_stack([a[c] for c in columns])
    y = np.column_stack([b[c] for c in columns])
    return np.abs(x - y).max() / np.abs(x).max()


def continuation():
    whole = prepared("continuationWhole", 0.3)
    run_solver(whole)

    case = prepared("continuation", 0.1)
    logs = [continue_to(case, 0.1, ["fiberFoam"], "log.serial1")]
    run(case, "decomposePar", "-time", "0.1")
    per_processor = [fiber_count(os.path.join(case, f"processor{i}", "0.1"))
                     for i in range(2)]
    logs.append(continue_to(case, 0.2, MPIRUN, "log.parallel"))
    run(case, "reconstructPar", "-time", "0.2")
    logs.append(continue_to(case, 0.3, ["fiberFoam"], "log.serial2"))

    serial, continued = histories(whole), histories(case)
    if serial["t"].size != continued["t"].size or np.any(
            serial["fiberId"] != continued["fiberId"]) or np.any(
            np.abs(serial["t"] - continued["t"]) > 1e-12):
        print("continuation: the histories hold different rows: FAIL")
        return False
    worst = 0
    for group in (("x", "y", "z"), ("axis_x", "axis_y", "axis_z"),
                  ("U_x", "U_y", "U_z"), ("omega_x", "omega_y", "omega_z")):
        worst = max(worst, relative_difference(serial, continued, group))
    U_whole = read_internal_field(os.path.join(whole, "0.3", "U"))
    U_continued = read_internal_field(os.path.join(case, "0.3", "U"))
    fluid = np.abs(U_whole - U_continued).max() / np.abs(U_whole).max()
    read_back = all("Read 6 fibers" in log and "Placed" not in log
                    for log in logs[1:])
    ok = (worst <= TOLERANCE and fluid <= TOLERANCE and read_back
          and min(per_processor) > 0)
    print(f"continuation serial -> parallel -> serial: fibers at 0.1 s on "
          f"the processors {per_processor}; max relative difference from "
          f"the uninterrupted run: fibers {worst:.3e}, fluid U {fluid:.3e} "
          f"(tolerance {TOLERANCE:g}); every continuation read its 6 "
          f"fibers: {read_back}: {'PASS' if ok else 'FAIL'}")
    return ok


def fiber_count(time_dir):
    """Fibers in a written time's cloud (0 without coordinates)."""
    path = os.path.join(time_dir, CLOUD, "coordinates")
    if not os.path.exists(path):
        return 0
    with open(path) as f:
        body = f.read().split("}", 1)[1]
    return int(re.search(r"^(\d+)", body, re.M).group(1))


def copy_of(written, name):
    case = os.path.join(RUNS, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(written, case)
    set_entry(case, "controlDict", "endTime", 0.2)
    return case


def empty_coordinates(case):
    path = os.path.join(case, "0.1", CLOUD, "coordinates")
    with open(path) as f:
        header = f.read().split("}", 1)[0]
    with open(path, "w") as f:
        f.write(header + "}\n0\n(\n)\n")


def remove(*parts):
    def change(case):
        path = os.path.join(case, *parts)
        if not os.path.exists(path):
            raise RuntimeError(f"{path} was not written")
        (shutil.rmtree if os.path.isdir(path) else os.remove)(path)
    return change


REFUSALS = [
    ("coordinates deleted", remove("0.1", CLOUD, "coordinates"),
     ["records 6 fibers written, but 0 were read",
      "0.1/lagrangian/fiberCloud: 0 fibers read, no coordinates"]),
    ("coordinates empty", empty_coordinates,
     ["records 6 fibers written, but 0 were read",
      "0.1/lagrangian/fiberCloud: 0 fibers read"]),
    ("lagrangian/ missing at a later time", remove("0.1", "lagrangian"),
     ["records 6 fibers written, but 0 were read",
      "0.1/lagrangian/fiberCloud: 0 fibers read, no coordinates"]),
    ("a fiber field missing", remove("0.1", CLOUD, "omega"),
     ["holds 6 fibers", "not their fields", "omega"]),
    ("the cloud's state missing", remove("0.1", "uniform", "fiberCloudState"),
     ["fiberCloudState", "nFibers", "not written completely"]),
]


def given_at_start(written):
    """Fibers given at the start of a case (0/lagrangian, no run wrote 0)
    are read, not placed again."""
    case = copy_of(written, "continuationGiven")
    shutil.rmtree(os.path.join(case, "0", "lagrangian"), ignore_errors=True)
    shutil.move(os.path.join(case, "0.1", "lagrangian"),
                os.path.join(case, "0"))
    shutil.rmtree(os.path.join(case, "0.1"))
    log = continue_to(case, 0.005, ["fiberFoam"], "log.fiberFoam")
    ok = "Read 6 fibers given at the start" in log and "Placed" not in log
    print(f"fibers given at the start read, none placed: "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def refusals():
    written = prepared("continuationWritten", 0.1)
    run_solver(written)
    results = [given_at_start(written)]
    for index, (name, change, words) in enumerate(REFUSALS):
        case = copy_of(written, f"continuationRefused{index}")
        change(case)
        results.append(check_refused(name, case, words))

    case = copy_of(written, "continuationRefusedProcessor")
    run(case, "decomposePar", "-time", "0.1")
    n0 = fiber_count(os.path.join(case, "processor0", "0.1"))
    n1 = fiber_count(os.path.join(case, "processor1", "0.1"))
    remove("processor1", "0.1", "lagrangian")(case)
    results.append(n0 > 0 and n1 > 0 and check_refused(
        f"processor1's lagrangian/ missing ({n1} of 6 fibers)", case,
        [f"records 6 fibers written, but {n0} were read",
         "processor1/0.1/lagrangian/fiberCloud: 0 fibers read, no "
         "coordinates"],
        command=MPIRUN))
    return results


def main():
    try:
        results = [continuation()]
    except RuntimeError as error:
        print(f"continuation serial -> parallel -> serial: {error}\nFAIL")
        results = [False]
    results += refusals()
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
