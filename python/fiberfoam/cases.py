"""Prepare and run copies of a template case."""

import os
import shutil

from .foamFields import run, set_entry


def make_case(template, case, entries=()):
    """Copy template to case (replacing it), restore 0/ from 0.orig/, set
    the (dictionary, entry, value) triples and run blockMesh."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(template, case, ignore=shutil.ignore_patterns(
        "0", "[1-9]*", "0.[0-9]*", "processor*", "postProcessing", "VTK",
        "log.*", "polyMesh"))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    for dictionary, entry, value in entries:
        set_entry(case, dictionary, entry, value)
    run(case, "blockMesh")
    return case


def run_solver(case, solver="fiberFoam"):
    run(case, solver)
    return case
