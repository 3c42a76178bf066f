#!/usr/bin/python3
"""Validation: the particle stress of dilute fibers against theory.

One inertia-free fiber in the settled shear box (gammaDot = 10 1/s), one-way
coupled, so that it sees exact simple shear; its particle stress is the
cloud's bulk measure (stress.dat: Batchelor's S + 1/2 eps.T_field per box
volume). The case computes the theory itself, from Kim & Karrila's
resistance functions of the Cox spheroid (not the solver's kernels):

    S = (20/3) pi eta a^3 [X^M d0 + Y^M d1 + Z^M d2] : E
      + 4 pi eta a^3 Y^H [(Delta x p) p + p (Delta x p)],

Delta = Omega - omega at the fiber's angular velocity omega: Jeffery's
for a torque-free fiber, the torque balance with the field
mu0 M S l H0 (p.e)(p x e) otherwise (DESIGN.md, "Rheology"). Averaged over
the motion (a period, or the locked state), as the intrinsic viscosity
(eta_eff/eta - 1)/phi and the normal-stress differences over
eta gammaDot phi, phi the cylinder's volume fraction:

  (a) in-plane Jeffery orbits, l/D = 10 and 20;
  (b) log-rolling (orbit constant C = 0) and a 3D orbit (axis 45 deg from
      the vorticity axis in the flow-vorticity plane), l/D = 10;
  (c) the field along the gradient at K/K_c = 0.5 (rotating, averaged over
      its period) and 1.5, 3 (locked), l/D = 10.

Each within 1e-3 of theory (the shear part; the normal-stress differences
within 1e-3 of the shear part). One-way, the walls measure the fluid alone
(eta_eff/eta = 1): the wall measure needs the fibers' stresslet in the
fluid, which point-force coupling does not give it (README, "Rheology").

The walls: (a) at l/D = 10 and the three scenes of (c) again, two-way
coupled with the stresslet (l/dx = 0.4), each wall's shear traction
averaged over the same window. Both walls within 5e-3 of theory, and
within 2e-3 of that run's own bulk measure. One deterministic fiber has no
statistical error to speak of: the block-average error bar is printed for
the locked fibers (over whole periods of a rotating one the mean is exact
and blocks would only see the rotation); what separates the walls from
theory is the fiber sampling its own disturbance, which the two-way
bulk's departure from the one-way bulk measures (printed).

Writes diluteRheology.png (intrinsic viscosity against K/K_c: theory line,
both measures as points with error bars) and ends with the verdict line.
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver, set_linear_couette  # noqa
from fiberfoam.jeffery import cox_aspect_ratio, jeffery_period  # noqa: E402
from fiberfoam.rheology import block_mean, read_stress  # noqa
from fiberfoam.verdict import Verdict  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"
GAMMA_DOT, L_FIBER, ETA, H0, DT = 10.0, 1e-4, 0.096, 1000.0, 0.005
MU0 = 4e-7 * np.pi
# The measurement is deterministic and errs by 1.4e-4 (bulk), 9.2e-4
# (walls, the fiber's own disturbance); a 2 % tolerance would pass a
# missing resistance function (Z^M alone is 1.2 % at l/D = 20)
TOLERANCE, WALL_TOLERANCE, WALL_BULK_TOLERANCE = 1e-3, 5e-3, 2e-3
EPS = np.zeros((3, 3, 3))
EPS[0, 1, 2] = EPS[1, 2, 0] = EPS[2, 0, 1] = 1
EPS[0, 2, 1] = EPS[2, 1, 0] = EPS[1, 0, 2] = -1


# Theory -------------------------------------------------------------------

def resistance_functions(re):
    """X^M, Y^M, Z^M, Y^C, Y^H of a prolate spheroid of aspect ratio re
    (Kim & Karrila); Y^H such that Jeffery's lambda = Y^H/Y^C."""
    e = np.sqrt(1 - 1 / re**2)
    L = np.log((1 + e) / (1 - e))
    D = -2 * e + (1 + e**2) * L
    XM = 8 / 15 * e**5 / ((3 - e**2) * L - 6 * e)
    YM = 4 / 5 * e**5 * (2 * e * (1 - 2 * e**2) - (1 - e**2) * L) / (
        (2 * e * (2 * e**2 - 3) + 3 * (1 - e**2) * L) * D)
    ZM = 16 / 5 * e**5 * (1 - e**2) / (
        3 * (1 - e**2)**2 * L - 2 * e * (3 - 5 * e**2))
    YC = 4 / 3 * e**3 * (2 - e**2) / D
    YH = 4 / 3 * e**5 / D
    return XM, YM, ZM, YC, YH


class Fiber:
    """A fiber of aspect ratio rc = l/D in the shear u = gammaDot z e_x."""

    def __init__(self, rc, ratio=0.0):
        self.rc = rc
        self.re = cox_aspect_ratio(rc)
        self.a = 0.5 * L_FIBER
        self.D = L_FIBER / rc
        self.XM, self.YM, self.ZM, self.YC, self.YH = \
            resistance_functions(self.re)
        self.E = 0.5 * GAMMA_DOT * (np.outer([1, 0, 0], [0, 0, 1])
                                    + np.outer([0, 0, 1], [1, 0, 0]))
        self.Omega = np.array([0, 0.5 * GAMMA_DOT, 0])
        s = self.re**2 + 1
        self.A, self.B = GAMMA_DOT * self.re**2 / s, GAMMA_DOT / s
        self.Kc = 2 * GAMMA_DOT * self.re / s
        self.K = ratio * self.Kc
        # The field's torque scale mu0 M S l H0 = K 8 pi eta a^3 Y^C
        self.c = self.K * 8 * np.pi * ETA * self.a**3 * self.YC
        self.M = self.c / (MU0 * np.pi * self.D**2 / 4 * L_FIBER * H0)

    def stress(self, p, omega):
        """S + 1/2 eps.T_field of the fiber at axis p turning at omega."""
        E, I = self.E, np.eye(3)
        q = E @ p
        s = p @ q
        pp = np.outer(p, p)
        pq = np.outer(p, q) + np.outer(q, p)
        d0 = 1.5 * s * (pp - I / 3)
        d1 = pq - 2 * s * pp
        d2 = E + 0.5 * s * (I + pp) - pq
        w = np.cross(self.Omega - omega, p)
        S = 20 / 3 * np.pi * ETA * self.a**3 * (
            self.XM * d0 + self.YM * d1 + self.ZM * d2) \
            + 4 * np.pi * ETA * self.a**3 * self.YH * (
                np.outer(w, p) + np.outer(p, w))
        e = np.array([0, 0, 1.0])
        T = self.c * (p @ e) * np.cross(p, e)
        return S + 0.5 * np.einsum("ijk,k->ij", EPS, T)

    def intrinsic(self, P):
        """Shear, N1, N2 of a fiber's stress P over eta gammaDot V_fiber."""
        scale = ETA * GAMMA_DOT * np.pi * self.D**2 / 4 * L_FIBER
        return np.array([P[0, 2], P[0, 0] - P[2, 2], P[2, 2] - P[1, 1]]) \
            / scale

    def in_plane_rate(self, theta):
        """dtheta/dt in the flow-gradient plane (theta from the flow)."""
        return -(self.A * np.sin(theta)**2 + self.B * np.cos(theta)**2) \
            + self.K * np.sin(theta) * np.cos(theta)

    def in_plane_average(self):
        """Time average over the rotation (K < K_c) or at the locked angle,
        of shear, N1, N2 (over eta gammaDot V_fiber)."""
        def at(theta):
            p = np.array([np.cos(theta), 0, np.sin(theta)])
            omega = np.array([0, -self.in_plane_rate(theta), 0])
            return self.intrinsic(self.stress(p, omega))
        if self.K >= self.Kc:
            s = self.re**2 + 1
            locked = np.arctan((self.K * s + np.sqrt(
                self.K**2 * s**2 - 4 * GAMMA_DOT**2 * self.re**2))
                / (2 * GAMMA_DOT * self.re**2))
            return at(locked)
        # dt = dtheta/|rate| over a half turn (the line's period)
        theta = np.linspace(0, np.pi, 200001)
        weight = 1 / np.abs(self.in_plane_rate(theta))
        values = np.array([at(th) for th in theta[::50]])
        w = weight[::50]
        return np.trapz(values * w[:, None], theta[::50], axis=0) \
            / np.trapz(w, theta[::50])

    def jeffery_average(self, p0, periods=2):
        """Time average of shear, N1, N2 along the torque-free orbit from
        axis p0 (RK4 over whole Jeffery periods)."""
        lam = (self.re**2 - 1) / (self.re**2 + 1)

        def rate(p):
            q = self.E @ p
            return np.cross(self.Omega, p) + lam * (q - (p @ q) * p)
        T = jeffery_period(GAMMA_DOT, self.re)
        n = int(periods * T / 2e-4)
        h = periods * T / n
        p = np.asarray(p0, float) / np.linalg.norm(p0)
        values = []
        for _ in range(n + 1):
            dp = rate(p)
            omega = np.cross(p, dp) + (self.Omega @ p) * p
            values.append(self.intrinsic(self.stress(p, omega)))
            k1 = dp
            k2 = rate(p + h / 2 * k1)
            k3 = rate(p + h / 2 * k2)
            k4 = rate(p + h * k3)
            p = p + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            p /= np.linalg.norm(p)
        return np.trapz(np.array(values), dx=h, axis=0) / (periods * T)


# Measurement --------------------------------------------------------------

def window_mean(t, x, window):
    """Trapezoid mean of x(t) over window = (t0, t1), the ends
    interpolated."""
    grid = np.concatenate(([window[0]], t[(t > window[0]) & (t < window[1])],
                           [window[1]]))
    return np.trapz(np.interp(grid, t, x), grid) / (window[1] - window[0])


def measure(name, fiber, axis, magnetic, window, two_way=False,
            steady=False):
    """The fiber's intrinsic shear, N1, N2 from the solver's bulk stress
    (each row holds the step's stress at its midpoint) and each wall's
    intrinsic shear (at the step's end) averaged over window, with its
    block-average error where the state is steady (nan otherwise)."""
    case = os.path.join(HERE, "runs", name + ("TwoWay" if two_way else ""))
    make_case(os.path.join(HERE, "case"), case,
              [(PROPERTIES, "fibers/diameter", fiber.D),
               (PROPERTIES, "magnetic/type",
                "magneticCharges" if magnetic else "none"),
               (PROPERTIES, "magnetic/magnetisation/M", fiber.M),
               (PROPERTIES, "coupling",
                "{ type twoWay; stresslet true; }" if two_way
                else "{ type oneWay; }"),
               ("controlDict", "endTime", round(window[1] + 2 * DT, 6)),
               ("controlDict", "deltaT", DT),
               ("controlDict", "writeInterval", 1000)])
    positions = os.path.join(case, "constant", "fiberPositions")
    with open(positions) as f:
        text = f.read()
    with open(positions, "w") as f:
        f.write(re.sub(r"\(1 0 0\)", "({} {} {})".format(*axis), text))
    set_linear_couette(case)
    run_solver(case)
    c, eta = read_stress(case)
    # window_mean holds the end values beyond the rows: rows that stop
    # short of the window (a run cut off) must fail, not be extended
    if c["t"][0] > window[0] + 1.5 * DT or c["t"][-1] < window[1]:
        raise ValueError(f"{case}: stress.dat holds t = {c['t'][0]:g} to "
                         f"{c['t'][-1]:g} s, not the window {window[0]:g} "
                         f"to {window[1]:g} s")
    phi = np.pi * fiber.D**2 / 4 * L_FIBER / 1e-9
    scale = eta * c["gammaDot"] * phi
    series = [c["total_xz"] / scale,
              (c["total_xx"] - c["total_zz"]) / scale,
              (c["total_zz"] - c["total_yy"]) / scale]
    bulk = np.array([window_mean(c["t"] - 0.5 * DT, x, window)
                     for x in series])
    inside = (c["t"] >= window[0]) & (c["t"] <= window[1])
    walls = []
    for wall in ("wallBottom_xz", "wallTop_xz"):
        x = (c[wall] / (eta * c["gammaDot"]) - 1) / phi
        # A block error only where the state is steady: over whole periods
        # of a rotating fiber the mean is exact, its blocks are not
        walls.append((window_mean(c["t"], x, window),
                      block_mean(x[inside], DT)[1] if steady else np.nan))
    return bulk, walls


def main():
    result = Verdict("diluteRheology")
    rows, wallRows = [], []
    print(f"{'scene':>22} {'[eta] measured':>15} {'theory':>10} "
          f"{'error':>9} {'N1 meas':>9} {'theory':>9} {'N2 meas':>9} "
          f"{'theory':>9}")

    def compare(label, fiber, axis, magnetic, window, theory, walls=False):
        name = label.replace(" ", "").replace("/", "").replace("=", "")
        measured, oneWayWalls = measure(name, fiber, axis, magnetic, window)
        error = abs(measured[0] / theory[0] - 1)
        normal = np.max(np.abs(measured[1:] - theory[1:])) / abs(theory[0])
        rows.append((label, measured, theory, error, normal, oneWayWalls))
        print(f"{label:>22} {measured[0]:15.5f} {theory[0]:10.5f} "
              f"{error:9.2e} {measured[1]:9.4f} {theory[1]:9.4f} "
              f"{measured[2]:9.4f} {theory[2]:9.4f}")
        if walls:
            bulk, wall = measure(name, fiber, axis, magnetic, window, True,
                                 steady=fiber.K >= fiber.Kc)
            wallRows.append((label, theory[0], measured[0], bulk[0], wall))
        return measured

    # (a) in-plane Jeffery orbits, two periods from the flow direction
    for rc in (10, 20):
        fiber = Fiber(rc)
        T = jeffery_period(GAMMA_DOT, fiber.re)
        compare(f"in-plane l/D = {rc}", fiber, (1, 0, 0), False,
                (0, T), fiber.in_plane_average(), walls=rc == 10)
    # (b) log-rolling and a 3D orbit, l/D = 10
    fiber = Fiber(10)
    T = jeffery_period(GAMMA_DOT, fiber.re)
    compare("log-rolling l/D = 10", fiber, (0, 1, 0), False, (0, 1.0),
            fiber.jeffery_average((0, 1, 0), 1))
    axis = (np.sqrt(0.5), np.sqrt(0.5), 0)
    compare("3D orbit l/D = 10", fiber, axis, False, (0, T),
            fiber.jeffery_average(axis, 1))
    # (c) the field along the gradient
    field = {}
    for ratio in (0.5, 1.5, 3.0):
        fiber = Fiber(10, ratio)
        if ratio < 1:
            period = np.pi / np.sqrt(fiber.A * fiber.B - fiber.K**2 / 4)
            window = (0, 2 * period)
        else:
            window = (5.0, 6.0)
        theory = fiber.in_plane_average()
        field[ratio] = (compare(f"field K/K_c = {ratio:g}", fiber,
                                (1, 0, 0), True, window, theory, walls=True),
                        theory)

    worst = max(r[3] for r in rows)
    worst_normal = max(r[4] for r in rows)
    oneWay = max(abs(w[0]) for r in rows for w in r[5])
    print(f"\none-way, the walls measure the fluid alone: largest wall "
          f"(eta_eff/eta - 1)/phi = {oneWay:.2e}")
    result.check("intrinsic viscosity max relative error", worst, TOLERANCE,
                 worst <= TOLERANCE)
    result.check("normal-stress differences max error over the shear part",
                 worst_normal, TOLERANCE, worst_normal <= TOLERANCE)

    print(f"\ntwo-way with the stresslet, (eta_eff/eta - 1)/phi:\n"
          f"{'scene':>22} {'theory':>9} {'one-way bulk':>12} "
          f"{'two-way bulk':>12} {'still wall':>20} {'moving wall':>20} "
          f"{'wall error':>10}")
    worstWall = worstBulk = 0
    for label, theory, oneWayBulk, bulk, wall in wallRows:
        error = max(abs(w[0] / theory - 1) for w in wall)
        worstWall = max(worstWall, error)
        worstBulk = max(worstBulk, max(abs(w[0] / bulk - 1) for w in wall))
        print(f"{label:>22} {theory:9.4f} {oneWayBulk:12.4f} {bulk:12.4f} "
              + " ".join(f"{w[0]:10.4f} +-{w[1]:7.1e}" for w in wall)
              + f" {error:10.2e}")
    result.check("walls (two-way, stresslet) max relative error against "
                 "theory", worstWall, WALL_TOLERANCE,
                 worstWall <= WALL_TOLERANCE)
    result.check("walls against the same run's bulk, max relative "
                 "difference", worstBulk, WALL_BULK_TOLERANCE,
                 worstBulk <= WALL_BULK_TOLERANCE)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ratios = np.concatenate((np.linspace(0, 0.98, 25),
                             np.linspace(1.02, 3.5, 25)))
    ax.plot(ratios, [Fiber(10, r).in_plane_average()[0] for r in ratios],
            lw=2, alpha=0.6, label="theory (in-plane, l/D = 10)")
    ax.plot([0] + list(field), [rows[0][1][0]]
            + [m[0] for m, _ in field.values()], "o",
            label="fiberFoam, bulk stress (one-way)")
    for index, (side, marker) in enumerate((("still", "v"), ("moving", "^"))):
        ax.errorbar([0] + list(field), [r[4][index][0] for r in wallRows],
                    np.nan_to_num([2 * r[4][index][1] for r in wallRows]),
                    fmt=marker, mfc="none", capsize=3,
                    label=f"{side} wall (two-way, stresslet; 2 sigma)")
    ax.set_xlabel("K/K_c (field along the gradient)")
    ax.set_ylabel("(eta_eff/eta - 1)/phi")
    ax.set_title("Dilute magnetic fibers: particle viscosity")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "diluteRheology.png"), dpi=110)
    print(f"plot: {os.path.join(HERE, 'diluteRheology.png')}")
    return result.finish()


if __name__ == "__main__":
    sys.exit(main())
