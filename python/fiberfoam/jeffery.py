"""Jeffery orbits: theory and measurement from a fiber history file."""

import numpy as np


def cox_aspect_ratio(rc):
    """Equivalent spheroid aspect ratio of a cylinder of aspect ratio rc."""
    return 1.24 * rc / np.sqrt(np.log(rc))


def jeffery_period(gamma_dot, re):
    """Period of a full 2 pi turn of the axis vector."""
    return 2 * np.pi / gamma_dot * (re + 1 / re)


def jeffery_angle(t, gamma_dot, re):
    """Angle from the flow direction in the flow-gradient plane of a fiber
    starting along the flow: tan(theta) = -tan(w t)/re, w = gamma_dot re/
    (re^2 + 1); returned continuous (unwrapped), decreasing."""
    w = gamma_dot * re / (re**2 + 1)
    phase = w * np.asarray(t)
    turns = np.floor(phase / np.pi + 0.5)
    return np.arctan(-np.tan(phase - turns * np.pi) / re) - turns * np.pi


def read_history(path):
    """Columns of fiberHistory.dat: a dict of arrays keyed by the header."""
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(names)}


def flow_gradient_angle(history):
    """Unwrapped angle of the axis from the flow direction (x) towards the
    gradient direction (z)."""
    return np.unwrap(np.arctan2(history["axis_z"], history["axis_x"]))


def measured_period(t, angle):
    """Full-turn period from the times the unwrapped angle passes multiples
    of -pi (the fiber's line returns every half period), linearly
    interpolated; needs at least two passes."""
    k = np.arange(1, int(np.floor(-angle.min() / np.pi)) + 1)
    if k.size < 2:
        raise ValueError("fewer than two half turns recorded")
    times = [np.interp(-kk * np.pi, angle[::-1], t[::-1]) for kk in k]
    return 2 * (times[-1] - times[0]) / (k[-1] - k[0])


def resistance(re):
    """X_A, Y_A, Y_C of a prolate spheroid of aspect ratio re (closed
    forms; re well above 1)."""
    e = np.sqrt(1 - 1 / re**2)
    L = np.log((1 + e) / (1 - e))
    D1 = -2 * e + (1 + e**2) * L
    XA = 8 / 3 * e**3 / D1
    YA = 16 / 3 * e**3 / (2 * e + (3 * e**2 - 1) * L)
    YC = 4 / 3 * e**3 * (2 - e**2) / D1
    return XA, YA, YC


def critical_field_rate(gamma_dot, re):
    """K_c = 2 gamma_dot re/(re^2 + 1): the field-torque rate K below which
    a fiber in shear with the field along the gradient keeps rotating."""
    return 2 * gamma_dot * re / (re**2 + 1)


def magnetisation_for(ratio, gamma_dot, length, diameter, eta, H0):
    """The magnetisation M that gives K/K_c = ratio, K = mu0 M S l H0/
    (8 pi eta a^3 Y_C), a = l/2, S = pi D^2/4, for a fiber of that length
    and diameter in shear gamma_dot."""
    re = cox_aspect_ratio(length / diameter)
    _, _, YC = resistance(re)
    K = ratio * critical_field_rate(gamma_dot, re)
    return K * 8 * np.pi * eta * (0.5 * length)**3 * YC / (
        4e-7 * np.pi * np.pi * diameter**2 / 4 * length * H0)
