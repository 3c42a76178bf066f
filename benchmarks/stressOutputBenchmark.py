#!/usr/bin/python3
"""Benchmark: what the stress output (writeStress) costs the cloud.

The magnetorheology tutorial's scene with the field on (80 fibers, contacts,
magnetic charges, two-way with stresslets), 200 steps, run with
writeStress true and false in interleaved rounds; prints the cloud's own
time ('fiberCloud: ... took', summed) of each run, the means and their
ratio.

A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/stressOutputBenchmark.py [--rounds 4] [--steps 200]
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_solver  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(os.environ["FIBERFOAM_DIR"],
                        "tutorials/fiberFoam/magnetorheology")


def cloud_seconds(case):
    with open(os.path.join(case, "log.fiberFoam")) as f:
        return sum(float(t) for t in re.findall(r"took (\S+) s", f.read()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--steps", type=int, default=200)
    args = parser.parse_args()
    times = {"true": [], "false": []}
    for round_ in range(args.rounds):
        for write in times:
            case = make_case(
                TEMPLATE, os.path.join(HERE, "runs", f"stress_{write}"),
                [("constant/fiberCloudProperties", "writeStress", write),
                 ("controlDict", "endTime", args.steps * 0.005),
                 ("controlDict", "writeInterval", 1000)])
            run_solver(case)
            times[write].append(cloud_seconds(case))
            print(f"round {round_ + 1}: writeStress {write:5}: cloud "
                  f"{times[write][-1]:.3f} s")
    on, off = (sum(times[w]) / len(times[w]) for w in ("true", "false"))
    print(f"mean cloud time {on:.3f} s with the stress output, {off:.3f} s "
          f"without: ratio {on / off:.4f}")


if __name__ == "__main__":
    sys.exit(main())
