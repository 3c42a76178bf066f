#!/usr/bin/python3
"""Summary of the forcedBox tutorial: the fluxes through the box against
the momentum balance, the profile through the force, and (after
./Allrun -compare) the difference to fiberFoam on the same case.

Writes forcedBox.png. With --check (the tutorial's test) it exits non-zero
unless what is still to come of the y-flux is the slowest mode's decay
within 5%, and, after -compare, the difference to fiberFoam stays below
2% of U. A log without a flux line for every step, or a compare/ that
lacks one of the run's times, is an error, not a pass.
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, read_dictionary_scalars, read_internal_field,
    time_directories)


def log_history(path):
    """Times and fluxes (x, y) from the solver log, one flux line a
    step."""
    with open(path) as f:
        text = f.read()
    times = [float(t) for t in re.findall(r"^Time = (\S+)", text, re.M)]
    flux = np.array(re.findall(
        r"flux per width \(x, y\) = \(([-+0-9.eE]+) ([-+0-9.eE]+)\)",
        text), dtype=float)
    if not times or len(flux) != len(times):
        raise ValueError(f"{path}: {len(flux)} 'flux per width (x, y)' "
                         f"lines for {len(times)} 'Time =' lines")
    return np.array(times), flux


def main():
    check = "--check" in sys.argv[1:]
    t, flux = log_history("log.vorticityPotentialFoam")
    centres = cell_centres(".")
    force = read_internal_field(os.path.join("0", "bodyForce"))
    nu = read_dictionary_scalars(
        os.path.join("constant", "transportProperties"))["nu"]
    column = force[:, 1].mean()   # Lz <f_y>, Lz = 1

    # Settled, nu d2<v>/dz2 = -<f_y>(z) between still walls: the flux is
    # int <f_y>(s) s (1 - s)/(2 nu) ds
    heights = np.unique(np.round(centres[:, 2], 12))
    layer = np.array([force[np.isclose(centres[:, 2], z), 1].mean()
                      for z in heights])
    settled = (layer * heights * (1 - heights)).sum() / len(heights) / (2 * nu)
    print(f"flux along y at t = {t[-1]:g}: {flux[-1, 1]:.5f}; settled "
          f"(momentum balance) {settled:.5f}; the force alone, without wall "
          f"stress, would give {column * t[-1]:.5f}")
    to_come = 1 - flux[-1, 1] / settled
    slowest = np.exp(-np.pi**2 * nu * t[-1])
    print(f"  still to come: 1 - Q_y/settled = {to_come:.4f}; the slowest "
          f"mode's decay exp(-pi^2 nu t) = {slowest:.4f}")
    failures = int(abs(to_come / slowest - 1) > 0.05)
    print(f"flux along x: {flux[-1, 0]:.5f} (settled Couette: 0.5; still to "
          f"come {1 - flux[-1, 0] / 0.5:.4f})")

    nearest = centres[np.argmin(((centres[:, :2] - 0.5)**2).sum(1)), :2]
    line = np.flatnonzero(np.abs(centres[:, :2] - nearest).max(1) < 1e-9)
    line = line[np.argsort(centres[line, 2])]
    times = time_directories(".")

    compare = os.path.isdir("compare")
    if compare:
        missing = [name for name in times if not os.path.isfile(
            os.path.join("compare", name, "U"))]
        if missing:
            raise FileNotFoundError(
                "compare/ (./Allrun -compare) has no U at t = "
                + ", ".join(missing))
    elif check:
        # Legitimate: the comparison is what -compare adds
        print("no compare/: the difference to fiberFoam is not checked "
              "(./Allrun -compare runs it)")
    if compare:
        print("max |U_vorticityPotentialFoam - U_fiberFoam| / U:")
        for name in times:
            a = read_internal_field(os.path.join(name, "U"))
            b = read_internal_field(os.path.join("compare", name, "U"))
            difference = np.linalg.norm(a - b, axis=1).max()
            print(f"  t = {name}: {difference:.3e}")
            failures += int(difference > 0.02)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4))
    for name in times:
        u = read_internal_field(os.path.join(name, "U"))
        shown, = left.plot(u[line, 1], centres[line, 2], label=f"t = {name}")
        if compare:
            b = read_internal_field(os.path.join("compare", name, "U"))
            left.plot(b[line, 1], centres[line, 2], "o", mfc="none", ms=3,
                      color=shown.get_color())
    left.set_xlabel("u_y through the force")
    left.set_ylabel("z")
    left.set_title("vorticityPotentialFoam (lines)"
                   + (", fiberFoam (circles)" if compare else ""),
                   fontsize=9)
    left.legend(fontsize=8)
    right.plot(t, flux[:, 0], label="Q_x")
    right.plot(t, flux[:, 1], label="Q_y")
    right.plot(t, column * t, "k--", lw=0.8, label="force alone")
    right.axhline(0.5, color="C0", ls=":", label="Q_x settled")
    right.axhline(settled, color="C1", ls=":", label="Q_y settled")
    right.set_ylim(0, 0.6)
    right.set_xlabel("t")
    right.set_ylabel("flux per unit width")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("forcedBox.png", dpi=110)
    print(f"plot: {os.path.abspath('forcedBox.png')}; ParaView: "
          f"{os.path.abspath('forcedBox.foam')}")
    return failures if check else 0


if __name__ == "__main__":
    sys.exit(main())
