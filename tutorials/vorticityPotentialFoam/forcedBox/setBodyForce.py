#!/usr/bin/python3
"""Write the tutorial's body force into 0/bodyForce: a Gaussian force per
unit mass along y, amplitude 6 and width 0.15 Lz, at the box centre."""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.foamFields import (  # noqa: E402
    cell_centres, set_internal_field)

AMPLITUDE, WIDTH, CENTRE = 6.0, 0.15, np.array([0.5, 0.5, 0.5])


def main():
    centres = cell_centres(".")
    force = np.zeros_like(centres)
    r2 = ((centres - CENTRE)**2).sum(1)
    force[:, 1] = AMPLITUDE * np.exp(-r2 / (2 * WIDTH**2))
    set_internal_field(os.path.join("0", "bodyForce"), force)
    print(f"bodyForce: Gaussian along y, amplitude {AMPLITUDE}, width "
          f"{WIDTH}; total {force[:, 1].sum() / len(force):.5f} per unit "
          "volume of the box")


if __name__ == "__main__":
    sys.exit(main())
