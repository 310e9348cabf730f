#!/usr/bin/python3
"""Checks the Rayleigh-Taylor analysis's linear-growth parts on synthetic
data: the tank's linear theory for a cos and a sin start, the projection of
v_y on the run's mode, the sinh fit, and the run's parameters as read from
its dictionaries, and the pictures made from particles brought back from
another host (CTest: analysis_test_rayleighTaylor)."""

import math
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
        import subprocess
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
