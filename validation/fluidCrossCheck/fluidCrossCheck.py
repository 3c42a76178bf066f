#!/usr/bin/python3
"""Validation: fiberFoam against vorticityPotentialFoam on a forced shear box.

The unit shear box (U = 1, Lz = 1, nu = 0.1: Re = 10), cyclic in x and y,
starts from steady Couette flow; at t = 0 a body force is switched on and
both solvers run to t = 0.2 with the same cell force field (0/bodyForce):

  - smooth forcing of fixed width sigma, three localised features: a
    Gaussian force along x, one along y, and a smooth couple about y
    (zero net force); the forces along x and y have net totals, so the
    box's fluxes grow with them;
  - the singular force pair a fiber's torque gives the fluid, put on the
    cells by the cloud-in-cell kernel of the two-way coupling, on one mesh.

The finite-volume and the vorticity-vector-potential discretisations
share no code; both are second order, so their difference must fall at
second order. Checks:

  1. Smooth forcing on three meshes: velocity difference (L2 and max over
     the cells, relative to U); observed order >= 1.8 in both norms, max
     difference <= 1% of U on the finest mesh.
  2. Torque pair on one mesh: the difference is printed against the
     disturbance's peak, near the pair and away from it (beyond four
     cells), where the rotlet far field must agree to 1% of the peak.
  3. fiberFoam's time-step error (deltaT halved, coarsest mesh) must stay
     below a tenth of the solver difference there.
  4. vorticityPotentialFoam's semi-implicit SBDF2 scheme (one step per
     deltaT) on the finest mesh: its max difference to fiberFoam <= 1% of
     U, and to its own explicit RK4 run (printed).
  5. What SBDF2's step costs: on the coarsest mesh, steps from 2e-3 to
     0.1 (Courant numbers up to about 3, no sub-steps) against RK4 there;
     the order over the three smallest steps >= 1.8.

Writes fluidCrossCheck.png (profiles through the forcing, both solvers)
and ends with the line 'validation fluidCrossCheck: ... PASS|FAIL'.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    make_case, run_solver, set_linear_couette)
from fiberfoam.convergence import observed_orders  # noqa: E402
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, read_internal_field, set_internal_field)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SOLVERS = ("fiberFoam", "vorticityPotentialFoam")
END_TIME = "0.2"

# Feature centres of the smooth forcing (unit box)
FORCE_X_CENTRE = np.array([0.3, 0.3, 0.4])
FORCE_Y_CENTRE = np.array([0.7, 0.3, 0.6])
COUPLE_CENTRE = np.array([0.5, 0.75, 0.5])

# SBDF2 steps of the step study (divisors of END_TIME)
SBDF2_STEPS = (0.002, 0.004, 0.008, 0.04, 0.1)

# The torque pair: centre off the cell centres, moment about y
PAIR_CENTRE = np.array([0.52, 0.47, 0.51])


def periodic_offset(centres, point):
    """r - point with the minimum image in x and y (unit box)."""
    d = centres - point
    d[:, :2] -= np.round(d[:, :2])
    return d


def smooth_forcing(centres, amplitude, sigma):
    """Force per unit mass on the cells: Gaussians along x and y, and the
    couple (z - c_z, 0, -(x - c_x)) amplitude/sigma exp(-r^2/2 sigma^2)."""
    f = np.zeros_like(centres)
    for axis, centre in ((0, FORCE_X_CENTRE), (1, FORCE_Y_CENTRE)):
        r = periodic_offset(centres, centre)
        f[:, axis] += amplitude * np.exp(-(r**2).sum(1) / (2 * sigma**2))
    r = periodic_offset(centres, COUPLE_CENTRE)
    g = amplitude / sigma * np.exp(-(r**2).sum(1) / (2 * sigma**2))
    f[:, 0] += g * r[:, 2]
    f[:, 2] -= g * r[:, 0]
    return f


def torque_pair_forcing(centres, n, torque, separation):
    """The force pair of a point torque (moment torque e_y) on the cells,
    cloud-in-cell weights as in the two-way coupling, per unit mass
    (rho = 1, unit box with n^3 cells)."""
    h = 1.0 / n
    f = np.zeros_like(centres)
    index = np.rint(centres / h - 0.5).astype(int)
    lookup = {tuple(ijk): i for i, ijk in enumerate(index)}
    tau = np.array([1.0, 0, 0])
    force = np.array([0, 0, -torque / separation])  # moment torque e_y
    for sign in (1, -1):
        point = PAIR_CENTRE + sign * 0.5 * separation * tau
        s = point / h - 0.5
        lower = np.floor(s).astype(int)
        if lower[2] < 0 or lower[2] + 1 >= n:
            raise ValueError("torque pair too close to a wall")
        frac = s - lower
        for corner in np.ndindex(2, 2, 2):
            c = np.array(corner)
            w = np.prod(np.where(c, frac, 1 - frac))
            ijk = lower + c
            ijk[:2] %= n
            f[lookup[tuple(ijk)]] += sign * w * force / h**3
    return f


def run_pair(name, n, delta_t, forcing, scheme="RK4", solvers=SOLVERS,
             entries=()):
    """The solvers on an n^3 mesh with forcing(centres), and
    vorticityPotentialFoam's time scheme (and more dictionary entries);
    returns the cell centres and {solver: U at END_TIME}."""
    velocities = {}
    for solver in solvers:
        case = make_case(os.path.join(HERE, "case"),
                         os.path.join(HERE, "runs",
                                      f"{solver}-{scheme}-{name}"),
                         [("caseParameters", "nx", n),
                          ("caseParameters", "ny", n),
                          ("caseParameters", "nz", n),
                          ("controlDict", "deltaT", delta_t),
                          ("vorticityPotentialDict", "timeScheme", scheme)]
                         + list(entries))
        centres = cell_centres(case)
        set_linear_couette(case)
        set_internal_field(os.path.join(case, "0", "bodyForce"),
                           forcing(centres))
        run_solver(case, solver)
        velocities[solver] = read_internal_field(
            os.path.join(case, END_TIME, "U"))
    return centres, velocities


def difference_norms(velocities, mask=None):
    """L2 (root mean square) and max of |U_fv - U_vp| over the cells."""
    d = np.linalg.norm(velocities[SOLVERS[0]] - velocities[SOLVERS[1]],
                       axis=1)
    if mask is not None:
        d = d[mask]
    return np.sqrt((d**2).mean()), d.max()


def column(centres, point, axis):
    """Cells on the grid line along axis nearest to point, sorted."""
    other = [d for d in range(3) if d != axis]
    offset = centres[:, other] - point[other]
    nearest = centres[np.argmin((offset**2).sum(1)), other]
    cells = np.flatnonzero(
        np.abs(centres[:, other] - nearest).max(1) < 1e-9)
    return cells[np.argsort(centres[cells, axis])]


def plot(smooth, pair, path):
    """Profiles through the forcing features and the torque pair."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [
        ("u_x - u_Couette along z through the x-force", smooth,
         FORCE_X_CENTRE, 2, 0, True),
        ("u_y along z through the y-force", smooth, FORCE_Y_CENTRE, 2, 1,
         False),
        ("u_z along x through the couple", smooth, COUPLE_CENTRE, 0, 2,
         False),
        ("u_z along x through the torque pair", pair, PAIR_CENTRE, 0, 2,
         False),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    styles = {"fiberFoam": dict(ls="-", marker="o", mfc="none"),
              "vorticityPotentialFoam": dict(ls="--", marker="x")}
    for ax, (title, (centres, velocities, n), point, axis, component,
             couette) in zip(axes.flat, panels):
        cells = column(centres, point, axis)
        s = centres[cells, axis]
        for solver in SOLVERS:
            u = velocities[solver][cells, component]
            if couette:
                u = u - centres[cells, 2]
            ax.plot(s, u, ms=4, label=solver, **styles[solver])
        ax.set_title(f"{title} ({n}$^3$)", fontsize=9)
        ax.set_xlabel("xyz"[axis])
        ax.legend(fontsize=7)
    fig.suptitle(f"fiberFoam and vorticityPotentialFoam, t = {END_TIME} "
                 "(U = Lz = 1, Re = 10)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--meshes", type=int, nargs=3, default=(16, 24, 32))
    parser.add_argument("--sigma", type=float, default=0.15,
                        help="width of the smooth forcing")
    parser.add_argument("--amplitude", type=float, default=6.0,
                        help="peak force per unit mass of the smooth forcing")
    parser.add_argument("--deltaT", type=float, default=1e-3,
                        help="controlDict deltaT (fiberFoam's step)")
    parser.add_argument("--pairMesh", type=int, default=24)
    parser.add_argument("--torque", type=float, default=5e-4,
                        help="moment of the force pair (per unit density)")
    args = parser.parse_args()

    def forcing(centres):
        return smooth_forcing(centres, args.amplitude, args.sigma)

    print(f"smooth forcing: sigma = {args.sigma}, amplitude = "
          f"{args.amplitude}; deltaT = {args.deltaT}, t = {END_TIME}")
    print(f"{'mesh':>6} {'h/sigma':>8} {'|u - u_Couette| max':>20} "
          f"{'L2 diff/U':>11} {'max diff/U':>11}")
    l2, peak, runs = [], [], {}
    for n in args.meshes:
        centres, velocities = run_pair(f"smooth{n}", n, args.deltaT, forcing)
        runs[n] = (centres, velocities)
        disturbance = velocities[SOLVERS[0]].copy()
        disturbance[:, 0] -= centres[:, 2]
        e2, emax = difference_norms(velocities)
        l2.append(e2)
        peak.append(emax)
        print(f"{n:6d} {1 / n / args.sigma:8.3f} "
              f"{np.linalg.norm(disturbance, axis=1).max():20.4f} "
              f"{e2:11.3e} {emax:11.3e}")
    l2_order = observed_orders(l2, args.meshes)
    max_order = observed_orders(peak, args.meshes)
    print("observed order of the difference: L2 "
          + ", ".join(f"{p:.2f}" for p in l2_order) + "; max "
          + ", ".join(f"{p:.2f}" for p in max_order))

    coarse = args.meshes[0]
    _, halved = run_pair(f"smooth{coarse}-halfStep", coarse,
                         args.deltaT / 2, forcing, solvers=SOLVERS[:1])
    time_error = np.linalg.norm(
        runs[coarse][1][SOLVERS[0]] - halved[SOLVERS[0]], axis=1).max()
    print(f"fiberFoam time-step effect ({coarse}^3, deltaT halved): max "
          f"{time_error:.2e} of U, against the solver difference "
          f"{peak[0]:.2e}")

    finest = args.meshes[-1]
    _, implicit = run_pair(f"smooth{finest}", finest, args.deltaT, forcing,
                           "SBDF2", SOLVERS[1:])
    implicit[SOLVERS[0]] = runs[finest][1][SOLVERS[0]]
    sbdf2_max = difference_norms(implicit)[1]
    sbdf2_rk4 = np.linalg.norm(implicit[SOLVERS[1]]
                               - runs[finest][1][SOLVERS[1]], axis=1).max()
    print(f"vorticityPotentialFoam SBDF2 on {finest}^3: max difference to "
          f"fiberFoam {sbdf2_max:.3e} of U, to its RK4 run {sbdf2_rk4:.2e}")

    print(f"\nSBDF2 step on {coarse}^3 (no sub-steps) against RK4 there")
    print(f"{'deltaT':>8} {'max diff/U':>12}")
    step_errors = []
    for dt in SBDF2_STEPS:
        _, v = run_pair(f"smooth{coarse}-step{dt:g}", coarse, dt, forcing,
                        "SBDF2", SOLVERS[1:],
                        [("vorticityPotentialDict", "maxCourant", 100)])
        step_errors.append(np.linalg.norm(
            v[SOLVERS[1]] - runs[coarse][1][SOLVERS[1]], axis=1).max())
        print(f"{dt:8g} {step_errors[-1]:12.3e}")
    step_order = observed_orders(step_errors[2::-1], [1, 2, 4])
    print("order over the three smallest steps: "
          + ", ".join(f"{p:.2f}" for p in step_order))

    n = args.pairMesh
    h = 1.0 / n
    print(f"\ntorque pair on {n}^3: moment {args.torque} e_y, separation "
          f"{0.5 * h:.4g} (h/2), identical cloud-in-cell deposition")
    centres, velocities = run_pair(
        f"torquePair{n}", n, args.deltaT,
        lambda c: torque_pair_forcing(c, n, args.torque, 0.5 * h))
    disturbance = velocities[SOLVERS[0]].copy()
    disturbance[:, 0] -= centres[:, 2]
    pair_peak = np.linalg.norm(disturbance, axis=1).max()
    far = np.linalg.norm(periodic_offset(centres, PAIR_CENTRE), axis=1) \
        > 4 * h
    near_l2, near_max = difference_norms(velocities, ~far)
    far_l2, far_max = difference_norms(velocities, far)
    print(f"peak disturbance {pair_peak:.4f} U; difference within 4 cells: "
          f"L2 {near_l2:.3e}, max {near_max:.3e}; beyond: L2 "
          f"{far_l2:.3e}, max {far_max:.3e} "
          f"({far_max / pair_peak:.2%} of the peak)")

    path = os.path.join(HERE, "fluidCrossCheck.png")
    plot((*runs[finest], finest), (centres, velocities, n), path)
    print(f"\nplot: {path}")

    result = Verdict("fluidCrossCheck")
    result.check("finest max difference/U", peak[-1], 0.01,
                 peak[-1] <= 0.01)
    # np.min: a nan order fails the check, min() would skip it
    order = float(np.min(l2_order + max_order))
    result.check("order of the difference", order, ">= 1.8", order >= 1.8)
    result.check("fiberFoam time-step effect/difference",
                 time_error / peak[0], "< 0.1", time_error < 0.1 * peak[0])
    result.check("SBDF2 finest max difference/U", sbdf2_max, 0.01,
                 sbdf2_max <= 0.01)
    step_min = float(np.min(step_order))
    result.check("SBDF2 order in the step", step_min, ">= 1.8",
                 step_min >= 1.8)
    result.check("torque pair far-field difference/peak",
                 far_max / pair_peak, 0.01, far_max <= 0.01 * pair_peak)
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
