#!/usr/bin/python3
"""Benchmark: what the stress output (writeStress) costs the cloud.

The magnetorheology tutorial's scene with the field on (80 fibers, contacts,
magnetic charges, two-way with stresslets), 200 steps, run with
writeStress true and false in interleaved rounds; prints the cloud's own
time ('fiberCloud: ... took', summed) of each run, each round's ratio, the
means and the median ratio. With --start, from the latest time of that
case (the tutorial's fieldOn/: the chained state) instead of from rest.

A benchmark, not a test: it prints figures and passes no verdict.

Usage: benchmarks/stressOutputBenchmark.py [--rounds 4] [--steps 200]
                                           [--start CASE]
"""

import argparse
import os
import re
import shutil
import statistics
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
    parser.add_argument("--start", help="a run of the scene to start from")
    args = parser.parse_args()
    start, latest = 0.0, None
    if args.start:
        times = [d for d in os.listdir(args.start)
                 if re.fullmatch(r"[0-9.eE+-]+", d)]
        if not times:
            parser.error(f"--start {args.start}: no time directory")
        latest = max(times, key=float)
        start = float(latest)
    # The scene alone, not the tutorial's runs
    template = os.path.join(HERE, "runs", "stressTemplate")
    shutil.rmtree(template, ignore_errors=True)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(TEMPLATE, d), os.path.join(template, d))
    times = {"true": [], "false": []}
    for round_ in range(args.rounds):
        for write in times:
            case = make_case(
                template, os.path.join(HERE, "runs", f"stress_{write}"),
                [("constant/fiberCloudProperties", "writeStress", write),
                 ("controlDict", "endTime", start + args.steps * 0.005),
                 ("controlDict", "writeInterval", 1000)])
            if latest is not None:
                shutil.copytree(os.path.join(args.start, latest),
                                os.path.join(case, latest))
            run_solver(case)
            times[write].append(cloud_seconds(case))
            print(f"round {round_ + 1}: writeStress {write:5}: cloud "
                  f"{times[write][-1]:.3f} s")
    on, off = (sum(times[w]) / len(times[w]) for w in ("true", "false"))
    ratios = [a / b for a, b in zip(times["true"], times["false"])]
    print("ratio per round: " + ", ".join(f"{r:.4f}" for r in ratios))
    print(f"mean cloud time {on:.3f} s with the stress output, {off:.3f} s "
          f"without: ratio {on / off:.4f}, median of the rounds "
          f"{statistics.median(ratios):.4f}")


if __name__ == "__main__":
    sys.exit(main())
