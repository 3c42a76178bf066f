#!/usr/bin/python3
"""Test: bad input stops fiberFoam with a message that names the keyword or
the fiber and says what is allowed.

Each case changes one thing in tests/cases/fiberBox, runs fiberFoam, and
requires a non-zero exit and the expected words in its output. A fiber
made invalid in a written cloud (restarted from it) must stop with an
OpenFOAM fatal error naming the fiber, the time and the quantity, not an
uncaught exception of the physics kernels; a restart from a written time
whose fibers have another size than fibers/length and diameter stops
before that, naming the keywords. Misspelled optional keywords of the
cloud's dictionary and of its contact, magnetic, coupling and history
dictionaries are warned about, naming them, and the run goes on.
"""

import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.environ["FIBERFOAM_DIR"], "python"))
from fiberfoam.cases import check_refused, make_case  # noqa: E402
from fiberfoam.foamFields import run, set_entry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROPERTIES = "constant/fiberCloudProperties"


def positions(*fibers):
    """A positions file body with the given (centre, axis) pairs."""
    rows = "\n".join(f"    (({c}) ({a}))" for c, a in fibers)
    return ("FoamFile { version 2.0; format ascii; class dictionary; "
            f"object fiberPositions; }}\nfibers\n(\n{rows}\n);\n")


def remove(entry, dictionary=PROPERTIES):
    return lambda case: run(case, "foamDictionary", dictionary, "-entry",
                            entry, "-remove", log="log.foamDictionary")


def setting(entry, value, dictionary=PROPERTIES):
    return lambda case: set_entry(case, dictionary, entry, value)


def fibers_file(*fibers):
    def write(case):
        with open(os.path.join(case, "constant", "fiberPositions"), "w") as f:
            f.write(positions(*fibers))
    return write


def box(**sizes):
    """Resize the box (caseParameters) and mesh it again."""
    def change(case):
        for name, value in sizes.items():
            set_entry(case, "caseParameters", name, value)
        run(case, "blockMesh")
    return change


def maxwell_fluid(case):
    """An upper-convected Maxwell fluid (laminarModel Maxwell, its stress
    field sigma given)."""
    with open(os.path.join(case, "constant/turbulenceProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; "
                "object turbulenceProperties; }\nsimulationType laminar;\n"
                "laminar { laminarModel Maxwell; MaxwellCoeffs { nuM 1e-4; "
                "lambda 0.1; } }\n")
    with open(os.path.join(case, "0/sigma"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class "
                "volSymmTensorField; object sigma; }\ndimensions [0 2 -2 0 0 "
                "0 0];\ninternalField uniform (0 0 0 0 0 0);\nboundaryField\n"
                "{ bottom { type zeroGradient; } top { type zeroGradient; } "
                "\".*\" { type cyclic; } }\n")


def changes(*steps):
    return lambda case: [step(case) for step in steps]


def given_with_diameter(value, fiber=3):
    """Run to 0.1 s, give its cloud to the case's start (0/lagrangian) with
    the diameter of the fiber of that id set to value, and run again from
    the start (a restart from a written time refuses fibers of another
    size). The cloud writes its fibers in the order of their cells."""
    def change(case):
        set_entry(case, "controlDict", "endTime", 0.1)
        run(case, "fiberFoam")
        shutil.move(os.path.join(case, "0.1", "lagrangian"),
                    os.path.join(case, "0", "lagrangian"))
        shutil.rmtree(os.path.join(case, "0.1"))
        cloud = os.path.join(case, "0/lagrangian/fiberCloud")
        with open(os.path.join(cloud, "fiberId")) as f:
            ids = re.search(r"^\d+\(([\d\s]*)\)", f.read(), re.M).group(1)
        index = [int(i) for i in ids.split()].index(fiber)
        path = os.path.join(cloud, "diameter")
        with open(path) as f:
            text = f.read()
        n, D = re.search(r"^(\d+)\{(.*)\}$", text, re.M).groups()
        values = [D] * int(n)
        values[index] = str(value)
        with open(path, "w") as f:
            f.write(text.replace(f"{n}{{{D}}}", f"{n}({' '.join(values)})"))
        set_entry(case, "controlDict", "endTime", 0.2)
    return change


def restarted_with_length(value):
    """Run to 0.1 s, change fibers/length in the dictionary, and restart
    from there."""
    def change(case):
        set_entry(case, "controlDict", "endTime", 0.1)
        run(case, "fiberFoam")
        set_entry(case, PROPERTIES, "fibers/length", value)
        set_entry(case, "controlDict", "endTime", 0.2)
    return change


MAGNETIC = ("{{ type magneticCharges; H0 1000; direction (0 0 1); "
            "magnetisation {{ type constant; M {}; }} fieldTorque true; "
            "periodicShells 0; wallImages false; }}")


CASES = [
    ("unknown hydrodynamics", setting("hydrodynamics/type", "stokesian"),
     ["stokesian", "spheroid", "none"]),
    ("unknown coupling", setting("coupling/type", "threeWay"),
     ["threeWay", "oneWay", "twoWay"]),
    ("unknown sampling", setting("sampling/type", "nearest"),
     ["nearest", "lattice", "interpolation"]),
    ("unknown orientation scheme", setting("orientationScheme", "RK4"),
     ["RK4", "Euler", "midpoint"]),
    ("missing fiber length", remove("fibers/length"), ["length"]),
    ("negative diameter", setting("fibers/diameter", -1e-5),
     ["diameter", "positive"]),
    ("l/D below Cox's range", setting("fibers/length", 2e-5),
     ["l/D >= 3"]),
    ("missing fluid density", remove("rho", "constant/transportProperties"),
     ["rho", "transportProperties"]),
    ("fiber outside the box", fibers_file(("2e-3 5e-4 5e-4", "1 0 0")),
     ["fiber 0", "outside the box"]),
    ("fiber cutting a wall", fibers_file(("5e-4 5e-4 2e-5", "0 0 1")),
     ["fiber 0", "cuts a wall"]),
    ("overlapping fibers", fibers_file(("5e-4 5e-4 5e-4", "1 0 0"),
                                       ("5.2e-4 5.05e-4 5e-4", "0 1 0")),
     ["fibers 0 and 1 overlap"]),
    ("random: number and volume fraction",
     lambda case: [setting("initialFibers", "{ type random; number 3; "
                           "volumeFraction 0.01; }")(case)],
     ["number", "volumeFraction"]),
    ("random: too dense to place",
     setting("initialFibers", "{ type random; volumeFraction 0.4; "
             "maxAttempts 50; }"),
     ["placed only", "maxAttempts"]),
    ("fibers longer than the box side",
     changes(box(Lx=5e-4, Ly=5e-4), setting("fibers/length", 6e-4)),
     ["length + diameter", "box's side", "enlarge the box"]),
    ("fibers longer than the gap",
     changes(box(Lz=3e-4), setting("fibers/length", 3e-4)),
     ["length + diameter", "gap Lz"]),
    ("fibers reaching half the box side",
     changes(setting("fibers/length", 4.95e-4),
             fibers_file(("5e-4 2e-4 5e-4", "1 0 0"),
                         ("5e-4 8e-4 5e-4", "1 0 0"))),
     ["length + diameter", "nearest periodic image"]),
    ("two PISO correctors at diffusion number 160",
     changes(setting("deltaT", 0.025, "system/controlDict"),
             setting("PIMPLE/nCorrectors", 2, "system/fvSolution")),
     ["nu dt/dx^2 = 1", "exceeds 40", "nCorrectors 3", "lower deltaT"]),
    ("a non-Newtonian fluid", maxwell_fluid,
     ["Maxwell", "Newtonian", "laminarModel Stokes"]),
    ("a generalised-Newtonian transport model",
     changes(setting("transportModel", "CrossPowerLaw",
                     "constant/transportProperties"),
             setting("CrossPowerLawCoeffs", "{ nu0 1e-3; nuInf 1e-4; "
                     "m 1; n 0.5; }", "constant/transportProperties")),
     ["transportModel CrossPowerLaw", "transportModel Newtonian"]),
    ("given: a fiber's l/D below 3", given_with_diameter(5e-5),
     ["FOAM FATAL ERROR", "fiber 3 at time 0.005", "l/D >= 3", "l/D = 2"]),
    ("given: a fiber's diameter negative", given_with_diameter(-1e-5),
     ["FOAM FATAL ERROR", "fiber 3 at time 0.005", "diameter",
      "positive"]),
    ("restart: fibers/length changed", restarted_with_length(1.2e-4),
     ["fibers/length 0.00012", "cannot change at a restart"]),
    ("maxSubCycles 0", setting("maxSubCycles", 0),
     ["maxSubCycles 0", "at least 1"]),
    ("a negative constant magnetisation", setting("magnetic",
                                                  MAGNETIC.format(-5)),
     ["M -5", "must not be negative"]),
    ("roughness as large as the fiber radius",
     setting("contact", "{ type roughContact; roughness 5e-6; friction 0.3; "
             "frictionLaw coulomb; lubrication none; outerGap 0; "
             "referenceVelocity 1e-5; }"),
     ["roughness 5", "must stay below the fiber radius"]),
    ("history of a fiber not in the cloud", setting("history/fibers",
                                                    "(0 99)"),
     ["fibers: 99 are not in the cloud", "ids 0 to 5"]),
    ("one cell across the gap", box(nz=1), ["1 cell across the gap",
                                            "nz >= 2"]),
]


def main():
    failures = 0
    for index, (name, change, words) in enumerate(CASES):
        case = make_case(os.path.join(HERE, "fiberBox"),
                         os.path.join(HERE, "runs", f"badInput{index}"))
        change(case)
        failures += not check_refused(name, case, words)

    # A submodel given by its type alone is that submodel, not an error
    case = make_case(os.path.join(HERE, "fiberBox"),
                     os.path.join(HERE, "runs", "submodelWord"),
                     [(PROPERTIES, "contact", "none"),
                      (PROPERTIES, "magnetic", "none"),
                      ("controlDict", "endTime", 0.01)])
    ran = subprocess.run(["fiberFoam"], cwd=case, capture_output=True,
                         text=True).returncode == 0
    failures += not ran
    print(f"'contact none;' and 'magnetic none;' as words: "
          f"{'PASS' if ran else 'FAIL'}")

    # Misspelled optional keywords: a warning naming each, the run goes on
    case = make_case(os.path.join(HERE, "fiberBox"),
                     os.path.join(HERE, "runs", "misspelled"),
                     [(PROPERTIES, "maxSubCycle", 5),
                      (PROPERTIES, "history/intervall", 2),
                      (PROPERTIES, "coupling", "{ type twoWay; "
                                               "stresslett true; }"),
                      (PROPERTIES, "initialFibers/files", "x"),
                      (PROPERTIES, "sampling/kernel", "x"),
                      ("controlDict", "endTime", 0.01)])
    done = subprocess.run(["fiberFoam"], cwd=case, capture_output=True,
                          text=True)
    output = done.stdout + done.stderr
    warned = done.returncode == 0 and all(
        f"keyword {key} is unknown here" in output
        for key in ("maxSubCycle", "intervall", "stresslett", "files",
                    "kernel"))
    failures += not warned
    print(f"misspelled optional keywords warned, the run goes on: "
          f"{'PASS' if warned else 'FAIL'}")
    print(f"{len(CASES) + 2 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
