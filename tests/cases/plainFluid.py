#!/usr/bin/python3
"""Test: without constant/fiberCloudProperties fiberFoam is the carrier
fluid alone, on any mesh: bit for bit pimpleFoam.

OpenFOAM's own pimpleFoam tutorial planarPoiseuille (from the source
set-up unpacked: a channel started by a pressure-gradient source, with the
laminar models Stokes and Maxwell), run to t = 0.5 with pimpleFoam and
with fiberFoam: the end time must hold the same files, every field
identical.
The shear-box checks, the fiber cloud and its Newtonian-fluid check do
not apply there.
"""

import filecmp
import glob
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.foamFields import run, set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
END = "0.5"


def tutorial():
    """The planarPoiseuille tutorial of the OpenFOAM source in use."""
    roots = [os.environ.get("FOAM_TUTORIALS", "")] + glob.glob(os.path.join(
        os.environ.get("FIBERFOAM_CACHE", os.path.expanduser(
            "~/.cache/fiberFoam")), "openfoam-*", "tutorials"))
    for root in roots:
        path = os.path.join(root, "incompressible/pimpleFoam/laminar/"
                            "planarPoiseuille")
        if os.path.isdir(path):
            return path
    raise RuntimeError("no planarPoiseuille tutorial in " + str(roots))


def prepared(name, model):
    case = os.path.join(HERE, "runs", name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(tutorial(), case)
    for template, target in (("system/controlDict.template",
                              "system/controlDict"),
                             ("constant/turbulenceProperties.template",
                              "constant/turbulenceProperties")):
        with open(os.path.join(case, template)) as f:
            text = f.read()
        with open(os.path.join(case, target), "w") as f:
            f.write(text.replace("END_TIME", END)
                    .replace("LAMINAR_MODEL", model))
    set_entry(case, "controlDict", "writeInterval", END)
    run(case, "blockMesh")
    return case


def main():
    failures = 0
    for model in ("Stokes", "Maxwell"):
        reference = prepared(f"plain_pimpleFoam_{model}", model)
        run(reference, "pimpleFoam")
        case = prepared(f"plain_fiberFoam_{model}", model)
        run(case, "fiberFoam")
        names = sorted(os.listdir(os.path.join(reference, END)))
        fields = [n for n in names
                  if os.path.isfile(os.path.join(reference, END, n))]
        different = [n for n in fields if not filecmp.cmp(
            os.path.join(reference, END, n), os.path.join(case, END, n),
            shallow=False)]
        extra = sorted(set(os.listdir(os.path.join(case, END)))
                       - set(names))
        ok = len(fields) >= 2 and not different and not extra
        failures += not ok
        print(f"planarPoiseuille ({model}): {len(fields)} fields at t = "
              f"{END} ({', '.join(fields)}); different from pimpleFoam: "
              f"{different or 'none'}; written by fiberFoam alone: "
              f"{extra or 'none'}: {'PASS' if ok else 'FAIL'}")
    print(f"{2 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
