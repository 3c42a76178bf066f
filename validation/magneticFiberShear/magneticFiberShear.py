#!/usr/bin/python3
"""Validation: one magnetised fiber in shear, the field along the gradient.

A fiber (l/D = 10) in the flow-gradient plane of the settled shear box
(gammaDot = 10 1/s), field H0 along z, no images, field torque on, small
Reynolds and Stokes numbers. With theta its angle from the flow direction,

    dtheta/dt = -(A sin^2 theta + B cos^2 theta) + K sin theta cos theta,

A = gammaDot re^2/(re^2 + 1), B = gammaDot/(re^2 + 1),
K = mu0 M S l H0/(8 pi eta a^3 Y_C). Below K_c = 2 gammaDot re/(re^2 + 1)
it rotates with period 2 pi/sqrt(AB - K^2/4); above, it locks at
tan theta* = [K(re^2+1) + sqrt(K^2 (re^2+1)^2 - 4 gammaDot^2 re^2)]/
(2 gammaDot re^2).

  One-way: periods for K/K_c = 0, 0.5, 0.8 and locked angles for 1.5, 3,
  each within 1% (of the period, of theta*).
  Two-way (inertia-free fiber): the locked fiber's torque goes into the
  fluid and disturbs the flow it samples; the error of theta* at K/K_c = 3
  is printed against l/dx on three meshes and must stay within
  TWO_WAY_TOLERANCE: 1e-3, 1e-2, 7e-2 at l/dx = 0.4, 0.8, 1.6 (measured
  4.3e-4, 4.0e-3, 3.5e-2: the fiber sampling its own couple's
  disturbance; two PISO correctors on 16^3 gave 0.47), the fiber at rest
  at the end (|omega| below 1e-2 gammaDot; measured up to 7.6e-4).
  A stiff field, K/K_c = 1e4, at K dt from 2.4 to 120 (fluid steps): the
  field torque is linearised in the fiber's rotation and the cloud
  sub-steps to K dt_sub <= 2, where the midpoint scheme's relaxation is
  monotone; the fiber must lock at theta* within 1% and come to rest
  (|omega| below 1e-3 gamma_dot) at every step size. An explicit field
  torque froze 29 deg off the field at K dt = 2.4 and spun chaotically
  above. With maxSubCycles too small for it, the run stops naming the
  field torque.

Writes magneticFiberShear.png and ends with the verdict line.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import (  # noqa: E402
    check_refused, make_case, run_solver)
from fiberfoam.jeffery import (  # noqa: E402
    cox_aspect_ratio, critical_field_rate, flow_gradient_angle,
    magnetisation_for, measured_period, read_history)
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
GAMMA_DOT, L_FIBER, D_FIBER, ETA, H0 = 10.0, 1e-4, 1e-5, 0.096, 1000.0
# Two-way theta* error allowed on each mesh (cells: tolerance), about twice
# the measured 4.3e-4, 4.0e-3, 3.5e-2 at l/dx = 0.4, 0.8, 1.6
TWO_WAY_TOLERANCE = {4: 1e-3, 8: 1e-2, 16: 7e-2}


def model(ratio):
    """A, B, K, K_c for K/K_c = ratio, and the magnetisation giving it."""
    re = cox_aspect_ratio(L_FIBER / D_FIBER)
    s = re**2 + 1
    A, B = GAMMA_DOT * re**2 / s, GAMMA_DOT / s
    Kc = critical_field_rate(GAMMA_DOT, re)
    M = magnetisation_for(ratio, GAMMA_DOT, L_FIBER, D_FIBER, ETA, H0)
    return re, A, B, ratio * Kc, Kc, M


def theory_angle(t, ratio):
    """theta(t) of the model from theta = 0 (RK4 on a fine grid)."""
    _, A, B, K, _, _ = model(ratio)
    f = lambda th: -(A * np.sin(th)**2 + B * np.cos(th)**2) \
        + K * np.sin(th) * np.cos(th)
    grid = np.linspace(0, t.max(), 20001)
    h = grid[1] - grid[0]
    th = np.zeros_like(grid)
    for n in range(grid.size - 1):
        k1 = f(th[n])
        k2 = f(th[n] + h / 2 * k1)
        k3 = f(th[n] + h / 2 * k2)
        k4 = f(th[n] + h * k3)
        th[n + 1] = th[n] + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return np.interp(t, grid, th)


def locked_angle(ratio):
    re, A, B, K, _, _ = model(ratio)
    s = re**2 + 1
    return np.arctan((K * s + np.sqrt(K**2 * s**2 - 4 * GAMMA_DOT**2
                                      * re**2)) / (2 * GAMMA_DOT * re**2))


def run(name, ratio, coupling="oneWay", cells=8, end=12.0, inertia="true",
        dt=0.005, spin=False):
    _, _, _, _, _, M = model(ratio)
    case = make_case(
        os.path.join(HERE, "case"), os.path.join(HERE, "runs", name),
        [(PROPERTIES, "magnetic/magnetisation/M", M),
         (PROPERTIES, "coupling/type", coupling),
         (PROPERTIES, "particleInertia", inertia),
         ("controlDict", "endTime", end),
         ("controlDict", "deltaT", dt),
         ("controlDict", "writeInterval", end)]
        + [("caseParameters", n, cells) for n in ("nx", "ny", "nz")])
    run_solver(case)
    path = os.path.join(case, "postProcessing/fiberCloud/0/fiberHistory.dat")
    h = read_history(path)
    # The angle at the end is what is checked: a history that stops short
    # of the end time must not be read as the end
    if not h["t"].size or h["t"][-1] < end - 0.5 * dt:
        raise ValueError(f"{path}: ends at t = "
                         f"{h['t'][-1] if h['t'].size else None}, not at "
                         f"the end time {end:g}")
    if spin:
        return h["t"], flow_gradient_angle(h), np.abs(h["omega_y"])
    return h["t"], flow_gradient_angle(h)


def main():
    result = Verdict("magneticFiberShear")
    curves = {}
    print(f"{'K/K_c':>6} {'measured':>12} {'theory':>12} {'error':>9}")
    worst = 0
    for ratio in (0.0, 0.5, 0.8):
        re, A, B, K, _, _ = model(ratio)
        T = 2 * np.pi / np.sqrt(A * B - K**2 / 4)
        t, angle = run(f"K{ratio:g}", ratio, end=round(1.2 * T, 2))
        measured = measured_period(t, angle)
        error = abs(measured / T - 1)
        worst = max(worst, error)
        curves[ratio] = (t, angle)
        print(f"{ratio:6g} {measured:10.5f} s {T:10.5f} s {error:9.2e}")
    for ratio in (1.5, 3.0):
        star = locked_angle(ratio)
        t, angle = run(f"K{ratio:g}", ratio, end=6.0)
        line = np.mod(angle[-1], np.pi)
        error = abs(line / star - 1)
        worst = max(worst, error)
        curves[ratio] = (t, angle)
        print(f"{ratio:6g} {np.degrees(line):10.4f} deg {np.degrees(star):8.4f}"
              f" deg {error:9.2e}   (locked angle)")
    result.check("one-way max error", worst, 0.01, worst <= 0.01)

    print("\ntwo-way coupled, inertia-free, K/K_c = 3: locked angle against"
          " l/dx")
    print(f"{'cells':>6} {'l/dx':>6} {'theta* [deg]':>13} {'error':>9}")
    star = locked_angle(3.0)
    two_way = []
    for cells in (4, 8, 16):
        t, angle, spin = run(f"twoWay{cells}", 3.0, "twoWay", cells, 6.0,
                             "false", spin=True)
        line = np.mod(angle[-1], np.pi)
        two_way.append((cells, abs(line / star - 1), spin[-1] / GAMMA_DOT))
        print(f"{cells:6d} {L_FIBER / (1e-3 / cells):6.2f} "
              f"{np.degrees(line):13.4f} {abs(line / star - 1):9.2e}")
    for cells, error, _ in two_way:
        tolerance = TWO_WAY_TOLERANCE[cells]
        result.check(f"two-way theta* error at l/dx "
                     f"{L_FIBER / (1e-3 / cells):.2g}", error, tolerance,
                     error <= tolerance)
    # np.max: a nan fails the check, max() would skip it
    two_way_spin = float(np.max([w for _, _, w in two_way]))
    result.check("two-way |omega|/gammaDot at the end", two_way_spin, 1e-2,
                 two_way_spin < 1e-2)

    print("\nstiff field, K/K_c = 1e4, one-way: locked angle and spin at the"
          " end against K dt")
    print(f"{'K dt':>7} {'theta* [deg]':>13} {'error':>9} "
          f"{'|omega|/gammaDot':>17}")
    _, _, _, K, _, _ = model(1e4)
    star = locked_angle(1e4)
    stiff_worst, stiff_spin = 0, 0
    for dt in (1e-4, 4e-4, 5e-3):
        t, angle, spin = run(f"stiff{dt:g}", 1e4, end=0.1, dt=dt, spin=True)
        error = abs(np.mod(angle[-1], np.pi) / star - 1)
        stiff_worst = max(stiff_worst, error)
        stiff_spin = max(stiff_spin, spin[-1] / GAMMA_DOT)
        print(f"{K * dt:7.3g} {np.degrees(np.mod(angle[-1], np.pi)):13.4f} "
              f"{error:9.2e} {spin[-1] / GAMMA_DOT:17.2e}")
    result.check("stiff field max locked-angle error", stiff_worst, 0.01,
                 stiff_worst <= 0.01 and stiff_spin < 1e-3)
    _, _, _, _, _, M = model(1e4)
    capped = make_case(
        os.path.join(HERE, "case"), os.path.join(HERE, "runs", "stiffCapped"),
        [(PROPERTIES, "magnetic/magnetisation/M", M),
         (PROPERTIES, "maxSubCycles", 10)])
    stopped = check_refused("stiff field with maxSubCycles 10", capped,
                            ["field torque", "maxSubCycles", "H0"])
    result.check("stiff field too few sub-steps stops", int(not stopped), 0,
                 stopped)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for ratio, (t, angle) in curves.items():
        line, = ax.plot(t, np.degrees(theory_angle(t, ratio)), lw=3,
                        alpha=0.35)
        ax.plot(t, np.degrees(angle), "--", lw=1, color=line.get_color(),
                label=f"K/K_c = {ratio:g}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle from the flow direction [deg]")
    ax.set_title("Magnetised fiber in shear: fiberFoam (dashed), model")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "magneticFiberShear.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'magneticFiberShear.png')}")
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
