"""End-to-end chains of fibers, from a fiber history (fiberHistory.dat).

Two fibers are bonded when their nearest ends are closer than 1.5 D
(across the cyclic faces in x and y); chains are the clusters of bonded
fibers (union-find), so a chain's length is its number of fibers.
"""

import numpy as np

from .jeffery import read_history


def read_frames(path):
    """Times, centres (frames x fibers x 3) and axes of a history that
    records the same fibers at every time it writes."""
    h = read_history(path)
    n = int(np.sum(h["t"] == h["t"][0]))
    times = h["t"].reshape(-1, n)[:, 0]
    centres = np.stack([h["x"], h["y"], h["z"]], axis=1).reshape(-1, n, 3)
    axes = np.stack([h["axis_x"], h["axis_y"], h["axis_z"]],
                    axis=1).reshape(-1, n, 3)
    return times, centres, axes


def cluster_sizes(centres, axes, length, diameter, box):
    """Sizes of the end-to-end clusters of one frame; box = (Lx, Ly)."""
    n = len(centres)
    ends = np.concatenate([centres + 0.5 * length * axes,
                           centres - 0.5 * length * axes])
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    d = ends[:, None, :] - ends[None, :, :]
    d[..., :2] -= box * np.round(d[..., :2] / box)
    near = np.linalg.norm(d, axis=2) < 1.5 * diameter
    for p, q in zip(*np.nonzero(np.triu(near, 1))):
        i, j = p % n, q % n
        if i != j:
            parent[root(i)] = root(j)
    roots = [root(i) for i in range(n)]
    return np.bincount(np.unique(roots, return_inverse=True)[1])


def chain_statistics(centres, axes, length, diameter, box):
    """Of one frame: number of chains (two or more fibers), their mean
    length, the largest, and the share of fibers in chains."""
    sizes = cluster_sizes(centres, axes, length, diameter, box)
    chained = sizes[sizes > 1]
    return {
        "chains": int(chained.size),
        "mean": float(chained.mean()) if chained.size else 0.0,
        "largest": int(sizes.max()),
        "share": float(chained.sum() / len(centres)),
    }
