#!/usr/bin/python3
"""Test: the magneticChains tutorial forms chains along the field without
overlaps.

Runs tutorials/fiberFoam/magneticChains in a copy and requires: the mean
|z.e_H| rises from about 1/2 to above 0.95; at least five end-to-end chains
form; no contact gap (fiber-fiber or wall) goes deeper than the roughness;
the fiber count stays 40.
"""

import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TUTORIAL = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "tutorials/fiberFoam/magneticChains")


def main():
    case = run_solver(make_case(TUTORIAL, os.path.join(HERE, "runs",
                                                       "magneticChains")))
    summary = subprocess.run(
        [os.environ["FIBERFOAM_PYTHON"], "chainSummary.py"], cwd=case,
        capture_output=True, text=True, check=True).stdout
    rows = [line.split() for line in summary.splitlines()
            if re.match(r"\s*[0-9.]+\s+[0-9.]+\s+\d+\s+\d+\s+\d+%", line)]
    first, last = rows[0], rows[-1]
    with open(os.path.join(case, "log.fiberFoam")) as f:
        log = f.read()
    gaps = np.array([float(g) for g in
                     re.findall(r"smallest gap/D ([-0-9.eE+]+)", log)])
    counts = set(re.findall(r"fiberCloud: (\d+) fibers", log))
    ok = (float(first[1]) < 0.6 and float(last[1]) > 0.95
          and int(last[2]) >= 5 and gaps.min() > -0.05 and counts == {"40"})
    print(f"magneticChains: alignment {first[1]} -> {last[1]}, chains "
          f"{last[2]} (largest {last[3]}, {last[4]} of fibers), smallest "
          f"gap/D {gaps.min():.4f} (roughness 0.05), fibers {counts}: "
          f"{'PASS' if ok else 'FAIL'}")
    print(f"{int(ok)} passed, {int(not ok)} failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
