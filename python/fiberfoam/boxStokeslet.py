"""The regular part of the shear box's Stokeslet: what a point force's
periodic images and the no-slip walls add to the velocity at the force.

A force F e_x at height z0 in Stokes flow, periodic in x and y (Lx, Ly),
between no-slip walls at z = 0 and H, moves the fluid at its own point by
the free-space Stokeslet (singular) plus a regular velocity G F; a small
body there moves with its free-space mobility plus G F (the Hasimoto-type
box correction, here with walls). Computed mode by mode of the lateral
Fourier series (k on the box's lattice):

  - k = 0: the plane-averaged flow, F z0 (H - z0)/(eta H Lx Ly);
  - k != 0: the walls' correction to the free mode, the homogeneous
    Stokes solutions (e^{+-kz}, z e^{+-kz}) that bring the free mode to
    rest at both walls, toroidal and poloidal (through w = i beta,
    (D^2 - k^2)^2 beta = k k_x f'/eta); it falls as e^{-2k min(z0, H-z0)};
  - the free modes summed over the lattice minus the free Stokeslet
    itself, both with the same lateral Gaussian of width s, whose
    difference converges as s -> 0 (the lattice's Madelung-type constant).

faxen_check() reproduces Faxen's coefficient for a sphere moving parallel
to two walls at mid-gap: G = -1.004/(6 pi eta h), h = H/2, for Lx, Ly >> H.
"""

import numpy as np


def _lattice(Lx, Ly, k_max):
    """The lateral wave vectors k != 0 with |k| <= k_max."""
    nx = int(k_max * Lx / (2 * np.pi)) + 1
    ny = int(k_max * Ly / (2 * np.pi)) + 1
    kx, ky = np.meshgrid(2 * np.pi * np.arange(-nx, nx + 1) / Lx,
                         2 * np.pi * np.arange(-ny, ny + 1) / Ly,
                         indexing="ij")
    kx, ky = kx.ravel(), ky.ravel()
    k = np.hypot(kx, ky)
    keep = (k > 0) & (k <= k_max)
    return kx[keep], ky[keep], k[keep]


def _wall_correction(kx, k, H, z0):
    """Per mode, eta A times the walls' correction to u_x at z0 for a unit
    force along x."""
    hat_x = kx / k
    E = np.exp(-k * H)
    h1, h2 = z0, H - z0

    # Toroidal (in-plane, across k): free v = C e^{-k|z - z0|}/(2k),
    # C = t_x; v_h = d1 e^{k(z - H)} + d2 e^{-kz} zero at both walls
    t_x2 = 1 - hat_x**2
    v0 = np.exp(-k * h1) / (2 * k)
    vH = np.exp(-k * h2) / (2 * k)
    det = 1 - E**2
    d1 = (-vH + E * v0) / det
    d2 = (-v0 + E * vH) / det
    toroidal = t_x2 * (d1 * np.exp(-k * h2) + d2 * np.exp(-k * h1))

    # Poloidal: free beta = -C (z - z0) e^{-k|z - z0|}/4, C = k_x/k, with
    # u_par = -beta'/k; beta_h = (c1 + c2 (z - H)) e^{k(z - H)}
    # + (c3 + c4 z) e^{-kz}, beta and beta' zero at both walls
    bf0 = h1 * np.exp(-k * h1) / 4
    dbf0 = -np.exp(-k * h1) * (1 - k * h1) / 4
    bfH = -h2 * np.exp(-k * h2) / 4
    dbfH = -np.exp(-k * h2) * (1 - k * h2) / 4
    n = k.size
    M = np.zeros((n, 4, 4))
    M[:, 0] = np.stack([E, -H * E, np.ones(n), np.zeros(n)], axis=1)
    M[:, 1] = np.stack([k * E, E * (1 - k * H), -k, np.ones(n)], axis=1)
    M[:, 2] = np.stack([np.ones(n), np.zeros(n), E, H * E], axis=1)
    M[:, 3] = np.stack([k, np.ones(n), -k * E, E * (1 - k * H)], axis=1)
    rhs = -np.stack([bf0, dbf0, bfH, dbfH], axis=1)
    c = np.linalg.solve(M, rhs[..., None])[..., 0]
    e1, e2 = np.exp(k * (z0 - H)), np.exp(-k * z0)
    dbeta = ((c[:, 1] + k * (c[:, 0] + c[:, 1] * (z0 - H))) * e1
             + (c[:, 3] - k * (c[:, 2] + c[:, 3] * z0)) * e2)
    poloidal = hat_x**2 * (-dbeta / k)
    return toroidal + poloidal


def _lattice_minus_free(Lx, Ly, s):
    """eta times the free modes' lattice sum minus the free Stokeslet,
    both with a lateral Gaussian of width s (u_x at the force, unit force
    along x): sum (2 - kx^2/k^2)/(4 k A) e^{-k^2 s^2/2} - integral."""
    kx, ky, k = _lattice(Lx, Ly, 9 / s)
    A = Lx * Ly
    lattice = np.sum((2 - (kx / k)**2) / (4 * k * A)
                     * np.exp(-0.5 * (k * s)**2))
    free = 3 / (16 * np.pi) * np.sqrt(np.pi / 2) / s
    return lattice - free


def regular_velocity(Lx, Ly, H, z0, eta, include_plane=True):
    """G: the regular velocity along x at the force per unit force along x
    [m/(N s)]. include_plane False leaves out the plane-averaged flow."""
    h = min(z0, H - z0)
    kx, _, k = _lattice(Lx, Ly, 45 / h)
    walls = np.sum(_wall_correction(kx, k, H, z0)) / (Lx * Ly)
    # The Madelung-type part, extrapolated in s^2 from two widths
    s = min(Lx, Ly) / 40
    lattice = (4 * _lattice_minus_free(Lx, Ly, s / 2)
               - _lattice_minus_free(Lx, Ly, s)) / 3
    plane = z0 * (H - z0) / (H * Lx * Ly) if include_plane else 0
    return (walls + lattice + plane) / eta


def faxen_check(eta=1.0):
    """G 6 pi eta h at mid-gap for Lx = Ly = 16 H (Faxen: -1.004)."""
    H = 1.0
    return regular_velocity(16 * H, 16 * H, H, 0.5 * H, eta) \
        * 6 * np.pi * eta * 0.5 * H


if __name__ == "__main__":
    print(f"Faxen's mid-gap coefficient: {faxen_check():.4f} (-1.004)")
