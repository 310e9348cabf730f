#!/usr/bin/python3
"""Tests of couetteStartup.py (plain asserts).

    /usr/bin/python3 tutorials/twoPhase/analysis/test_couetteStartup.py

The exact series of couetteStartup.py against an independent solution (the
method of images, a sum of erfc), and the script on synthetic runs made from
../couetteStartup's dictionaries: the exact profile gives momentum 1 and no
profile error; a profile scaled by 0.6 gives momentum 0.6 and fails the
--max-momentum-error bound that the exact one passes. Exits 0 and prints OK
when all pass.
"""

import math
import os
import shutil
import sys
import tempfile

import numpy as np

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import couetteStartup   # noqa: E402
import runTable         # noqa: E402
import validate         # noqa: E402

CASE = os.path.join(HERE, "..", "couetteStartup")
H, U, NU = 0.02, 0.36, 1e-6


def images(y, t):
    """u(y, t) of the Couette start-up by the method of images."""
    s = 2 * math.sqrt(NU * t)
    return U * sum(np.array([math.erfc(((2 * k + 1) * H - yi) / s) - math.erfc(((2 * k + 1) * H + yi) / s)
                             for yi in y]) for k in range(6))


def rows():
    dp = H / 31
    return (np.arange(31) + 0.5) * dp


def test_series_against_images():
    y = rows()
    for t in (0.05, 0.25, 1.0, 20.0):
        a = couetteStartup.exact(y, t, H, U, NU)
        b = images(y, t)
        assert np.max(np.abs(a - b)) < 1e-4 * U, (t, np.max(np.abs(a - b)))
    # steady state: the linear profile
    assert np.allclose(couetteStartup.exact(y, 1e4, H, U, NU), U * y / H, atol=1e-6)


def make_run(root, name, scale):
    run = runTable.synthetic_run(CASE, root, name)
    y = rows()
    for t in (0.05, 0.25, 0.5):
        runTable.write_sampled_profile(run, t, y, scale * images(y, t))
    return run


def analyse(args):
    return runTable.run_script(os.path.join(HERE, "couetteStartup.py"), args)


def test_script_on_synthetic_runs():
    root = tempfile.mkdtemp(prefix="couetteStartupTest")
    try:
        good = make_run(root, "exact_p0", 1.0)
        slow = make_run(root, "scaled_p0", 0.6)
        rc, out, err = analyse(["--no-plot", root, good, slow])
        assert rc == 0, (rc, out, err)
        table = validate.read_csv(os.path.join(root, "validation.csv"))
        assert [(r["run"], float(r["time"])) for r in table] == [("exact_p0", 0.5), ("scaled_p0", 0.5)]
        e, s = table
        assert abs(float(e["momentumRatio"]) - 1) < 1e-4 and float(e["profileError"]) < 1e-4
        assert abs(float(s["momentumRatio"]) - 0.6) < 1e-4
        assert float(e["hByDp"]) == 1.3 and float(e["pressureLevel"]) == 0
        assert abs(float(e["uRow1"]) - float(e["uRow1Exact"])) < 1e-4 * U
        assert float(e["uRow1"]) > float(e["uRow2"]) > float(e["uRow4"]) > 0
        # the bound: the exact run passes, the scaled one fails and is named
        assert analyse(["--no-plot", "--max-momentum-error", "0.3", root, good])[0] == 0
        rc, out, err = analyse(["--no-plot", "--max-momentum-error", "0.3", root, good, slow])
        assert rc == 1 and "FAILED: scaled_p0" in out, (rc, out)
        # a run without samples is an error, not a pass
        os.makedirs(os.path.join(root, "runs", "empty", "system"))
        shutil.copy(os.path.join(good, "system", "sphParticlesDict"), os.path.join(root, "runs", "empty", "system"))
        shutil.copy(os.path.join(good, "system", "runParameters"), os.path.join(root, "runs", "empty", "system"))
        shutil.copytree(os.path.join(good, "constant"), os.path.join(root, "runs", "empty", "constant"))
        rc, out, err = analyse(["--no-plot", root, os.path.join(root, "runs", "empty")])
        assert rc == 1 and "no postProcessing/profile" in err, (rc, err)
    finally:
        shutil.rmtree(root)


if __name__ == "__main__":
    tests = [v for k, v in sorted(globals().items()) if k.startswith("test_") and callable(v)]
    for test in tests:
        test()
        print("passed %s" % test.__name__)
    print("OK")
