#!/usr/bin/env python3
"""Kelvin-Helmholtz analysis (paper section 3.4): for each run directory
    - the amplitude of the lambda = 1/6 mode of v_y on the interface line
      y = 0 (postProcessing/interface/<t>/y0_U.xy, every 40 steps) against
      time; its exponential growth rate fitted from the last time it is
      below 2 times its smallest value to the first time it reaches 8 times
      it (after the start-up transient, before saturation);
    - linear theory for a vortex sheet: sigma = k |v2 - v1| sqrt(rho1 rho2) /
      (rho1 + rho2), and eq. 28, tau = (rho1 + rho2) lambda / (sqrt(rho1 rho2)
      |v2 - v1|) = 2 pi / sigma: the measured onset time is 2 pi over the
      measured rate; tPeak, the time of the mode's largest amplitude (the
      rolled-up vortices), is given beside it;
    - the largest v_y mode of wavelength lambda/4 and shorter on the same
      line (growth.csv shortModesMax) and the first time it reaches half
      the lambda mode (tShortModes): the particle-scale instabilities of
      the sheet, which grow faster than the lambda mode;
    - the layer's measured vorticity thickness d (dU over the largest
      gradient of the x-averaged u_x) at the written times inside the fit
      window, and the linear rate of a broken-line layer of that thickness
      with the run's densities (shearLayerTheory.py): how much of the
      shortfall against the vortex sheet the layer's thickness explains;
      and the mean over those times of the linear rate of the measured
      x-averaged u_x(y) and rho(y) themselves (the Rayleigh equation with
      variable density, shearLayerTheory.profileGrowthRate), what the
      run's own layer supports;
    - interface quality at the last time (../analysis/interfaceQuality.py)
      and the mixing-layer width (heavy particles' highest minus light
      particles' lowest, isolated ones left out);
    - the cost (steps, wall time, time per step);
    - the rate over fixed intervals (WINDOWS, windowRates.csv), the linear
      rate of a start from the layer's eigenmode, which grows from t = 0.
Writes validation.csv, growth.csv, layerRates.csv, windowRates.csv and, unless --no-plot, growth.png and
particles_dp<mm>_t<T>.png (standard beside multiphase).

Usage: kelvinHelmholtz.py [--no-plot] [--check] caseDir runDir...
--check exits 1 unless every run ended and its mode grew at least twofold
(what the coarse test resolution, dp 10 mm, k h = 0.5, still shows), or
when shearLayerTheory's limits (vortex sheet, Rayleigh) fail."""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import interfaceQuality  # noqa: E402
import shearLayerTheory  # noqa: E402
import sphFields  # noqa: E402

LAMBDA = 1.0 / 6
K = 2 * math.pi / LAMBDA
DV = 1.0                     # |v2 - v1|
LO, HI = (-0.5, -0.25), (0.5, 0.25)


def runBox(run):
    """The run's box (Allrun -one-wavelength and -half-height cut it), from
    its sphParticlesDict; the tutorial's own where a run has none."""
    try:
        return sphFields.domainBox(os.path.join(run, "system", "sphParticlesDict"))
    except (OSError, KeyError):
        return LO, HI


SHORT = 4   # modes of wavelength lambda/SHORT and shorter: the particle-scale ones


def modeSeries(run):
    """(t, a, short): the amplitude a of the lambda mode of v_y on y = 0 and
    the largest amplitude among the modes of wavelength lambda/SHORT and
    shorter (m >= SHORT L/lambda waves in the box; a vortex sheet's rate
    grows with k, so these, seeded by the particles' noise, outgrow the
    lambda mode where the layer is thin and dissipation small)."""
    base = os.path.join(run, "postProcessing", "interface")
    out = []
    if not os.path.isdir(base):
        return np.array([]), np.array([]), np.array([])
    mShort = int(round(SHORT * (HI[0] - LO[0]) / LAMBDA))
    for name in os.listdir(base):
        try:
            t = float(name)
        except ValueError:
            continue
        d = np.loadtxt(os.path.join(base, name, "y0_U.xy"))
        x, vy = d[:, 0], d[:, 2]
        a = 2.0 / len(x) * abs(np.sum(vy * np.exp(-1j * K * (x + 0.5))))
        # the sample points are uniform over the period: the DFT's m-th term is the wave of wavelength L/m
        spectrum = 2.0 / len(x) * np.abs(np.fft.rfft(vy))
        out.append((t, a, float(spectrum[mShort:].max()) if len(spectrum) > mShort else 0.0))
    out.sort()
    return tuple(np.array([o[i] for o in out]) for i in range(3))


def fluidProfileFields(run, name):
    """(y, u_x, rho) of the fluid particles at a written time, read once for
    both measures below; None where the time has no velocity field."""
    d = os.path.join(run, name)
    if not os.path.isfile(os.path.join(d, "U")):
        return None
    fluid = sphFields.readField(os.path.join(d, "kind")) == 0
    return (sphFields.readField(os.path.join(d, "position"))[fluid, 1],
            sphFields.readField(os.path.join(d, "U"))[fluid, 0],
            sphFields.readField(os.path.join(d, "rho"))[fluid])


def xAveragedProfile(fields, dp, yMax):
    """(y, <u_x>, <rho>) averaged along x in bins of dp across |y| < yMax,
    bins without particles left out."""
    y, u, rho = fields
    edges = np.arange(-yMax, yMax + 1e-12, dp)
    idx = np.digitize(y, edges) - 1
    ok = (idx >= 0) & (idx < len(edges) - 1)
    count = np.bincount(idx[ok], None, len(edges) - 1)
    mean = lambda f: np.bincount(idx[ok], f[ok], len(edges) - 1) / np.maximum(count, 1)
    filled = count > 0
    centres = 0.5 * (edges[1:] + edges[:-1])
    return centres[filled], mean(u)[filled], mean(rho)[filled]


def vorticityThickness(fields, dp):
    """dU / max |d<u_x>/dy| of the x-averaged u_x, binned by dp across
    |y| < 0.08 m."""
    y, u, _ = xAveragedProfile(fields, dp, 0.08)
    return DV / np.abs(np.gradient(u, y)).max()


def profileRate(fields, dp):
    """The linear growth rate of the lambda mode that the x-averaged u_x and
    rho support (shearLayerTheory.profileGrowthRate; |y| < 0.15 m, where the
    mode has decayed to 0.4 %, on a grid of dp/2)."""
    y, u, rho = xAveragedProfile(fields, dp, 0.15)
    grid = np.linspace(-0.15, 0.15, int(round(0.3 / (dp / 2))) + 1)
    return shearLayerTheory.profileGrowthRate(grid, np.interp(grid, y, u), np.interp(grid, y, rho), K)


def layerSeries(run, dp):
    """(t, d, rate) at each written time with a velocity field: the
    vorticity thickness and the growth rate the measured profile supports."""
    out = []
    for t, name in sphFields.timeDirs(run):
        fields = fluidProfileFields(run, name)
        if fields is not None:
            out.append((t, vorticityThickness(fields, dp), profileRate(fields, dp)))
    return out


def windowMeans(layers, window):
    """The mean thickness and profile rate over the written times inside the
    fit window (their mean rate times the window is the growth the measured
    profiles predict), and those times."""
    inside = [(t, d, r) for t, d, r in layers if window[0] <= t <= window[1]]
    if not inside:
        return float("nan"), float("nan"), []
    return (float(np.mean([d for _, d, _ in inside])), float(np.mean([r for _, _, r in inside])),
            [t for t, _, _ in inside])


def fitGrowth(t, a):
    """Rate of a ~ exp(sigma t) from the last time a is below 2 times its
    minimum (before the peak) to the first time it reaches 8 times it."""
    if len(t) < 5:
        return float("nan"), (float("nan"), float("nan"))
    peak = int(np.argmax(a))
    iMin = int(np.argmin(a[:peak + 1]))
    above8 = np.flatnonzero(a[iMin:peak + 1] >= 8 * a[iMin])
    if len(above8) == 0:
        return float("nan"), (float("nan"), float("nan"))
    j8 = iMin + int(above8[0])
    below2 = np.flatnonzero(a[iMin:j8] < 2 * a[iMin])
    j2 = iMin + int(below2[-1]) + 1
    if j8 - j2 < 2:
        return float("nan"), (float("nan"), float("nan"))
    idx = np.arange(j2, j8 + 1)
    sigma = np.polyfit(t[idx], np.log(a[idx]), 1)[0]
    return float(sigma), (float(t[idx[0]]), float(t[idx[-1]]))


# Fixed intervals for the linear rate where the eightfold fit window does
# not apply (a mode started from the layer's eigenmode grows from t = 0,
# and a thin layer stays linear for a few tens of milliseconds only:
# doc/validation.md): windowRates.csv.
WINDOWS = ((0, 0.02), (0, 0.03), (0.02, 0.04), (0, 0.05), (0, 0.08), (0.05, 0.1), (0.1, 0.2))


def windowRate(t, a, t0, t1, minSamples=5):
    """The log-slope rate of a over [t0, t1] (least squares of log a), or
    nan where the series has fewer than minSamples samples there or does
    not cover the interval's end."""
    inside = (t >= t0 - 1e-9) & (t <= t1 + 1e-9) & (a > 0)
    if inside.sum() < minSamples or t.max() < t1 - 1e-3 * (t1 - t0):
        return float("nan")
    return float(np.polyfit(t[inside], np.log(a[inside]), 1)[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("case")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()

    rows, growthRows, layerRows, windowRows, series, failures = [], [], [], [], {}, []
    for run in args.runs:
        name = os.path.basename(run.rstrip("/"))
        model = name.split("_dp")[0]
        dp = sphFields.entry(os.path.join(run, "system", "runParameters"), "dp")
        log = sphFields.solverLog(run)
        ph = log["phases"]
        r1, r2 = ph["light"]["rho0"], ph["heavy"]["rho0"]
        sigmaTheory = K * DV * math.sqrt(r1 * r2) / (r1 + r2)
        tauEq28 = (r1 + r2) * LAMBDA / (math.sqrt(r1 * r2) * DV)
        t, a, short = modeSeries(run)
        caughtUp = np.flatnonzero(short >= 0.5 * a)
        sigma, window = fitGrowth(t, a)
        for t0, t1 in WINDOWS:
            rate = windowRate(t, a, t0, t1)
            if rate == rate:
                windowRows.append({"run": name, "from": t0, "to": t1, "rate": "%.3f" % rate,
                                   "onset": "%.4f" % (2 * math.pi / rate) if rate > 0 else "",
                                   "onsetError": "%.4f" % (2 * math.pi / rate / tauEq28 - 1) if rate > 0 else ""})
        layers = layerSeries(run, dp)
        series[run] = (dp, model, t, a, sigma, window, layers, short)
        for ti, ai, si in zip(t, a, short):
            growthRows.append({"run": name, "t": "%.5f" % ti, "vyModeAmplitude": "%.6g" % ai,
                               "shortModesMax": "%.6g" % si})
        thickness, sigmaProfile, thicknessTimes = windowMeans(layers, window)
        for tl, dl, rl in layers:
            layerRows.append({"run": name, "t": "%.5f" % tl, "vorticityThickness": "%.6g" % dl,
                              "brokenLineRate": "%.4f" % shearLayerTheory.growthRate(K, DV, dl, r1, r2),
                              "profileRate": "%.4f" % rl})
        sigmaLayer = shearLayerTheory.growthRate(K, DV, thickness, r1, r2) if thickness == thickness else float("nan")
        times = sphFields.timeDirs(run)
        x, phase, _ = sphFields.fluidState(run, times[-1][1])
        heavy = sphFields.phaseNames(os.path.join(run, times[-1][1], "phase")).index("heavy")
        lo, hi = runBox(run)
        m = interfaceQuality.measures(x, phase, dp, lo, hi, periodicX=hi[0] - lo[0])
        keep = m.pop("keep")
        m.pop("keepMask")
        yHeavyTop = x[keep & (phase == heavy), 1].max()
        yLightBottom = x[keep & (phase != heavy), 1].min()
        row = {"run": name, "model": model, "dp": dp, "particles": log["particles"], "endTime": times[-1][0],
               "ended": log["ended"], "sigmaMeasured": "%.3f" % sigma, "sigmaTheory": "%.3f" % sigmaTheory,
               "sigmaError": "%.4f" % (sigma / sigmaTheory - 1), "fitFrom": window[0], "fitTo": window[1],
               "onsetMeasured": "%.4f" % (2 * math.pi / sigma) if sigma > 0 else "",
               "onsetEq28": "%.4f" % tauEq28,
               "layerThickness": "%.5f" % thickness, "thicknessTimes": " ".join("%g" % t for t in thicknessTimes),
               "sigmaLayerTheory": "%.3f" % sigmaLayer, "sigmaLayerError": "%.4f" % (sigma / sigmaLayer - 1),
               "sigmaProfileTheory": "%.3f" % sigmaProfile, "sigmaProfileError": "%.4f" % (sigma / sigmaProfile - 1),
               "tPeak": "%.4f" % t[int(np.argmax(a))] if len(a) else "",
               "tShortModes": "%.4f" % t[caughtUp[0]] if len(caughtUp) else "",
               "onsetError": "%.4f" % (2 * math.pi / sigma / tauEq28 - 1) if sigma > 0 else "",
               "voids": m["voids"], "voidArea": "%.5f" % m["voidArea"], "isolatedShare": "%.5f" % m["isolatedShare"], "gapRatio": "%.4f" % m["gapRatio"],
               "interfaceLength": "%.4f" % m["interfaceLength"], "mixingWidth": "%.4f" % (yHeavyTop - yLightBottom),
               "steps": log["steps"], "wallTime": log["wallTime"],
               "msPerStep": "%.3f" % (1e3 * log["wallTime"] / log["steps"]) if log["steps"] else ""}
        rows.append(row)
        if args.check:
            failures += shearLayerTheory.selfCheck() if run == args.runs[0] else []
            if not log["ended"]:
                failures.append("%s did not reach its end time" % run)
            if len(a) == 0 or a.max() < 2 * a.min():
                failures.append("%s: the v_y mode did not grow twofold" % run)

    sphFields.writeCsv(os.path.join(args.case, "growth.csv"), ["run", "t", "vyModeAmplitude", "shortModesMax"],
                       growthRows)
    sphFields.writeCsv(os.path.join(args.case, "windowRates.csv"), ["run", "from", "to", "rate", "onset", "onsetError"],
                       windowRows)
    sphFields.writeCsv(os.path.join(args.case, "layerRates.csv"),
                       ["run", "t", "vorticityThickness", "brokenLineRate", "profileRate"], layerRows)
    return sphFields.finish(args.case, rows, series, failures, None if args.no_plot else plot)


def plot(case, series):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, axRate) = plt.subplots(1, 2, figsize=(12, 4.5))
    sheet = K * DV * math.sqrt(2e6) / 3000
    for run, (dp, model, t, a, sigma, window, layers, short) in series.items():
        label = "%s dp %.3g mm" % (model, dp * 1e3)
        line, = ax.semilogy(t, a, interfaceQuality.lineStyle(model), label=label)
        ax.semilogy(t, np.maximum(short, 1e-6), "-", lw=0.6, alpha=0.6, color=line.get_color(),
                    label="its modes of lambda/%d and shorter (largest)" % SHORT)
        if sigma == sigma:
            tt = np.linspace(window[0], window[1], 20)
            i0 = int(np.argmin(abs(t - window[0])))
            ax.semilogy(tt, a[i0] * np.exp(sigma * (tt - t[i0])), ":", color=line.get_color(),
                        label="fit %.1f 1/s" % sigma)
            axRate.plot(window, [sigma, sigma], "-", lw=3, alpha=0.5, color=line.get_color(),
                        label="%s: fitted over its window" % label)
        if layers:
            tl = [x[0] for x in layers]
            axRate.plot(tl, [x[2] for x in layers], "o-", ms=3, color=line.get_color(),
                        label="%s: what its x-averaged profile supports" % label)
    axRate.axhline(sheet, color="k", ls="--", lw=1, label="vortex sheet (eq. 28: 2 pi / rate)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("v_y mode amplitude on y = 0 [m/s]")
    ax.set_ylim(1e-4, None)
    ax.set_title("Kelvin-Helmholtz, lambda = 1/6 (vortex-sheet theory: %.1f 1/s)" % sheet)
    ax.legend(fontsize=7)
    axRate.set_xlabel("t [s]")
    axRate.set_ylabel("growth rate [1/s]")
    axRate.set_ylim(0, 1.1 * sheet)
    axRate.set_title("linear rate of the run's own layer (Rayleigh equation, variable density)", fontsize=9)
    axRate.legend(fontsize=6)
    fig.tight_layout()
    sphFields.savePng(fig, os.path.join(case, "growth.png"))

    byRes = {}
    for run, s in series.items():
        byRes.setdefault(s[0], {})[s[1]] = run
    for dp, runs in sorted(byRes.items(), reverse=True):
        models = sorted(runs, key=interfaceQuality.modelOrder)
        tEnd = min(sphFields.timeDirs(r)[-1][0] for r in runs.values())
        for tWant in sorted({0.5 * tEnd, tEnd}):
            fig, axes = plt.subplots(len(models), 1, figsize=(7, 2.2 * len(models) + 0.4), squeeze=False)
            for ax, m in zip(axes[:, 0], models):
                t, name = min(sphFields.timeDirs(runs[m]), key=lambda tn: abs(tn[0] - tWant))
                x, phase, _ = sphFields.fluidState(runs[m], name)
                ax.set_aspect("equal")
                lo, hi = runBox(runs[m])
                ax.set_xlim(lo[0], hi[0])
                ax.set_ylim(lo[1], hi[1])
                interfaceQuality.drawParticles(fig, ax, x, phase == 1, dp)
                ax.set_title("%s, t = %g s" % (m, t), fontsize=9)
                ax.set_xticks([])
                ax.set_yticks([])
            fig.suptitle("dp = %.3g mm (red: heavy 2000, -0.5 m/s; blue: light 1000, +0.5 m/s)" % (dp * 1e3), fontsize=9)
            fig.tight_layout()
            sphFields.savePng(fig, os.path.join(case, "particles_dp%.3gmm_t%g.png" % (dp * 1e3, tWant)))


if __name__ == "__main__":
    sys.exit(main())
