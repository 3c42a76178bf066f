#!/usr/bin/python3
"""Validation: a fiber pulled by a constant force, along and across its axis.

One fiber (l = 100 um, l/D = 10) at the centre of a still 1 mm box, pulled
along x by buoyant gravity F = (rho_p - rho) V g, with its axis along x
(parallel) or along y (perpendicular). In unbounded fluid its velocity is
v0 = F/(6 pi eta a X_A) or F/(6 pi eta a Y_A).

  One-way coupled the fluid stays still: |v/v0 - 1| (tolerance 1%).
  Two-way coupled the box's own response adds its plane-averaged flow: the
  net force F on the fluid between still walls drives, once settled,
  u_plane(z) = F z (L - z)/(eta L Lx Ly) at the fiber's height (the box-size
  correction, 7.8% of v0 here), so the reference is v0 + u_plane. What is
  left is the fiber sampling its own disturbance (self-induced velocity),
  which grows with l/dx: printed as a table over four meshes. The mesh rule
  (l/dx at most the stated value) must keep it within 5%.
  The same two-way runs on vorticityPotentialFoam (SBDF2): its error
  against v0 + u_plane within the mesh rule (tolerance 5%) and its
  velocity against fiberFoam's, mesh by mesh.

Writes pulledFiber.png and ends with the verdict line.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, write_fiber_positions)
from fiberfoam.foamFields import read_dictionary_scalars  # noqa: E402
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, read_history, resistance)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
RULE = 0.5          # two-way: l/dx at most this keeps the error below 5%
MAX_DIFFUSION = 25  # nu dt/dx^2 above ~100 made PISO unstable with the
                    # concentrated force on the 32^3 mesh


def expected(case, axis):
    """v0 and the plane-averaged box flow at the fiber's height."""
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
    L, z = box["Lz"], 0.5 * box["Lz"]
    u_plane = F * z * (L - z) / (eta * L * box["Lx"] * box["Ly"])
    return v0, u_plane, l / (L / box["nz"])


def delta_t(cells, L=1e-3, nu=1e-4):
    """The case's 1 ms, or less where the diffusion number would exceed
    MAX_DIFFUSION (a divisor of the 0.05 s run)."""
    steps = max(50, int(np.ceil(0.05 * MAX_DIFFUSION ** -1 * nu
                                / (L / cells) ** 2)))
    return 0.05 / steps


def run_fiber(axis, coupling, cells, solver="fiberFoam"):
    case = make_case(
        os.path.join(HERE, "case"),
        os.path.join(HERE, "runs", f"{solver}_{axis}_{coupling}_{cells}"),
        [(PROPERTIES, "history/fibers", "all"),
         ("controlDict", "deltaT", delta_t(cells))]
        + [("caseParameters", n, cells) for n in ("nx", "ny", "nz")])
    direction = (1, 0, 0) if axis == "parallel" else (0, 1, 0)
    write_fiber_positions(case, [((5.01e-4, 5.02e-4, 5e-4), direction)])
    from fiberfoam.foamFields import set_entry
    set_entry(case, PROPERTIES, "coupling/type", coupling)
    run_solver(case, solver)
    history = read_history(
        os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat"))
    return case, history["t"], history["U_x"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--meshes", type=int, nargs="+",
                        default=(4, 6, 8, 12, 16))
    args = parser.parse_args()
    result = Verdict("pulledFiber")

    print("one-way coupled (fluid at rest)")
    worst_one_way = 0
    for axis in ("parallel", "perpendicular"):
        case, t, u = run_fiber(axis, "oneWay", args.meshes[0])
        v0, _, _ = expected(case, axis)
        error = abs(u[-1] / v0 - 1)
        worst_one_way = max(worst_one_way, error)
        print(f"  {axis:>13}: v = {u[-1]:.6e} m/s, v0 = {v0:.6e} m/s, "
              f"error {error:.2e}")

    print("\ntwo-way coupled: error against v0 + u_plane")
    print(f"{'axis':>13} {'cells':>6} {'l/dx':>6} {'v [m/s]':>12} "
          f"{'v0 [m/s]':>12} {'u_plane/v0':>11} {'error':>9}")
    table, histories = [], {}
    for axis in ("parallel", "perpendicular"):
        for cells in args.meshes:
            case, t, u = run_fiber(axis, "twoWay", cells)
            v0, u_plane, l_dx = expected(case, axis)
            error = u[-1] / (v0 + u_plane) - 1
            table.append((axis, l_dx, error))
            histories[(axis, cells)] = (t, u / (v0 + u_plane))
            print(f"{axis:>13} {cells:6d} {l_dx:6.2f} {u[-1]:12.5e} "
                  f"{v0:12.5e} {u_plane / v0:11.4f} {error:9.2e}")
    within = [abs(e) for _, l_dx, e in table if l_dx <= RULE]
    print(f"\nmesh rule: l/dx <= {RULE} keeps the two-way error within 5%"
          f" (the fiber samples its own disturbance; the error grows about"
          f" linearly with l/dx)")

    print("\nvorticityPotentialFoam (SBDF2), two-way coupled")
    print(f"{'axis':>13} {'cells':>6} {'l/dx':>6} {'v [m/s]':>12} "
          f"{'error':>9} {'v/v_fiberFoam - 1':>18}")
    within_vp = []
    for axis in ("parallel", "perpendicular"):
        for cells in args.meshes:
            case, _, u = run_fiber(axis, "twoWay", cells,
                                   "vorticityPotentialFoam")
            v0, u_plane, l_dx = expected(case, axis)
            error = u[-1] / (v0 + u_plane) - 1
            fv = [e for a, l, e in table if a == axis and l == l_dx][0]
            if l_dx <= RULE:
                within_vp.append(abs(error))
            print(f"{axis:>13} {cells:6d} {l_dx:6.2f} {u[-1]:12.5e} "
                  f"{error:9.2e} {(1 + error) / (1 + fv) - 1:18.2e}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for axis, marker in (("parallel", "o-"), ("perpendicular", "s-")):
        rows = [(l_dx, 100 * e) for a, l_dx, e in table if a == axis]
        ax.plot(*zip(*rows), marker, label=axis)
    ax.axhspan(-5, 5, color="g", alpha=0.1, label="5% band")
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
    result.check(f"two-way max error for l/dx <= {RULE}",
                 max(within) if within else float("nan"), 0.05,
                 bool(within) and max(within) <= 0.05)
    result.check(f"vorticityPotentialFoam two-way max error for l/dx <= "
                 f"{RULE}", max(within_vp) if within_vp else float("nan"),
                 0.05, bool(within_vp) and max(within_vp) <= 0.05)
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
