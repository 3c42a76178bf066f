#!/usr/bin/python3
"""Test: two-way coupling stays stable where fibers are held.

A fiber held by a wall, a contact or lubrication does not follow the fluid,
so its drag on the cells it samples is a stiff exchange: taken explicitly
(drag rate K dt up to about 200 here) it diverged within 20 to 100 steps,
the fluid reaching many times the wall speed. The coupling takes the held
drag implicitly (fiberCloud::SU); these scenes must stay bounded:

  1. the rheology scene at the walls: 200 fibers, l/D = 10, volume
     fraction 0.5%, 0.68 mm box on 8^3 cells, rough contacts with
     lubrication, dt = 5 ms, 150 steps;
  2. a dense pack: 344 fibers, volume fraction 10%, 0.3 mm box on 8^3
     cells, lubrication, 50 steps.

Each: the fiber count is kept, no pair overlaps beyond the roughness, the
fibers' angular velocity over the second half of the run stays within
twice the shear rate (Jeffery's largest is below it; the random pack
starts with pairs inside the roughness, which spin apart first), the
fluid below the wall speed, the Courant number below 0.2, and the held
drag rate K dt exceeds 1 (the scene is beyond what the explicit exchange
survives).
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.foamFields import read_internal_field  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
ROUGHNESS_OVER_D = 0.05
CONTACT = ("{ type roughContact; roughness 5e-7; friction 0.3; "
           "frictionLaw coulomb; lubrication reynolds; outerGap 2e-6; "
           "referenceVelocity 3e-4; }")


def numbers(pattern, text):
    return np.array([float(g) for g in re.findall(pattern, text)])


def scene(name, box, number, steps):
    shear_rate = 3.0
    wall_speed = shear_rate * box
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [("caseParameters", n, box) for n in ("Lx", "Ly", "Lz")]
        + [("caseParameters", "Uwall", wall_speed),
           (PROPERTIES, "initialFibers",
            f"{{ type random; number {number}; seed 7; }}"),
           (PROPERTIES, "coupling/type", "twoWay"),
           (PROPERTIES, "contact", CONTACT),
           (PROPERTIES, "bodyForce/type", "none"),
           (PROPERTIES, "history/interval", 1000),
           ("controlDict", "deltaT", 0.005),
           ("controlDict", "endTime", 0.005 * steps),
           ("controlDict", "writeInterval", 0.005 * steps)])
    run_solver(case)
    with open(os.path.join(case, "log.fiberFoam")) as f:
        text = f.read()
    counts = numbers(r"fiberCloud: (\d+) fibers", text)
    spins = numbers(r"max \|omega\| ([-0-9.eE+]+)", text)
    gaps = numbers(r"smallest gap/D ([-0-9.eE+]+)", text)
    courant = numbers(r"Courant Number mean: \S+ max: ([-0-9.eE+]+)", text)
    stiffness = numbers(r"held drag rate K dt up to ([-0-9.eE+]+)", text)
    late_spin = spins[steps // 2:].max()
    end = f"{0.005 * steps:g}"
    U = read_internal_field(os.path.join(case, end, "U"))
    fluid = np.linalg.norm(U, axis=1).max() / wall_speed
    ok = (len(counts) == steps and counts.min() == counts.max() == number
          and gaps.min() > -ROUGHNESS_OVER_D
          and late_spin < 2 * shear_rate and fluid < 1
          and courant.max() < 0.2 and stiffness.max() > 1
          and np.all(np.isfinite(spins)))
    print(f"{name}: {len(counts)} steps, {int(counts[-1])} fibers, smallest "
          f"gap/D {gaps.min():.4f} (roughness {ROUGHNESS_OVER_D}), max "
          f"|omega| {late_spin:.3f} over the second half (shear rate"
          f" {shear_rate}), fluid "
          f"max |U| {fluid:.3f} of the wall speed, Courant up to "
          f"{courant.max():.3f}, held drag rate K dt up to "
          f"{stiffness.max():.3g}: {'PASS' if ok else 'FAIL'}")
    return ok


def fluid_alone(steps=400):
    """The same box with no fibers at diffusion number 155 (three PISO
    correctors): Couette flow must stay exact, no wall-normal velocity."""
    box, wall_speed = 6.8e-4, 3.0 * 6.8e-4
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs",
                                                     "heldFluidAlone"),
        [("caseParameters", n, box) for n in ("Lx", "Ly", "Lz")]
        + [("caseParameters", "Uwall", wall_speed),
           (PROPERTIES, "initialFibers", "{ type none; }"),
           ("controlDict", "endTime", 0.005 * steps),
           ("controlDict", "writeInterval", 0.005 * steps)])
    set_linear_couette(case)
    run_solver(case)
    U = read_internal_field(os.path.join(case, f"{0.005 * steps:g}", "U"))
    normal = np.abs(U[:, 2]).max() / wall_speed
    ok = normal < 1e-10
    print(f"fluid alone: {steps} steps, largest wall-normal velocity "
          f"{normal:.2e} of the wall speed (tolerance 1e-10): "
          f"{'PASS' if ok else 'FAIL'}")
    return ok


def main():
    results = [fluid_alone(), scene("heldAtWalls", 6.8e-4, 200, 150),
               scene("heldDensePack", 3e-4, 344, 50)]
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
