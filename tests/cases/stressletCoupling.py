#!/usr/bin/python3
"""Test: with stresslet coupling the walls measure the bulk viscosity.

A dilute suspension of non-magnetic, inertia-free fibers (tests/cases/
fiberBox, 0.5 mm box, 8^3 cells, 60 fibers of l/D = 10 placed at random,
phi = 0.38 %), two-way coupled, from settled Couette flow over about one
Jeffery period. The particle viscosity eta_eff/eta - 1 of the bulk stress
(Batchelor's, stress.dat) and of each wall's shear traction are compared
over the run's second half:

  stresslet true: each fiber's stresslet goes to the fluid as force
    dipoles (first moment -S); both walls must agree with the bulk within
    1 % of its particle part;
  stresslet false: a force- and torque-free fiber gives the fluid nothing,
    and the walls must miss most of the bulk's particle part (below a
    quarter of it);
  a field-held fiber (one fiber at K/K_c = 2.8, the field along the
    gradient), stresslet true: its stresslet and its field couple, given to
    the fluid as a pure couple, make both walls read the bulk within 1 %
    of its particle part (a single force pair for the torque gave the
    walls a stresslet as large as the couple: 17 % too much).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver, set_linear_couette  # noqa
from fiberfoam.rheology import steady_viscosity  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"


HELD = ("{ type magneticCharges; H0 1000; direction (0 0 1); "
        "magnetisation { type constant; M 3e4; } fieldTorque true; "
        "periodicShells 0; wallImages false; }")


def run(stresslet, held=False):
    name = "stresslet" + ("On" if stresslet else "Off") + \
        ("Held" if held else "")
    scene = [(PROPERTIES, "initialFibers/number", 1),
             (PROPERTIES, "magnetic", HELD),
             ("caseParameters", "Lx", 1e-3), ("caseParameters", "Ly", 1e-3),
             ("caseParameters", "Lz", 1e-3),
             ("caseParameters", "Uwall", 1e-2)] if held else []
    case = make_case(
        os.path.join(HERE, "fiberBox"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "coupling/type", "twoWay"),
         (PROPERTIES, "coupling/stresslet", str(stresslet).lower()),
         (PROPERTIES, "bodyForce/type", "none"),
         (PROPERTIES, "particleInertia", "false"),
         (PROPERTIES, "initialFibers/type", "random"),
         (PROPERTIES, "initialFibers/number", 60),
         (PROPERTIES, "initialFibers/seed", 3),
         (PROPERTIES, "history/fibers", "(0)"),
         ("caseParameters", "Lx", 5e-4), ("caseParameters", "Ly", 5e-4),
         ("caseParameters", "Lz", 5e-4), ("caseParameters", "Uwall", 5e-3),
         ("controlDict", "endTime", 4.0),
         ("controlDict", "writeInterval", 4.0)] + scene)
    set_linear_couette(case)
    run_solver(case)
    return steady_viscosity(case, start=1.0)


def main():
    failures = 0
    for stresslet, held in ((True, False), (False, False), (True, True)):
        r = run(stresslet, held)
        bulk, bulk_error = r["bulk"]
        part = bulk - 1
        print(f"stresslet {str(stresslet).lower()}"
              f"{', a field-held fiber' if held else ''}: bulk eta_eff/eta - 1 = "
              f"{part:.4e} +- {bulk_error:.1e}")
        for wall in ("wallBottom", "wallTop"):
            value, error = r[wall]
            ratio = (value - 1) / part
            ok = abs(ratio - 1) <= 0.01 if stresslet else abs(ratio) < 0.25
            failures += not ok
            print(f"  {wall}: eta_eff/eta - 1 = {value - 1:.4e} +- "
                  f"{error:.1e}, {ratio:.4f} of the bulk's (tolerance "
                  f"{'|. - 1| <= 0.01' if stresslet else '|.| < 0.25'}): "
                  f"{'PASS' if ok else 'FAIL'}")
        ok = part > 0
        failures += not ok
        print(f"  the fibers thicken the suspension: {'PASS' if ok else 'FAIL'}")
    print(f"{9 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
