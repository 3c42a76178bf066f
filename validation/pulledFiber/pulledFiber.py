#!/usr/bin/python3
"""Validation: a fiber pulled by a constant force, along and across its axis.

One fiber (l = 100 um, l/D = 10) at the centre of a still 1 mm box, pulled
along x by buoyant gravity F = (rho_p - rho) V g, with its axis along x
(parallel) or along y (perpendicular). In unbounded fluid its velocity is
v0 = F/(6 pi eta a X_A) or F/(6 pi eta a Y_A).

  One-way coupled the fluid stays still: |v/v0 - 1| (tolerance 1%).
  Two-way coupled the box's own response moves the fiber too: its force's
  periodic images and the no-slip walls give the fluid at the fiber the
  regular velocity G F of the box's Stokeslet (fiberfoam.boxStokeslet:
  the plane-averaged flow F z (L - z)/(eta L Lx Ly), 6 to 9% of v0 in the
  1 mm box, and the lateral modes, which take back all but 0.3% of it;
  its Faxen coefficient at mid-gap is checked), so the reference is
  v0 + G F. What is left is the fiber sampling its own disturbance
  (self-induced velocity): tabled over five meshes of the 1 mm box (l/dx
  0.4 to 1.6) and four of a 2.4 mm box with l/dx <= 0.5 (0.21 to 0.5),
  the fiber at a cell vertex (its kernel spread over 8 cells) and at a
  cell centre (mostly one). Checked: its ratio to l/dx within 25% over
  the large box's meshes (at a vertex linear; at a centre it falls
  slowly with l/dx), the same at a vertex in both boxes (within 10%: the
  box's share is in the reference), and within TOLERANCE for
  l/dx <= RULE: 0.17 to 0.77 l/dx on fiberFoam (parallel at a vertex to
  perpendicular at a centre), 0.12 to 0.28 l/dx on
  vorticityPotentialFoam (SBDF2), so that l/dx 0.5 gives up to 32% and
  14%. The point-force coupling has no correction for it yet.

Writes pulledFiber.png and ends with the verdict line.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.boxStokeslet import (  # noqa: E402
    faxen_check, regular_velocity)
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, write_fiber_positions)
from fiberfoam.foamFields import read_dictionary_scalars  # noqa: E402
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, read_history, resistance)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
RULE = 0.5          # two-way: l/dx at most this keeps the error below
TOLERANCE = {"fiberFoam": 0.35,  # this (the fiber's self-induced
             "vorticityPotentialFoam": 0.15}  # velocity)
LARGE_BOX = 2.4e-3  # 24 l: four meshes with l/dx <= RULE
PLACES = ("vertex", "centre")
MAX_DIFFUSION = 25  # nu dt/dx^2 above ~100 made PISO unstable with the
                    # concentrated force on the 32^3 mesh


def expected(case, axis, z):
    """v0, the box's regular velocity G F and its plane-averaged part at
    the fiber's height, and l/dx."""
    fibers = read_dictionary_scalars(os.path.join(case, PROPERTIES))
    transport = read_dictionary_scalars(
        os.path.join(case, "constant/transportProperties"))
    box = read_dictionary_scalars(
        os.path.join(case, "system/caseParameters"))
    l, D = fibers["length"], fibers["diameter"]
    rho, eta = transport["rho"], transport["rho"] * transport["nu"]
    F = (fibers["density"] - rho) * np.pi * D**2 * l / 4 * 50.0
    re = cox_aspect_ratio(l / D)
    XA, YA, _ = resistance(re)
    v0 = F / (6 * np.pi * eta * 0.5 * l * (XA if axis == "parallel" else YA))
    L = box["Lz"]
    u_plane = F * z * (L - z) / (eta * L * box["Lx"] * box["Ly"])
    u_box = F * regular_velocity(box["Lx"], box["Ly"], L, z, eta)
    return v0, u_box, u_plane, l / (L / box["nz"])


def end_time(L):
    """0.05 s in the 1 mm box: 50 of the plane flow's settling times
    L^2/(pi^2 nu); the same number in a larger box."""
    return 0.05 * (L / 1e-3) ** 2


def delta_t(cells, L=1e-3, nu=1e-4):
    """The case's 1 ms, or less where the diffusion number would exceed
    MAX_DIFFUSION (a divisor of the run)."""
    end = end_time(L)
    steps = max(round(end / 1e-3), int(np.ceil(
        end * MAX_DIFFUSION ** -1 * nu / (L / cells) ** 2)))
    return end / steps


def centre_of(place, cells, L):
    """The fiber's centre next to the box's: at a cell vertex or at a cell
    centre, where its kernel samples 8 cells evenly or mostly one (the
    least and the most of its own disturbance)."""
    dx = L / cells
    if place == "vertex":
        return [round(0.5 * cells) * dx + o * L for o in (1e-3, 2e-3, 0)]
    return [(np.floor(0.5 * cells) + 0.5) * dx] * 3


def run_fiber(axis, coupling, cells, solver="fiberFoam", L=1e-3,
              place="vertex"):
    name = f"{solver}_{axis}_{coupling}_{cells}" \
        + ("" if L == 1e-3 else f"_box{L * 1e3:g}mm") \
        + ("" if place == "vertex" else "_" + place)
    case = make_case(
        os.path.join(HERE, "case"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "history/fibers", "all"),
         ("controlDict", "deltaT", delta_t(cells, L)),
         ("controlDict", "endTime", end_time(L))]
        + [("caseParameters", n, cells) for n in ("nx", "ny", "nz")]
        + [("caseParameters", n, L) for n in ("Lx", "Ly", "Lz")])
    direction = (1, 0, 0) if axis == "parallel" else (0, 1, 0)
    write_fiber_positions(case, [(centre_of(place, cells, L), direction)])
    from fiberfoam.foamFields import set_entry
    set_entry(case, PROPERTIES, "coupling/type", coupling)
    run_solver(case, solver)
    history = read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    return case, history["t"], history["U_x"], history["z"][0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--meshes", type=int, nargs="+",
                        default=(4, 6, 8, 12, 16))
    parser.add_argument("--large-box-meshes", type=int, nargs="+",
                        default=(5, 6, 8, 12))
    args = parser.parse_args()
    result = Verdict("pulledFiber")
    runs = [(cells, 1e-3) for cells in args.meshes] \
        + [(cells, LARGE_BOX) for cells in args.large_box_meshes]

    print("one-way coupled (fluid at rest)")
    worst_one_way = 0
    for axis in ("parallel", "perpendicular"):
        case, t, u, z = run_fiber(axis, "oneWay", args.meshes[0])
        v0, _, _, _ = expected(case, axis, z)
        error = abs(u[-1] / v0 - 1)
        worst_one_way = max(worst_one_way, error)
        print(f"  {axis:>13}: v = {u[-1]:.6e} m/s, v0 = {v0:.6e} m/s, "
              f"error {error:.2e}")

    print("\ntwo-way coupled: error against v0 + G F (G the box's "
          "regular Stokeslet; its plane-averaged part u_plane alone was "
          "the earlier reference), the fiber at a cell vertex and at a "
          "cell centre")
    print(f"{'solver':>22} {'axis':>13} {'box [mm]':>8} {'cells':>6} "
          f"{'l/dx':>6} {'G F/v0':>8} {'u_plane/v0':>11} {'vertex':>9} "
          f"{'centre':>9}   (G F, u_plane at the centre)")
    table = []
    for solver in ("fiberFoam", "vorticityPotentialFoam"):
        for axis in ("parallel", "perpendicular"):
            for cells, L in runs:
                errors = []
                for place in PLACES:
                    case, t, u, z = run_fiber(axis, "twoWay", cells, solver,
                                              L, place)
                    v0, u_box, u_plane, l_dx = expected(case, axis, z)
                    errors.append(u[-1] / (v0 + u_box) - 1)
                table.append((solver, axis, L, l_dx, errors))
                print(f"{solver:>22} {axis:>13} {L * 1e3:8.1f} {cells:6d} "
                      f"{l_dx:6.2f} {u_box / v0:8.4f} {u_plane / v0:11.4f} "
                      f"{errors[0]:9.2e} {errors[1]:9.2e}")
    within = {solver: [max(map(abs, e)) for s, _, _, l_dx, e in table
                       if s == solver and l_dx <= RULE + 1e-9]
              for solver in ("fiberFoam", "vorticityPotentialFoam")}
    # The error over l/dx, for each solver, axis and place: constant
    # along the large box's meshes (linear in l/dx), and at the vertex
    # (mid-gap in both boxes) the same in the 1 mm box: the box's share is
    # in the reference, not in the error (a cell centre of the 4-cell box
    # lies 1.5 cells from a wall, whose discrete effect adds to it)
    slopes = {}
    for solver, axis, L, l_dx, errors in table:
        for place, e in zip(PLACES, errors):
            slopes.setdefault((solver, axis, place, L), []).append(
                e / l_dx)
    spread = max(max(v) / min(v) for k, v in slopes.items()
                 if k[3] == LARGE_BOX)
    boxes = max(abs(v[0] / np.mean(slopes[k[:3] + (LARGE_BOX,)]) - 1)
                for k, v in slopes.items()
                if k[3] == 1e-3 and k[2] == "vertex")
    print("\nerror / (l/dx) over the large box's meshes (mean):")
    for k, v in slopes.items():
        if k[3] == LARGE_BOX:
            print(f"  {k[0]:>22} {k[1]:>13} {k[2]:>7}: {np.mean(v):.3f}"
                  f" (spread {max(v) / min(v):.3f}); 1 mm box at l/dx "
                  f"{table[0][3]:g}: "
                  f"{slopes[k[:3] + (1e-3,)][0]:.3f}")
    print(f"\nmesh rule: l/dx <= {RULE} keeps the two-way error within "
          + " and ".join(f"{t:.0%} ({s})" for s, t in TOLERANCE.items())
          + " wherever the fiber lies in its cell (it samples its own "
          "disturbance, most at a cell centre; the error grows about "
          "linearly with l/dx)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for axis, marker in (("parallel", "o"), ("perpendicular", "s")):
        for k, (place, line) in enumerate(zip(PLACES, ("-", ":"))):
            rows = sorted((x, 100 * e[k]) for s, a, _, x, e in table
                          if s == "fiberFoam" and a == axis)
            ax.plot(*zip(*rows), marker + line, label=f"{axis}, {place}")
    ax.axvspan(0, RULE, color="g", alpha=0.1, label=f"l/dx <= {RULE}")
    ax.axvline(RULE, color="k", lw=0.8, ls="--")
    ax.set_xlabel("l / dx")
    ax.set_ylabel("two-way velocity error [%]")
    ax.set_title("Pulled fiber: self-induced velocity against l/dx")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "pulledFiber.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'pulledFiber.png')}")

    result.check("one-way max velocity error", worst_one_way, 0.01,
                 worst_one_way <= 0.01)
    faxen = faxen_check()
    result.check("box Stokeslet's mid-gap coefficient against Faxen's "
                 "-1.004 (box 16 gaps wide)", abs(faxen / -1.004 - 1),
                 0.005, abs(faxen / -1.004 - 1) <= 0.005)
    for solver, errors in within.items():
        result.check(f"{solver} two-way max error for l/dx <= {RULE}",
                     max(errors) if errors else float("nan"),
                     TOLERANCE[solver],
                     bool(errors) and max(errors) <= TOLERANCE[solver])
    result.check("largest over smallest error/(l/dx) on the large box",
                 spread, 1.25, spread <= 1.25)
    result.check("1 mm box's error/(l/dx) at a vertex against the large "
                 "box's",
                 boxes, 0.1, boxes <= 0.1)
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
