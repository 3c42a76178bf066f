#!/usr/bin/python3
"""Test: the processors exchange halos, not every fiber, and the
trajectories on 2, 4 and 8 of them equal the serial ones.

A sheared box at volume fraction 0.5 % (about 2600 fibers, l/D 10, l a
sixteenth of the box side) with contacts and magnetic charges cut off at
1.2 l, with wall images, the far pairs held over the sub-steps and only
the needing fibers sub-stepping. Decomposed (2 1 1), (2 1 2) and (2 2 2),
one-way coupled: every fiber's history equals serial to 1e-10 relative
(also at ten times the shear on (8 1 1), where pairs that may touch
within the step lie beyond the contact range, and with two fibers on
(4 1 1), two processors holding neither fibers nor a halo),
fibers cross processors, the bytes a processor receives per step and the
share of the other processors' fibers its halos hold fall with the
process count, and that share is below a half (gathering every fiber
would hold all).
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_parallel, run_solver, set_linear_couette,
    write_fiber_positions)
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
SIDE = 4e-4
LENGTH = 2.5e-5
TOLERANCE = 1e-10
DECOMPOSITIONS = {2: "(2 1 1)", 4: "(2 1 2)", 8: "(2 2 2)"}
MAGNETIC = ("{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation { type saturating; susceptibility 1000; "
            "saturation 1.7e6; } fieldTorque true; periodicShells 0; "
            f"wallImages true; cutoff {1.2 * LENGTH}; "
            f"nearRadius {0.8 * LENGTH}; }}")
# Two fibers 0.1 mm apart, cut off at 0.15 mm: no halo reaches the outer
# slabs of a (4 1 1) decomposition
SPARSE_MAGNETIC = ("{ type magneticCharges; H0 3000; direction (0 0 1); "
                   "magnetisation { type saturating; susceptibility 1000; "
                   "saturation 1.7e6; } fieldTorque true; "
                   "periodicShells 0; wallImages true; cutoff 1.5e-4; }")
CONTACT = ("{ type roughContact; roughness 1.25e-7; friction 0.3; "
           "frictionLaw coulomb; lubrication reynolds; outerGap 5e-7; }")
def run_case(n_procs, layout=None, uwall=1e-2, steps=10):
    """The scene on n_procs processors (decomposed as layout) for the
    given steps: its fibers' histories and the log's exchange figures."""
    name = (f"halo{'Fast' if uwall > 1e-2 else ''}_"
            f"{n_procs if n_procs > 1 else 'serial'}")
    entries = [("caseParameters", n, SIDE) for n in ("Lx", "Ly", "Lz")]
    entries += [("caseParameters", "Uwall", uwall),
                (PROPERTIES, "fibers/length", LENGTH),
                (PROPERTIES, "fibers/diameter", LENGTH / 10),
                (PROPERTIES, "initialFibers",
                 "{ type random; volumeFraction 0.005; seed 5; }"),
                (PROPERTIES, "contact", CONTACT),
                (PROPERTIES, "magnetic", MAGNETIC),
                (PROPERTIES, "bodyForce/type", "none"),
                (PROPERTIES, "particleInertia", "false"),
                ("controlDict", "deltaT", 4e-4),
                ("controlDict", "endTime", steps * 4e-4),
                ("controlDict", "writeInterval", steps * 4e-4),
                ("fvSolution", "solvers/p/tolerance", 1e-12)]
    if n_procs > 1:
        entries += [("decomposeParDict", "numberOfSubdomains", n_procs),
                    ("decomposeParDict", "coeffs/n",
                     layout or DECOMPOSITIONS[n_procs])]
    case = make_case(os.path.join(HERE, "fiberBox"),
                     os.path.join(HERE, "runs", name), entries)
    set_linear_couette(case)
    if n_procs > 1:
        run_parallel(case, n_procs)
    else:
        run_solver(case)
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    halos = [(float(b), float(s)) for b, s in re.findall(
        r"exchanges: (\S+) bytes received per processor .* held (\S+) of", log)]
    return read_history(os.path.join(
        case, "postProcessing/fiberCloud/0/fiberHistory.dat")), halos


def crossed_processors(history, n_fibers):
    """Whether a fiber crossed the mid-plane x or z (not by wrapping)."""
    crossed = False
    for c in ("x", "z"):
        v = history[c].reshape(-1, n_fibers) - 0.5 * SIDE
        step = np.abs(np.diff(v, axis=0)) < 0.25 * SIDE
        crossed |= bool(np.any((np.sign(v[1:]) != np.sign(v[:-1])) & step))
    return crossed


def difference(history, serial):
    """Largest difference of the histories relative to the largest
    component, by vector (position, axis, velocity, angular velocity)."""
    if history["t"].size != serial["t"].size or np.any(
            history["fiberId"] != serial["fiberId"]):
        return np.inf
    worst = 0
    for vector in ("", "axis_", "U_", "omega_"):
        columns = [f"{vector}{c}" for c in "xyz"]
        a = np.column_stack([history[c] for c in columns])
        b = np.column_stack([serial[c] for c in columns])
        worst = max(worst, np.abs(a - b).max() / np.abs(b).max())
    return worst


def fast_shear():
    """Ten times the shear on eight slabs: pairs that may touch within the
    step lie beyond the contact range, and must still be found."""
    serial, _ = run_case(1, uwall=0.1, steps=3)
    history, _ = run_case(8, "(8 1 1)", uwall=0.1, steps=3)
    worst = difference(history, serial)
    ok = worst <= TOLERANCE
    print(f"ten times the shear, 8 processors (8 1 1): max relative "
          f"difference from serial {worst:.2e} (tolerance {TOLERANCE:g}): "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def sparse():
    """Two fibers on four slabs: the outer two processors have neither
    fibers nor a halo, and still take part in every exchange."""
    histories = []
    for n_procs in (1, 4):
        entries = [(PROPERTIES, "magnetic", SPARSE_MAGNETIC),
                   (PROPERTIES, "bodyForce/type", "none"),
                   ("controlDict", "endTime", 0.02)]
        if n_procs > 1:
            entries += [("decomposeParDict", "numberOfSubdomains", 4),
                        ("decomposeParDict", "coeffs/n", "(4 1 1)")]
        case = make_case(os.path.join(HERE, "fiberBox"), os.path.join(
            HERE, "runs", f"haloSparse_{n_procs}"), entries)
        write_fiber_positions(case, [((0.45e-3, 0.5e-3, 0.5e-3), (1, 0, 1)),
                                     ((0.55e-3, 0.5e-3, 0.5e-3), (1, 0, 1))])
        set_linear_couette(case)
        try:
            if n_procs > 1:
                run_parallel(case, n_procs, timeout=120)
            else:
                run_solver(case)
        except RuntimeError as error:
            print(f"two fibers on (4 1 1): {n_procs} processes failed "
                  f"or hung: {str(error).splitlines()[0]}: FAIL")
            return False
        histories.append(read_history(os.path.join(
            case, "postProcessing/fiberCloud/0/fiberHistory.dat")))
    worst = difference(histories[1], histories[0])
    ok = worst <= TOLERANCE
    print(f"two fibers on (4 1 1), two processors without fibers or halo: "
          f"max relative difference from serial {worst:.2e} (tolerance "
          f"{TOLERANCE:g}): {'PASS' if ok else 'FAIL'}")
    return ok


def main():
    serial, _ = run_case(1)
    n_fibers = int(np.sum(serial["t"] == serial["t"][0]))
    failures = 0
    received, shares = {}, {}
    for n_procs in DECOMPOSITIONS:
        history, halos = run_case(n_procs)
        worst = difference(history, serial)
        same_rows = np.isfinite(worst)
        crossed = crossed_processors(history, n_fibers)
        received[n_procs] = np.mean([b for b, _ in halos]) if halos else 0
        share = max((s for _, s in halos), default=1)
        shares[n_procs] = share
        ok = same_rows and worst <= TOLERANCE and crossed and share < 0.5
        failures += not ok
        print(f"{n_procs} processors {DECOMPOSITIONS[n_procs]}: max relative "
              f"difference from serial {worst:.2e} (tolerance "
              f"{TOLERANCE:g}); fibers crossed processors {crossed}; "
              f"{received[n_procs]:.4g} bytes received per processor and "
              f"step, the halos at most {share:.3f} of the other "
              f"processors' fibers (tolerance 0.5): "
              f"{'PASS' if ok else 'FAIL'}")
    counts, held = list(received.values()), list(shares.values())
    falling = all(b < a for a, b in zip(counts, counts[1:])) and all(
        b < a for a, b in zip(held, held[1:]))
    failures += not falling
    bytes_list = ", ".join(f"{b:.4g}" for b in counts)
    share_list = ", ".join(f"{s:.3f}" for s in held)
    print(f"bytes received per processor ({bytes_list}) and the halos' "
          f"share ({share_list}) fall with the process count: "
          f"{'PASS' if falling else 'FAIL'}")
    failures += not fast_shear()
    failures += not sparse()
    print(f"{3 + len(DECOMPOSITIONS) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
