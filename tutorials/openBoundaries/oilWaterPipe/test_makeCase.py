#!/usr/bin/python3
"""Checks the start that makeCase.py writes (--start rest|layered): where
the water ends, that the hydrostatic pressure is continuous there and holds
the level at the pipe's centre, that the interFoam twin gets the same
interface, that an unknown start is refused, and that the equilibrium
monitor waits one flow-through time after the ramp. Runs without the solver
(CTest: analysis_test_makeCase)."""

import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "twoPhase", "analysis"))
import exact  # noqa: E402

D, ROWS, LEVEL = 0.02, 31, 2000.0
CASES = {"case1": (0.085, 0.16), "case2": (0.25, 0.20), "case3": (0.085, 1.0), "case4": (0.65, 0.16)}
C0 = {"case1": 10.0, "case2": 20.0, "case3": 20.0, "case4": 20.0}     # caseParameters: case1's own c0


def makeCase(out, *args):
    return subprocess.run([sys.executable, "-B", os.path.join(HERE, "makeCase.py")] + list(args) + [out],
                          capture_output=True, text=True)


def fluidEntries(out):
    """The water's top (from the phase expression) and p(y) of the fluid block."""
    with open(os.path.join(out, "system", "sphParticlesDict")) as f:
        text = f.read()
    top = float(re.search(r'phase\s*\{\s*oil "y > ([0-9.eE+-]+)"; water "1"; \}', text).group(1))
    cond, above, below = re.search(r'p\s+"y > ([0-9.eE+-]+) \? ([^:]+) : ([^"]+)";', text).groups()
    assert float(cond) == top, (cond, top)

    def p(y):
        return eval((above if y > top else below).replace("^", "**"), {"y": y})
    return top, p


class StartTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def check(self, top, p):
        eps = 1e-9
        self.assertAlmostEqual(p(top - eps), p(top + eps), delta=1e-3)   # continuous at the water's top
        self.assertAlmostEqual(p(D / 2), LEVEL, delta=1e-3)                # the outlet's level at the centre
        self.assertGreater(p(0.0), p(D))                                   # hydrostatic: falls upwards

    def test_restFillsThePipeWithWater(self):
        out = os.path.join(self.tmp.name, "rest")
        r = makeCase(out, "--case", "case2")
        self.assertEqual(r.returncode, 0, r.stderr)
        top, p = fluidEntries(out)
        self.assertEqual(top, D)
        self.check(top, p)

    def test_layeredPutsTheWaterAtTheDevelopedHeight(self):
        dp = D / ROWS
        for case, (vOil, vWater) in CASES.items():
            out = os.path.join(self.tmp.name, case)
            r = makeCase(out, "--case", case, "--start", "layered")
            self.assertEqual(r.returncode, 0, r.stderr)
            top, p = fluidEntries(out)
            dev = exact.stratified(998, 1e-6, 840, 1.19e-5, 0.8 * vWater * D, 0.8 * vOil * D, D)
            self.assertLessEqual(abs(top - (dev.yi + D / 2)), 0.5 * dp + 1e-12, case)   # snapped to a row
            self.assertAlmostEqual(top / dp, round(top / dp), places=6)
            self.assertLess(top, D)
            self.check(top, p)
            # the twin's oil starts at the same height
            twin = os.path.join(self.tmp.name, case + "_twin")
            r = makeCase(twin, "--case", case, "--start", "layered", "--solver", "interFoam")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(twin, "system", "setFieldsDict")) as f:
                box = re.search(r"boxToCell \{ box \(-1 ([0-9.eE+-]+) -1\)", f.read()).group(1)
            self.assertAlmostEqual(float(box), top, places=9)

    def test_noStopBeforeOneFlowThroughAfterTheRamp(self):
        # the steadyState monitor's minTime: ramp (rampFactor L/c0) + max(1 s, L/Ubar)
        for case, (vOil, vWater) in CASES.items():
            out = os.path.join(self.tmp.name, case)
            r = makeCase(out, "--case", case, "--start", "layered", "--ramp-factor", "10")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "system", "controlDict")) as f:
                minTime = float(re.search(r"minTime\s+([0-9.eE+-]+);", f.read()).group(1))
            ramp = 10 * 2.0 / C0[case]
            self.assertAlmostEqual(minTime, ramp + max(1.0, 2.0 / (0.8 * (vOil + vWater))), places=6, msg=case)

    def test_anEndBeforeTheMonitorCanStopIsWarnedOf(self):
        # the earliest stops at rampFactor 20: case 1 4 + 10.2 s (c0 10), case 2 2 + 5.6 s
        for case, end, warned in (("case1", "10", True), ("case1", "20", False), ("case2", "10", False)):
            out = os.path.join(self.tmp.name, case + end)
            r = makeCase(out, "--case", case, "--end-time", end)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual("leaves the equilibrium monitor no time" in r.stderr, warned, (case, end, r.stderr))

    def test_aCaseMayHaveItsOwnSoundSpeed(self):
        # a copy of the tutorial's script and parameters, case1 with c0 12
        here = os.path.join(self.tmp.name, "tutorial")
        os.makedirs(here)
        with open(os.path.join(HERE, "caseParameters")) as f:
            text = f.read()
        text, n = re.subn(r"(case1\s*\{[^}]*?)\s*(c0\s+[^;]+;\s*)?\}", r"\1 c0 12; }", text, count=1)
        self.assertEqual(n, 1)
        for name, body in (("caseParameters", text), ("makeCase.py", open(os.path.join(HERE, "makeCase.py")).read())):
            with open(os.path.join(here, name), "w") as f:
                f.write(body)
        env = dict(os.environ, SPH_PROJECT_DIR=os.path.join(HERE, "..", "..", ".."))
        for case, c0 in (("case1", 12.0), ("case2", 20.0)):
            out = os.path.join(self.tmp.name, case)
            r = subprocess.run([sys.executable, "-B", os.path.join(here, "makeCase.py"), "--case", case,
                                "--ramp-factor", "10", out], capture_output=True, text=True, env=env)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "constant", "phaseProperties")) as f:
                self.assertEqual([float(v) for v in re.findall(r"c0\s+\[[^]]*\]\s+([0-9.eE+-]+);", f.read())],
                                 [c0, c0], case)
            with open(os.path.join(out, "constant", "openBoundaries")) as f:
                ramps = {float(v) for v in re.findall(r"rampTime\s+([0-9.eE+-]+);", f.read())}
            self.assertEqual(len(ramps), 1, case)
            self.assertAlmostEqual(ramps.pop(), 10 * 2.0 / c0, places=8, msg=case)   # rampFactor L/c0, the case's c0
        bad = text.replace("c0 12;", "c0 fast;")
        with open(os.path.join(here, "caseParameters"), "w") as f:
            f.write(bad)
        r = subprocess.run([sys.executable, "-B", os.path.join(here, "makeCase.py"), "--case", "case1",
                            os.path.join(self.tmp.name, "bad")], capture_output=True, text=True, env=env)
        self.assertEqual(r.returncode, 1)
        self.assertIn("c0 must be a positive number", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "bad")))

    def test_unknownStartIsRefused(self):
        out = os.path.join(self.tmp.name, "bad")
        r = makeCase(out, "--case", "case1", "--start", "stratified")
        self.assertEqual(r.returncode, 1)
        self.assertIn("valid: rest layered", r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
