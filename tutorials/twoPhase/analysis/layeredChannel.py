#!/usr/bin/python3
"""The layeredChannel tutorial's runs against the exact developed two-layer flow.

For each run: u_x sampled at the 31 fluid rows' heights every 50 ms
(postProcessing/profile/<t>/across_U.xy), against the steady profile of
exact.TwoLayerFlow (water below the height a, oil above, body force F per
unit mass, fixed walls at y = 0 and H), in which the run started. The
reference is that state as the sets sample it at t = 0 (the Shepard sum
reads the exact rows 2 % low at the walls and the interface); per sampled
time: each layer's flow rate (the rows' u_x times dp) over the
reference's (waterFlowRatio, oilFlowRatio: 1 while the particles hold the
developed flow), the peak of u_x over the reference's (peakRatio), the
profile's RMS difference from the reference over its peak (profileError),
and u_x on the first water row over the reference's (wallRowRatio: above 1
when the profile blunts). The exact flow rates are in the log line. Writes validation.csv
(t = 0.5 s, 1 s and the last sampled time of each run) and layers.png
(unless --no-plot). With --max-flow-error E it exits 1 when a layer's flow
rate at a run's last time is more than E from its value at t = 0.

Usage: layeredChannel.py [--no-plot] [--max-flow-error E] caseDir run...
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact      # noqa: E402
import foamdict   # noqa: E402
import runTable   # noqa: E402

fail = runTable.script_failure("layeredChannel.py")


def parameters(run):
    """(H, dp, a, level, hByDp, the exact TwoLayerFlow) of a run."""
    def pick(spd, phases):
        H, a = foamdict.scalar(spd, "H"), foamdict.scalar(spd, "a")
        flow = exact.TwoLayerFlow(foamdict.scalar(phases, "water.rho0"), foamdict.scalar(phases, "water.nu"),
                                  foamdict.scalar(phases, "oil.rho0"), foamdict.scalar(phases, "oil.nu"),
                                  F=foamdict.scalar(spd, "F"), y_interface=a - 0.5 * H, height=H)
        return (H, foamdict.scalar(spd, "dp"), a, foamdict.scalar(spd, "pressureLevel"),
                foamdict.scalar(spd, "hByDp"), flow)
    return runTable.set_up(run, pick, fail)


def measure(run):
    H, dp, a, level, hByDp, flow = parameters(run)
    name = os.path.basename(os.path.normpath(run))
    sampled = runTable.sampled_profiles(run, fail)
    if not sampled:
        fail("%s: no sampled profile" % run)
    t0, y0, ue = sampled[0]
    if t0 != 0:
        fail("%s: no profile sampled at t = 0 (the reference)" % run)
    water = y0 < a
    bottom = np.argmin(y0)
    qW, qO = ue[water].sum() * dp, ue[~water].sum() * dp
    series = []
    for t, y, u in sampled:
        if len(u) != len(ue):
            fail("%s: the profile at t = %g has %d points, the one at t = 0 %d" % (run, t, len(u), len(ue)))
        series.append({
            "run": name,
            "hByDp": hByDp,
            "pressureLevel": level,
            "time": t,
            "waterFlowRatio": float(u[water].sum() * dp / qW),
            "oilFlowRatio": float(u[~water].sum() * dp / qO),
            "peakRatio": float(u.max() / ue.max()),
            "profileError": float(np.sqrt(np.mean((u - ue) ** 2)) / ue.max()),
            "wallRowRatio": float(u[bottom] / ue[bottom]),
        })
    return series, (H, dp, flow, qW / flow.flow_rates()[0], qO / flow.flow_rates()[1]), sampled[-1][1:]


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (axF, axP) = plt.subplots(1, 2, figsize=(11, 4.5))
    for run, (series, geom, (y, u)) in results:
        t = [s["time"] for s in series]
        label = os.path.basename(run)
        line, = axF.plot(t, [s["waterFlowRatio"] for s in series], "-", label="%s water" % label)
        axF.plot(t, [s["oilFlowRatio"] for s in series], "--", color=line.get_color(), label="%s oil" % label)
        axP.plot(u, 1e3 * y, "o-", ms=3, color=line.get_color(), label="%s, t = %.2f s" % (label, series[-1]["time"]))
        H, dp, flow = geom[:3]
        yy = np.linspace(0, H, 400)
        axP.plot([flow.u(v - 0.5 * H) for v in yy], 1e3 * yy, "--", lw=1, color=line.get_color())
    axP.axhline(1e3 * (flow.yi + 0.5 * H), color="0.6", lw=0.8)
    axF.axhline(1, color="k", ls="--", lw=1)
    axF.set_xlabel("t [s]")
    axF.set_ylabel("layer flow rate / at t = 0")
    axF.set_title("flow rates (solid: water, dashed: oil)")
    axP.set_xlabel("u_x [m/s]")
    axP.set_ylabel("y [mm]")
    axP.set_title("profiles (dashed: each run's exact start), dp %.3f mm" % (1e3 * dp))
    runTable.save_figure(fig, path, (axF, axP))


def main(argv):
    noPlot, maxErr, case, runs = runTable.options(
        argv, "--max-flow-error", "layeredChannel.py [--no-plot] [--max-flow-error E] caseDir run...", fail)
    rows = []
    results = runTable.measured_runs(case, runs, measure)
    for path, measured in results:
        series = measured[0]
        last = series[-1]
        print("%-14s sampled at t = 0: water %.3f, oil %.3f of the exact flow rates"
              % (last["run"], measured[1][3], measured[1][4]))
        rows += runTable.rows_at(series, (0.5, 1))
        print("%-14s h %.1f dp, level %6g Pa, t = %.2f s: flow rate water %.3f, oil %.3f of t = 0, peak %.3f,"
              " profile error %.1f %% of the peak, first water row %.2f of t = 0"
              % (last["run"], last["hByDp"], last["pressureLevel"], last["time"], last["waterFlowRatio"],
                 last["oilFlowRatio"], last["peakRatio"], 100 * last["profileError"], last["wallRowRatio"]))
    runTable.write_csv(rows, os.path.join(case, "validation.csv"))
    if not noPlot:
        plot(results, os.path.join(case, "layers.png"))
    if maxErr is None:
        return 0
    return runTable.failed(["%s: %s %.4f at t = %.2f s (bound 1 +- %g)" % (r["run"], k, r[k], r["time"], maxErr)
                            for r in (m[0][-1] for _, m in results) for k in ("waterFlowRatio", "oilFlowRatio")
                            if not abs(r[k] - 1) <= maxErr])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
