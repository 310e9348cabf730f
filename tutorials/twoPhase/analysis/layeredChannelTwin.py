#!/usr/bin/python3
"""The layered channel's interFoam twins (../layeredChannel/makeInterFoam.py) against their exact start.

For each twin and each written time: u_x and alpha.water averaged over the
cells of each row (the mean profile, whatever waves the disturbance
makes), each phase's flow rate (sum of u_x alpha, resp. u_x (1 - alpha),
times dx, per unit width) over the exact start's (waterFlowRatio,
oilFlowRatio), the mean profile's peak over the exact peak (peakRatio),
its RMS difference from the exact profile over the exact peak
(profileError), the first row's mean u_x over the exact (wallRowRatio:
above 1 when the profile blunts, as the SPH runs' does) and the RMS of
u_y over the cells (vRms [m/s]: the disturbance's size). The exact start
is exact.TwoLayerFlow for the twin's uniform force G (twinParameters).
Writes validation_interFoam.csv (every written time of each twin) and
twins.png (unless --no-plot).

Usage: layeredChannelTwin.py [--no-plot] caseDir twin...
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact      # noqa: E402
import foamdict   # noqa: E402
import runTable   # noqa: E402

fail = runTable.script_failure("layeredChannelTwin.py")


def internal_field(path):
    """The internalField of an ascii OpenFOAM field: N or N x 3 values."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if not m:
        fail("%s: no nonuniform ascii internalField" % path)
    n = int(m.group(2))
    body = text[m.end():]
    end = body.find("\n)")
    if end < 0:
        fail("%s: the internalField list is not closed" % path)
    values = np.array(body[:end].replace("(", " ").replace(")", " ").split(), dtype=float)
    width = 3 if m.group(1) == "vector" else 1
    if values.size != n * width:
        fail("%s: %d values for %d entries" % (path, values.size, n))
    return values.reshape(n, 3) if width == 3 else values


def twin_parameters(twin):
    path = os.path.join(twin, "twinParameters")
    try:
        with open(path) as f:
            p = dict(line.split() for line in f if line.strip())
        return {k: float(v) for k, v in p.items()}
    except (OSError, ValueError) as e:
        fail("%s: %s" % (path, e))


def exact_profile(case, p):
    """The exact start's u_x at the cell rows' centres (the twin's G)."""
    spd = foamdict.read(os.path.join(case, "system", "sphParticlesDict"))
    H = foamdict.scalar(spd, "H")
    flow = exact.TwoLayerFlow(foamdict.scalar(spd, "rhoWater"), foamdict.scalar(spd, "nuWater"),
                              foamdict.scalar(spd, "rhoOil"), foamdict.scalar(spd, "nuOil"), F=0.0, G=p["G"],
                              y_interface=p["waterCells"] * p["dx"] - 0.5 * H, height=H)
    y = (np.arange(int(p["ny"])) + 0.5) * p["dx"]
    return y, np.array([flow.u(v - 0.5 * H) for v in y])


def written_times(twin):
    times = [d for d in os.listdir(twin) if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(os.path.join(twin, d))]
    return sorted(times, key=float)


def measure(case, twin):
    p = twin_parameters(twin)
    nx, ny, dx, nw = int(p["nx"]), int(p["ny"]), p["dx"], int(p["waterCells"])
    y, ue = exact_profile(case, p)
    qW, qO = ue[:nw].sum() * dx, ue[nw:].sum() * dx
    name = os.path.basename(os.path.normpath(twin))
    series, profile = [], None
    for t in written_times(twin):
        U = internal_field(os.path.join(twin, t, "U"))
        alpha = internal_field(os.path.join(twin, t, "alpha.water"))
        if len(alpha) != nx * ny or len(U) != nx * ny:
            fail("%s/%s: %d cells, twinParameters says %d x %d" % (twin, t, len(alpha), nx, ny))
        u = U[:, 0].reshape(ny, nx)
        a = alpha.reshape(ny, nx)
        um = u.mean(axis=1)
        series.append({
            "run": name, "noise": p["noise"], "mode": p["mode"], "length": p["length"], "time": float(t),
            "waterFlowRatio": float((u * a).sum() * dx / nx / qW),
            "oilFlowRatio": float((u * (1 - a)).sum() * dx / nx / qO),
            "peakRatio": float(um.max() / ue.max()),
            "profileError": float(np.sqrt(np.mean((um - ue) ** 2)) / ue.max()),
            "wallRowRatio": float(um[0] / ue[0]),
            "vRms": float(np.sqrt(np.mean(U[:, 1] ** 2))),
        })
        profile = um
    if not series:
        fail("%s: no written time" % twin)
    return series, (y, ue, profile)


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (axR, axP) = plt.subplots(1, 2, figsize=(11, 4.5))
    for name, series, (y, ue, um) in results:
        t = [s["time"] for s in series]
        line, = axR.plot(t, [s["peakRatio"] for s in series], "o-", ms=3, label="%s peak" % name)
        axR.plot(t, [s["wallRowRatio"] for s in series], "s--", ms=3, color=line.get_color(),
                 label="%s first row" % name)
        axP.plot(um, 1e3 * y, "-", color=line.get_color(), label="%s, t = %g s" % (name, t[-1]))
    axP.plot(results[0][2][1], 1e3 * results[0][2][0], "k--", lw=1, label="exact start")
    axR.axhline(1, color="k", lw=0.8)
    axR.set_xlabel("t [s]")
    axR.set_ylabel("over the exact start")
    axR.set_title("interFoam twins: peak (solid), first row (dashed)")
    axP.set_xlabel("row-mean u_x [m/s]")
    axP.set_ylabel("y [mm]")
    axP.set_title("mean profiles at the last time")
    runTable.save_figure(fig, path, (axR, axP))


def main(argv):
    noPlot, _, case, twins = runTable.options(argv, None, "layeredChannelTwin.py [--no-plot] caseDir twin...", fail)
    results, rows = [], []
    for twin in twins:
        series, profiles = measure(case, os.path.join(case, twin) if not os.path.isabs(twin) else twin)
        results.append((series[0]["run"], series, profiles))
        rows += series
        last = series[-1]
        print("%-22s noise %g, mode %g, L %.1f mm, t = %g s: flow rate water %.3f, oil %.3f of the exact, peak %.3f,"
              " profile error %.1f %%, first row %.2f, v_rms %.4f m/s (%.4f at t = %g s)"
              % (last["run"], last["noise"], last["mode"], 1e3 * last["length"], last["time"],
                 last["waterFlowRatio"], last["oilFlowRatio"], last["peakRatio"], 100 * last["profileError"],
                 last["wallRowRatio"], last["vRms"], series[0]["vRms"], series[0]["time"]))
    runTable.write_csv(rows, os.path.join(case, "validation_interFoam.csv"))
    if not noPlot:
        plot(results, os.path.join(case, "twins.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
