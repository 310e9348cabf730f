#!/usr/bin/python3
"""Tests of layeredChannel.py (plain asserts).

    /usr/bin/python3 tutorials/twoPhase/analysis/test_layeredChannel.py

The initial velocity that ../layeredChannel's sphParticlesDict writes as an
expression against exact.TwoLayerFlow (the formula in the dictionary is the
exact one), and the script on synthetic runs made from that case's
dictionaries: a run that keeps its t = 0 profile gives flow ratios 1 and no
profile error; one whose water layer slows to 0.8 (a blunting, first water
row faster) gives waterFlowRatio 0.8, a wall row ratio above 1, and fails
the --max-flow-error bound that the steady one passes. Exits 0 and prints
OK when all pass.
"""

import os
import re
import shutil
import sys
import tempfile

import numpy as np

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import exact      # noqa: E402
import foamdict   # noqa: E402
import runTable   # noqa: E402
import validate   # noqa: E402

CASE = os.path.join(HERE, "..", "layeredChannel")


def case_flow():
    spd = foamdict.read(os.path.join(CASE, "system", "sphParticlesDict"))
    H, a, dp = foamdict.scalar(spd, "H"), foamdict.scalar(spd, "a"), foamdict.scalar(spd, "dp")
    flow = exact.TwoLayerFlow(foamdict.scalar(spd, "rhoWater"), foamdict.scalar(spd, "nuWater"),
                              foamdict.scalar(spd, "rhoOil"), foamdict.scalar(spd, "nuOil"),
                              F=foamdict.scalar(spd, "F"), y_interface=a - 0.5 * H, height=H)
    return spd, H, a, dp, flow


def test_initial_expression_is_the_exact_profile():
    """The U expressions of the dictionary, with its macros expanded, in
    Python's arithmetic (^ as **), at the rows' heights."""
    spd, H, a, dp, flow = case_flow()
    text = open(os.path.join(CASE, "system", "sphParticlesDict")).read()
    macros = {k: str(foamdict.scalar(spd, k)) for k in ("H", "a", "F", "rhoWater", "nuWater", "rhoOil", "nuOil")}

    def expression(layer):
        body = re.search(r"\n\s*" + layer + r"\s*\{.*?U\s+\(\"([^\"]+)\"", text, re.S).group(1)
        for k in sorted(macros, key=len, reverse=True):
            body = body.replace("$" + k, macros[k])
        return body.replace("^", "**")
    for layer, rows in (("water", range(0, 11)), ("oil", range(11, 31))):
        e = expression(layer)
        for j in rows:
            y = (j + 0.5) * dp
            assert abs(eval(e, {"y": y}) - flow.u(y - 0.5 * H)) < 1e-12, (layer, j)


def make_run(root, name, waterScale):
    spd, H, a, dp, flow = case_flow()
    run = runTable.synthetic_run(CASE, root, name)
    y = (np.arange(31) + 0.5) * dp
    u0 = np.array([flow.u(v - 0.5 * H) for v in y])
    for t in (0, 0.5, 1.0):
        u = u0.copy()
        if t > 0:
            u[y < a] *= waterScale
            u[0] = u0[0] * (2 - waterScale)     # the first row faster as the layer slows
        runTable.write_sampled_profile(run, t, y, u)
    return run


def analyse(args):
    return runTable.run_script(os.path.join(HERE, "layeredChannel.py"), args)


def test_script_on_synthetic_runs():
    root = tempfile.mkdtemp(prefix="layeredChannelTest")
    try:
        good = make_run(root, "steady", 1.0)
        slow = make_run(root, "blunted", 0.8)
        rc, out, err = analyse(["--no-plot", root, good, slow])
        assert rc == 0, (rc, out, err)
        table = validate.read_csv(os.path.join(root, "validation.csv"))
        assert [(r["run"], float(r["time"])) for r in table] == [("steady", 0.5), ("steady", 1), ("blunted", 0.5),
                                                                ("blunted", 1)], table
        s, b = table[1], table[3]
        assert abs(float(s["waterFlowRatio"]) - 1) < 1e-9 and abs(float(s["oilFlowRatio"]) - 1) < 1e-9
        assert float(s["profileError"]) < 1e-9 and abs(float(s["peakRatio"]) - 1) < 1e-9
        assert float(s["hByDp"]) == 2 and float(s["pressureLevel"]) == 2000
        assert abs(float(b["oilFlowRatio"]) - 1) < 1e-9 and abs(float(b["wallRowRatio"]) - 1.2) < 1e-9
        assert 0.79 < float(b["waterFlowRatio"]) < 0.82 and float(b["profileError"]) > 0.05
        # the sampled flow rates at t = 0 are logged against the exact ones
        # (here the midpoint sums of the exact profile over the rows)
        spd, H, a, dp, flow = case_flow()
        y = (np.arange(31) + 0.5) * dp
        qW = sum(flow.u(v - 0.5 * H) for v in y if v < a) * dp
        m = re.search(r"steady +sampled at t = 0: water (\d\.\d+), oil (\d\.\d+) of the exact", out)
        assert m and abs(float(m.group(1)) - qW / flow.flow_rates()[0]) < 1e-3, out
        # the bound: the steady run passes, the blunted one fails and is named
        assert analyse(["--no-plot", "--max-flow-error", "0.05", root, good])[0] == 0
        rc, out, err = analyse(["--no-plot", "--max-flow-error", "0.05", root, good, slow])
        assert rc == 1 and "FAILED: blunted: waterFlowRatio" in out and "FAILED: steady" not in out, (rc, out)
        # a run without samples, or without one at t = 0, is an error, not a pass
        empty = runTable.synthetic_run(CASE, root, "empty")
        rc, out, err = analyse(["--no-plot", root, empty])
        assert rc == 1 and "no postProcessing/profile" in err, (rc, err)
        shutil.rmtree(os.path.join(good, "postProcessing", "profile", "0"))
        rc, out, err = analyse(["--no-plot", root, good])
        assert rc == 1 and "no profile sampled at t = 0" in err, (rc, err)
    finally:
        shutil.rmtree(root)


if __name__ == "__main__":
    tests = [v for k, v in sorted(globals().items()) if k.startswith("test_") and callable(v)]
    for test in tests:
        test()
        print("passed %s" % test.__name__)
    print("OK")
