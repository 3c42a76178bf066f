"""The suspension's stress from postProcessing/<cloud>/<t0>/stress.dat.

The cloud writes, each step, the particle stress per unit box volume by
contribution (fiberStress.H), the fluid's Sigma_xz, Sigma_yz on each wall,
<pp> and the mean magnetisation. From them, for the steady state:

    bulk:  eta_eff/eta = 1 + <total_xz>/(eta gammaDot)
    walls: eta_eff/eta = <wall_xz>/(eta gammaDot), bottom and top
    N1 = <total_xx - total_zz>, N2 = <total_zz - total_yy>

(flow x, gradient z, vorticity y; the Newtonian fluid has no normal-stress
differences). Each mean has an error bar from block averages: blocks of at
least three correlation times (the integrated autocorrelation time of the
series), at least ten blocks.
"""

import glob
import os
import re

import numpy as np


MU0 = 4e-7 * np.pi


def log_magnetisation(case):
    """M and H0 [A/m] from the case's log.fiberFoam ((0, 0) without a
    field)."""
    with open(os.path.join(case, "log.fiberFoam")) as f:
        found = re.search(r"magnetisation M = (\S+) A/m at H0 = (\S+) A/m",
                          f.read())
    return (float(found.group(1)), float(found.group(2))) if found else (0, 0)


def mason_number(eta, gamma_dot, M):
    """Mn = eta gammaDot/(mu0 M^2) (inf without a field)."""
    return eta * gamma_dot / (MU0 * M**2) if M > 0 else np.inf


def read_rows(path, columns):
    """The numeric rows of a stress.dat; a last line that a killed run left
    half-written is dropped, any other malformed line is an error naming
    the file."""
    with open(path) as f:
        lines = [line for line in f if line.strip() and line[0] != "#"]
    widths = [len(line.split()) for line in lines]
    if lines and columns and widths[-1] != columns:
        lines, widths = lines[:-1], widths[:-1]
    if columns and any(w != columns for w in widths):
        bad = next(i for i, w in enumerate(widths) if w != columns)
        raise ValueError(f"{path}: row {bad + 1} has {widths[bad]} columns, "
                         f"the header {columns}")
    if not lines:
        return np.empty((0, columns or 0))
    return np.array([[float(x) for x in line.split()] for line in lines])


def read_stress(path):
    """Columns of a stress.dat (or of every stress.dat of a case, in time
    order, restarts appended): a dict of arrays keyed by the header, and
    the fluid viscosity eta from the header."""
    if os.path.isdir(path):
        files = sorted(
            glob.glob(os.path.join(path, "postProcessing", "*", "*",
                                   "stress.dat")),
            key=lambda f: float(os.path.basename(os.path.dirname(f))))
        if not files:
            raise FileNotFoundError(f"no postProcessing/*/*/stress.dat in "
                                    f"{path}")
    else:
        files = [path]
    names, eta, blocks = None, None, []
    starts = [float(os.path.basename(os.path.dirname(f))) for f in files] \
        if len(files) > 1 else []
    for index, f in enumerate(files):
        with open(f) as stream:
            for line in stream:
                if not line.startswith("#"):
                    break
                found = re.search(r"eta ([-+.0-9eE]+) Pa s", line)
                if found:
                    eta = float(found.group(1))
                if line.startswith("# t "):
                    names = line[1:].split()
        data = read_rows(f, len(names) if names else None)
        # A run restarted from t0 replaces what an earlier run wrote after
        # t0 (an abandoned continuation, or the steps a kill lost)
        if index + 1 < len(starts) and data.size:
            data = data[data[:, 0] <= starts[index + 1] + 1e-12 * max(
                1.0, abs(starts[index + 1]))]
        if data.size:
            blocks.append(data)
    if names is None or eta is None:
        raise ValueError(f"{files[0]}: not a stress.dat (no header)")
    data = np.vstack(blocks)
    if np.any(np.diff(data[:, 0]) <= 0):
        raise ValueError(f"{path}: the stress.dat files overlap in time")
    columns = {name: data[:, i] for i, name in enumerate(names)}
    return columns, eta


def correlation_time(x, dt):
    """Integrated autocorrelation time of a series sampled every dt: dt
    (1/2 + sum of the autocorrelation up to its first zero crossing)."""
    x = np.asarray(x, float) - np.mean(x)
    n = x.size
    if n < 4 or not np.any(x):
        return dt
    spectrum = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(spectrum * np.conj(spectrum))[:n]
    acf /= acf[0]
    first = np.argmax(acf <= 0) if np.any(acf <= 0) else n
    return dt * (0.5 + acf[1:first].sum())


def block_mean(x, dt):
    """Mean, its standard error from block averages, and the correlation
    time found. Blocks of three correlation times; where that leaves fewer
    than ten, ten shorter blocks. The error is at least sigma sqrt(2 tau/T)
    of a stationary series of length T, which short blocks underestimate;
    below thirty correlation times the window is too short to trust
    either."""
    x = np.asarray(x, float)
    tau = correlation_time(x, dt)
    length = max(1, int(np.ceil(3 * tau / dt)))
    blocks = x.size // length
    if blocks < 10:
        length = max(1, x.size // 10)
        blocks = x.size // length
    means = x[:blocks * length].reshape(blocks, length).mean(axis=1)
    error = means.std(ddof=1) / np.sqrt(blocks) if blocks > 1 else np.inf
    # Never below the error the correlation time gives the mean of a
    # stationary series, sigma sqrt(2 tau/T): short blocks underestimate
    error = max(error, x.std() * np.sqrt(2 * tau / (x.size * dt)))
    return x.mean(), error, tau


def steady_viscosity(path, start=None):
    """Steady-state measures from the rows at t >= start (default: the
    second half of the run): a dict of (mean, error) for 'bulk',
    'wallBottom', 'wallTop' (eta_eff/eta), 'N1', 'N2' (over eta gammaDot),
    and 'tau' (the largest correlation time found), 't' (the window)."""
    c, eta = read_stress(path)
    t = c["t"]
    if not np.all(c["gammaDot"] > 0):
        raise ValueError(f"{path}: the shear rate is not positive in some "
                         "rows: a viscosity needs a sheared box")
    if start is None:
        start = t[0] + 0.5 * (t[-1] - t[0])
    keep = t >= start
    if keep.sum() < 20:
        raise ValueError(f"only {keep.sum()} steps after t = {start:g}: run "
                         "longer or start earlier")
    dt = np.median(np.diff(t[keep]))
    scale = eta * c["gammaDot"][keep]
    series = {
        "bulk": 1 + c["total_xz"][keep] / scale,
        "wallBottom": c["wallBottom_xz"][keep] / scale,
        "wallTop": c["wallTop_xz"][keep] / scale,
        "N1": (c["total_xx"][keep] - c["total_zz"][keep]) / scale,
        "N2": (c["total_zz"][keep] - c["total_yy"][keep]) / scale,
    }
    result, tau = {}, 0
    for name, x in series.items():
        mean, error, tau_x = block_mean(x, dt)
        result[name] = (mean, error)
        tau = max(tau, tau_x)
    result["tau"] = tau
    result["t"] = (t[keep][0], t[keep][-1])
    return result


def report(result):
    """Lines a person reads: each measure with its error bar."""
    t0, t1 = result["t"]
    lines = [f"steady state t = {t0:g} ... {t1:g} s, correlation time "
             f"{result['tau']:.3g} s"]
    spans = (t1 - t0) / max(result["tau"], 1e-300)
    if spans < 30:
        lines.append(f"warning: the window holds {spans:.3g} correlation "
                     "times, fewer than 30 (ten blocks of three): the error "
                     "bars are rough; run longer")
    labels = {
        "bulk": "eta_eff/eta from the bulk stress  ",
        "wallBottom": "eta_eff/eta from the still wall   ",
        "wallTop": "eta_eff/eta from the moving wall  ",
        "N1": "N1/(eta gammaDot) (particle)      ",
        "N2": "N2/(eta gammaDot) (particle)      ",
    }
    for name, label in labels.items():
        mean, error = result[name]
        lines.append(f"{label} {mean:.6g} +- {error:.2g}")
    return lines
