#!/usr/bin/python3
"""Validation: start-up plane Couette flow against the analytic series.

The gap is h = 1, the top wall starts at U = 1, nu = 1 (times in h^2/nu).
The velocity u(z, t) of fiberFoam (finite volumes) and of
vorticityPotentialFoam (vorticity-vector potential, whose flux through the
box grows with the wall stress; both its time schemes, RK4 and SBDF2) is
compared with the series solution at the sampled times, while the boundary
layer is still growing.

  1. Accuracy at the default mesh and time step: max |u - u_exact|/U over
     the sampled times (tolerance 0.5%), each solver.
  2. Spatial order: three meshes, time step small enough that the time
     error is far below the spatial one (order >= 1.8 required), each
     solver.
  3. Time-step effect: three time steps on the finest mesh, fiberFoam
     (backward) and vorticityPotentialFoam SBDF2 (RK4 sub-steps within its
     explicit stability limit, far below its spatial error): both schemes
     are second order, each order printed must be >= 1.8 (measured 2.35,
     2.21 and 2.34, 2.21).

Writes couetteStartup.png (profiles against theory) and ends with the line
'validation couetteStartup: ... PASS|FAIL'; the exit status follows it.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.convergence import observed_orders  # noqa: E402
from fiberfoam.couette import startup_velocity  # noqa: E402
from fiberfoam.cases import make_case, run_solver  # noqa: E402
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, read_internal_field)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLE_TIMES = ("0.005", "0.02", "0.05")


# The runs compared: label -> (solver, vorticityPotentialFoam's timeScheme)
SOLVERS = {
    "fiberFoam": ("fiberFoam", None),
    "vorticityPotentialFoam RK4": ("vorticityPotentialFoam", "RK4"),
    "vorticityPotentialFoam SBDF2": ("vorticityPotentialFoam", "SBDF2"),
}


def run_case(name, nz, delta_t, label="fiberFoam"):
    """Run the template case with nz cells across the gap; return
    {time: (z, u_x)}."""
    solver, scheme = SOLVERS[label]
    entries = [("caseParameters", "nz", nz),
               ("controlDict", "deltaT", delta_t)]
    if scheme:
        entries.append(("vorticityPotentialDict", "timeScheme", scheme))
    case = make_case(os.path.join(HERE, "case"),
                     os.path.join(HERE, "runs",
                                  f"{label.replace(' ', '-')}-{name}"),
                     entries)
    run_solver(case, solver)
    z = cell_centres(case)[:, 2]
    order = np.argsort(z)
    return {t: (z[order],
                read_internal_field(os.path.join(case, t, "U"))[order, 0])
            for t in SAMPLE_TIMES}


def max_error(profiles):
    """Largest |u - u_exact|/U over all cells and sampled times."""
    return max(np.abs(u - startup_velocity(z, float(t), 1, 1, 1)).max()
               for t, (z, u) in profiles.items())


def plot(profiles, path):
    """Profiles of both solvers ({solver: {time: (z, u)}}) and theory."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    zf = np.linspace(0, 1, 400)
    markers = dict(zip(SOLVERS, "ox+"))
    for t in SAMPLE_TIMES:
        line, = ax.plot(startup_velocity(zf, float(t), 1, 1, 1), zf,
                        label=f"theory, t = {t}")
        for solver, runs in profiles.items():
            z, u = runs[t]
            ax.plot(u, z, markers[solver], ms=3, color=line.get_color(),
                    mfc="none", label=f"{solver}, t = {t}")
    ax.set_xlabel("u / U")
    ax.set_ylabel("z / h")
    ax.set_title("Start-up Couette flow (t in h$^2$/$\\nu$)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--nz", type=int, default=50)
    parser.add_argument("--deltaT", type=float, default=2e-4)
    parser.add_argument("--meshes", type=int, nargs=3, default=(20, 40, 80))
    parser.add_argument("--fineDeltaT", type=float, default=1e-5)
    parser.add_argument("--steps", type=float, nargs=3,
                        default=(1e-3, 5e-4, 2.5e-4))
    args = parser.parse_args()

    default = {solver: run_case("default", args.nz, args.deltaT, solver)
               for solver in SOLVERS}
    error = {solver: max_error(default[solver]) for solver in SOLVERS}
    for solver in SOLVERS:
        print(f"{solver}, default mesh nz = {args.nz}, deltaT = "
              f"{args.deltaT}: max |u - u_exact|/U = {error[solver]:.3e}")
    for label in list(SOLVERS)[1:]:
        difference = max(np.abs(default["fiberFoam"][t][1]
                                - default[label][t][1]).max()
                         for t in SAMPLE_TIMES)
        print(f"max |u_fiberFoam - u_{label}|/U = {difference:.3e}")
    plot(default, os.path.join(HERE, "couetteStartup.png"))

    space_order, fine_runs = {}, {}
    for solver in SOLVERS:
        print(f"\n{solver}: spatial convergence (deltaT = "
              f"{args.fineDeltaT})")
        print(f"{'nz':>6} {'max error/U':>14} {'order':>8}")
        fine_runs[solver] = [run_case(f"mesh{n}", n, args.fineDeltaT, solver)
                             for n in args.meshes]
        space = [max_error(profiles) for profiles in fine_runs[solver]]
        space_order[solver] = observed_orders(space, args.meshes)
        for n, e, p in zip(args.meshes, space,
                           [None] + space_order[solver]):
            print(f"{n:6d} {e:14.4e} {'' if p is None else f'{p:8.3f}'}")

    finest = args.meshes[-1]
    time_order = {}
    for label in ("fiberFoam", "vorticityPotentialFoam SBDF2"):
        print(f"\n{label}: time-step convergence (nz = {finest}; error "
              f"against its finest-mesh, small-step run)")
        reference = fine_runs[label][-1]
        print(f"{'deltaT':>10} {'max diff/U':>14} {'order':>8}")
        time_errors = []
        for dt in args.steps:
            profiles = run_case(f"dt{dt:g}", finest, dt, label)
            time_errors.append(max(
                np.abs(profiles[t][1] - reference[t][1]).max()
                for t in SAMPLE_TIMES))
        time_order[label] = observed_orders(
            time_errors, [1 / dt for dt in args.steps])
        for dt, e, p in zip(args.steps, time_errors,
                            [None] + time_order[label]):
            print(f"{dt:10.3g} {e:14.4e} "
                  f"{'' if p is None else f'{p:8.3f}'}")

    print(f"\nplot: {os.path.join(HERE, 'couetteStartup.png')}")
    result = Verdict("couetteStartup")
    for solver in SOLVERS:
        result.check(f"{solver} max error/U", error[solver], 0.005,
                     error[solver] <= 0.005)
        # np.min: a nan order fails the check, min() would skip it
        order = float(np.min(space_order[solver]))
        result.check(f"{solver} spatial order", order, ">= 1.8",
                     order >= 1.8)
    for label, orders in time_order.items():
        order = float(np.min(orders))
        result.check(f"{label} time-step order", order, ">= 1.8",
                     order >= 1.8)
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
