#!/usr/bin/env python3
"""Rayleigh-Taylor analysis (paper section 3.3): for each run directory
    - the spike tip (lowest heavy particle) and the bubble tip (highest light
      particle) against time, particles isolated in the other phase left out,
      beside the nonlinear bubble and spike speeds of Goncharov (2002);
    - for the small-amplitude runs (A < 0.05 m), the growth rate n of the
      run's mode (sin or cos(2 pi x), system/runParameters' 'mode') from its
      vertical velocity on y = 1 (postProcessing/interface/<t>/y1_U.xy,
      every 40 steps), fitted to b sinh(n t) (a fluid at rest first) while
      the interface amplitude stays linear (k a < 0.3) and the mode still
      grows, against linear theory sqrt(A k g) with its viscous correction
      sqrt(A k g + nu^2 k^4) - nu k^2, nu = alpha h c/8 (2-D, h from the
      run's hByDp). Between the tank's side walls only cos(m pi x) are
      modes: a cos(2 pi x) start grows as one sinh, a sin(2 pi x) start as
      the sum of its cos(m pi x) parts (m odd), each at its own rate
      (tankTheory, drawn beside the runs). The interface amplitude itself
      (from the heavy volume in each column) moves only when particles
      cross a column boundary, which at a = 1 dp takes a third of a
      second: it is reported, not fitted;
    - interface quality: voids (points of a dp/2 grid inside the tank farther
      than 1 dp from every particle), the share of particles isolated inside
      the other phase (every neighbour within 2 dp of the other phase), the
      interface length (unlike pairs closer than 1.5 dp, times dp/3: 3 such
      pairs per dp of a straight lattice interface), the mixing-layer width;
    - the cost: steps, wall time, time per step and particle-steps per second;
    - with --reference DIR (repeatable): the tips of interFoam twins of the
      tank (../rayleighTaylor/makeInterFoam.py, Allrun -interFoam) drawn
      beside the runs, in tips.csv, and in each run's row (the twin named
      interFoam_<label> for the run <model>_<label>): the twin's speeds
      over the same 1.5-3 s, the run's against them, its tips at the run's
      end time.
Writes validation.csv (one row per run), tips.csv (tips against time) and,
unless --no-plot, tips.png, growth.png and particles_<res>_t<T>.png.

Usage: rayleighTaylor.py [--no-plot] [--check] [--linear-only] [--pictures-only]
                         [--reference interFoamDir]... caseDir runDir...
--check exits 1 unless every run ended, the spike fell and the bubble rose."""
import argparse
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import interFoamTips  # noqa: E402
import interfaceQuality  # noqa: E402
import sphFields  # noqa: E402

L, H, G, Y0 = 1.0, 2.0, 1.0, 1.0      # tank, |g|, mean interface height
K = 2 * math.pi                        # wavenumber of the perturbation
LINEAR_MAX = 0.3 / K                   # k a below 0.3: the linear regime
SHAPES = {"sin": np.sin, "cos": np.cos}


def viscousRate(At, k, nu):
    """Linear growth rate of a mode of wavenumber k, with the viscosity's
    correction (equal kinematic viscosities)."""
    return math.sqrt(At * k * G + nu ** 2 * k ** 4) - nu * k ** 2


def tankTheory(t, A, At, nu, mode, sideWalls=True, terms=400):
    """Linear theory's v_y coefficient of the mode(2 pi x) shape on y = 1
    for an interface y = Y0 - A mode(2 pi x) at rest at t = 0, in a tank
    periodic in x (sideWalls False: both shapes are modes, A n sinh(n t)) or
    between side walls at x = 0 and L = 1. The walls' modes are cos(m pi x):
    cos(2 pi x) is one; sin(2 pi x) = sum over odd m of P_m cos(m pi x),
    P_m = 2 int_0^1 sin(2 pi x) cos(m pi x) dx = (2/pi)(1/(m+2) - 1/(m-2)),
    so its coefficient is A sum P_m^2 n_m sinh(n_m t) (sum P_m^2 = 1)."""
    t = np.asarray(t, dtype=float)
    if mode == "cos" or not sideWalls:
        n = viscousRate(At, K, nu)
        return A * n * np.sinh(n * t)
    b = np.zeros_like(t)
    for m in range(1, 2 * terms, 2):
        P = 2.0 / math.pi * (1.0 / (m + 2) - 1.0 / (m - 2))
        n = viscousRate(At, m * math.pi, nu)
        b += A * P * P * n * np.sinh(n * t)
    return b


def tipSpeeds(ts, yBubble, ySpike):
    """(bubble, spike) speeds: the slopes of the tips over 1.5-3 s (the
    nonlinear stage, before the roll-ups reach the walls), or None with
    fewer than three times there."""
    ts = np.asarray(ts)
    win = (ts >= 1.5) & (ts <= 3.0)
    if win.sum() < 3:
        return None
    return (np.polyfit(ts[win], np.asarray(yBubble)[win], 1)[0],
            -np.polyfit(ts[win], np.asarray(ySpike)[win], 1)[0])


def readReferences(dirs):
    """{twin's folder name: (label, t, ySpike, yBubble, speeds)} of the
    interFoam twins."""
    refs = {}
    for d in dirs:
        ts, spikes, bubbles = interFoamTips.tipSeries(d)
        refs[os.path.basename(d.rstrip("/"))] = (interFoamTips.label(d), ts, spikes, bubbles,
                                                 tipSpeeds(ts, bubbles, spikes))
    return refs


def referenceColumns(run, endTime, speeds, refs):
    """The columns of a run's row against its twin (interFoam_<label> for
    the run <model>_<label>), none without one."""
    name = os.path.basename(run.rstrip("/"))
    twin = "interFoam_" + name.split("_", 1)[1] if "_" in name else None
    if twin not in refs:
        return {}
    label, ts, spikes, bubbles, twinSpeeds = refs[twin]
    cols = {"interFoam": twin,
            "ySpikeInterFoam": "%.4f" % np.interp(endTime, ts, spikes),
            "yBubbleInterFoam": "%.4f" % np.interp(endTime, ts, bubbles)}
    if twinSpeeds is not None:
        cols["bubbleSpeedInterFoam"] = "%.4f" % twinSpeeds[0]
        cols["spikeSpeedInterFoam"] = "%.4f" % twinSpeeds[1]
        if speeds is not None:
            cols["bubbleSpeedVsInterFoam"] = "%+.1f%%" % (100 * (speeds[0] / twinSpeeds[0] - 1))
            cols["spikeSpeedVsInterFoam"] = "%+.1f%%" % (100 * (speeds[1] / twinSpeeds[1] - 1))
    return cols


def interfaceMeasures(x, phase, dp, heavy):
    m = interfaceQuality.measures(x, phase, dp, (0.0, 0.0), (L, H))
    h, l = m.pop("keep") & (phase == heavy), m["keepMask"] & (phase != heavy)
    m.pop("keepMask")
    m["ySpike"] = x[h, 1].min() if h.any() else float("nan")
    m["yBubble"] = x[l, 1].max() if l.any() else float("nan")
    m["mixingWidth"] = m["yBubble"] - m["ySpike"]
    return m


def modeAmplitude(x, phase, vol, dp, heavy, mode="sin"):
    """a of eta(x) = Y0 - a mode(2 pi x), eta from the heavy volume of each column."""
    n = int(round(L / dp))
    col = np.clip((x[:, 0] / dp).astype(int), 0, n - 1)
    thick = np.bincount(col, weights=np.where(phase == heavy, vol, 0.0), minlength=n) / dp
    eta = H - thick
    xc = (np.arange(n) + 0.5) * dp
    return -2.0 / n * np.sum((eta - eta.mean()) * SHAPES[mode](K * xc))


def vyModeSeries(run, mode="sin"):
    """(t, b): b the mode(2 pi x) coefficient of v_y on y = 1, per sample."""
    base = os.path.join(run, "postProcessing", "interface")
    out = []
    for name in (os.listdir(base) if os.path.isdir(base) else []):
        try:
            t = float(name)
        except ValueError:
            continue
        d = np.loadtxt(os.path.join(base, name, "y1_U.xy"))
        out.append((t, 2.0 / len(d) * np.sum(d[:, 2] * SHAPES[mode](K * d[:, 0]))))
    out.sort()
    return np.array([o[0] for o in out]), np.array([o[1] for o in out])


def fitGrowth(tv, b, ta, a):
    """n of |b| = B sinh(n t) up to the first time the interface amplitude a
    (at times ta) leaves the linear regime, or |b| (smoothed over 41 samples)
    reaches the maximum it then falls 3 % below; least squares in log |b| over a grid of n (B from
    each n's mean). Returns n and the end of the window."""
    tEnd = ta[-1]
    out = np.flatnonzero(np.abs(a) > LINEAR_MAX)
    if len(out):
        tEnd = ta[out[0]]
    if len(b) > 20:
        # 0.2 s: the acoustic wiggle out; normalised by the samples present,
        # so that the ends are not pulled down (a growing record seemed to fall)
        box = np.ones(41)
        smooth = np.convolve(np.abs(b), box, mode="same") / np.convolve(np.ones(len(b)), box, mode="same")
        runMax = np.maximum.accumulate(smooth)
        falling = np.flatnonzero((smooth < 0.97 * runMax) & (tv > 0.1))
        if len(falling):
            tEnd = min(tEnd, tv[int(np.argmax(smooth[:falling[0]]))])
    sel = (tv > 0) & (tv <= tEnd) & (np.abs(b) > 0)
    t, lb = tv[sel], np.log(np.abs(b[sel]))
    if len(t) < 5:
        return float("nan"), float(tEnd)
    ns = np.linspace(0.05, 5, 4951)
    best, bestErr = float("nan"), np.inf
    for n in ns:
        r = lb - np.log(np.sinh(n * t))
        err = np.sum((r - r.mean()) ** 2)
        if err < bestErr:
            best, bestErr = float(n), err
    if best in (ns[0], ns[-1]):
        best = float("nan")  # no sinh-shaped growth in the window: not a rate
    return best, float(tEnd)


def runInfo(run):
    """dp, A, the model, the perturbation's shape (runs made before 'mode'
    existed are sin) and h/dp (from runParameters, or the run's
    sphParticlesDict where older runs had it, else 1.3)."""
    params = os.path.join(run, "system", "runParameters")
    dp = sphFields.entry(params, "dp")
    A = sphFields.entry(params, "A")
    mode = sphFields.word(params, "mode", "sin")
    if mode not in SHAPES:
        raise ValueError("%s: mode '%s' is not one of %s" % (params, mode, " ".join(SHAPES)))
    hByDp = 1.3
    for where in (params, os.path.join(run, "system", "sphParticlesDict")):
        try:
            hByDp = sphFields.entry(where, "hByDp")
            break
        except (KeyError, OSError):
            pass
    model = os.path.basename(run.rstrip("/")).split("_dp")[0]
    return dp, A, model, mode, hByDp


def hasSideWalls(run):
    """False where the run's constant/domain is periodic in x."""
    with open(os.path.join(run, "constant", "domain")) as fh:
        for line in fh:
            m = re.match(r"\s*periodic\s*\(([^)]*)\)", line)
            if m:
                return "x" not in m.group(1).split()
    return True


def linearViscosity(log, dp, hByDp):
    """The artificial viscosity's kinematic viscosity, alpha h c/8 (2-D)."""
    ph = log["phases"]
    cMean = 0.5 * (ph["light"]["c0"] + ph["heavy"]["c0"])
    return ph["light"]["alpha"] * hByDp * dp * cMean / 8


def growthColumns(run, log, vy, ta, a):
    """The linear-growth columns of a run's row: the fitted rate beside
    theory's (vy: vyModeSeries; ta, a: the interface amplitude's record)."""
    dp, A, model, mode, hByDp = runInfo(run)
    tv, bv = vy
    ph = log["phases"]
    At = (ph["heavy"]["rho0"] - ph["light"]["rho0"]) / (ph["heavy"]["rho0"] + ph["light"]["rho0"])
    n, tEnd = fitGrowth(tv, bv, ta, a)
    viscous = viscousRate(At, K, linearViscosity(log, dp, hByDp))
    return {"mode": mode, "hByDp": hByDp, "sideWalls": "yes" if hasSideWalls(run) else "no",
            "growthRate": "%.4f" % n, "growthFitUntil": tEnd, "growthInviscid": "%.4f" % math.sqrt(At * K * G),
            "growthViscous": "%.4f" % viscous, "growthError": "%.4f" % (n / viscous - 1)}


def linearOnly(case, runs, plotting):
    """The linear runs from their sampled v_y and logs alone (runs brought
    back from another host without their particle fields): the interface
    amplitude is A plus the time integral of the mode's v_y (linear
    kinematics), the rest as main() has it. validation.csv and growth.png."""
    rows, series = [], {}
    for run in runs:
        dp, A, model, mode, _ = runInfo(run)
        log = sphFields.solverLog(run)
        tv, bv = vyModeSeries(run, mode)
        t = np.concatenate([[0.0], tv[tv > 0]])
        b = np.concatenate([[0.0], bv[tv > 0]])
        a = A + np.concatenate([[0.0], np.cumsum(0.5 * (b[1:] + b[:-1]) * np.diff(t))])
        row = {"run": os.path.basename(run.rstrip("/")), "model": model, "dp": dp, "A": A,
               "particles": log["particles"], "endTime": tv[-1] if len(tv) else "", "ended": log["ended"],
               "steps": log["steps"], "wallTime": log["wallTime"],
               "msPerStep": "%.3f" % (1e3 * log["wallTime"] / log["steps"]) if log["steps"] else ""}
        row.update(growthColumns(run, log, (tv, bv), t, a))
        rows.append(row)
        series[run] = (dp, A, model, t, [], a, (tv, bv))
    return sphFields.finish(case, rows, series, [], plotting)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--plots-from", metavar="TIPS_CSV",
                    help="only the plots, with the tip series of this tips.csv (runs brought back from another "
                         "host with packParticles.py: the pictures' time directories only)")
    ap.add_argument("--pictures-only", action="store_true",
                    help="only the particle pictures, standard beside multiphase, from the runs' time directories "
                         "(also packParticles.py's fluid.npz of runs brought back from another host)")
    ap.add_argument("--linear-only", action="store_true",
                    help="the linear growth only, from each run's postProcessing/interface and log (no particle "
                         "fields needed: runs brought back from another host)")
    ap.add_argument("--reference", action="append", default=[], metavar="INTERFOAM_DIR",
                    help="an interFoam twin of the tank (makeInterFoam.py): its tips beside the runs'")
    ap.add_argument("case")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    try:
        refs = readReferences(args.reference)
    except (OSError, ValueError) as e:
        print("rayleighTaylor.py: reference: %s" % e, file=sys.stderr)
        return 1
    plotter = None if args.no_plot else (lambda case, series: plot(case, series, refs))

    if args.linear_only:
        return linearOnly(args.case, args.runs, None if args.no_plot else plotGrowth)

    if args.pictures_only:
        particlePictures(args.case, {run: runInfo(run)[:3] for run in args.runs})
        return 0
    if args.plots_from:
        return replot(args.case, args.runs, args.plots_from, refs)
    rows, tipRows, series, failures = [], [], {}, []
    for run in args.runs:
        dp, A, model, mode, hByDp = runInfo(run)
        log = sphFields.solverLog(run)
        times = sphFields.timeDirs(run)
        names = sphFields.phaseNames(os.path.join(run, times[0][1], "phase"))
        heavy = names.index("heavy")
        ts, tips, amps = [], [], []
        for t, name in times:
            x, phase, vol = sphFields.fluidState(run, name)
            m = interfaceMeasures(x, phase, dp, heavy)
            a = modeAmplitude(x, phase, vol, dp, heavy, mode)
            ts.append(t)
            tips.append(m)
            amps.append(a)
            tipRows.append({"run": os.path.basename(run.rstrip("/")), "t": t, "ySpike": "%.5f" % m["ySpike"],
                            "yBubble": "%.5f" % m["yBubble"], "modeAmplitude": "%.6f" % a,
                            "voids": m["voids"], "isolatedShare": "%.5f" % m["isolatedShare"], "gapRatio": "%.4f" % m["gapRatio"],
                            "interfaceLength": "%.4f" % m["interfaceLength"]})
        series[run] = (dp, A, model, np.array(ts), tips, np.array(amps), vyModeSeries(run, mode))
        last = tips[-1]
        rhoL, rhoH = log["phases"]["light"]["rho0"], log["phases"]["heavy"]["rho0"]
        At = (rhoH - rhoL) / (rhoH + rhoL)
        row = {"run": os.path.basename(run.rstrip("/")), "model": model, "dp": dp, "A": A,
               "particles": log["particles"], "endTime": ts[-1], "ended": log["ended"],
               "ySpike": "%.4f" % last["ySpike"], "yBubble": "%.4f" % last["yBubble"],
               "voids": last["voids"], "voidArea": "%.5f" % last["voidArea"],
               "isolatedShare": "%.5f" % last["isolatedShare"], "gapRatio": "%.4f" % last["gapRatio"], "interfaceLength": "%.4f" % last["interfaceLength"],
               "mixingWidth": "%.4f" % last["mixingWidth"], "steps": log["steps"], "wallTime": log["wallTime"],
               "msPerStep": "%.3f" % (1e3 * log["wallTime"] / log["steps"]) if log["steps"] else "",
               "particleStepsPerSecond": "%.4g" % (log["particles"] * log["steps"] / log["wallTime"])
               if log["steps"] else ""}
        # Goncharov 2002, 2-D: V = sqrt(2 A g / ((1 +- A) 3 k)) for bubble (+) and spike (-)
        row["bubbleSpeedTheory"] = "%.4f" % math.sqrt(2 * At * G / ((1 + At) * 3 * K))
        row["spikeSpeedTheory"] = "%.4f" % math.sqrt(2 * At * G / ((1 - At) * 3 * K))
        speeds = tipSpeeds(ts, [m["yBubble"] for m in tips], [m["ySpike"] for m in tips])
        if A >= 0.05:
            if speeds is not None:
                row["bubbleSpeed"], row["spikeSpeed"] = "%.4f" % speeds[0], "%.4f" % speeds[1]
            row.update(referenceColumns(run, ts[-1], speeds, refs))
        if A < 0.05:
            row.update(growthColumns(run, log, series[run][6], np.array(ts), np.array(amps)))
        rows.append(row)
        if args.check:
            if not log["ended"]:
                failures.append("%s did not reach its end time" % run)
            if not (tips[-1]["ySpike"] < tips[0]["ySpike"] - 0.05 and tips[-1]["yBubble"] > tips[0]["yBubble"] + 0.05):
                failures.append("%s: the spike did not fall or the bubble did not rise by 0.05 m" % run)

    for twin, (_, rts, spikes, bubbles, _) in refs.items():
        tipRows += [{"run": twin, "t": t, "ySpike": "%.5f" % s, "yBubble": "%.5f" % b}
                    for t, s, b in zip(rts, spikes, bubbles)]
    sphFields.writeCsv(os.path.join(args.case, "tips.csv"), list(tipRows[0].keys()), tipRows)
    return sphFields.finish(args.case, rows, series, failures, plotter)


def replot(case, runs, tipsCsv, refs):
    """The plots from a tips.csv and the runs' pictured time directories."""
    import csv
    with open(tipsCsv) as fh:
        rows = list(csv.DictReader(fh))
    series = {}
    for run in runs:
        dp, A, model, mode, _ = runInfo(run)
        mine = [r for r in rows if r["run"] == os.path.basename(run.rstrip("/"))]
        ts = np.array([float(r["t"]) for r in mine])
        tips = [{"yBubble": float(r["yBubble"]), "ySpike": float(r["ySpike"])} for r in mine]
        amps = np.array([float(r["modeAmplitude"]) for r in mine])
        series[run] = (dp, A, model, ts, tips, amps, vyModeSeries(run, mode))
    plot(case, series, refs)
    return 0


def plot(case, series, refs=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for run, (dp, A, model, ts, tips, amps, _) in series.items():
        if A < 0.05:
            continue
        style = interfaceQuality.lineStyle(model)
        lab = "%s dp %.3g mm" % (model, dp * 1e3)
        ax.plot(ts, [m["yBubble"] for m in tips], style, label=lab + " bubble")
        ax.plot(ts, [m["ySpike"] for m in tips], style, label=lab + " spike")
    for k, (label, rts, spikes, bubbles, _) in enumerate((refs or {}).values()):
        style = dict(color="k", lw=1.2, ls=("-", "--", ":", "-.")[k % 4])
        ax.plot(rts, bubbles, label=label + " bubble / spike", **style)
        ax.plot(rts, spikes, **style)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tip height y [m]")
    ax.set_title("Rayleigh-Taylor: bubble and spike tips")
    if ax.lines:  # linear runs alone have no tips drawn
        ax.legend(fontsize=7)
    fig.tight_layout()
    sphFields.savePng(fig, os.path.join(case, "tips.png"))

    plotGrowth(case, series)
    particlePictures(case, series)


def plotGrowth(case, series):
    """growth.png: the linear runs' mode against time with its fit and
    theory (left), and its ratio to the theory (right)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lin = {r: s for r, s in series.items() if s[1] < 0.05}
    if not lin:
        return
    fig, (ax, axr) = plt.subplots(1, 2, figsize=(12, 4.8))
    for run, (dp, A, model, ts, tips, amps, (tv, bv)) in lin.items():
        if len(tv) == 0:
            continue
        _, _, _, mode, hByDp = runInfo(run)
        log = sphFields.solverLog(run)
        walls = hasSideWalls(run)
        tank = "side walls" if walls else "periodic in x"
        line, = ax.semilogy(tv, np.abs(bv), lw=1, label="%s dp %.3g mm, h %.3g dp, %s(2 pi x), %s" % (
            model, dp * 1e3, hByDp, mode, tank))
        if log["phases"]:
            rhoL, rhoH = log["phases"]["light"]["rho0"], log["phases"]["heavy"]["rho0"]
            theory = tankTheory(tv, A, (rhoH - rhoL) / (rhoH + rhoL), linearViscosity(log, dp, hByDp), mode, walls)
            ax.semilogy(tv, theory, ":", color=line.get_color(), lw=1, label="linear theory, %s(2 pi x), %s" % (mode, tank))
            ok = (tv > 0.05) & (theory > 0)
            axr.plot(tv[ok], np.abs(bv[ok]) / theory[ok], color=line.get_color(), lw=1)
        n, tEnd = fitGrowth(tv, bv, ts, amps)
        if n == n:
            sel = (tv > 0) & (tv <= tEnd)
            r = np.log(np.abs(bv[sel])) - np.log(np.sinh(n * tv[sel]))
            tt = tv[sel]
            ax.semilogy(tt, np.exp(r.mean()) * np.sinh(n * tt), "--", color=line.get_color(), lw=0.8,
                        label="fit to t = %.2f s: n = %.3f 1/s" % (tEnd, n))
    ax.set_ylim(bottom=5e-4)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|v_y| of the perturbation's mode on y = 1 [m/s]")
    ax.set_title("A = 0.01 m: linear growth (theory %.3f 1/s inviscid)" % math.sqrt((1800 - 1000) / 2800 * K * G),
                 fontsize=10)
    ax.legend(fontsize=6)
    axr.axhline(1, color="k", lw=0.6)
    axr.axhspan(0.9, 1.1, color="0.9")
    axr.set_xlabel("t [s]")
    axr.set_ylabel("|v_y| / linear theory of the same tank")
    axr.set_title("ratio to the theory (grey: within 10 %)", fontsize=10)
    fig.tight_layout()
    sphFields.savePng(fig, os.path.join(case, "growth.png"))


def particlePictures(case, series):
    """The particles at the paper's instant (t = 5 s) and midway, standard
    beside multiphase, per resolution."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    byRes = {}
    for run, s in series.items():
        if s[1] >= 0.05:
            byRes.setdefault(s[0], {})[s[2]] = run
    for dp, runs in sorted(byRes.items(), reverse=True):
        tEnd = min(sphFields.timeDirs(r)[-1][0] for r in runs.values())
        for tWant in sorted({round(tEnd / 2, 6), tEnd}):
            models = sorted(runs, key=interfaceQuality.modelOrder)
            fig, axes = plt.subplots(1, len(models), figsize=(3.2 * len(models), 5.6), squeeze=False)
            for ax, m in zip(axes[0], models):
                t, name = min(sphFields.timeDirs(runs[m]), key=lambda tn: abs(tn[0] - tWant))
                x, phase, _ = sphFields.fluidState(runs[m], name)
                ax.set_aspect("equal")
                ax.set_xlim(0, L)
                ax.set_ylim(0, H)
                interfaceQuality.drawParticles(fig, ax, x, phase == 1, dp)
                ax.set_title("%s, t = %g s" % (m, t), fontsize=9)
                ax.set_xticks([])
                ax.set_yticks([])
            fig.suptitle("dp = %.3g mm (red: heavy 1800, blue: light 1000)" % (dp * 1e3), fontsize=9)
            fig.tight_layout()
            sphFields.savePng(fig, os.path.join(case, "particles_dp%.3gmm_t%g.png" % (dp * 1e3, tWant)))


if __name__ == "__main__":
    sys.exit(main())
