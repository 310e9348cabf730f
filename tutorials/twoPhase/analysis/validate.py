#!/usr/bin/python3
"""Validation of the twoPhase Poiseuille and Couette runs against the exact solutions.

Usage:
    validate.py [options] <caseDir> <runDir>...

For each run directory (a case made by the tutorial's Allrun, e.g.
runs/dp0.04mm) it reads
    postProcessing/profile/<latest time>/centreline_U.xy    y Ux Uy Uz per line
                                                            ('#' lines ignored)
    constant/domain               nParticles, dp, h0 (written by sphParticles)
    system/sphParticlesDict       yInterface (from its #include "resolution")
    <latest time>/uniform/time    index: the number of time steps
    log.sphFoam                   nThreads : N (OpenMP); 'End' on the last line
    wallTime                      wall-clock seconds of sphFoam (Allrun writes it)
checks the run's phases (constant/phaseProperties), body force and moving
wall against the parameters of exact.py, and computes
    pct_rmse_eq25        100 sqrt(mean((u_sph - u_exact)^2)), u in m/s: the
                         paper's eq. (25) as printed
    nrmse_exact          sqrt(mean((u_sph - u_exact)^2)) / max|u_exact|
    pct_rmse_paper_formula, nrmse_paper_formula
                         the same against the paper's formulas as printed
                         (eqs. 23-24, 26-27; see exact.py)
The exact solution has its interface where the run's particles put it
(yInterface, between two lattice rows); nrmse_exact_y0 is against the
interface at y = 0 of the paper's set-up, nrmse_exact_interior leaves out
the two sample points on the walls, and steady_change is the largest change
of the profile between the last two written times over max|u_exact|.

Writes <caseDir>/validation.csv (one row per run) and, unless --no-plot,
<caseDir>/velocityProfiles.png (needs matplotlib).

Options:
    --flow poiseuille|couette   the case (default: from the case directory's name)
    --max-nrmse X               exit 1 when a run's nrmse_exact exceeds X
    --no-plot                   no PNG
    --output FILE               CSV path (default <caseDir>/validation.csv)
"""

import math
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import exact      # noqa: E402
import foamdict   # noqa: E402

COLUMNS = [
    # the columns asked for, in this order
    "particles", "dp", "h0", "steps", "wall_s", "threads",
    "pct_rmse_eq25", "nrmse_exact", "nrmse_paper_formula", "paper_pct_rmse",
    # more
    "run", "pct_rmse_paper_formula", "y_interface", "nrmse_exact_y0",
    "nrmse_exact_interior", "t_profile", "steady_change", "n_points",
    "ended", "paper_particles", "paper_dp", "paper_h0",
]


class ValidationError(Exception):
    pass


# --------------------------------------------------------------------------
# reading a run

def _is_number(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def numeric_dirs(path):
    """Sub-directories of path with numeric (time) names, sorted by value."""
    if not os.path.isdir(path):
        return []
    names = [n for n in os.listdir(path) if _is_number(n) and os.path.isdir(os.path.join(path, n))]
    return sorted(names, key=float)


def read_xy(path):
    """(y, Ux) pairs of an OpenFOAM raw set file; '#' lines and blank lines skipped."""
    pts = []
    with open(path) as fh:
        for lineno, line in enumerate(fh, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            cols = s.split()
            if len(cols) < 2:
                raise ValidationError("%s:%d: expected 'y Ux Uy Uz', got '%s'" % (path, lineno, s))
            try:
                y, ux = float(cols[0]), float(cols[1])
            except ValueError:
                raise ValidationError("%s:%d: not numbers: '%s'" % (path, lineno, s))
            if not (math.isfinite(y) and math.isfinite(ux)):
                raise ValidationError("%s:%d: not finite: '%s'" % (path, lineno, s))
            pts.append((y, ux))
    if not pts:
        raise ValidationError("%s: no data" % path)
    return pts


def profiles(run, set_name="centreline", field="U", fo="profile"):
    """[(time, path)] of the profile files of a run, oldest first."""
    base = os.path.join(run, "postProcessing", fo)
    out = []
    for t in numeric_dirs(base):
        p = os.path.join(base, t, "%s_%s.xy" % (set_name, field))
        if os.path.isfile(p):
            out.append((float(t), p))
    return out


def run_steps(run):
    """The 'index' of <latest time>/uniform/time, or None."""
    for t in reversed(numeric_dirs(run)):
        p = os.path.join(run, t, "uniform", "time")
        if os.path.isfile(p):
            with open(p) as fh:
                m = re.search(r"^\s*index\s+(\d+)\s*;", fh.read(), re.M)
            return int(m.group(1)) if m else None
    return None


def run_log_info(run):
    """(threads or None, ended: bool) from log.sphFoam."""
    p = os.path.join(run, "log.sphFoam")
    if not os.path.isfile(p):
        return None, False
    threads, last = None, ""
    with open(p, errors="replace") as fh:
        for line in fh:
            m = re.match(r"^\s*nThreads\s*:\s*(\d+)", line)
            if m and threads is None:
                threads = int(m.group(1))
            if line.strip():
                last = line.strip()
    return threads, last == "End"


def run_wall(run):
    p = os.path.join(run, "wallTime")
    if not os.path.isfile(p):
        return None
    with open(p) as fh:
        try:
            return float(fh.read().split()[0])
        except (ValueError, IndexError):
            return None


def run_geometry(run):
    """(particles or None, dp, h0, yInterface) of a run."""
    spd = os.path.join(run, "system", "sphParticlesDict")
    try:
        d = foamdict.read(spd)
    except (OSError, foamdict.FoamDictError) as e:
        raise ValidationError("cannot read %s: %s" % (spd, e))
    yi = foamdict.scalar(d, "yInterface") if "yInterface" in d else 0.0
    dom = os.path.join(run, "constant", "domain")
    if os.path.isfile(dom):
        dd = foamdict.read(dom)
        return int(foamdict.scalar(dd, "nParticles")), foamdict.scalar(dd, "dp"), foamdict.scalar(dd, "h0"), yi
    dp = foamdict.scalar(d, "dp")
    h0 = foamdict.scalar(d, "h0") if "h0" in d else dp * (foamdict.scalar(d, "hByDp") if "hByDp" in d else 1.3)
    return None, dp, h0, yi


def check_parameters(case, run):
    """Errors (a list of strings) where the run's set-up differs from exact.CASES[case]."""
    c = exact.CASES[case]
    errors = []

    def close(a, b):
        return abs(a - b) <= 1e-9 * max(abs(a), abs(b), 1e-300)

    pp_path = os.path.join(run, "constant", "phaseProperties")
    try:
        pp = foamdict.read(pp_path)
        for side in ("bottom", "top"):
            name = c[side]["name"]
            for key, want in (("rho0", c[side]["rho"]), ("nu", c[side]["nu"])):
                got = foamdict.scalar(pp, name + "." + key)
                if not close(got, want):
                    errors.append("%s: %s.%s = %g, exact.py expects %g" % (pp_path, name, key, got, want))
    except (OSError, KeyError, ValueError, foamdict.FoamDictError) as e:
        errors.append("%s: %s" % (pp_path, e))

    bf_path = os.path.join(run, "constant", "bodyForce")
    F = 0.0
    if os.path.isfile(bf_path):
        try:
            F = foamdict.vector(foamdict.read(bf_path), "value")[0]
        except (KeyError, ValueError, foamdict.FoamDictError) as e:
            errors.append("%s: %s" % (bf_path, e))
    if not close(F, c["F"]) and not (F == 0 and c["F"] == 0):
        errors.append("%s: body force %g, exact.py expects %g" % (bf_path, F, c["F"]))

    spd_path = os.path.join(run, "system", "sphParticlesDict")
    try:
        spd = foamdict.read(spd_path)
        for side, wall in (("U_bottom", "bottom"), ("U_top", "top")):
            key = "walls.%s.U" % wall
            try:
                U = foamdict.vector(spd, key)[0]
            except KeyError:
                U = 0.0
            if not close(U, c[side]) and not (U == 0 and c[side] == 0):
                errors.append("%s: %s x = %g, exact.py expects %g" % (spd_path, key, U, c[side]))
    except (OSError, ValueError, foamdict.FoamDictError) as e:
        errors.append("%s: %s" % (spd_path, e))
    return errors


# --------------------------------------------------------------------------
# errors

def rmse(pts, f):
    return math.sqrt(sum((u - f(y)) ** 2 for y, u in pts) / len(pts))


def paper_row(case, dp):
    for n, pdp, ph0, err in exact.CASES[case]["paper"]:
        if abs(dp / pdp - 1) < 0.05:
            return n, pdp, ph0, err
    return None


def validate_run(case, run):
    """One row (a dict of COLUMNS) for a run directory."""
    errs = check_parameters(case, run)
    if errs:
        raise ValidationError("run %s does not match the %s case of exact.py:\n    %s"
                              % (run, case, "\n    ".join(errs)))
    profs = profiles(run)
    if not profs:
        raise ValidationError("run %s: no postProcessing/profile/<time>/centreline_U.xy" % run)
    t, path = profs[-1]
    pts = read_xy(path)
    particles, dp, h0, yi = run_geometry(run)
    ex = exact.flow(case, yi)
    ex0 = exact.flow(case, 0.0)
    paper = exact.paper_formula(case)
    umax = ex.umax()
    r_ex = rmse(pts, ex.u)
    r_paper = rmse(pts, paper)
    tol = 1e-6 * ex.H
    interior = [(y, u) for y, u in pts if ex.yB + tol < y < ex.yT - tol]

    steady = None
    if len(profs) > 1:
        prev = read_xy(profs[-2][1])
        if len(prev) == len(pts) and all(abs(a[0] - b[0]) <= tol for a, b in zip(prev, pts)):
            steady = max(abs(a[1] - b[1]) for a, b in zip(prev, pts)) / umax

    threads, ended = run_log_info(run)
    pr = paper_row(case, dp)
    return {
        "particles": particles,
        "dp": dp,
        "h0": h0,
        "steps": run_steps(run),
        "wall_s": run_wall(run),
        "threads": threads,
        "pct_rmse_eq25": 100.0 * r_ex,
        "nrmse_exact": r_ex / umax,
        "nrmse_paper_formula": r_paper / exact.paper_umax(case),
        "paper_pct_rmse": pr[3] if pr else None,
        "run": os.path.normpath(run),
        "pct_rmse_paper_formula": 100.0 * r_paper,
        "y_interface": yi,
        "nrmse_exact_y0": rmse(pts, ex0.u) / ex0.umax(),
        "nrmse_exact_interior": rmse(interior, ex.u) / umax if interior else None,
        "t_profile": t,
        "steady_change": steady,
        "n_points": len(pts),
        "ended": "yes" if ended else "no",
        "paper_particles": pr[0] if pr else None,
        "paper_dp": pr[1] if pr else None,
        "paper_h0": pr[2] if pr else None,
        "_points": pts,
    }


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return "%.6g" % v
    return str(v)


def write_csv(rows, path):
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(",".join(COLUMNS) + "\n")
        for r in rows:
            fh.write(",".join(_fmt(r[c]) for c in COLUMNS) + "\n")
    os.replace(tmp, path)


def read_csv(path):
    with open(path) as fh:
        lines = [ln.rstrip("\n") for ln in fh if ln.strip()]
    head = lines[0].split(",")
    return [dict(zip(head, ln.split(","))) for ln in lines[1:]]


# --------------------------------------------------------------------------
# plot

def plot(case, rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("validate.py: matplotlib not found: no %s\n" % path)
        return False
    ex0 = exact.flow(case, 0.0)
    paper = exact.paper_formula(case)
    n = 401
    fig, ax = plt.subplots(figsize=(6.4, 6.6))
    ys = [ex0.yB + ex0.H * i / (n - 1) for i in range(n)]
    ax.plot([ex0.u(y) for y in ys], [y * 1e3 for y in ys], "k-", lw=1.5,
            label="exact (continuous stress, interface y = 0)")
    for lo, hi, lab in ((ex0.yB, 0.0, "paper's formula as printed"), (0.0, ex0.yT, None)):
        yy = [lo + (hi - lo) * i / 200 for i in range(201)]
        if hi == 0.0:
            yy[-1] = 0.0
        else:
            yy[0] = 1e-15
        ax.plot([paper(y) for y in yy], [y * 1e3 for y in yy], "--", color="tab:red", lw=1.2, label=lab)
    markers = ["o", "s", "^", "D", "v"]
    colours = ["tab:blue", "tab:green", "tab:purple", "tab:orange", "tab:brown"]
    for k, r in enumerate(rows):
        col = colours[k % len(colours)]
        pts = r["_points"]
        lab = "SPH dp = %.4g mm" % (r["dp"] * 1e3)
        if r["particles"]:
            lab += " (%d particles)" % r["particles"]
        ax.plot([u for _, u in pts], [y * 1e3 for y, _ in pts], markers[k % len(markers)],
                color=col, mfc="none", ms=5, label=lab)
        if abs(r["y_interface"]) > 0:
            exr = exact.flow(case, r["y_interface"])
            ax.plot([exr.u(y) for y in ys], [y * 1e3 for y in ys], ":", color=col, lw=1,
                    label="exact, interface y = %.4g mm" % (r["y_interface"] * 1e3))
    ax.axhline(0.0, color="0.7", lw=0.6)
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("y [mm]")
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 3))
    title = {"poiseuille": "Two-phase Poiseuille flow", "couette": "Two-phase Couette flow"}[case]
    if rows:
        title += ", t = %.4g s" % rows[0]["t_profile"]
    ax.set_title(title)
    ax.set_ylim(-0.5, 0.5)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return True


# --------------------------------------------------------------------------

def guess_flow(case_dir):
    name = os.path.basename(os.path.abspath(case_dir)).lower()
    for c in exact.CASES:
        if c in name:
            return c
    return None


def main(argv):
    args = list(argv[1:])
    flow, bound, do_plot, output = None, None, True, None
    pos = []
    while args:
        a = args.pop(0)
        if a in ("-h", "-help", "--help"):
            print(__doc__)
            return 0
        if a == "--flow":
            if not args:
                sys.stderr.write("validate.py: --flow needs a value\n")
                return 1
            flow = args.pop(0)
        elif a == "--max-nrmse":
            try:
                bound = float(args.pop(0))
            except (IndexError, ValueError):
                sys.stderr.write("validate.py: --max-nrmse needs a number\n")
                return 1
        elif a == "--no-plot":
            do_plot = False
        elif a == "--output":
            if not args:
                sys.stderr.write("validate.py: --output needs a file name\n")
                return 1
            output = args.pop(0)
        elif a.startswith("-") and a != "-":
            sys.stderr.write("validate.py: unknown option '%s'\n" % a)
            return 1
        else:
            pos.append(a)
    if len(pos) < 2:
        sys.stderr.write("Usage: validate.py [--flow poiseuille|couette] [--max-nrmse X] [--no-plot] "
                         "[--output FILE] <caseDir> <runDir>...\n")
        return 1
    case_dir, runs = pos[0], pos[1:]
    flow = flow or guess_flow(case_dir)
    if flow not in exact.CASES:
        sys.stderr.write("validate.py: cannot tell the flow of '%s': give --flow %s\n"
                         % (case_dir, "|".join(exact.CASES)))
        return 1
    try:
        rows = [validate_run(flow, r) for r in runs]
    except (ValidationError, OSError, KeyError, ValueError, foamdict.FoamDictError) as e:
        sys.stderr.write("validate.py: %s\n" % e)
        return 1
    rows.sort(key=lambda r: -r["dp"])
    csv = output or os.path.join(case_dir, "validation.csv")
    write_csv(rows, csv)

    print("%s: %d run(s), written %s" % (flow, len(rows), csv))
    print("%-22s %9s %9s %10s %12s %12s %12s %12s"
          % ("run", "particles", "dp [mm]", "t [s]", "%RMSE eq25", "nRMSE", "nRMSE paper", "paper %RMSE"))
    for r in rows:
        print("%-22s %9s %9.4g %10.4g %12.4g %12.4g %12.4g %12s"
              % (r["run"], _fmt(r["particles"]), r["dp"] * 1e3, r["t_profile"], r["pct_rmse_eq25"],
                 r["nrmse_exact"], r["nrmse_paper_formula"], _fmt(r["paper_pct_rmse"])))
        if r["ended"] != "yes":
            print("    warning: log.sphFoam of %s does not end with 'End'" % r["run"])
    if do_plot:
        png = os.path.join(case_dir, "velocityProfiles.png")
        if plot(flow, rows, png):
            print("written %s" % png)

    if bound is not None:
        bad = [r for r in rows if not r["nrmse_exact"] <= bound]
        for r in bad:
            sys.stderr.write("validate.py: %s: nrmse_exact %.4g exceeds %.4g\n" % (r["run"], r["nrmse_exact"], bound))
        if bad:
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
