#!/usr/bin/python3
"""Benchmark: the cloud on 1, 2, 4 and 8 processes, and what they exchange.

The scene of benchmarks/dpmComparisonBenchmark.py (24 750 fibers,
l = 20 um, l/D = 10, volume fraction 0.5 %, 16^3 cells, dt = 5 ms,
two-way) with the full physics: roughContact and magnetic charges with
wall images, a 0.1 mm cut-off, and the pairs 40 um or more apart held over
the sub-steps. Serial and 'mpirun -np 2' (decomposed (2 1 1)) interleave
round by round: the wall-clock time per step (mean over the steps after
the first; median over the rounds) and the speed-up. Then 4 and 8
processes, (2 1 2) and (2 2 2): on this 2-core machine they are
oversubscribed, so only what each processor receives counts there: the
bytes per processor and step (halos, hand-overs, deposits, samples and
reactions: the log's "exchanges:" line) and the share of the other
processors' fibers its halos held (gathering every fiber would hold all
of them).

A benchmark, not a test: it prints figures and passes no verdict
(tests/cases/halo.py checks the trajectories against serial).

Usage: benchmarks/parallelBenchmark.py [--rounds 2] [--steps 4]
           [--fibers 24750]
"""

import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from dpmComparisonBenchmark import case_dir, fiber_run  # noqa: E402

SCENE = "+ magnetic 0.1 mm, held"
LAYOUTS = {1: None, 2: (2, 1, 1), 4: (2, 1, 2), 8: (2, 2, 2)}


def exchanged(name):
    """Mean bytes received per processor and step, and the largest share
    of the other processors' fibers the halos held."""
    with open(os.path.join(case_dir(name), "log.fiberFoam")) as f:
        halos = re.findall(r"exchanges: (\S+) bytes received per processor .*"
                           r" held (\S+) of", f.read())
    if not halos:
        return None, None
    return (np.mean([float(b) for b, _ in halos]),
            max(float(s) for _, s in halos))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--steps", type=int, default=4)
    parser.add_argument("--fibers", type=int, default=24750)
    args = parser.parse_args()

    times = {1: [], 2: []}
    for _ in range(args.rounds):
        for n in times:
            name = f"parallel_{n}"
            times[n].append(fiber_run(name, SCENE, args.steps, args.fibers,
                                      layout=LAYOUTS[n])[0])
    serial, two = (np.median(times[n]) for n in times)
    print(f"{args.fibers} fibers, {SCENE}, {args.steps} steps, "
          f"{args.rounds} rounds")
    print(f"serial {serial:.3f} s per step, -np 2 {two:.3f} s per step: "
          f"speed-up {serial / two:.2f}; by round: "
          + ", ".join(f"{a / b:.2f}" for a, b in zip(times[1], times[2])))

    print("| processes | layout | bytes received per processor and step "
          "| halos' share of the other processors' fibers |")
    print("| --- | --- | --- | --- |")
    for n in (2, 4, 8):
        name = f"parallel_{n}"
        if n > 2:
            fiber_run(name, SCENE, args.steps, args.fibers,
                      layout=LAYOUTS[n])
        received, share = exchanged(name)
        print(f"| {n} | ({' '.join(map(str, LAYOUTS[n]))}) | "
              f"{received:.4g} | {share:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
