#!/usr/bin/python3
"""Test: a written time whose cloud files are incomplete stops the run,
naming what is missing; fibers are placed only at the start of a case.

tests/cases/fiberBox, six fibers, two-way coupled: from a serial run
written at 0.1 s, restarts with the cloud's coordinates deleted or empty,
the whole lagrangian/ missing, one fiber field missing, the cloud's state
(the fiber count) missing, and, decomposed, one processor's lagrangian/
missing, must each exit non-zero naming what is missing; fibers given at
the start of a case (0/lagrangian) are read, not placed again.
"""

import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    check_refused, make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import run, set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = os.path.join(HERE, "runs")
PROPERTIES = "constant/fiberCloudProperties"
CLOUD = "lagrangian/fiberCloud"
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
    results = refusals()
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
