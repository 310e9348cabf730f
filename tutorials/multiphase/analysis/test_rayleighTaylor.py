#!/usr/bin/python3
"""Checks the Rayleigh-Taylor analysis's linear-growth parts on synthetic
data: the tank's linear theory for a cos and a sin start, the projection of
v_y on the run's mode, the sinh fit, and the run's parameters as read from
its dictionaries, the pictures made from particles brought back from
another host, and the tips of an interFoam twin beside a run's
(CTest: analysis_test_rayleighTaylor)."""

import math
import subprocess
import os
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import rayleighTaylor as rt  # noqa: E402
import sphFields  # noqa: E402

AT = 800.0 / 2800.0


def writeRun(root, mode=None, hByDp=None):
    """A run directory with the dictionaries runInfo reads."""
    os.makedirs(os.path.join(root, "system"))
    with open(os.path.join(root, "system", "runParameters"), "w") as fh:
        fh.write("dp          0.005;\nA           0.01;\n")
        if mode:
            fh.write("mode        %s;        // sin or cos\n" % mode)
    with open(os.path.join(root, "system", "sphParticlesDict"), "w") as fh:
        fh.write("dimensions  2;\n")
        if hByDp:
            fh.write("hByDp       %s;\n" % hByDp)


class TankTheory(unittest.TestCase):
    def test_cosStartIsOneSinh(self):
        t = np.linspace(0, 2, 21)
        nu = 1.25e-3
        n = rt.viscousRate(AT, rt.K, nu)
        np.testing.assert_allclose(rt.tankTheory(t, 0.01, AT, nu, "cos"), 0.01 * n * np.sinh(n * t), rtol=1e-12)
        self.assertAlmostEqual(rt.viscousRate(AT, rt.K, 0.0), math.sqrt(AT * rt.K), places=12)
        self.assertLess(n, math.sqrt(AT * rt.K))

    def test_periodicTankMakesSinAModeToo(self):
        t = np.linspace(0, 2, 21)
        np.testing.assert_allclose(rt.tankTheory(t, 0.01, AT, 1e-3, "sin", sideWalls=False),
                                   rt.tankTheory(t, 0.01, AT, 1e-3, "cos"), rtol=1e-12)

    def test_sinCoefficientsAreTheProjectionOnTheWallModes(self):
        x = np.linspace(0, 1, 200001)
        for m in (1, 3, 5, 7):
            P = 2.0 / math.pi * (1.0 / (m + 2) - 1.0 / (m - 2))
            self.assertAlmostEqual(P, 2 * np.trapz(np.sin(2 * np.pi * x) * np.cos(m * np.pi * x), x), places=8)

    def test_sinStartStartsSlowerAndEndsFaster(self):
        # at rest the sin shape's parts are mostly cos(pi x), k = pi: a slower
        # start than the cos(2 pi x) mode; later cos(3 pi x) and above outgrow it
        nu = 1.25e-3
        t0, t1 = np.array([1e-3]), np.array([4.0])
        sinStart, cosStart = rt.tankTheory(t0, 0.01, AT, nu, "sin"), rt.tankTheory(t0, 0.01, AT, nu, "cos")
        self.assertTrue(0.7 < sinStart[0] / cosStart[0] < 0.9)
        self.assertGreater(rt.tankTheory(t1, 0.01, AT, nu, "sin")[0], rt.tankTheory(t1, 0.01, AT, nu, "cos")[0])

    def test_sinStartSumsToTheWholeShape(self):
        # inviscid and at t -> 0, v_y = A n^2 t per part: the sum of P_m^2 = 1
        # weighs A k_m g At; with every k_m = 2 pi it would be the cos start
        total = sum((2.0 / math.pi * (1.0 / (m + 2) - 1.0 / (m - 2))) ** 2 for m in range(1, 20001, 2))
        self.assertAlmostEqual(total, 1.0, places=6)


class ModeAndFit(unittest.TestCase):
    def test_projectionPicksTheRunsMode(self):
        with tempfile.TemporaryDirectory() as root:
            for t in (0.0, 0.5):
                d = os.path.join(root, "postProcessing", "interface", "%g" % t)
                os.makedirs(d)
                x = (np.arange(400) + 0.5) / 400
                vy = (0.003 * np.cos(2 * np.pi * x) + 0.001 * np.sin(2 * np.pi * x)) * (t + 1)
                np.savetxt(os.path.join(d, "y1_U.xy"), np.column_stack([x, 0 * x, vy, 0 * x]))
            tc, bc = rt.vyModeSeries(root, "cos")
            ts, bs = rt.vyModeSeries(root, "sin")
            np.testing.assert_allclose(tc, [0.0, 0.5])
            np.testing.assert_allclose(bc, [0.003, 0.0045], atol=1e-12)
            np.testing.assert_allclose(bs, [0.001, 0.0015], atol=1e-12)

    def test_fitRecoversTheRateOfASinh(self):
        rng = np.random.default_rng(1)
        tv = np.arange(1, 301) * 0.005
        bv = 0.01 * 1.2 * np.sinh(1.2 * tv) * (1 + 0.01 * rng.standard_normal(tv.size))
        ta = np.arange(0, 31) * 0.05
        n, tEnd = rt.fitGrowth(tv, bv, ta, 0.01 * np.cosh(1.2 * ta))
        self.assertAlmostEqual(n, 1.2, delta=0.01)
        self.assertAlmostEqual(tEnd, 1.5)

    def test_fitRefusesAStall(self):
        tv = np.arange(1, 301) * 0.005
        bv = 0.01 * np.tanh(5 * tv)
        n, _ = rt.fitGrowth(tv, bv, np.arange(0, 31) * 0.05, np.full(31, 0.01))
        self.assertTrue(math.isnan(n))


class InterFoamTwin(unittest.TestCase):
    def test_speedsAreTheSlopesOverTheNonlinearStage(self):
        t = np.arange(0, 5.01, 0.25)
        bubble, spike = 1.0 + 0.16 * t + 0.3 * (t > 3) * (t - 3) ** 2, 1.0 - 0.2 * t
        b, s = rt.tipSpeeds(t, bubble, spike)   # 1.5-3 s only: the curve after 3 s is left out
        self.assertAlmostEqual(b, 0.16)
        self.assertAlmostEqual(s, 0.2)
        self.assertIsNone(rt.tipSpeeds([0, 1, 2], [1, 1, 1], [1, 1, 1]))

    def test_aRunIsComparedWithTheTwinOfItsResolution(self):
        t = np.arange(0, 5.01, 0.25)
        refs = {"interFoam_dp10mm": ("interFoam 200 x 400, nu 0.0016", t, 0.85 - 0.15 * t, 1.15 + 0.125 * t,
                                     (0.125, 0.15))}
        cols = rt.referenceColumns("runs/standard_dp10mm/", 5.0, (0.1375, 0.12), refs)
        self.assertEqual(cols["interFoam"], "interFoam_dp10mm")
        self.assertEqual(cols["bubbleSpeedVsInterFoam"], "+10.0%")
        self.assertEqual(cols["spikeSpeedVsInterFoam"], "-20.0%")
        self.assertEqual(float(cols["ySpikeInterFoam"]), 0.1)
        self.assertEqual(float(cols["yBubbleInterFoam"]), 1.775)
        # the twin's tips at the run's end time, between its written times
        self.assertAlmostEqual(float(rt.referenceColumns("runs/multiphase_dp10mm", 2.1, None, refs)["ySpikeInterFoam"]),
                               0.535)
        self.assertNotIn("bubbleSpeedVsInterFoam", rt.referenceColumns("runs/multiphase_dp10mm", 5.0, None, refs))
        # no twin of that resolution: no columns
        self.assertEqual(rt.referenceColumns("runs/standard_dp5mm", 5.0, (0.1, 0.1), refs), {})

    def test_aMissingTwinIsAMessageNotATraceback(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([sys.executable, "-B", os.path.join(HERE, "rayleighTaylor.py"), "--no-plot",
                                "--reference", os.path.join(d, "interFoam_dp10mm"), d, os.path.join(d, "run")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("rayleighTaylor.py: reference:", r.stderr)
            self.assertNotIn("Traceback", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "validation.csv")))


class RunParameters(unittest.TestCase):
    def test_sideWallsComeFromTheDomain(self):
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "constant"))
            path = os.path.join(root, "constant", "domain")
            for text, walls in (("periodic   (x);\n", False), ("periodic   ();\n", True),
                                ("periodic   (y);\n", True), ("dp 0.01;\n", True)):
                with open(path, "w") as fh:
                    fh.write("dimensions 2;\n" + text)
                self.assertEqual(rt.hasSideWalls(root), walls, text)

    def test_modeAndKernelWidthAreRead(self):
        with tempfile.TemporaryDirectory() as root:
            run = os.path.join(root, "standard_dp5mm_linear")
            writeRun(run, "cos", "2.0")
            self.assertEqual(rt.runInfo(run), (0.005, 0.01, "standard", "cos", 2.0))

    def test_kernelWidthOfRunParametersComesFirst(self):
        with tempfile.TemporaryDirectory() as root:
            run = os.path.join(root, "standard_dp5mm_linear")
            writeRun(run, "cos", "1.3")
            with open(os.path.join(run, "system", "runParameters"), "a") as fh:
                fh.write("hByDp       2.0;        // h/dp\n")
            self.assertEqual(rt.runInfo(run)[4], 2.0)

    def test_olderRunsAreSinWithTheTutorialsKernel(self):
        with tempfile.TemporaryDirectory() as root:
            run = os.path.join(root, "multiphase_dp5mm")
            writeRun(run)
            self.assertEqual(rt.runInfo(run), (0.005, 0.01, "multiphase", "sin", 1.3))

    def test_unknownModeIsRefused(self):
        with tempfile.TemporaryDirectory() as root:
            run = os.path.join(root, "standard_dp5mm")
            writeRun(run, "tan")
            with self.assertRaises(ValueError):
                rt.runInfo(run)

    def test_wordWithoutDefaultIsAKeyError(self):
        with tempfile.TemporaryDirectory() as root:
            writeRun(os.path.join(root, "r"))
            with self.assertRaises(KeyError):
                sphFields.word(os.path.join(root, "r", "system", "runParameters"), "mode")


class PicturesOnly(unittest.TestCase):
    def test_picturesFromPackedParticles(self):
        """--pictures-only: one PNG per instant, standard beside multiphase,
        from packParticles.py's fluid.npz (no fields, no logs)."""
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("no matplotlib")
        with tempfile.TemporaryDirectory() as root:
            runs = []
            for model in ("standard", "multiphase"):
                run = os.path.join(root, "runs", "%s_dp5mm" % model)
                writeRun(run)
                with open(os.path.join(run, "system", "runParameters"), "w") as fh:
                    fh.write("dp          0.005;\nA           0.15;\n")
                for t in ("2.5", "5"):
                    os.makedirs(os.path.join(run, t))
                    g = np.mgrid[0.0025:1:0.05, 0.0025:2:0.05].reshape(2, -1).T
                    np.savez(os.path.join(run, t, "fluid.npz"), xy=g, phase=(g[:, 1] > 1).astype(np.int8),
                             vol=np.full(len(g), 0.0025))
                runs.append(run)
            r = subprocess.run([sys.executable, "-B", os.path.join(HERE, "rayleighTaylor.py"), "--pictures-only",
                                root] + runs, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            made = sorted(f for f in os.listdir(root) if f.endswith(".png"))
            self.assertEqual(made, ["particles_dp5mm_t2.5.png", "particles_dp5mm_t5.png"])
            self.assertFalse(os.path.exists(os.path.join(root, "validation.csv")))


if __name__ == "__main__":
    unittest.main()
