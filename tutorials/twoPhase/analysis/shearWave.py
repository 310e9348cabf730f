#!/usr/bin/python3
"""Decay of the shearWave tutorial's runs against the exact viscous decay.

For each run: u_x sampled across the wave every 10 ms (postProcessing/
profile/<t>/across_U.xy), projected on sin(2 pi y / L) to the mode's
amplitude a(t); the decay rate from a straight-line fit of ln a over
t >= fitStart (the first 50 ms hold the start's acoustic adjustment), against
the exact nu k^2 (k = 2 pi / L); a at the last time against the exact
U exp(-nu k^2 t); and the part of the profile that is not the mode, as the
RMS of u_x - a sin(k y) over the samples, relative to a (rows of particles
that slide as blocks show up there). Writes validation.csv (and decay.png
unless --no-plot). With --max-rate-error E it exits 1 when a run's rate is
more than E (relative) from nu k^2.

Usage: shearWave.py [--no-plot] [--max-rate-error E] caseDir run...
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foamdict   # noqa: E402
import runTable   # noqa: E402

fitStart = 0.05


fail = runTable.script_failure("shearWave.py")


def parameters(run):
    return runTable.set_up(run, lambda spd, phases: (
        foamdict.scalar(spd, "L"), foamdict.scalar(spd, "U"), foamdict.scalar(spd, "pressureLevel"),
        foamdict.scalar(phases, "water.nu")), fail)


def profiles(run):
    """(t, y, u_x) of every sampled time, in time order."""
    out = runTable.sampled_profiles(run, fail)
    if len(out) < 3:
        fail("%s: fewer than 3 sampled times" % run)
    return out


def measure(run):
    L, U, level, nu = parameters(run)
    k = 2 * math.pi / L
    times, amps, resid = [], [], []
    for t, y, u in profiles(run):
        s = np.sin(k * y)
        a = float(np.dot(u, s) / np.dot(s, s))
        times.append(t)
        amps.append(a)
        resid.append(float(np.sqrt(np.mean((u - a * s) ** 2))))
    times, amps = np.array(times), np.array(amps)
    window = (times >= fitStart) & (amps > 0)
    rate = float("nan")
    if window.sum() >= 3:
        rate = -np.polyfit(times[window], np.log(amps[window]), 1)[0]
    viscous = nu * k * k
    tEnd = times[-1]
    row = {
        "run": os.path.basename(os.path.normpath(run)),
        "model": os.path.basename(os.path.normpath(run)).split("_")[0],
        "pressureLevel": level,
        "endTime": tEnd,
        "decayRate": rate,
        "viscousRate": viscous,
        "rateError": (rate - viscous) / viscous,
        "amplitudeEnd": amps[-1],
        "amplitudeEndExact": U * math.exp(-viscous * tEnd),
        "amplitudeRatioEnd": amps[-1] / (U * math.exp(-viscous * tEnd)),
        "residualEnd": resid[-1] / abs(amps[-1]) if amps[-1] != 0 else float("inf"),
    }
    return row, times, amps, U, viscous




def plot(curves, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, t, a, U, viscous in curves:
        ax.plot(t, a / U, label=name)
    t = np.linspace(0, max(c[1][-1] for c in curves), 100)
    ax.plot(t, np.exp(-curves[0][4] * t), "k--", label="exact (viscous)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("mode amplitude / U")
    ax.set_title("shear wave, dp 0.65 mm, water: SPH against exp(-nu k^2 t)")
    runTable.save_figure(fig, path, (ax,))


def main(argv):
    noPlot, maxErr, case, runs = runTable.options(
        argv, "--max-rate-error", "shearWave.py [--no-plot] [--max-rate-error E] caseDir run...", fail)
    rows, curves = [], []
    for run in runs:
        row, t, a, U, viscous = measure(os.path.join(case, run) if not os.path.isabs(run) else run)
        rows.append(row)
        curves.append((row["run"], t, a, U, viscous))
        print("%-16s level %6g Pa: decay rate %.4f 1/s (viscous %.4f, %+.0f %%), amplitude at %.2f s %.2f of exact,"
              " off-mode RMS %.2f of the amplitude"
              % (row["run"], row["pressureLevel"], row["decayRate"], row["viscousRate"], 100 * row["rateError"],
                 row["endTime"], row["amplitudeRatioEnd"], row["residualEnd"]))
    runTable.write_csv(rows, os.path.join(case, "validation.csv"))
    if not noPlot:
        plot(curves, os.path.join(case, "decay.png"))
    if maxErr is None:
        return 0
    return runTable.failed(["%s decays at %.4f 1/s, %+.0f %% from the viscous %.4f (bound %.0f %%)"
                            % (r["run"], r["decayRate"], 100 * r["rateError"], r["viscousRate"], 100 * maxErr)
                            for r in rows if not (abs(r["rateError"]) <= maxErr)])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
