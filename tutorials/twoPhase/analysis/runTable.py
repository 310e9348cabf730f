"""What the diagnostics' scripts (shearWave.py, couetteStartup.py,
layeredChannel.py) and their tests share: their command line,
[--no-plot] [--<bound> E] caseDir run..., reading a run's set-up and its
sampled profiles, the rows of validation.csv they pick and write
(atomically), their bounds' failures, their figures, and the synthetic
runs and script calls of their tests."""

import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foamdict   # noqa: E402


def options(argv, bound, usage, fail):
    """(noPlot, the bound's value or None, caseDir, runs) from argv; fail(msg)
    on a bound without a number or fewer than two positional arguments."""
    noPlot = "--no-plot" in argv
    argv = [a for a in argv if a != "--no-plot"]
    value = None
    if bound in argv:
        i = argv.index(bound)
        try:
            value = float(argv[i + 1])
        except (IndexError, ValueError):
            fail("%s needs a number" % bound)
        del argv[i:i + 2]
    if len(argv) < 2:
        fail("usage: " + usage)
    return noPlot, value, argv[0], argv[1:]


def write_csv(rows, path):
    """rows (dicts with the same keys) as CSV, through a temporary file."""
    keys = list(rows[0].keys())
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join(("%.6g" % r[key]) if isinstance(r[key], float) else str(r[key]) for key in keys) + "\n")
    os.replace(tmp, path)


def rows_at(series, times):
    """The rows of a run's series (dicts with "time") at the given times,
    then its last row once."""
    last = series[-1]
    return [s for s in series if s is not last and min(abs(s["time"] - t) for t in times) < 1e-9] + [last]


def failed(messages):
    """1 after printing each message as a FAILED line, 0 when there are none."""
    for m in messages:
        print("FAILED: " + m)
    return 1 if messages else 0


def save_figure(fig, path, axes=()):
    """fig as a PNG at path, through a temporary file; axes get a light
    grid and a small legend first."""
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    os.replace(tmp, path)


def measured_runs(case, runs, measure):
    """[(path, measure(path))] of each run, a path relative to caseDir
    unless absolute."""
    out = []
    for run in runs:
        path = run if os.path.isabs(run) else os.path.join(case, run)
        out.append((path, measure(path)))
    return out


def synthetic_run(case, root, name):
    """root/runs/name holding a copy of case's system/ and constant/: a
    test's run, whose samples the test then writes."""
    run = os.path.join(root, "runs", name)
    os.makedirs(run)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(case, d), os.path.join(run, d))
    return run


def run_script(script, args):
    """(exit status, stdout, stderr) of python script (a path) with args."""
    p = subprocess.run([sys.executable, "-B", script] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def script_failure(script):
    """fail(msg) for a script: the message on stderr after its name, exit 1."""
    def fail(msg):
        print("%s: %s" % (script, msg), file=sys.stderr)
        sys.exit(1)
    return fail


def set_up(run, pick, fail):
    """pick(sphParticlesDict, phaseProperties) of the run; fail names the run
    and the reason when a file or a keyword is missing or malformed."""
    try:
        spd = foamdict.read(os.path.join(run, "system", "sphParticlesDict"))
        phases = foamdict.read(os.path.join(run, "constant", "phaseProperties"))
        return pick(spd, phases)
    except (OSError, KeyError, ValueError, IndexError, foamdict.FoamDictError) as e:
        fail("%s: cannot read the set-up: %s" % (run, e))


def write_sampled_profile(run, t, y, u):
    """postProcessing/profile/<t>/across_U.xy as the sets function object
    writes it (y, u_x, 0, 0): the tests' synthetic runs."""
    out = os.path.join(run, "postProcessing", "profile", "%g" % t)
    os.makedirs(out)
    np.savetxt(os.path.join(out, "across_U.xy"), np.column_stack([y, u, 0 * u, 0 * u]))


def sampled_profiles(run, fail):
    """(t, y, u_x) of every sampled time of postProcessing/profile/<t>/across_U.xy, in time order."""
    base = os.path.join(run, "postProcessing", "profile")
    if not os.path.isdir(base):
        fail("%s: no postProcessing/profile (did sphFoam run?)" % run)
    out = []
    for name in os.listdir(base):
        try:
            t = float(name)
        except ValueError:
            continue
        path = os.path.join(base, name, "across_U.xy")
        if os.path.isfile(path):
            a = np.loadtxt(path, ndmin=2)
            out.append((t, a[:, 0], a[:, 1]))
    return sorted(out, key=lambda s: s[0])
