#!/usr/bin/python3
"""Tests of ../layeredChannel/makeInterFoam.py and layeredChannelTwin.py (plain asserts; no OpenFOAM needed).

    /usr/bin/python3 tutorials/twoPhase/analysis/test_layeredChannelTwin.py

makeInterFoam.py writes a twin whose start is the exact profile for its
force G (the analysis reads it back at t = 0 with all ratios 1 and no
u_y), whose cell noise has the RMS asked for and leaves the row means
within the noise's sampling error, and whose box-long mode leaves the
row means unchanged (sin kx sums to zero over the cells of a row) with
the largest u_y asked for. A later time made by hand from the start with
the water slowed to 0.8 and the first row sped up gives waterFlowRatio
0.8 and a wall row ratio above 1. Bad options fail with a message.
Exits 0 and prints OK when all pass.
"""

import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import layeredChannelTwin as twin   # noqa: E402

CASE = os.path.join(HERE, "..", "layeredChannel")
MAKE = os.path.join(CASE, "makeInterFoam.py")


def make(out, *opts):
    return subprocess.run([sys.executable, "-B", MAKE, *opts, CASE, out], capture_output=True, text=True)


def write_time(src, t, U):
    """A time directory t of the twin src with the velocity U (from 0/U's header and boundary)."""
    d = os.path.join(src, t)
    os.makedirs(d)
    shutil.copy(os.path.join(src, "0", "alpha.water"), d)
    with open(os.path.join(src, "0", "U")) as f:
        text = f.read()
    head, rest = text.split("internalField", 1)
    boundary = rest[rest.index("\n);\n") + 4:]
    with open(os.path.join(d, "U"), "w") as f:
        f.write(head + "internalField nonuniform List<vector> %d\n(\n" % len(U)
                + "\n".join("(%.9g %.9g 0)" % (a, b) for a, b, _ in U) + "\n);\n" + boundary)


def main():
    tmp = tempfile.mkdtemp()
    try:
        exact_dir = os.path.join(tmp, "exact")
        r = make(exact_dir)
        assert r.returncode == 0, r.stderr
        series, (y, ue, um) = twin.measure(CASE, exact_dir)
        s0 = series[0]
        for k in ("waterFlowRatio", "oilFlowRatio", "peakRatio", "wallRowRatio"):
            assert abs(s0[k] - 1) < 1e-7, (k, s0[k])
        assert s0["profileError"] < 1e-7 and s0["vRms"] == 0, s0
        p = twin.twin_parameters(exact_dir)
        assert int(p["nx"]) == 40 and int(p["ny"]) == 62 and int(p["waterCells"]) == 22, p
        assert 0.58 < ue.max() < 0.61, ue.max()   # G = rho_w F: peak 0.595 m/s

        # slowed water, faster first row: a blunting
        U = twin.internal_field(os.path.join(exact_dir, "0", "U")).copy()
        nx, ny, nw = int(p["nx"]), int(p["ny"]), int(p["waterCells"])
        Ur = U.reshape(ny, nx, 3)
        Ur[:nw, :, 0] *= 0.8
        Ur[0, :, 0] *= 2.0
        write_time(exact_dir, "0.5", Ur.reshape(-1, 3))
        series, _ = twin.measure(CASE, exact_dir)
        s = series[-1]
        assert s["time"] == 0.5
        expected = (0.8 * ue[:nw].sum() + 0.8 * ue[0]) / ue[:nw].sum()   # the first row counted twice its 0.8
        assert abs(s["waterFlowRatio"] - expected) < 1e-7, (s["waterFlowRatio"], expected)
        assert abs(s["wallRowRatio"] - 1.6) < 1e-7 and abs(s["oilFlowRatio"] - 1) < 1e-7, s

        noisy = os.path.join(tmp, "noise")
        assert make(noisy, "--noise", "0.05").returncode == 0
        s0 = twin.measure(CASE, noisy)[0][0]
        # RMS of u_y is 5 % of the peak within the sampling error of 2,480 cells
        assert abs(s0["vRms"] / (0.05 * ue.max()) - 1) < 0.05, s0["vRms"]
        assert s0["profileError"] < 0.02, s0

        wave = os.path.join(tmp, "mode")
        assert make(wave, "--mode", "0.15", "--length", "0.08").returncode == 0
        s0 = twin.measure(CASE, wave)[0][0]
        assert abs(s0["peakRatio"] - 1) < 1e-9 and s0["profileError"] < 1e-9, s0
        Uw = twin.internal_field(os.path.join(wave, "0", "U"))
        assert abs(np.abs(Uw[:, 1]).max() / (0.15 * ue.max()) - 1) < 0.01

        bad = make(os.path.join(tmp, "bad"), "--noise", "-1")
        assert bad.returncode == 1 and "must be >= 0" in bad.stderr, bad.stderr
        bad = make(os.path.join(tmp, "bad"), "--speed", "1")
        assert bad.returncode == 1 and "unknown option" in bad.stderr, bad.stderr
        assert not os.path.exists(os.path.join(tmp, "bad"))
    finally:
        shutil.rmtree(tmp)
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
