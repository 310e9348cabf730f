"""The bubble and spike tips of an interFoam twin of the Rayleigh-Taylor tank
(tutorials/multiphase/rayleighTaylor/makeInterFoam.py): the lowest cell
centre with alpha.heavy > 0.5 (spike) and the highest with alpha.heavy < 0.5
(bubble) at each written time, on the block mesh that makeInterFoam.py
writes (one block, cells numbered row by row from the bottom). Only the
standard library and numpy."""
import os
import re

import numpy as np

_NUMBER = re.compile(r"^[0-9.eE+-]+$")


def meshSize(case):
    """(nx, ny, height) of the twin's blockMeshDict: the block's cell counts
    and the top of the tank."""
    path = os.path.join(case, "system", "blockMeshDict")
    text = open(path).read()
    m = re.search(r"hex\s*\([^)]*\)\s*\(\s*(\d+)\s+(\d+)\s+1\s*\)", text)
    v = re.search(r"vertices\s*\(\s*\(([^)]*)\)\s*\(([^)]*)\)\s*\(([^)]*)\)", text)
    if not m or not v:
        raise ValueError("%s: not a blockMeshDict of makeInterFoam.py (one hex block, vertices first)" % path)
    return int(m.group(1)), int(m.group(2)), float(v.group(3).split()[1])


def viscosity(case):
    """The twin's kinematic viscosity (both phases have the same)."""
    path = os.path.join(case, "constant", "transportProperties")
    m = re.search(r"\bnu\s+([0-9.eE+-]+)\s*;", open(path).read())
    if not m:
        raise ValueError("%s: no nu" % path)
    return float(m.group(1))


def alphaValues(path):
    """The internal field of a written alpha.heavy (ascii, nonuniform or
    uniform), or None where the file holds none."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s+\d+\s*\((.*?)\)\s*;", text, re.S)
    if m:
        return np.array(m.group(1).split(), dtype=float)
    return None


def tipSeries(case):
    """(t, ySpike, yBubble) arrays over the twin's written times."""
    nx, ny, height = meshSize(case)
    dy = height / ny
    times = sorted((d for d in os.listdir(case) if _NUMBER.match(d)
                    and os.path.exists(os.path.join(case, d, "alpha.heavy"))), key=float)
    ts, spikes, bubbles = [], [], []
    for t in times:
        a = alphaValues(os.path.join(case, t, "alpha.heavy"))
        if a is None or a.size != nx * ny:
            continue
        rows = a.reshape(ny, nx)
        heavyRows = np.nonzero(rows.max(axis=1) > 0.5)[0]
        lightRows = np.nonzero(rows.min(axis=1) < 0.5)[0]
        if heavyRows.size == 0 or lightRows.size == 0:
            continue
        ts.append(float(t))
        spikes.append((heavyRows.min() + 0.5) * dy)
        bubbles.append((lightRows.max() + 0.5) * dy)
    if not ts:
        raise ValueError("%s: no written alpha.heavy of %d x %d cells" % (case, nx, ny))
    return np.array(ts), np.array(spikes), np.array(bubbles)


def label(case):
    nx, ny, _ = meshSize(case)
    return "interFoam %d x %d, nu %.2g" % (nx, ny, viscosity(case))
