#!/usr/bin/python3
"""Summary of the jefferyOrbit tutorial: the fiber's measured period against
Jeffery's, and its angle in the flow-gradient plane against theory
(jefferyOrbit.png).

--check: exit non-zero unless the period is within 1e-3 of Jeffery's
(ctest)."""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.foamFields import read_dictionary_scalars  # noqa: E402
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, flow_gradient_angle, jeffery_angle, jeffery_period,
    measured_period, read_history)
from fiberfoam.verdict import Verdict  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--check", action="store_true",
                    help="exit non-zero when the tolerance is missed")
args = parser.parse_args()

params = read_dictionary_scalars("system/caseParameters")
gamma_dot = params["Uwall"] / params["Lz"]
fibers = read_dictionary_scalars("constant/fiberCloudProperties")
re = cox_aspect_ratio(fibers["length"] / fibers["diameter"])

history = read_history("postProcessing/fiberCloud/0/fiberHistory.dat")
t = history["t"]
angle = flow_gradient_angle(history)
period = measured_period(t, angle)
theory = jeffery_period(gamma_dot, re)
print(f"jefferyOrbit: l/D = {fibers['length'] / fibers['diameter']:g}, "
      f"re = {re:.4f}, gammaDot = {gamma_dot:g} 1/s")
print(f"jefferyOrbit: period {period:.6f} s, Jeffery {theory:.6f} s, "
      f"relative error {period / theory - 1:.2e}")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(t / theory, np.degrees(jeffery_angle(t, gamma_dot, re)), "k-",
        lw=2, alpha=0.4, label="Jeffery")
ax.plot(t / theory, np.degrees(angle), "r--", lw=1, label="fiberFoam")
ax.set_xlabel("t / T_J")
ax.set_ylabel("angle from the flow direction [deg]")
ax.set_title(f"Jeffery orbit, l/D = {fibers['length'] / fibers['diameter']:g}:"
             f" period error {period / theory - 1:.1e}")
ax.legend()
fig.tight_layout()
fig.savefig("jefferyOrbit.png", dpi=110)
print(f"jefferyOrbit: picture {os.path.abspath('jefferyOrbit.png')}; in "
      f"ParaView open VTK/fiberCloud/fiberCloud.vtk.series (rods) and "
      f"jefferyOrbit.foam (flow)")

verdict = Verdict("jefferyOrbit")
verdict.check("period error", abs(period / theory - 1), 1e-3,
              abs(period / theory - 1) <= 1e-3)
status = verdict.finish()
sys.exit(status if args.check else 0)
