#!/usr/bin/python3
"""Test: contacts between fibers and with the walls (roughContact).

  1. Two spanwise fibers (along y) in shear, 8 um apart in height (less
     than a diameter), the upper one behind, without lubrication: it must
     ride over the lower one, never overlapping deeper than the roughness,
     and leave it farther apart in height than they started (the
     irreversible shift of rough contacts; with lubrication on, it passes
     at 1.7 um and returns to 7.92 um, nearly reversibly).
     On two processors the same collision (across the processor boundary
     and the cyclic faces, through the contact halo) gives the serial
     trajectories to 1e-10.
  2. A dense random pack (volume fraction 10%, 344 fibers) under magnetic
     attraction (field along z, cut-off sums) with contacts (F_c times 4):
     no overlap deeper than the roughness over the run, no NaN, the fiber
     count conserved, and the field turns the fibers: the mean |z.e_H|
     rises from the first recorded frame (0.05 s) to the end (0.5 s) by
     0.03 to 0.12 (measured 0.464 -> 0.522, a rise of 0.058).
     In both, no friction force exceeds its Coulomb limit mu |F_n| (the
     cloud re-solves with lowered friction where it would).
  3. A dense pack under strong gravity, whose contacts need sub-steps: a
     fluid step that would need more sub-steps than allowed stops with the
     limit named and the step that would do. (Left to settle with the
     paper's F_c alone, that pack overlapped by 0.38 D at the bottom; F_c
     now takes at least a resting fiber's own load, but not the weight of
     the fibers above it.)
  4. A sheared pack at 1 % (subStepFibers needing against all): under half
     the fibers take the sub-steps (measured 19 %), and every position
     stays within 1e-3 of the largest displacement of the path where all
     fibers take them (measured 1.1e-5; sub-steps 0.8 times as long move
     them by 7e-4; before pairs within lubrication's reach took the
     sub-steps, 4.7e-3).
  5. The magnetic pack of 2. over 20 steps: the sub-steps are those of its
     stiffest fibers (23), while each sub-stepping fiber solves at the
     largest multiple of the sub-step within its own limit (12.6 times a
     step on average); its positions stay within 5e-2 of the largest
     displacement of the path where every fiber solves at every sub-step
     (measured 1.9e-2; with the stiffest fibers' sub-steps for all that
     take them, 1.3e-2). The sub-stepping fibers solve at 0.53 of the
     sub-steps (tolerance 0.75); in one run its cloud took 2.33 s against
     the every-fiber path's 4.37 s (not checked: timing).
  6. A flow starting up from rest in a tall gap (1.85 mm, walls 18.5 mm/s
     apart, 1 %): the contact search reaches by the fibers' motion
     relative to the fluid's own profile across the gap, not to the walls'
     Couette flow the fluid has not reached yet, so from the second step
     on it reaches at most 1.5 times as far as in the last (measured
     1.54, 1.38, 1.29 ... 1.28 l: 1.2; against the Couette flow 3.88,
     1.99, 1.34 ... 1.34 l, 2.9 times); on two processors, the gap's
     layers split between them, the reaches are the serial ones. Fibers
     at rest near the moving wall turn at its fluid's shear, not the
     walls' shear rate: the first step's overlap stays within 3
     roughnesses (measured 1.72; 4.59 with the walls' shear rate).
"""

import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_parallel, run_solver, set_linear_couette,
    write_fiber_positions)
from fiberfoam.foamFields import set_entry  # noqa: E402
from fiberfoam.jeffery import read_history  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
ROUGHNESS_OVER_D = 0.05
# The magnetic pack's rise of mean |z.e_H| over the run: about half and
# twice the measured 0.058
ALIGNMENT_RISE = (0.03, 0.12)
# The sheared dilute pack of 4.: its run, and the departure of the
# positions with sub-steps for the fibers that need them from those with
# sub-steps for all, over the largest displacement
SUB_STEP_END = 0.2
SUB_STEP_DEPARTURE = 1e-3
# The magnetic pack of 5. over its run: the share of the sub-steps at which
# its sub-stepping fibers solve, and its departure from every fiber at
# every sub-step, over the largest displacement (measured 0.53, 1.9e-2)
OWN_MULTIPLES_END = 0.1
OWN_MULTIPLES_SHARE = 0.75
OWN_MULTIPLES_DEPARTURE = 5e-2
# The start-up scene of 6.: the gap, and the most its contact search may
# reach from the second step on over the last step's
START_UP_GAP = 1.85e-3
START_UP_REACH = 1.5
# Its roughness over D, and the deepest overlap it may reach, in
# roughnesses (measured 1.72; with the walls' shear rate as the turning of
# fibers at rest near the moving wall, 4.59)
START_UP_ROUGHNESS_OVER_D = 0.05
START_UP_OVERLAP = 3
CONTACT = ("{ type roughContact; roughness %g; friction 0.3; "
           "frictionLaw coulomb; lubrication %s; outerGap %g; "
           "referenceVelocity %g; }")


def smallest_gaps(log):
    """Smallest gaps over D per step, fiber counts, and the largest
    friction over its Coulomb limit in the run. roughContact logs all
    three every step: a run without them is an error, not a pass."""
    with open(log) as f:
        text = f.read()
    gaps = [float(g) for g in re.findall(r"smallest gap/D ([-0-9.eE+]+)",
                                         text)]
    counts = [int(n) for n in re.findall(r"fiberCloud: (\d+) fibers", text)]
    friction = [float(r) for r in re.findall(
        r"largest friction/\(mu \|F_n\|\) ([-0-9.eE+]+)", text)]
    for name, found in (("contact: ... smallest gap/D", gaps),
                        ("fiberCloud: N fibers", counts),
                        ("contact: largest friction/(mu |F_n|)", friction)):
        if not found:
            raise ValueError(f"{log}: no '{name}' line")
    # np.max: a nan ratio fails the check, max() would skip it
    return np.array(gaps), counts, float(np.max(friction))


def collision_case(name):
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "contact", CONTACT % (5e-7, "none", 0, 1e-3)),
         (PROPERTIES, "bodyForce/type", "none"),
         ("controlDict", "endTime", 0.6)])
    write_fiber_positions(case, [((3.0e-4, 5e-4, 4.96e-4), (0, 1, 0)),
                                 ((2.7e-4, 5e-4, 5.04e-4), (0, 1, 0))])
    set_linear_couette(case)
    return case


def history(case):
    return read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))


def collision():
    case = run_solver(collision_case("collide"))
    gaps, _, friction = smallest_gaps(os.path.join(case, "log.fiberFoam"))
    h = history(case)
    # Separation in x by the minimum image across the cyclic faces
    x = h["x"].reshape(-1, 2)
    z = h["z"].reshape(-1, 2)
    dx = (x[:, 1] - x[:, 0] + 5e-4) % 1e-3 - 5e-4
    passed = dx[0] < 0 < dx[-1]
    dz0, dz1 = z[0, 1] - z[0, 0], z[-1, 1] - z[-1, 0]
    ok = (gaps.min() > -ROUGHNESS_OVER_D and passed and dz1 > dz0
          and gaps.min() < ROUGHNESS_OVER_D and friction <= 1 + 1e-6)
    print(f"collision in shear: smallest gap/D {gaps.min():.4f} (roughness"
          f" {ROUGHNESS_OVER_D}), upper fiber passed {passed}, height "
          f"difference {1e6 * dz0:.2f} -> {1e6 * dz1:.2f} um, friction up "
          f"to {friction:.4f} of mu |F_n|: "
          f"{'PASS' if ok else 'FAIL'}")

    parallel = history(run_parallel(collision_case("collideParallel"), 2))
    difference = max(
        np.abs(h[c] - parallel[c]).max() / np.abs(h[c]).max()
        for c in ("x", "z", "U_x", "U_z", "omega_y"))
    ok_parallel = difference < 1e-10
    print(f"collision on two processors: max relative difference "
          f"{difference:.2e} (tolerance 1e-10): "
          f"{'PASS' if ok_parallel else 'FAIL'}")
    return ok and ok_parallel


def pack(name, extra=()):
    entries = [
        ("caseParameters", "Lx", 2.5e-4), ("caseParameters", "Ly", 2.5e-4),
        ("caseParameters", "Lz", 2.5e-4), ("caseParameters", "Uwall", 0),
        ("caseParameters", "nx", 4), ("caseParameters", "ny", 4),
        ("caseParameters", "nz", 4),
        (PROPERTIES, "fibers/length", 5e-5),
        (PROPERTIES, "fibers/diameter", 5e-6),
        (PROPERTIES, "initialFibers",
         "{ type random; volumeFraction 0.1; seed 3; }"),
        (PROPERTIES, "contact", CONTACT % (2.5e-7, "reynolds", 1e-6, 2e-3)),
        (PROPERTIES, "bodyForce/g", "(0 0 -1000)"),
        (PROPERTIES, "history/interval", 10),
        ("controlDict", "endTime", 0.5),
        ("controlDict", "writeInterval", 0.25)] + list(extra)
    return make_case(os.path.join(HERE, "fiberBox"),
                     os.path.join(HERE, "runs", name), entries)


def magnetic_pack_case(name, extra=()):
    """The dense magnetised pack of 2., at rest without gravity."""
    magnetic = ("{ type magneticCharges; H0 500; direction (0 0 1); "
                "magnetisation { type saturating; susceptibility 1000; "
                "saturation 1.7e6; } fieldTorque true; periodicShells 0; "
                "wallImages false; reflections 0; cutoff 6e-5; }")
    contact = ("{ type roughContact; roughness 2.5e-7; friction 0.3; "
               "lubrication reynolds; outerGap 1e-6; referenceVelocity 1e-5;"
               " forceScaleFactor 4; }")
    return make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [("caseParameters", n, 1.5e-4) for n in ("Lx", "Ly", "Lz")]
        + [("caseParameters", n, 3) for n in ("nx", "ny", "nz")]
        + [("caseParameters", "Uwall", 0),
           (PROPERTIES, "fibers/length", 5e-5),
           (PROPERTIES, "fibers/diameter", 5e-6),
           (PROPERTIES, "initialFibers",
            "{ type random; volumeFraction 0.1; seed 3; }"),
           (PROPERTIES, "contact", contact),
           (PROPERTIES, "magnetic", magnetic),
           (PROPERTIES, "bodyForce/type", "none"),
           (PROPERTIES, "particleInertia", "false"),
           (PROPERTIES, "history/interval", 10),
           ("controlDict", "endTime", 0.5),
           ("controlDict", "writeInterval", 0.25)] + list(extra))


def magnetic_pack():
    case = run_solver(magnetic_pack_case("magPack"))
    gaps, counts, friction = smallest_gaps(
        os.path.join(case, "log.fiberFoam"))
    h = history(case)
    finite = all(np.all(np.isfinite(v)) for v in h.values())
    n = int(np.sum(h["t"] == h["t"][0]))
    aligned = np.abs(h["axis_z"][-n:]).mean()
    rise = aligned - np.abs(h["axis_z"][:n]).mean()
    turned = ALIGNMENT_RISE[0] <= rise <= ALIGNMENT_RISE[1]
    print(f"magnetic dense pack: mean |z.e_H| rises by {rise:.3f} "
          f"(tolerance {ALIGNMENT_RISE[0]:g} to {ALIGNMENT_RISE[1]:g}): "
          f"{'PASS' if turned else 'FAIL'}")
    ok = (gaps.min() > -ROUGHNESS_OVER_D and finite and counts
          and min(counts) == max(counts) and friction <= 1 + 1e-6
          and turned)
    print(f"magnetic dense pack: {counts[0]} fibers throughout "
          f"{len(set(counts)) == 1}, smallest gap/D {gaps.min():.4f} "
          f"(roughness {ROUGHNESS_OVER_D}), finite {finite}, mean |z.e_H| "
          f"{np.abs(h['axis_z'][:n]).mean():.2f} -> {aligned:.2f}, friction "
          f"up to {friction:.4f} of mu |F_n|: "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def too_stiff():
    case = pack("tooStiff", [(PROPERTIES, "maxSubCycles", 2)])
    result = subprocess.run(["fiberFoam"], cwd=case, capture_output=True,
                            text=True, timeout=300)
    output = result.stdout + result.stderr
    ok = result.returncode != 0 and "maxSubCycles" in output \
        and "cloud needs a step below" in output \
        and "contacts' stiffness" in output
    print(f"too stiff for the step: exit {result.returncode}, message "
          f"names the limit {ok}: {'PASS' if ok else 'FAIL'}")
    return ok


def only_needing_sub_steps():
    """A sheared dilute pack: the fibers that need sub-steps take them."""
    histories, taken = [], []
    for fibers in (("needing", 1), ("all", 1), ("all", 0.8)):
        case = pack(f"subStep_{fibers[0]}{fibers[1]}", [
            ("caseParameters", "Uwall", 5e-4),
            (PROPERTIES, "contact",
             CONTACT % (2.5e-7, "reynolds", 1e-6, 1e-4)),
            (PROPERTIES, "initialFibers",
             "{ type random; volumeFraction 0.01; seed 3; }"),
            (PROPERTIES, "bodyForce/type", "none"),
            (PROPERTIES, "history/interval", 1),
            (PROPERTIES, "subStepFibers", fibers[0]),
            (PROPERTIES, "subStepFraction", fibers[1]),
            ("controlDict", "endTime", SUB_STEP_END)])
        run_solver(case)
        histories.append(history(case))
        with open(os.path.join(case, "log.fiberFoam")) as f:
            taken.append([(int(k), int(n)) for k, n in re.findall(
                r"taken by (\d+) of (\d+) fibers", f.read())])
    needing, every, finer = histories
    n = int(np.sum(every["t"] == every["t"][0]))

    def distance(a, b):
        # Across the cyclic faces (the box side 0.25 mm) to the nearest
        d = np.column_stack([a[:, c] - b[:, c] for c in range(3)])
        d[:, :2] -= 2.5e-4 * np.round(d[:, :2] / 2.5e-4)
        return np.linalg.norm(d, axis=1)

    def positions(h, rows=slice(None)):
        return np.column_stack([h[c][rows] for c in ("x", "y", "z")])

    moved = distance(positions(every, slice(-n, None)),
                     positions(every, slice(None, n))).max()
    departure = distance(positions(needing), positions(every)).max()
    finer_steps = distance(positions(finer), positions(every)).max()
    fraction = max(k / n for k, n in taken[0]) if taken[0] else 1
    ok = (bool(taken[0]) and not taken[1] and fraction < 0.5
          and departure < SUB_STEP_DEPARTURE * moved)
    print(f"sub-steps for the fibers that need them: taken by at most "
          f"{fraction:.0%} of the fibers (tolerance 50 %); positions within "
          f"{departure / moved:.2e} of the largest displacement of the "
          f"every-fiber path (tolerance {SUB_STEP_DEPARTURE:g}; sub-steps "
          f"0.8 times as long move them by {finer_steps / moved:.2e}): "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def own_multiples():
    """The magnetic pack: each sub-stepping fiber at its own multiple of
    the sub-step, against every fiber at every sub-step."""
    histories, logs = [], []
    for fibers in ("needing", "all"):
        case = run_solver(magnetic_pack_case(f"ownMultiples_{fibers}", [
            (PROPERTIES, "subStepFibers", fibers),
            (PROPERTIES, "history/interval", 1),
            ("controlDict", "endTime", OWN_MULTIPLES_END)]))
        histories.append(history(case))
        with open(os.path.join(case, "log.fiberFoam")) as f:
            logs.append(f.read())
    needing, every = histories
    n = int(np.sum(every["t"] == every["t"][0]))

    def positions(h, rows=slice(None)):
        return np.column_stack([h[c][rows] for c in ("x", "y", "z")])

    moved = np.linalg.norm(positions(every, slice(-n, None))
                           - positions(every, slice(None, n)), axis=1).max()
    departure = np.linalg.norm(positions(needing) - positions(every),
                               axis=1).max()
    # Sub-steps and the sub-stepping fibers' mean solves, each step
    steps = [(int(k), float(m)) for k, m in re.findall(
        r"(\d+) sub-steps, down to .*\(solving ([0-9.eE+-]+) times", logs[0])]
    share = (sum(m for _, m in steps) / sum(k for k, _ in steps)
             if steps else 1)
    ok = (share < OWN_MULTIPLES_SHARE
          and departure < OWN_MULTIPLES_DEPARTURE * moved)
    print(f"own multiples of the sub-step: the sub-stepping fibers solve at "
          f"{share:.2f} of the sub-steps (tolerance {OWN_MULTIPLES_SHARE:g}); "
          f"positions within {departure / moved:.2e} of the largest "
          f"displacement of the every-fiber path (tolerance "
          f"{OWN_MULTIPLES_DEPARTURE:g}): {'PASS' if ok else 'FAIL'}")
    return ok


def start_up_reaches(name, extra=()):
    """The tall gap from rest: the contact search's reach [l] per step, and
    the smallest gap over the roughness."""
    side = 8e-5
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [("caseParameters", "Lx", side), ("caseParameters", "Ly", side),
         ("caseParameters", "Lz", START_UP_GAP),
         ("caseParameters", "Uwall", 10 * START_UP_GAP),
         ("caseParameters", "nx", 2), ("caseParameters", "ny", 2),
         ("caseParameters", "nz", 32),
         (PROPERTIES, "fibers/length", 2e-5),
         (PROPERTIES, "fibers/diameter", 2e-6),
         (PROPERTIES, "initialFibers",
          "{ type random; volumeFraction 0.01; seed 3; }"),
         (PROPERTIES, "contact",
          CONTACT % (START_UP_ROUGHNESS_OVER_D * 2e-6, "reynolds", 1e-6, 0)),
         (PROPERTIES, "bodyForce/type", "none"),
         ("controlDict", "endTime", 0.03),
         ("controlDict", "writeInterval", 1000)] + list(extra))
    if extra:
        run_parallel(case, 2)
    else:
        run_solver(case)
    log = os.path.join(case, "log.fiberFoam")
    with open(log) as f:
        reaches = [float(r) for r in re.findall(
            r"search out to ([0-9.eE+-]+) l", f.read())]
    return reaches, smallest_gaps(log)[0].min() / START_UP_ROUGHNESS_OVER_D


def start_up():
    """A tall gap starting up from rest: the search stays short, and two
    processors splitting the gap's layers search alike."""
    reaches, gap = start_up_reaches("startUp")
    split, _ = start_up_reaches(
        "startUp_2", [("decomposeParDict", "numberOfSubdomains", 2),
                      ("decomposeParDict", "coeffs/n", "(1 1 2)")])
    ratio = max(reaches[1:]) / reaches[-1] if len(reaches) > 2 else np.inf
    ok = (bool(ratio <= START_UP_REACH) and split == reaches
          and gap > -START_UP_OVERLAP)
    print(f"start-up in a {1e3 * START_UP_GAP:g} mm gap: the contact search "
          f"out to {', '.join(f'{r:.3g}' for r in reaches)} l, from the "
          f"second step at most {ratio:.3g} times the last (tolerance "
          f"{START_UP_REACH:g}); on two processors "
          f"{'the same' if split == reaches else split}; overlaps at most "
          f"{max(-gap, 0):.3g} roughnesses (tolerance {START_UP_OVERLAP:g}): "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def main():
    results = [collision(), magnetic_pack(), too_stiff(),
               only_needing_sub_steps(), own_multiples(), start_up()]
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
