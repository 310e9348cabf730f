"""Reads sphFoam cases: particle fields (ascii or binary field files), the
time directories, system/runParameters-style entries and the solver log.
Only numpy; the format is doc/fieldFiles.md."""
import os
import re

import numpy as np

_CLASS_SHAPE = {"scalarField": (np.float64, 1), "vectorField": (np.float64, 3), "labelField": (np.int32, 1)}


def _header(text):
    m = re.search(r"FoamFile\s*\{(.*?)\}", text, re.S)
    if not m:
        raise ValueError("no FoamFile header")
    return m.group(1), m.end()


def _listLayout(path):
    """(raw bytes, format, dtype, width, count, offset of the first value,
    offset of the list's end) of a field file: ascii lists end at ")" after
    the values' last line; binary ones after count x width values."""
    with open(path, "rb") as fh:
        raw = fh.read()
    block, end = _header(raw[:4096].decode("latin-1"))
    cls = re.search(r"\bclass\s+(\w+)\s*;", block).group(1)
    fmt = re.search(r"\bformat\s+(\w+)\s*;", block).group(1)
    dtype, width = _CLASS_SHAPE[cls]
    # after the header and the banner comment line: the count, then '('
    m = re.compile(rb"\n\s*(\d+)\s*\n\(").search(raw, end)
    if not m:
        raise ValueError("%s: no list found" % path)
    n = int(m.group(1))
    start = m.end()
    if fmt == "binary":
        stop = start + n * width * np.dtype(dtype).itemsize
    else:
        stop = raw.index(b")\n\n", start) if width == 1 else raw.index(b"\n)", start) + 1
    return raw, fmt, dtype, width, n, start, stop


def readField(path):
    """The values of one field file as a numpy array (N or N x 3)."""
    raw, fmt, dtype, width, n, start, stop = _listLayout(path)
    if fmt == "binary":
        data = np.frombuffer(raw, dtype=dtype, count=n * width, offset=start)
    else:
        text = raw[start:stop].decode("ascii").replace("(", " ").replace(")", " ")
        data = np.array(text.split(), dtype=dtype)
    return data.reshape(n, width) if width == 3 else data


def writeField(path, values):
    """Replaces the values of an existing field file (same count, class and
    format, header and comments kept), atomically (temporary file, then
    rename): how a script edits a start that sphParticles wrote."""
    raw, fmt, dtype, width, n, start, stop = _listLayout(path)
    values = np.asarray(values, dtype=dtype)
    if values.shape != ((n, width) if width == 3 else (n,)):
        raise ValueError("%s: values of shape %s for a field of %d x %d" % (path, values.shape, n, width))
    if fmt == "binary":
        body = values.tobytes()
    elif width == 3:
        body = ("\n" + "".join("(%.17g %.17g %.17g)\n" % tuple(v) for v in values)).encode("ascii")
    else:
        one = "%d\n" if dtype == np.int32 else "%.17g\n"
        body = ("\n" + "".join(one % v for v in values)).encode("ascii")
    tmp = path + ".tmp"
    with open(tmp, "wb") as fh:
        fh.write(raw[:start] + body + raw[stop:])
    os.replace(tmp, path)


def phaseNames(path):
    """phaseNames (a b ...) from the header of a phase field file."""
    with open(path, "rb") as fh:
        head = fh.read(4096).decode("latin-1")
    m = re.search(r"phaseNames\s*\(([^)]*)\)", head)
    return m.group(1).split() if m else []


def timeDirs(case):
    """(time, name) of the case's time directories, sorted by time."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "position")) or os.path.isfile(os.path.join(case, name, "fluid.npz")):
            out.append((t, name))
    return sorted(out)


def entry(path, key):
    """The first number of 'key value;' in a dictionary file."""
    with open(path) as fh:
        for line in fh:
            m = re.match(r"\s*%s\s+([-+0-9.eE]+)\s*;" % re.escape(key), line)
            if m:
                return float(m.group(1))
    raise KeyError("%s: no entry '%s'" % (path, key))


def domainBox(path):
    """((x_min, y_min), (x_max, y_max)) of the domain block of a
    sphParticlesDict (the numbers as written: no macros)."""
    with open(path) as fh:
        text = fh.read()
    m = re.search(r"\bdomain\s*\{([^}]*)\}", text, re.S)
    ends = [re.search(r"\b%s\s*\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)" % key, m.group(1)) if m else None
            for key in ("min", "max")]
    if not all(ends):
        raise KeyError("%s: no domain { min (...); max (...); }" % path)
    return tuple((float(e.group(1)), float(e.group(2))) for e in ends)


def word(path, key, default=None):
    """The word of 'key word;' in a dictionary file, or default when the file
    has no such entry (None: a KeyError)."""
    with open(path) as fh:
        for line in fh:
            m = re.match(r"\s*%s\s+([A-Za-z_]\w*)\s*;" % re.escape(key), line)
            if m:
                return m.group(1)
    if default is None:
        raise KeyError("%s: no entry '%s'" % (path, key))
    return default


def solverLog(case):
    """Steps, particles, wall time and phase constants from log.sphFoam."""
    info = {"steps": None, "particles": None, "ended": False, "phases": {}, "wallTime": None}
    path = os.path.join(case, "log.sphFoam")
    if not os.path.isfile(path):
        return info
    with open(path) as fh:
        lines = fh.read().splitlines()
    for line in lines:
        m = re.match(r"\s*Steps:\s*(\d+),\s*particles:\s*(\d+),\s*wall time [^(]*\(([0-9.]+) s\)", line)
        if m:
            info["steps"], info["particles"], info["wallTime"] = int(m.group(1)), int(m.group(2)), float(m.group(3))
        m = re.match(r"\s+(\w+): rho0 ([0-9.eE+-]+), c0 ([0-9.eE+-]+), gamma ([0-9.eE+-]+), B ([0-9.eE+-]+), "
                     r"mu ([0-9.eE+-]+), alpha ([0-9.eE+-]+)", line)
        if m:
            info["phases"][m.group(1)] = {"rho0": float(m.group(2)), "c0": float(m.group(3)),
                                          "alpha": float(m.group(7))}
    info["ended"] = bool(lines) and lines[-1].strip() == "End"
    return info


def fluidState(case, name):
    """Positions, phase index and volume (m/rho) of the fluid particles at one time."""
    d = os.path.join(case, name)
    if not os.path.isfile(os.path.join(d, "position")):
        # a run brought back from another host: packParticles.py's fluid.npz
        z = np.load(os.path.join(d, "fluid.npz"))
        x = np.zeros((len(z["phase"]), 3))
        x[:, :2] = z["xy"]
        return x, z["phase"].astype(np.int32), z["vol"].astype(np.float64)
    x = readField(os.path.join(d, "position"))
    phase = readField(os.path.join(d, "phase"))
    kind = readField(os.path.join(d, "kind"))
    vol = readField(os.path.join(d, "mass")) / readField(os.path.join(d, "rho"))
    fluid = kind == 0
    return x[fluid], phase[fluid], vol[fluid]


def writeCsv(path, keys, rows):
    """rows (dicts) as CSV, written atomically (temporary file, then rename)."""
    import csv
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow(r)
    os.replace(tmp, path)


def savePng(fig, path):
    """A matplotlib figure as PNG, written atomically."""
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, path)


def writeValidation(case, rows):
    """validation.csv with the union of the rows' keys (in first-seen order),
    and each row printed on one line; returns the keys."""
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    writeCsv(os.path.join(case, "validation.csv"), keys, rows)
    for r in rows:
        print("  ".join("%s %s" % (k, r[k]) for k in keys if k in r))
    return keys


def finish(case, rows, series, failures, plot=None):
    """validation.csv, the plots (plot(case, series), unless None), the
    failures printed; returns the exit status."""
    writeValidation(case, rows)
    if plot is not None:
        plot(case, series)
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0
