"""Observed orders of convergence."""

import numpy as np


def observed_orders(errors, resolutions):
    """Orders between successive errors of a refined sequence; resolutions
    grow with refinement (cells per length, or 1/step)."""
    return [np.log(e0 / e1) / np.log(r1 / r0)
            for e0, e1, r0, r1 in zip(errors, errors[1:], resolutions,
                                      resolutions[1:])]
