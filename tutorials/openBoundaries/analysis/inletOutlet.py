#!/usr/bin/python3
"""Validation of the inlet-outlet Poiseuille channel (poiseuilleInletOutlet).

Plane Poiseuille flow between walls at y = 0 and y = H, fed through an
inlet buffer with the exact profile u = 6 Ubar (y/H)(1 - y/H) and left
through an outlet at p = 0. Measured against the exact solution:

- the velocity profiles across the channel at x = 10, 20 and 30 mm at the
  last time (nRMSE: RMS of u - u_exact over the 21 points, divided by the
  exact centreline speed 1.5 Ubar);
- the pressure gradient along the centreline (least squares over the middle
  half) against -12 mu Ubar / H^2;
- the mass flows through the inlet and outlet planes (the solver's
  postProcessing/openBoundaries/<t>/massFlow.dat), averaged from tAverage
  on, against each other and against rho0 Ubar H;
- the particle count (creation and removal keep it bounded).

Writes validation.csv and, unless --no-plot, inletOutlet.png.
Usage: inletOutlet.py [--no-plot] [--test] [--t-average T] caseDir
--test: exit 1 when a check fails (the bounds are below, in CHECKS).
"""

import glob
import os
import re
import sys

import numpy as np

# name: (bound, what), the bounds of --test
CHECKS = {
    "nrmseMax": (0.02, "largest profile nRMSE"),
    "massFlowImbalance": (0.01, "|inflow - outflow| / (rho0 Ubar H)"),
    "inflowError": (0.01, "|inflow - rho0 Ubar H| / (rho0 Ubar H)"),
    "gradientError": (0.05, "|dp/dx - exact| / |exact|"),
    "particleSpread": (0.02, "(max - min) particle count / initial"),
}


def plainEntries(path):
    """The plain 'key value;' entries of a dictionary file (no macros)."""
    text = re.sub(r"//[^\n]*", "", open(path).read())
    return {m.group(1): m.group(2) for m in re.finditer(r"^\s*(\w+)\s+([^;{}\s]+)\s*;", text, re.M)}


def phaseConstants(path):
    """rho0 and nu of the (single) phase of constant/phaseProperties."""
    text = re.sub(r"//[^\n]*", "", open(path).read())
    rho0 = float(re.search(r"rho0\s+\[[^\]]*\]\s+([^;\s]+)\s*;", text).group(1))
    nu = float(re.search(r"nu\s+\[[^\]]*\]\s+([^;\s]+)\s*;", text).group(1))
    return rho0, nu


def lastTimeDir(directory):
    times = [d for d in os.listdir(directory) if re.match(r"^[0-9.eE+-]+$", d)]
    return max(times, key=float)


def main(argv):
    args = list(argv[1:])
    plot = "--no-plot" not in args
    test = "--test" in args
    tAverage = 0.5
    if "--t-average" in args:
        tAverage = float(args[args.index("--t-average") + 1])
        del args[args.index("--t-average"):args.index("--t-average") + 2]
    args = [a for a in args if a not in ("--no-plot", "--test")]
    if len(args) != 1:
        print(__doc__)
        return 1
    case = args[0]
    par = plainEntries(os.path.join(case, "constant", "channel"))
    H, L, Ubar = float(par["H"]), float(par["L"]), float(par["Ubar"])
    rho0, nu = phaseConstants(os.path.join(case, "constant", "phaseProperties"))
    mu = rho0 * nu
    exactFlow = rho0 * Ubar * H
    exactGradient = -12 * mu * Ubar / H**2

    row = {"H": H, "L": L, "Ubar": Ubar, "nu": nu}
    profDir = os.path.join(case, "postProcessing", "profiles")
    tLast = lastTimeDir(profDir)
    row["time"] = float(tLast)
    profiles = {}
    nrmses = []
    for path in sorted(glob.glob(os.path.join(profDir, tLast, "*_U.xy"))):
        station = os.path.basename(path)[:-len("_U.xy")]
        d = np.loadtxt(path)
        y, u = d[:, 0], d[:, 1]
        exact = 6 * Ubar * (y / H) * (1 - y / H)
        e = float(np.sqrt(np.mean((u - exact) ** 2)) / (1.5 * Ubar))
        row["nrmse_" + station] = round(e, 6)
        nrmses.append(e)
        profiles[station] = (y, u)
    row["nrmseMax"] = round(max(nrmses), 6)

    pDir = os.path.join(case, "postProcessing", "pressure")
    d = np.loadtxt(os.path.join(pDir, lastTimeDir(pDir), "centreline_p.xy"))
    x, p = d[:, 0], d[:, 1]
    mid = (x >= 0.25 * L) & (x <= 0.75 * L)
    gradient = float(np.polyfit(x[mid], p[mid], 1)[0])
    row["dpdx"] = round(gradient, 4)
    row["dpdxExact"] = round(exactGradient, 4)
    row["gradientError"] = round(abs(gradient - exactGradient) / abs(exactGradient), 5)

    flows = sorted(glob.glob(os.path.join(case, "postProcessing", "openBoundaries", "*", "massFlow.dat")),
                   key=lambda f: float(f.split(os.sep)[-2]))
    m = np.vstack([np.loadtxt(f, ndmin=2) for f in flows])
    t, massIn, massOut, count = m[:, 0], m[:, 1], m[:, 3], m[:, -1]
    k = np.argmax(t >= tAverage)
    inflow = (massIn[-1] - massIn[k]) / (t[-1] - t[k])
    outflow = (massOut[-1] - massOut[k]) / (t[-1] - t[k])
    row["tAverage"] = tAverage
    row["inflow"] = round(float(inflow), 7)
    row["outflow"] = round(float(outflow), 7)
    row["exactFlow"] = exactFlow
    row["massFlowImbalance"] = round(float(abs(inflow - outflow) / exactFlow), 5)
    row["inflowError"] = round(float(abs(inflow - exactFlow) / exactFlow), 5)
    row["particlesMin"] = int(count.min())
    row["particlesMax"] = int(count.max())
    row["particleSpread"] = round(float((count.max() - count.min()) / count[0]), 5)

    keys = list(row)
    tmp = os.path.join(case, "validation.csv.tmp")
    with open(tmp, "w") as fh:
        fh.write(",".join(keys) + "\n" + ",".join(str(row[k]) for k in keys) + "\n")
    os.replace(tmp, os.path.join(case, "validation.csv"))
    print("  ".join("%s %s" % (k, row[k]) for k in keys))

    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(13, 4))
        ys = np.linspace(0, H, 101)
        ax[0].plot(6 * Ubar * (ys / H) * (1 - ys / H), ys * 1e3, "k-", label="exact")
        for station, (y, u) in profiles.items():
            ax[0].plot(u, y * 1e3, "o", ms=4, label="SPH " + station)
        ax[0].set_xlabel("u [m/s]")
        ax[0].set_ylabel("y [mm]")
        ax[0].set_title("profiles at t = %s s" % tLast)
        ax[0].legend(fontsize=7)
        ax[1].plot(x * 1e3, p, "o", ms=3, label="SPH")
        ax[1].plot(x * 1e3, p[mid].mean() + exactGradient * (x - x[mid].mean()), "k-", label="exact slope")
        ax[1].set_xlabel("x [mm]")
        ax[1].set_ylabel("p [Pa]")
        ax[1].set_title("centreline pressure")
        ax[1].legend(fontsize=7)
        # the mean flow over windows of 0.05 s, from the cumulative masses
        # (rows are uneven: one per log line and one per write)
        tg = np.arange(t[0], t[-1], 0.05)
        for mass, label in ((massIn, "inflow"), (massOut, "outflow")):
            ax[2].plot(0.5 * (tg[1:] + tg[:-1]), np.diff(np.interp(tg, t, mass)) / np.diff(tg), label=label)
        ax[2].axhline(exactFlow, color="k", lw=0.8, label="rho0 Ubar H")
        ax[2].set_xlabel("t [s]")
        ax[2].set_ylabel("mass flow [kg/(s m)]")
        ax[2].set_title("through the planes (means over 0.05 s)")
        ax[2].legend(fontsize=7)
        fig.tight_layout()
        tmpPng = os.path.join(case, "inletOutlet.tmp.png")
        fig.savefig(tmpPng, dpi=120)
        os.replace(tmpPng, os.path.join(case, "inletOutlet.png"))

    failures = ["%s = %s exceeds %s (%s)" % (k, row[k], bound, what)
                for k, (bound, what) in CHECKS.items() if row[k] > bound]
    for f in failures:
        print("FAILED: " + f)
    return 1 if (failures and test) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
