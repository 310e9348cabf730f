#!/usr/bin/python3
"""The couetteStartup tutorial's runs against the exact Couette start-up.

For each run: u_x sampled at the 31 fluid rows' heights every 50 ms
(postProcessing/profile/<t>/across_U.xy), against the exact series
u(y, t) = U y/H + (2U/pi) sum_n ((-1)^n / n) sin(n pi y / H) exp(-n^2 pi^2 nu t / H^2)
(fixed wall at y = 0, the wall at y = H moving at U from t = 0). Per sampled
time: the x-momentum the fluid has taken from the moving wall, sum of u_x
over the rows against the exact sum (momentumRatio: 1 when the arrangement
carries the viscous stress, below 1 when rows lock), the profile's RMS
difference from the exact one over U (profileError), and u_x on the first,
second and fourth row from the moving wall. Writes validation.csv (the last
sampled time and t = 0.5 s of each run) and startup.png (unless --no-plot).
With --max-momentum-error E it exits 1 when a run's momentumRatio at its
last time is more than E from 1.

Usage: couetteStartup.py [--no-plot] [--max-momentum-error E] caseDir run...
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foamdict   # noqa: E402
import runTable   # noqa: E402

seriesTerms = 5000     # the 1/n series converges at the rows (>= dp/2 from the walls) for t >= 50 ms


fail = runTable.script_failure("couetteStartup.py")


def parameters(run):
    return runTable.set_up(run, lambda spd, phases: (
        foamdict.scalar(spd, "H"), foamdict.scalar(spd, "dp"), foamdict.scalar(spd, "pressureLevel"),
        foamdict.scalar(spd, "hByDp"), foamdict.vector(spd, "walls.movingWall.U")[0],
        foamdict.scalar(phases, "water.nu")), fail)


def exact(y, t, H, U, nu):
    n = np.arange(1, seriesTerms + 1)[:, None]
    modes = ((-1.0) ** n / n) * np.sin(n * math.pi * y[None, :] / H) * np.exp(-(n * math.pi / H) ** 2 * nu * t)
    return U * y / H + (2 * U / math.pi) * modes.sum(axis=0)


def profiles(run):
    """(t, y, u_x) of every sampled time after the start, in time order."""
    out = [p for p in runTable.sampled_profiles(run, fail) if p[0] > 0]
    if not out:
        fail("%s: no sampled profile after t = 0" % run)
    return out


def measure(run):
    H, dp, level, hByDp, U, nu = parameters(run)
    name = os.path.basename(os.path.normpath(run))
    series = []
    sampled = profiles(run)
    for t, y, u in sampled:
        ue = exact(y, t, H, U, nu)
        top = np.argsort(-y)          # rows from the moving wall down
        series.append({
            "run": name,
            "hByDp": hByDp,
            "pressureLevel": level,
            "time": t,
            "momentumRatio": float(u.sum() / ue.sum()),
            "profileError": float(np.sqrt(np.mean((u - ue) ** 2)) / U),
            "uRow1": float(u[top[0]]), "uRow1Exact": float(ue[top[0]]),
            "uRow2": float(u[top[1]]), "uRow2Exact": float(ue[top[1]]),
            "uRow4": float(u[top[3]]), "uRow4Exact": float(ue[top[3]]),
        })
    return series, (H, dp, U, nu), sampled[-1][1:]




def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (axM, axP) = plt.subplots(1, 2, figsize=(11, 4.5))
    for run, (series, geom, (y, u)) in results:
        t = [s["time"] for s in series]
        axM.plot(t, [s["momentumRatio"] for s in series], "o-", ms=3, label=os.path.basename(run))
        H, dp = geom[0], geom[1]
        axP.plot(u, (H - y) / dp, "o-", ms=3, label="%s, t = %.2f s" % (os.path.basename(run), series[-1]["time"]))
    H, dp, U, nu = results[0][1][1]
    tEnd = results[0][1][0][-1]["time"]
    yy = np.linspace(dp / 2, H - dp / 2, 400)
    axP.plot(exact(yy, tEnd, H, U, nu), (H - yy) / dp, "k--", label="exact, t = %.2f s" % tEnd)
    axM.axhline(1, color="k", ls="--", lw=1)
    axM.set_xlabel("t [s]")
    axM.set_ylabel("fluid x-momentum / exact")
    axM.set_title("momentum taken from the moving wall")
    axP.set_ylim(12, 0)
    axP.set_xlabel("u_x [m/s]")
    axP.set_ylabel("distance from the moving wall [dp]")
    axP.set_title("Couette start-up, U = %.2f m/s, dp %.2f mm" % (U, 1e3 * dp))
    runTable.save_figure(fig, path, (axM, axP))


def main(argv):
    noPlot, maxErr, case, runs = runTable.options(
        argv, "--max-momentum-error", "couetteStartup.py [--no-plot] [--max-momentum-error E] caseDir run...", fail)
    rows = []
    results = runTable.measured_runs(case, runs, measure)
    for path, measured in results:
        series = measured[0]
        last = series[-1]
        rows += runTable.rows_at(series, (0.5,))
        print("%-14s h %.1f dp, level %6g Pa, t = %.2f s: momentum %.3f of exact, profile error %.1f %% of U,"
              " u_x on rows 1 / 2 / 4 from the moving wall %.3f / %.3f / %.3f (exact %.3f / %.3f / %.3f) m/s"
              % (last["run"], last["hByDp"], last["pressureLevel"], last["time"], last["momentumRatio"],
                 100 * last["profileError"], last["uRow1"], last["uRow2"], last["uRow4"],
                 last["uRow1Exact"], last["uRow2Exact"], last["uRow4Exact"]))
    runTable.write_csv(rows, os.path.join(case, "validation.csv"))
    if not noPlot:
        plot(results, os.path.join(case, "startup.png"))
    if maxErr is None:
        return 0
    return runTable.failed(["%s carries %.3f of the exact momentum at t = %.2f s (bound 1 +- %.2f)"
                            % (r["run"], r["momentumRatio"], r["time"], maxErr)
                            for r in (m[0][-1] for _, m in results) if not abs(r["momentumRatio"] - 1) <= maxErr])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
