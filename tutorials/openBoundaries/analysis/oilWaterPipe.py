#!/usr/bin/python3
"""Measures of the oil-water pipe runs (tutorials/openBoundaries/oilWaterPipe).

For each run directory (the last time written, its log and the open-boundary
monitor), writes one row of validation.csv. Time means cover the run's
last half, at most its last second (AVERAGE_SECONDS: the solver's
steadyState window).
- the mass flows through the two inlets and the outlet, averaged in time,
  beside the inflow eq. 29 gives (0.8 rho v_i D: the mean of 1 - (r/R)^4
  across the section is 4/5);
- the water holdup (area fraction of water) along the pipe in bins of D,
  its mean over the downstream half, and the equivalent interface height
  (holdup times D) at the three stations of the set-up;
- the pressure drop per metre along the centre line (least squares over the
  middle 80 % of the pipe, from the `pressure` set, averaged in time);
- the pattern measures: the interface roughness (standard deviation of the
  binned interface height over the downstream half, in D), the interface
  crossings per station line (the crossings of the sampled water
  fraction from one phase to the other, CROSSING: their time mean, and
  the share of lines crossed exactly once, 1 for stratified layers), the share of dispersed particles (all neighbours within 2 dp
  of the other phase; SPH only) and of smeared cells (interFoam only),
  the dispersed drops of each phase in the downstream half (connected
  regions that do not span it: count, mean and largest equivalent
  diameter; both codes), and a pattern name from the crossings and the
  roughness, the same criterion
  for both codes (thresholds in PATTERN; a first criterion, not calibrated
  against the experiments);
- the particle count over the run;
- the streamwise velocity across the pipe at the three stations (the
  `stations` sets, averaged in time), its peak per station in the row,
  and, in comparison.csv, its RMS difference from the interFoam twin's
  over the twin's peak;
- the water height at each station against time, from the same sets
  (D times the mean water fraction across the line), its time mean and
  its drift over the last two seconds (heightDrift_mm: the mean of the
  last second less that of the second before, the largest station's),
  the equilibrium monitor both codes share.

Runs of the interFoam twin (makeCase.py --solver interFoam) give the
holdup, interface heights, roughness and pressure gradient from their
alpha.water, cell centres and sets; comparison.csv puts each case's SPH
run (<case>_laminar) beside its twin (<case>_interFoam).

A run directory may also be a stored reference (row.csv, holdup.csv,
profiles.csv, heights.csv, as --write-reference DIR writes them for each
interFoam run into DIR/<run>/): its measures are read back, not made, so
that a case can be compared with an interFoam twin run elsewhere.

Usage: oilWaterPipe.py [--no-plot] [--test] [--write-reference DIR] caseDir runDir...
--test: exit 1 when a run did not end, lost or gained more than 2 % of its
particles (a sound run keeps its count to +-0.5 %: buffers recycle whole
particles; the pipe that drained by tensile instability lost 2.7 % of them
in 0.6 s, README.md), or an inlet's mean flow is off eq. 29's by more than 10 %.
Plots (unless --no-plot): pipe_<run>.png (the phases along the pipe),
holdup.png (the holdup along the pipe, all runs), profiles.png (U_x
across the pipe at the stations, all runs) and heights.png (the water
height at the stations against time, all runs); for the interFoam twin
pipe_<run>.png shows its cells coloured by alpha.water.
"""

import glob
import os
import re
import sys

import numpy as np

# sphFields (the field readers of the multiphase analyses) and exact (the
# two-layer channel flows of the twoPhase tutorials): beside this tutorial
# family in the source tree, or under $SPH_PROJECT_DIR in a copy.
for _family, _module in (("multiphase", "sphFields.py"), ("twoPhase", "exact.py")):
    for _d in (os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", _family, "analysis"),
               os.path.join(os.environ.get("SPH_PROJECT_DIR", ""), "tutorials", _family, "analysis")):
        if os.path.isfile(os.path.join(_d, _module)):
            sys.path.insert(0, _d)
            break
import exact             # noqa: E402
import interfaceQuality  # noqa: E402
import sphFields         # noqa: E402

# Thresholds of the pattern names (patternName): the share of station lines
# crossed exactly once by the interface below which the flow is dispersed,
# and the roughness (in D) above which a stratified flow is wavy.
PATTERN = {"stratified": 0.9, "wavy": 0.05}
# the fewest particles (or cells) of a dispersed drop (drops())
DROP_POINTS = 3
# the largest share of its particles a sound run gains or loses (--test)
COUNT_TOLERANCE = 0.02
# Time means span the run's last half, at most its last AVERAGE_SECONDS:
# the solver's steadyState window (makeCase.py), over which a run that
# stopped at equilibrium was steady. A full-size run from rest stops a
# few seconds after the oil front has left the pipe, and its last half
# held the front's passage at x = 1.5 m (case 2: 4.7 to 6 s of 7.9 s).
AVERAGE_SECONDS = 1.0


def averagingStart(tEnd):
    """The first time of the span the time means cover."""
    return max(0.5 * tEnd, tEnd - AVERAGE_SECONDS)


def parameters(run):
    """D, L, dp, the inlet speeds and densities of a run, from its dictionaries."""
    ob = open(os.path.join(run, "constant", "openBoundaries")).read()
    speeds = [float(v) for v in re.findall(r'U\s+\("([0-9.eE+-]+)\*\(1', ob)]
    dom = sphFields.entry(os.path.join(run, "constant", "domain"), "dp")
    pp = open(os.path.join(run, "constant", "phaseProperties")).read()
    rho = [float(v) for v in re.findall(r"rho0\s+\[[^\]]*\]\s+([0-9.eE+-]+)", pp)]
    nu = [float(v) for v in re.findall(r"\bnu\s+\[[^\]]*\]\s+([0-9.eE+-]+)", pp)]
    width = float(re.search(r"width\s+([0-9.eE+-]+)", ob).group(1))
    outlet = re.search(r"outlet\s*\{[^}]*origin\s+\(([^ ]+)", ob)
    return {"D": width, "L": float(outlet.group(1)), "dp": float(dom), "vWater": speeds[0], "vOil": speeds[1],
            "rhoWater": rho[0], "rhoOil": rho[1], "nuWater": nu[0], "nuOil": nu[1]}


def massFlows(run):
    files = sorted(glob.glob(os.path.join(run, "postProcessing", "openBoundaries", "*", "massFlow.dat")),
                   key=lambda f: float(f.split(os.sep)[-2]))
    if not files:
        return None
    # One file per start (postProcessing/openBoundaries/<startTime>); each
    # counts its cumulative masses from zero. A restart repeats the steps
    # after its start time, so the earlier file's rows from there on are
    # superseded, and the later file's masses continue from the earlier's.
    parts = [np.loadtxt(f, ndmin=2) for f in files]
    starts = [float(f.split(os.sep)[-2]) for f in files]
    out = []
    offset = None
    for k, m in enumerate(parts):
        if k + 1 < len(parts):
            m = m[m[:, 0] <= starts[k + 1] + 1e-12]
        if len(m) == 0:
            continue
        m = m.copy()
        if offset is not None:
            m[:, 1:-1:2] += offset
        offset = m[-1, 1:-1:2].copy()
        out.append(m)
    return np.vstack(out)


def massFlowsSelfCheck():
    """A run restarted at t = 1 from a write before its stop at 1.5:
    massFlows must drop the superseded rows and continue the masses."""
    import tempfile
    failures = []
    with tempfile.TemporaryDirectory() as run:
        def write(start, rows):
            d = os.path.join(run, "postProcessing", "openBoundaries", start)
            os.makedirs(d)
            np.savetxt(os.path.join(d, "massFlow.dat"), np.array(rows), header="time ...")
        # 2 kg/s into each inlet, 4 kg/s out, 100 particles
        write("0", [[t, 2 * t, 2, 2 * t, 2, 4 * t, 4, 100] for t in (0.5, 1.0, 1.5)])
        write("1", [[1 + t, 2 * t, 2, 2 * t, 2, 4 * t, 4, 100] for t in (0.5, 1.0)])
        m = massFlows(run)
        expected = [[t, 2 * t, 2, 2 * t, 2, 4 * t, 4, 100] for t in (0.5, 1.0, 1.5, 2.0)]
        if m is None or m.shape != (4, 8) or not np.allclose(m, expected):
            failures.append("massFlows does not stitch a restart: %s" % (None if m is None else m.tolist()))
    return failures


def holdupAlong(x, phase, vol, D, L, nBins):
    edges = np.linspace(0, L, nBins + 1)
    inPipe = (x[:, 1] >= 0) & (x[:, 1] <= D) & (x[:, 0] >= 0) & (x[:, 0] <= L)
    h = np.full(nBins, np.nan)
    b = np.clip(np.digitize(x[:, 0], edges) - 1, 0, nBins - 1)
    for k in range(nBins):
        m = inPipe & (b == k)
        if vol[m].sum() > 0:
            h[k] = vol[m & (phase == 0)].sum() / vol[m].sum()
    return 0.5 * (edges[1:] + edges[:-1]), h


def dispersedShare(x, phase, dp):
    """The share of particles isolated in the other phase (the instability
    analyses' criterion, interfaceQuality.isolated)."""
    from scipy.spatial import cKDTree
    if len(x) == 0:
        return 0.0
    return float(interfaceQuality.isolated(cKDTree(x[:, :2]), x, phase, dp).mean())


def drops(points, water, spacing, D, L):
    """The dispersed drops of each phase in the pipe's downstream half
    (L/2 < x < L, 0 < y < D): its connected regions (points of one phase
    closer than 1.5 spacings joined; a lattice's diagonal neighbours
    included) of at least DROP_POINTS points that do not span the half's
    length, as the continuous layers do (one or two particles or cells
    alone are strays, not resolved drops: dispersedShare counts the SPH
    ones). Their count per phase and the diameter of a circle of their area
    (spacing^2 a point), mean and largest over both phases, in mm. The same
    measure for particles (spacing dp) and for cells (their spacing)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    inHalf = (points[:, 0] > 0.5 * L) & (points[:, 0] < L) & (points[:, 1] > 0) & (points[:, 1] < D)
    out, diameters = {}, []
    for name, mine in (("Water", water), ("Oil", ~water)):
        p = points[inHalf & mine, :2]
        count = 0
        if len(p):
            pairs = cKDTree(p).query_pairs(1.5 * spacing, output_type="ndarray")
            graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(p), len(p)))
            n, label = connected_components(graph, directed=False)
            size = np.bincount(label, minlength=n)
            lo = np.full(n, np.inf)
            hi = np.full(n, -np.inf)
            np.minimum.at(lo, label, p[:, 0])
            np.maximum.at(hi, label, p[:, 0])
            spans = (lo < 0.5 * L + 2 * spacing) & (hi > L - 2 * spacing)
            drop = ~spans & (size >= DROP_POINTS)
            count = int(drop.sum())
            diameters += list(np.sqrt(4 * size[drop] * spacing ** 2 / np.pi))
        out["drops" + name] = count
    out["dropDiameterMean_mm"] = round(1e3 * float(np.mean(diameters)), 3) if diameters else 0.0
    out["dropDiameterMax_mm"] = round(1e3 * float(np.max(diameters)), 3) if diameters else 0.0
    return out


def pipePicture(case, name, points, rgb, reach, L, D, title):
    """pipe_<name>.png: the points along the pipe, each pixel in the colour
    (rgb, one row per point) of its nearest point, white farther than reach."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(12, 2.2))
    ax.set_xlim(0, L)
    ax.set_ylim(0, D)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    interfaceQuality.nearestImage(fig, ax, points, rgb, reach)
    sphFields.savePng(fig, os.path.join(case, "pipe_%s.png" % name))
    plt.close(fig)


def sampledTimes(setDir):
    """The sampled time directories of a set, in time order."""
    if not os.path.isdir(setDir):
        return []
    return sorted((d for d in os.listdir(setDir) if re.match(r"^[0-9.eE+-]+$", d)), key=float)


def averagedTimes(setDir):
    """The sampled time directories of a set that the time means cover."""
    times = sampledTimes(setDir)
    return [t for t in times if float(t) >= averagingStart(float(times[-1]))] if times else []


def meanGradient(run, L):
    """dp/dx on the centre line (least squares over the middle 80 %),
    averaged over the sampled times of the averaging span (both codes'
    pressures ring acoustically or numerically from step to step)."""
    pdir = os.path.join(run, "postProcessing", "pressure")
    grads = []
    for tp in averagedTimes(pdir):
        d = np.loadtxt(os.path.join(pdir, tp, "centreline_p.xy"))
        mid = (d[:, 0] > 0.1 * L) & (d[:, 0] < 0.9 * L)
        grads.append(np.polyfit(d[mid, 0], d[mid, 1], 1)[0])
    return round(float(np.mean(grads)), 3) if grads else float("nan")


# run name -> {station in mm: (y, mean U_x)}, for comparison.csv and profiles.png
PROFILES = {}


def velocityStations(run):
    """The streamwise velocity across the pipe at each station of the
    `stations` sets (x<mm>_U.xy, both codes), averaged over the sampled
    times of the averaging span: {mm: (y, mean U_x)}."""
    sdir = os.path.join(run, "postProcessing", "stations")
    sums, counts = {}, {}
    for tp in averagedTimes(sdir):
        for f in glob.glob(os.path.join(sdir, tp, "x*_U.xy")):
            mm = int(re.match(r"x(\d+)_U\.xy", os.path.basename(f)).group(1))
            d = np.loadtxt(f)
            if mm in sums and len(sums[mm][0]) != len(d):
                continue
            y, ux = d[:, 0], d[:, 1]
            sums[mm] = (y, sums[mm][1] + ux) if mm in sums else (y, ux.copy())
            counts[mm] = counts.get(mm, 0) + 1
    return {mm: (y, u / counts[mm]) for mm, (y, u) in sums.items()}


# run name -> {station in mm: (times, water height [m])}, for heights.png
HEIGHTS = {}


def stationWaterFractions(run, times=None):
    """(t, station in mm, y, water fraction) of every sampled time (or of
    the given time directories) on the `stations` lines (SPH: one minus
    the Shepard-interpolated phase index, oil 1; interFoam: alpha.water)."""
    sdir = os.path.join(run, "postProcessing", "stations")
    for tp in (sampledTimes(sdir) if times is None else times):
        for f in sorted(glob.glob(os.path.join(sdir, tp, "x*_*.xy"))):
            m = re.match(r"x(\d+)_(phase|alpha\.water)\.xy", os.path.basename(f))
            if not m:
                continue
            d = np.loadtxt(f)
            water = np.clip(1 - d[:, 1], 0, 1) if m.group(2) == "phase" else np.clip(d[:, 1], 0, 1)
            yield float(tp), int(m.group(1)), d[:, 0], water


def stationWaterHeights(run, D):
    """The water height at each station against time: D times the mean
    water fraction across the pipe on the `stations` lines, at every
    sampled time. {mm: (times, heights)}."""
    out = {}
    for t, mm, y, water in stationWaterFractions(run):
        height = np.sum(0.5 * (water[1:] + water[:-1]) * np.diff(y)) / (y[-1] - y[0]) * D
        out.setdefault(mm, ([], []))
        out[mm][0].append(t)
        out[mm][1].append(height)
    return {mm: (np.array(t), np.array(h)) for mm, (t, h) in out.items()}


# A crossing of the interface along a station line: the water fraction
# passing from below CROSSING[0] to above CROSSING[1] or back (a Schmitt
# trigger, so that an interpolated fraction wavering about 1/2 at one
# interface counts once).
CROSSING = (0.25, 0.75)


def crossings(water):
    """How many times a profile of the water fraction crosses from one
    phase to the other."""
    state, n = None, 0
    for w in water:
        now = "water" if w > CROSSING[1] else ("oil" if w < CROSSING[0] else state)
        if state is not None and now != state:
            n += 1
        state = now
    return n


def crossingsSelfCheck():
    failures = []
    for profile, want in (([1, 1, 0.9, 0.1, 0, 0], 1), ([1, 0.55, 0.45, 0.52, 0.48, 0], 1),
                          ([1, 0, 1, 1, 0, 0], 3), ([1, 1, 1], 0), ([0.5, 0.5], 0)):
        if crossings(profile) != want:
            failures.append("crossings(%s) = %d, not %d" % (profile, crossings(profile), want))
    return failures


def addInterfaceCrossings(row, run):
    """The interface crossings per station line over the averaged sampled
    times and the stations: their mean, and the share of lines crossed
    exactly once (stratifiedShare: 1 for layers that span every station;
    below where a phase breaks into drops or patches, which a line crosses
    twice or more, or misses). The same measure in both codes, from the
    same sets."""
    counts = [crossings(w) for _, _, _, w in
              stationWaterFractions(run, averagedTimes(os.path.join(run, "postProcessing", "stations")))]
    if counts:
        row["interfaceCrossings"] = round(float(np.mean(counts)), 3)
        row["stratifiedShare"] = round(float(np.mean([c == 1 for c in counts])), 3)


def patternName(row):
    """The pattern by the measured criteria (PATTERN), the same for both codes."""
    if row.get("stratifiedShare", 1) < PATTERN["stratified"]:
        return "dispersed"
    return "wavy stratified" if row["roughness"] > PATTERN["wavy"] else "smooth stratified"


def addStationHeights(row, run, D):
    """Per station: the water height's mean over the averaging span (beside
    the binned holdup of the last instant) and its drift, the mean over the
    last second less the mean over the second before, in mm: an equilibrium
    monitor that reads the same in both codes."""
    heights = stationWaterHeights(run, D)
    HEIGHTS[row["run"]] = heights
    drifts = []
    for mm, (t, h) in sorted(heights.items()):
        if len(t) < 4:
            continue
        last = t >= averagingStart(t[-1])
        row["meanWaterHeight_x%d" % mm] = round(float(h[last].mean()), 6)
        a, b = t >= t[-1] - 1, (t >= t[-1] - 2) & (t < t[-1] - 1)
        if t[-1] - t[0] >= 2 and a.any() and b.any():
            drifts.append(abs(float(h[a].mean() - h[b].mean())))
    if drifts:
        row["heightDrift_mm"] = round(1e3 * max(drifts), 3)


# SPH run name -> the developed two-layer laminar state of its case
DEVELOPED = {}


def addDeveloped(row, par):
    """The developed laminar state for the run's inflows (eq. 29's mean
    0.8 v_i D per inlet): flat layers under one pressure gradient, the
    far-downstream limit of the equations both codes solve
    (exact.stratified, walls at -D/2 and D/2); in comparison.csv and
    profiles.png."""
    D = par["D"]
    DEVELOPED[row["run"]] = exact.stratified(par["rhoWater"], par["nuWater"], par["rhoOil"], par["nuOil"],
                                             0.8 * par["vWater"] * D, 0.8 * par["vOil"] * D, D)


def developedValue(dev, measure):
    """A comparison.csv measure in the developed state (None: not defined)."""
    height = dev.yi + 0.5 * dev.H
    if measure == "holdupDownstream":
        return round(height / dev.H, 4)
    if measure.startswith(("interfaceHeight_x", "meanWaterHeight_x")):
        return round(height, 6)
    if measure == "dpdx":
        return round(-dev.G, 3)
    if measure.startswith("Umax_x"):
        return round(dev.umax(), 4)
    return None


def addProfiles(row, run):
    profiles = velocityStations(run)
    PROFILES[row["run"]] = profiles
    for mm, (y, u) in sorted(profiles.items()):
        row["Umax_x%d" % mm] = round(float(u.max()), 4)


def readOfField(path):
    """The internalField of an ascii OpenFOAM volField (scalars or vectors)."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\n\)\s*;", text, re.S)
    if not m:
        u = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        return None if not u else float(u.group(1))
    body = m.group(3)
    if m.group(1) == "vector":
        return np.array([[float(v) for v in t] for t in re.findall(r"\(([^ ]+) ([^ ]+) ([^ )]+)\)", body)])
    return np.array([float(v) for v in body.split()])


def isInterFoam(run):
    return "interFoam" in open(os.path.join(run, "system", "controlDict")).read()


def analyseInterFoam(case, run, plot):
    """The same measures for the interFoam twin: the holdup from alpha.water
    on the cells (all of one size: the SPH lattice), the pressure gradient
    from its centre-line set; no particle counts or inlet monitors."""
    text = open(os.path.join(run, "constant", "transportProperties")).read()
    times = sorted((float(d), d) for d in os.listdir(run) if re.match(r"^[0-9.eE+-]+$", d) and float(d) > 0
                   and os.path.isfile(os.path.join(run, d, "alpha.water")))
    tEnd, last = times[-1]
    C = readOfField(os.path.join(run, last, "C"))
    alpha = readOfField(os.path.join(run, last, "alpha.water"))
    pts = open(os.path.join(run, "constant", "polyMesh", "points")).read()
    xs = [float(v) for v in re.findall(r"\(([-0-9.eE+]+) [-0-9.eE+]+ [-0-9.eE+]+\)", pts)]
    L = max(xs)
    bm = open(os.path.join(run, "system", "controlDict")).read()
    D = float(re.search(r"x\d+ \{ type uniform; axis y; start \([^)]*\); end \([^ ]+ ([^ ]+) ", bm).group(1))
    row = {"run": os.path.basename(os.path.normpath(run)), "solver": "interFoam", "L": L, "endTime": tEnd,
           "ended": "End" in open(os.path.join(run, "log.interFoam")).read().rstrip().splitlines()[-4:]
           if os.path.isfile(os.path.join(run, "log.interFoam")) else False, "cells": len(alpha)}
    inPipe = C[:, 1] < D
    nBins = max(4, int(round(L / D)))
    edges = np.linspace(0, L, nBins + 1)
    b = np.clip(np.digitize(C[:, 0], edges) - 1, 0, nBins - 1)
    h = np.array([alpha[inPipe & (b == k)].mean() for k in range(nBins)])
    xc = 0.5 * (edges[1:] + edges[:-1])
    down = xc > 0.5 * L
    row["holdupDownstream"] = round(float(h[down].mean()), 4)
    for x in ([0.5, 1.0, 1.5] if L >= 1.6 else [0.25 * L, 0.5 * L, 0.75 * L]):
        row["interfaceHeight_x%g" % round(x * 1000)] = round(float(np.interp(x, xc, h) * D), 6)
    row["roughness"] = round(float(np.std(h[down])), 4)
    row["smearedShare"] = round(float(((alpha > 0.1) & (alpha < 0.9) & inPipe).sum() / inPipe.sum()), 4)
    from scipy.spatial import cKDTree
    spacing = float(np.median(cKDTree(C[:, :2]).query(C[:, :2], k=2)[0][:, 1]))
    row.update(drops(C, np.asarray(alpha) > 0.5, spacing, D, L))
    row["dpdx"] = meanGradient(run, L)
    addProfiles(row, run)
    addStationHeights(row, run, D)
    addInterfaceCrossings(row, run)
    row["pattern"] = patternName(row)
    logPath = os.path.join(run, "log.interFoam")
    if os.path.isfile(logPath):
        clock = re.findall(r"ClockTime = ([0-9.eE+-]+) s", open(logPath).read())
        row["wallTime"] = float(clock[-1]) if clock else float("nan")
    if plot:
        # the cells (one per SPH particle, the same lattice) coloured by alpha.water
        # (a mesh has no voids: every pixel takes its cell's colour)
        import matplotlib
        rgb = matplotlib.colormaps["RdBu"]((np.asarray(alpha) + 0.2) / 1.4)[:, :3]
        pipePicture(case, row["run"], C, rgb, np.inf, L, D, "%s, t = %s s (red: oil, blue: water)" % (row["run"], last))
    failures = [] if row["ended"] else ["%s: interFoam did not reach its end time" % row["run"]]
    return row, (xc, h), failures


# A stored reference: an interFoam twin's measures, written by
# --write-reference, read back as if the run were there (the tutorial keeps
# the full-size twins in ../oilWaterPipe/reference: hours on two cores).
REFERENCE_FILES = ("row.csv", "holdup.csv", "profiles.csv", "heights.csv")


def isReference(run):
    return os.path.isfile(os.path.join(run, "row.csv")) and not os.path.isdir(os.path.join(run, "system"))


def writeReference(outDir, row, series):
    """outDir/<run>/: the row (measure, value), the holdup along the pipe,
    the mean velocity profiles and the station heights against time."""
    d = os.path.join(outDir, row["run"])
    os.makedirs(d, exist_ok=True)
    sphFields.writeCsv(os.path.join(d, "row.csv"), ["measure", "value"],
                       [{"measure": k, "value": v} for k, v in row.items()])
    xc, h = series
    sphFields.writeCsv(os.path.join(d, "holdup.csv"), ["x", "holdup"],
                       [{"x": "%.6g" % a, "holdup": "%.6g" % b} for a, b in zip(xc, h)])
    sphFields.writeCsv(os.path.join(d, "profiles.csv"), ["station_mm", "y", "Ux"],
                       [{"station_mm": mm, "y": "%.6g" % a, "Ux": "%.6g" % b}
                        for mm, (y, u) in sorted(PROFILES.get(row["run"], {}).items()) for a, b in zip(y, u)])
    sphFields.writeCsv(os.path.join(d, "heights.csv"), ["station_mm", "t", "height"],
                       [{"station_mm": mm, "t": "%.6g" % a, "height": "%.6g" % b}
                        for mm, (t, hh) in sorted(HEIGHTS.get(row["run"], {}).items()) for a, b in zip(t, hh)])
    print("reference written: %s" % d)


def readReference(run):
    import csv

    def rows(name):
        with open(os.path.join(run, name)) as fh:
            return list(csv.DictReader(fh))

    def value(v):
        if v in ("True", "False"):
            return v == "True"
        try:
            return float(v) if re.search(r"[.eE]|nan|inf", v) else int(v)
        except ValueError:
            return v
    row = {r["measure"]: value(r["value"]) for r in rows("row.csv")}
    hold = rows("holdup.csv")
    series = (np.array([float(r["x"]) for r in hold]), np.array([float(r["holdup"]) for r in hold]))
    for name, store, col in (("profiles.csv", PROFILES, ("y", "Ux")), ("heights.csv", HEIGHTS, ("t", "height"))):
        out = {}
        for r in rows(name):
            out.setdefault(int(r["station_mm"]), ([], []))
            out[int(r["station_mm"])][0].append(float(r[col[0]]))
            out[int(r["station_mm"])][1].append(float(r[col[1]]))
        store[row["run"]] = {mm: (np.array(a), np.array(b)) for mm, (a, b) in out.items()}
    row["source"] = "stored reference"
    return row, series, []


def referenceSelfCheck():
    """A stored reference must read back as it was written."""
    import tempfile
    failures = []
    row = {"run": "caseX_interFoam", "solver": "interFoam", "ended": True, "cells": 7, "dpdx": -52.274}
    series = (np.array([0.1, 0.3]), np.array([0.4, 0.45]))
    PROFILES[row["run"]] = {500: (np.array([0.0, 0.01]), np.array([0.0, 0.5]))}
    HEIGHTS[row["run"]] = {500: (np.array([0.0, 0.01, 0.02]), np.array([0.02, 0.01, 0.008]))}
    with tempfile.TemporaryDirectory() as d:
        writeReference(d, row, series)
        back, s, _ = readReference(os.path.join(d, row["run"]))
    back.pop("source", None)
    if back != row or not all(np.allclose(a, b) for a, b in zip(s, series)) \
       or not np.allclose(HEIGHTS[row["run"]][500][1], [0.02, 0.01, 0.008]) \
       or not np.allclose(PROFILES[row["run"]][500][1], [0.0, 0.5]):
        failures.append("a stored reference does not read back: %s" % back)
    PROFILES.pop(row["run"])
    HEIGHTS.pop(row["run"])
    return failures


def analyse(case, run, plot):
    if isReference(run):
        return readReference(run)
    if isInterFoam(run):
        return analyseInterFoam(case, run, plot)
    par = parameters(run)
    D, L, dp = par["D"], par["L"], par["dp"]
    log = sphFields.solverLog(run)
    times = sphFields.timeDirs(run)
    tEnd, last = times[-1]
    x, phase, vol = sphFields.fluidState(run, last)
    row = {"run": os.path.basename(os.path.normpath(run)), "solver": "sphFoam", "dp": dp, "L": L, "vOil": par["vOil"],
           "vWater": par["vWater"], "endTime": tEnd, "ended": log.get("ended", False), "steps": log.get("steps", 0),
           "wallTime": log.get("wallTime", 0)}
    m = massFlows(run)
    failures = []
    if m is not None and len(m) > 2:
        t = m[:, 0]
        k = np.argmax(t >= averagingStart(t[-1]))
        span = t[-1] - t[k]
        for col, name in ((1, "waterIn"), (3, "oilIn"), (5, "outflow")):
            row[name] = round(float((m[-1, col] - m[k, col]) / span), 6) if span > 0 else float("nan")
        row["waterInEq29"] = round(0.8 * par["rhoWater"] * par["vWater"] * D, 6)
        row["oilInEq29"] = round(0.8 * par["rhoOil"] * par["vOil"] * D, 6)
        row["particlesMin"], row["particlesMax"] = int(m[:, -1].min()), int(m[:, -1].max())
        row["particlesStart"] = int(m[0, -1])
        for name in ("waterIn", "oilIn"):
            err = abs(row[name] - row[name + "Eq29"]) / row[name + "Eq29"]
            row[name + "Error"] = round(err, 4)
            if err > 0.10:
                failures.append("%s: %s %.4g differs from eq. 29's %.4g by %.0f %%"
                                % (row["run"], name, row[name], row[name + "Eq29"], 100 * err))
        if abs(row["particlesMax"] - row["particlesStart"]) > COUNT_TOLERANCE * row["particlesStart"] or \
           abs(row["particlesMin"] - row["particlesStart"]) > COUNT_TOLERANCE * row["particlesStart"]:
            failures.append("%s: the particle count left 2 %% of its start (%d-%d of %d)"
                            % (row["run"], row["particlesMin"], row["particlesMax"], row["particlesStart"]))
    if not row["ended"]:
        failures.append("%s: did not reach its end time" % row["run"])
    xc, h = holdupAlong(x, phase, vol, D, L, max(4, int(round(L / D))))
    down = xc > 0.5 * L
    row["holdupDownstream"] = round(float(np.nanmean(h[down])), 4)
    for xs in ([0.5, 1.0, 1.5] if L >= 1.6 else [0.25 * L, 0.5 * L, 0.75 * L]):
        row["interfaceHeight_x%g" % round(xs * 1000)] = round(float(np.interp(xs, xc, h) * D), 6)
    row["roughness"] = round(float(np.nanstd(h[down])), 4)
    row["dispersedShare"] = round(dispersedShare(x, phase, dp), 4)
    row.update(drops(x, phase == 0, dp, D, L))
    row["dpdx"] = meanGradient(run, L)
    addProfiles(row, run)
    addStationHeights(row, run, D)
    addInterfaceCrossings(row, run)
    row["pattern"] = patternName(row)
    addDeveloped(row, par)
    if plot:
        oil, water = np.array([0.851, 0.373, 0.008]), np.array([0.122, 0.471, 0.706])
        pipePicture(case, row["run"], x, np.where((phase == 1)[:, None], oil, water), row["dp"], L, D,
                    "%s, t = %s s (orange: oil, blue: water)" % (row["run"], last))
    return row, (xc, h), failures


def writeComparison(case, rows):
    """comparison.csv: per case, the SPH (laminar) run beside its interFoam
    twin (runs named <case>_laminar[_sigma] and <case>_interFoam[_sigma]),
    and the developed laminar state of the case where it defines the measure."""
    byName = {r["run"]: r for r in rows}
    keys = ["holdupDownstream", "roughness", "interfaceCrossings", "stratifiedShare", "dpdx", "dropsWater", "dropsOil",
            "dropDiameterMean_mm", "dropDiameterMax_mm"] + sorted(k for k in rows[0] if k.startswith("interfaceHeight_x")) \
        + sorted(k for k in rows[0] if k.startswith("meanWaterHeight_x")) \
        + sorted((k for k in rows[0] if k.startswith("Umax_x")), key=lambda k: int(k[6:]))
    out = []
    for name, r in byName.items():
        if "_laminar" not in name:
            continue
        twin = byName.get(name.replace("_laminar", "_interFoam"))
        if twin is None:
            continue
        for k in keys:
            if k in r and k in twin:
                diff = r[k] - twin[k]
                rel = diff / twin[k] if twin[k] else float("nan")
                dev = developedValue(DEVELOPED[name], k) if name in DEVELOPED else None
                out.append({"case": name.replace("_laminar", ""), "measure": k, "sphFoam": r[k],
                            "interFoam": twin[k], "difference": round(diff, 6), "relative": round(rel, 4),
                            "developedLaminar": "" if dev is None else dev})
        # the whole profiles: RMS of the difference on the twin's points, over the twin's peak
        mine, theirs = PROFILES.get(name, {}), PROFILES.get(twin["run"], {})
        for mm in sorted(set(mine) & set(theirs)):
            (y1, u1), (y2, u2) = mine[mm], theirs[mm]
            rms = float(np.sqrt(np.mean((np.interp(y2, y1, u1) - u2) ** 2)))
            out.append({"case": name.replace("_laminar", ""), "measure": "Uprofile_x%d_rms" % mm, "sphFoam": "",
                        "interFoam": "", "difference": round(rms, 6), "relative": round(rms / max(u2.max(), 1e-12), 4),
                        "developedLaminar": ""})
    if out:
        sphFields.writeCsv(os.path.join(case, "comparison.csv"), list(out[0]), out)
        for o in out:
            print("compare %(case)s %(measure)s: sphFoam %(sphFoam)s interFoam %(interFoam)s (%(relative)s)"
                  " developed laminar %(developedLaminar)s" % o)


def stationPlot(case, plt, store, fileName, draw, xlabel, ylabel, width, extra=None):
    """fileName: one panel per station, every run of store ({run: {mm: data}})
    drawn by draw(ax, data, style, name), then extra(ax) where given."""
    stations = sorted(set(mm for p in store.values() for mm in p))
    if not stations:
        return
    fig, axes = plt.subplots(1, len(stations), figsize=(width * len(stations), 3.4), sharey=True, squeeze=False)
    for ax, mm in zip(axes[0], stations):
        for name, p in store.items():
            if mm in p:
                draw(ax, p[mm], "interFoam" in name, name)
        if extra:
            extra(ax)
        ax.set_title("x = %g m" % (mm / 1000.0))
        ax.set_xlabel(xlabel)
    axes[0][0].set_ylabel(ylabel)
    axes[0][-1].legend(fontsize=6)
    fig.tight_layout()
    sphFields.savePng(fig, os.path.join(case, fileName))


def profilePlot(case, plt):
    """profiles.png: U_x across the pipe at each station, every run, and
    the developed laminar state of each case (one line per distinct state)."""
    states = {}
    for name, dev in DEVELOPED.items():
        states.setdefault((round(dev.yi, 9), round(dev.G, 9)), (name.split("_")[0], dev))

    def developedLines(ax):
        for label, dev in states.values():
            y = np.linspace(0, dev.H, 201)
            ax.plot([dev.u(v - 0.5 * dev.H) for v in y], 1e3 * y, "k:", lw=1, label="%s developed laminar" % label)
    stationPlot(case, plt, PROFILES, "profiles.png",
                lambda ax, d, twin, name: ax.plot(d[1], 1e3 * d[0], "s--" if twin else "o-", ms=3, label=name),
                "U_x [m/s] (time mean)", "y [mm]", 3, developedLines)


def heightPlot(case, plt):
    """heights.png: the water height at each station against time, every run."""
    stationPlot(case, plt, HEIGHTS, "heights.png",
                lambda ax, d, twin, name: ax.plot(d[0], 1e3 * d[1], "--" if twin else "-", lw=0.8, label=name),
                "t [s]", "water height [mm]", 3.2)


def main(argv):
    args = list(argv[1:])
    plot = "--no-plot" not in args
    test = "--test" in args
    args = [a for a in args if a not in ("--no-plot", "--test")]
    referenceOut = None
    if "--write-reference" in args:
        i = args.index("--write-reference")
        if i + 1 >= len(args):
            print(__doc__)
            return 1
        referenceOut = args[i + 1]
        del args[i:i + 2]
    if len(args) < 2:
        print(__doc__)
        return 1
    case, runs = args[0], args[1:]
    rows, series, failures = [], {}, \
        massFlowsSelfCheck() + referenceSelfCheck() + crossingsSelfCheck() if test else []
    for run in runs:
        row, s, f = analyse(case, run, plot)
        rows.append(row)
        series[row["run"]] = s
        failures += f
        if referenceOut and row.get("solver") == "interFoam" and not isReference(run):
            writeReference(referenceOut, row, s)
    sphFields.writeValidation(case, rows)
    writeComparison(case, rows)
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for name, (xc, h) in series.items():
            ax.plot(xc, h, label=name)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("water holdup")
        ax.set_ylim(0, 1)
        ax.legend(fontsize=7)
        fig.tight_layout()
        sphFields.savePng(fig, os.path.join(case, "holdup.png"))
        profilePlot(case, plt)
        heightPlot(case, plt)
    for f in failures:
        print("FAILED: " + f)
    return 1 if (failures and test) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
