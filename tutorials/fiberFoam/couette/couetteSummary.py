#!/usr/bin/python3
"""Summary of the couette tutorial: the plane-averaged velocity profile at
each write time against the start-up series, and the moving wall's mean
shear stress over nu*gammaDot. Writes couette.png.

--check: exit non-zero unless the profile is within 5e-3 U of the series at
every write time and the wall stress within 1e-3 of nu*gammaDot at the end
(ctest)."""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.couette import startup_velocity  # noqa: E402
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, read_dictionary_scalars, read_function_object,
    read_internal_field, time_directories)
from fiberfoam.verdict import Verdict  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--check", action="store_true",
                    help="exit non-zero when a tolerance is missed")
args = parser.parse_args()

params = read_dictionary_scalars("system/caseParameters")
h, U = params["Lz"], params["Uwall"]
nu = read_dictionary_scalars("constant/transportProperties")["nu"]
gamma_dot = U / h

z_cells = cell_centres(".")[:, 2]
levels, level_of_cell = np.unique(np.round(z_cells / h, 9),
                                  return_inverse=True)
z = levels * h

print(f"couette: h = {h:g} m, U = {U:g} m/s, nu = {nu:g} m2/s, "
      f"viscous time h^2/nu = {h * h / nu:g} s")
print(f"{'time [s]':>10} {'max |u - u_exact|/U':>22}")
profiles, errors = {}, []
for t in time_directories("."):
    ux = read_internal_field(os.path.join(t, "U"))[:, 0]
    mean = np.bincount(level_of_cell, ux) / np.bincount(level_of_cell)
    profiles[t] = mean
    error = np.abs(mean - startup_velocity(z, float(t), h, U, nu)).max() / U
    errors.append(error)
    print(f"{t:>10} {error:22.3e}")

stress = read_function_object(
    "postProcessing/topWallStress/0/surfaceFieldValue.dat")
ratio = stress[:, 1] / (nu * gamma_dot)  # tau_xz = nu du/dz at the wall
print(f"moving-wall tau_xz / (nu gammaDot) at t = {stress[-1, 0]:g} s:"
      f" {ratio[-1]:.6f} (1 when settled)")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
zf = np.linspace(0, h, 300)
shown = [t for t in profiles if float(t) in (0.005, 0.01, 0.02, 0.04, 0.1)]
for t in shown or list(profiles)[::4]:
    mean = profiles[t]
    line, = left.plot(startup_velocity(zf, float(t), h, U, nu) / U, zf / h,
                      lw=1)
    left.plot(mean / U, z / h, "o", ms=3, color=line.get_color(),
              label=f"t = {t} s")
left.set_xlabel("u / U  (lines: theory, dots: fiberFoam)")
left.set_ylabel("z / h")
left.legend(fontsize=8)
right.semilogy(stress[:, 0], ratio)
right.axhline(1, color="k", lw=0.5)
right.set_xlabel("t [s]")
right.set_ylabel(r"moving-wall stress / ($\nu\dot\gamma$)")
fig.suptitle("couette: the shear box started from rest")
fig.tight_layout()
fig.savefig("couette.png", dpi=110)
print(f"couette: picture {os.path.abspath('couette.png')}; "
      f"open {os.path.abspath('couette.foam')} in ParaView for the fields")

verdict = Verdict("couette")
verdict.check("largest profile error/U", max(errors), 5e-3,
              max(errors) <= 5e-3)
verdict.check("final moving-wall stress/(nu gammaDot) - 1",
              abs(ratio[-1] - 1), 1e-3, abs(ratio[-1] - 1) <= 1e-3)
status = verdict.finish()
sys.exit(status if args.check else 0)
