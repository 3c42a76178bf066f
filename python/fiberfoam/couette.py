"""Start-up plane Couette flow: the analytic series solution."""

import numpy as np


def startup_velocity(z, t, h, U, nu, terms=None):
    """u(z, t) of the fluid between a still wall (z = 0) and a wall that
    starts moving at U (z = h) at t = 0:

        u = U z/h + (2U/pi) sum_n (-1)^n/n sin(n pi z/h) exp(-n^2 pi^2 nu t/h^2)
    """
    z = np.asarray(z, dtype=float)
    if terms is None:
        # exp(-n^2 pi^2 tau) < 1e-30 beyond this n
        tau = max(nu * t / h**2, 1e-8)
        terms = int(np.ceil(np.sqrt(70.0 / (np.pi**2 * tau)))) + 1
    n = np.arange(1, terms + 1)[:, None]
    series = ((-1.0)**n / n * np.sin(n * np.pi * z[None, :] / h)
              * np.exp(-(n * np.pi)**2 * nu * t / h**2)).sum(axis=0)
    return U * z / h + 2.0 * U / np.pi * series
