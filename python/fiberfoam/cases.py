"""Prepare and run copies of a template case."""

import os
import shutil

from .foamFields import run, set_entry


def make_case(template, case, entries=(), skip=()):
    """Copy template to case (replacing it), without its results and the
    names in skip, restore 0/ from 0.orig/, set the (dictionary, entry,
    value) triples and run blockMesh."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(template, case, ignore=shutil.ignore_patterns(
        "0", "[1-9]*", "0.[0-9]*", "processor*", "postProcessing", "VTK",
        "log.*", "polyMesh", *skip))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    for dictionary, entry, value in entries:
        set_entry(case, dictionary, entry, value)
    run(case, "blockMesh")
    return case


def write_fiber_positions(case, fibers):
    """constant/fiberPositions, for initialFibers fromFile, with the given
    (centre, axis) pairs of 3-sequences."""
    rows = "".join(f"    (({c[0]} {c[1]} {c[2]}) ({a[0]} {a[1]} {a[2]}))\n"
                   for c, a in fibers)
    with open(os.path.join(case, "constant/fiberPositions"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; "
                f"object fiberPositions; }}\nfibers\n(\n{rows});\n")


def run_solver(case, solver="fiberFoam"):
    run(case, solver)
    return case


def run_parallel(case, n_procs, solver="fiberFoam", timeout=None):
    """decomposePar, then the solver on n_procs processes (more than the
    machine's cores oversubscribe them); with a timeout [s], mpirun stops
    the job after it (a run that hangs fails)."""
    run(case, "decomposePar", "-force")
    over = ["--oversubscribe"] if n_procs > (os.cpu_count() or 1) else []
    limit = ["--timeout", str(timeout)] if timeout else []
    run(case, "mpirun", *over, *limit, "-np", str(n_procs), solver,
        "-parallel", log="log." + solver)
    return case


def check_refused(name, case, words, solver="fiberFoam", command=None):
    """Run the solver (or command) in case; it must exit non-zero with every
    word of words in its output. Prints a PASS/FAIL line; returns True on
    PASS."""
    import subprocess

    result = subprocess.run(command or [solver], cwd=case,
                            capture_output=True, text=True, timeout=300)
    output = result.stdout + result.stderr
    missing = [w for w in words if w not in output]
    ok = result.returncode != 0 and not missing
    print(f"{name}: exit {result.returncode}"
          f"{', missing ' + str(missing) if missing else ''}: "
          f"{'PASS' if ok else 'FAIL'}")
    if not ok:
        print("    " + "\n    ".join(output.splitlines()[-12:]))
    return ok


def set_linear_couette(case):
    """Start from the settled Couette profile u = Uwall z/Lz (0/U)."""
    import numpy as np

    from .foamFields import (cell_centres, read_dictionary_scalars,
                             set_internal_field)

    params = read_dictionary_scalars(
        os.path.join(case, "system", "caseParameters"))
    z = cell_centres(case)[:, 2]
    u = np.zeros((z.size, 3))
    u[:, 0] = params["Uwall"] * z / params["Lz"]
    set_internal_field(os.path.join(case, "0", "U"), u)
