#!/usr/bin/python3
"""Summary of the magneticChains tutorial: how the fibers order in the field.

From the fiber history (every fiber, every 20 steps):
  - alignment: mean |z . e_H| of the axes (1/2 for isotropic axes, 1 when
    all are along the field);
  - chains: fibers joined end to end (the nearest ends of two fibers closer
    than 1.5 D, across the cyclic faces), grouped into clusters; printed as
    the number of clusters of two or more, the largest one and the share of
    fibers in chains.
Writes magneticChains.png.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.chains import chain_statistics, read_frames  # noqa: E402
from fiberfoam.foamFields import read_dictionary_scalars  # noqa: E402

box = read_dictionary_scalars("system/caseParameters")
fibers = read_dictionary_scalars("constant/fiberCloudProperties")
L = np.array([box["Lx"], box["Ly"]])
l, D = fibers["length"], fibers["diameter"]

times, centre, axis = read_frames(
    "postProcessing/fiberCloud/0/fiberHistory.dat")
n = centre.shape[1]

alignment, chains, largest, chained = [], [], [], []
print(f"magneticChains: {n} fibers, l = {l:g} m, D = {D:g} m")
print(f"{'t [s]':>7} {'mean |z.e_H|':>13} {'chains':>7} {'largest':>8} "
      f"{'in chains':>10}")
for k, t in enumerate(times):
    stats = chain_statistics(centre[k], axis[k], l, D, L)
    alignment.append(np.abs(axis[k][:, 2]).mean())
    chains.append(stats["chains"])
    largest.append(stats["largest"])
    chained.append(stats["share"])
    if k % max(1, len(times) // 10) == 0 or k == len(times) - 1:
        print(f"{t:7.2f} {alignment[-1]:13.3f} {chains[-1]:7d} "
              f"{largest[-1]:8d} {chained[-1]:10.0%}")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.plot(times, alignment)
left.axhline(0.5, color="k", lw=0.5, ls="--")
left.set_xlabel("t [s]")
left.set_ylabel("mean |z . e_H|")
left.set_ylim(0, 1.05)
right.plot(times, chains, label="chains (2 or more fibers)")
right.plot(times, largest, label="largest chain")
right.set_xlabel("t [s]")
right.set_ylabel("count")
right.legend()
fig.suptitle("magneticChains: fibers align with the field and join end to end")
fig.tight_layout()
fig.savefig("magneticChains.png", dpi=110)
print(f"magneticChains: picture {os.path.abspath('magneticChains.png')}; "
      "in ParaView open VTK/fiberCloud/fiberCloud.vtk.series")
