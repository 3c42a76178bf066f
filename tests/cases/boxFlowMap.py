#!/usr/bin/python3
"""Test: boxFlowMap, the map between a case's cells and the
vorticity-vector-potential grid, on tests/cases/fiberBox's mesh, serially
and on two and four processes (boxFlowMapTest: the cell centres in
lattice order on every processor, a field to the grid and back, a node
list to the grid and back, the walls' velocities read off U, and the
lattice cells within two of a processor's mapped to their owner and its
cell), each processor mapping fewer than all the lattice's cells."""

import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import make_case, run_parallel, run_solver  # noqa: E402
from fiberfoam.foamFields import set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def passed(case, log):
    text = open(os.path.join(case, log)).read()
    checks = [line for line in text.splitlines()
              if line.startswith("boxFlowMapTest:")]
    print("\n".join(checks))
    return len(checks) == 5 and all(c.endswith("PASS") for c in checks)


def main():
    # 16 cells across x and y: a processor of (2 2 1) maps 12 of them
    case = make_case(os.path.join(HERE, "fiberBox"),
                     os.path.join(HERE, "runs", "boxFlowMap"),
                     [("caseParameters", "nx", 16),
                      ("caseParameters", "ny", 16)])
    run_solver(case, "boxFlowMapTest")
    ok = passed(case, "log.boxFlowMapTest")
    for n_procs, layout in ((2, "(2 1 1)"), (4, "(2 2 1)")):
        set_entry(case, "decomposeParDict", "numberOfSubdomains", n_procs)
        set_entry(case, "decomposeParDict", "coeffs/n", layout)
        run_parallel(case, n_procs, "boxFlowMapTest")
        ok = passed(case, "log.boxFlowMapTest") and ok
        with open(os.path.join(case, "log.boxFlowMapTest")) as f:
            mapped = re.findall(r"maps at most (\d+) of the (\d+) cells",
                                f.read())
        partial = bool(mapped) and int(mapped[0][0]) < int(mapped[0][1])
        print(f"{n_procs} processes: each maps at most "
              f"{' of '.join(mapped[0]) if mapped else '?'} lattice cells: "
              f"{'PASS' if partial else 'FAIL'}")
        ok = ok and partial
    print(f"boxFlowMap serial and on 2 and 4 processes: "
          f"{'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
