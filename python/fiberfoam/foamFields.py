"""Read OpenFOAM ascii fields and run OpenFOAM commands from Python."""

import os
import re
import subprocess

import numpy as np

_LIST = re.compile(
    r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", re.S)
_UNIFORM = re.compile(r"internalField\s+uniform\s+(\([^)]*\)|[^;]+);")


def read_internal_field(path, n_cells=None):
    """Cell values of an ascii volField file: (n,) scalars or (n, 3) vectors.

    A uniform field needs n_cells to be expanded.
    """
    with open(path) as f:
        text = f.read()
    match = _LIST.search(text)
    if match:
        count = int(match.group(2))
        body = text[match.end():]
        body = body[:body.index("\n)")]
        numbers = np.array(re.findall(r"[-+0-9.eE]+", body), dtype=float)
        width = numbers.size // count
        if numbers.size != count * width:
            raise ValueError(f"{path}: expected {count} values")
        return numbers if width == 1 else numbers.reshape(count, width)
    match = _UNIFORM.search(text)
    if match is None:
        raise ValueError(f"{path}: no ascii internalField found "
                         "(is writeFormat binary?)")
    value = np.array(re.findall(r"[-+0-9.eE]+", match.group(1)), dtype=float)
    if n_cells is None:
        raise ValueError(f"{path}: uniform field, n_cells needed")
    return np.tile(value, (n_cells, 1)) if value.size > 1 \
        else np.full(n_cells, value[0])


def set_internal_field(path, values):
    """Replace the uniform internalField of an ascii volVectorField file by
    the cell values (n, 3)."""
    rows = "\n".join(f"({x:.17g} {y:.17g} {z:.17g})" for x, y, z in values)
    with open(path) as f:
        text = f.read()
    text, count = _UNIFORM.subn(
        f"internalField   nonuniform List<vector>\n{len(values)}\n(\n"
        f"{rows}\n)\n;", text, count=1)
    if count != 1:
        raise ValueError(f"{path}: no uniform internalField to replace")
    with open(path, "w") as f:
        f.write(text)


def run(case, *command, log=None):
    """Run an OpenFOAM command in a case; raise with the log tail on error."""
    name = log or "log." + os.path.basename(command[0])
    with open(os.path.join(case, name), "w") as out:
        status = subprocess.call(
            command, cwd=case, stdout=out, stderr=subprocess.STDOUT,
            env=dict(os.environ, PWD=os.path.abspath(case)))
    if status != 0:
        with open(os.path.join(case, name)) as f:
            tail = "".join(f.readlines()[-20:])
        raise RuntimeError(f"{' '.join(command)} failed in {case}:\n{tail}")


def cell_centres(case):
    """Cell centres (n, 3) of a case's mesh, written once into 0/C."""
    path = os.path.join(case, "0", "C")
    if not os.path.exists(path):
        run(case, "postProcess", "-func", "writeCellCentres", "-time", "0",
            log="log.writeCellCentres")
    return read_internal_field(path)


def set_entry(case, dictionary, entry, value):
    """Set one dictionary entry (foamDictionary -set); dictionary is a path
    in the case, or a name in system/. Sub-dictionary entries use '/'."""
    path = dictionary if "/" in dictionary else os.path.join(
        "system", dictionary)
    run(case, "foamDictionary", path, "-entry", entry, "-set", str(value),
        log="log.foamDictionary")


def read_dictionary_scalars(path):
    """Plain 'keyword value;' scalar entries of a dictionary file."""
    values = {}
    with open(path) as f:
        for line in f:
            match = re.match(r"\s*(\w+)\s+([-+0-9.eE]+)\s*;", line)
            if match:
                values[match.group(1)] = float(match.group(2))
    return values


def time_directories(case):
    """Names of a case's time directories after 0, in time order."""
    names = []
    for name in os.listdir(case):
        try:
            if float(name) > 0 and os.path.isdir(os.path.join(case, name)):
                names.append(name)
        except ValueError:
            pass
    return sorted(names, key=float)


def read_function_object(path):
    """Columns of a function object's .dat file; '(x y z)' become 3 columns."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in
                         line.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)
