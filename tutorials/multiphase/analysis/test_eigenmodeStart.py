#!/usr/bin/python3
"""Checks eigenmodeStart.py, the Kelvin-Helmholtz tutorial's start from the
smooth layer's own mode (Allrun -layer-thickness D -eigenmode-start): the
mode's v_y on y = 0 is the paper's perturbation in amplitude and phase, the
perturbation is divergence-free, its growth rate is the one the analysis
compares with, and the field files it rewrites keep their format and
content elsewhere (CTest: analysis_test_eigenmodeStart)."""

import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import eigenmodeStart as es  # noqa: E402
import shearLayerTheory as slt  # noqa: E402
import sphFields  # noqa: E402

LAM = 1 / 6
K = 2 * math.pi / LAM
D = 0.02


def readBytes(path):
    with open(path, "rb") as fh:
        return fh.read()


def fieldFile(path, cls, fmt, values):
    """A field file as sphFoam writes it (doc/fieldFiles.md), for the tests."""
    n = len(values)
    head = ("FoamFile\n{\n    version     2.0;\n    format      %s;\n    class       %s;\n    object      %s;\n}\n"
            "// * * //\n\n%d\n(" % (fmt, cls, os.path.basename(path), n)).encode("ascii")
    if fmt == "binary":
        dtype = np.int32 if cls == "labelField" else np.float64
        body = np.asarray(values, dtype=dtype).tobytes() + b")\n\n// end\n"
    elif cls == "vectorField":
        body = ("\n" + "".join("(%.17g %.17g %.17g)\n" % tuple(v) for v in values) + ")\n\n// end\n").encode("ascii")
    else:
        body = ("\n" + "".join("%s\n" % v for v in values) + ")\n\n// end\n").encode("ascii")
    with open(path, "wb") as fh:
        fh.write(head + body)


class EigenmodeVelocity(unittest.TestCase):
    def testInterfaceVelocityIsThePapersPerturbation(self):
        x = np.linspace(-0.5, 0.5, 97)
        uv, _ = es.eigenmodeVelocity(x, np.zeros_like(x), D, LAM, 1000, 2000)
        expected = 0.025 * np.sin(-K * (x + 0.5))
        self.assertLess(np.abs(uv[:, 1] - expected).max(), 1e-9)
        self.assertLess(np.abs(uv[:, 0]).max(), 0.2)  # tanh(0) = 0 plus the mode's u

    def testPerturbationIsDivergenceFree(self):
        xs = np.linspace(-0.5, 0.5, 401)
        ys = np.linspace(-0.2, 0.2, 801)
        X, Y = np.meshgrid(xs, ys)
        uv, _ = es.eigenmodeVelocity(X.ravel(), Y.ravel(), D, LAM, 1000, 2000)
        base = 0.5 * np.tanh(2 * Y / D)
        u = uv[:, 0].reshape(X.shape) - base
        v = uv[:, 1].reshape(X.shape)
        dvdy = np.gradient(v, ys, axis=0)
        div = np.gradient(u, xs, axis=1) + dvdy
        # to the differencing of the mode's steep part (its critical layer
        # near y = -3 mm, the kink of u at the density jump): 4 % of the
        # terms there (the paper's v_y alone: all of its dv/dy)
        self.assertLess(np.abs(div).max(), 0.05 * np.abs(dvdy).max())

    def testGrowthRateIsTheLayersFastest(self):
        grid = np.linspace(-0.25, 0.25, 1001)
        rho = np.where(grid > 0, 1000.0, 2000.0)
        expected = slt.profileGrowthRate(grid, 0.5 * np.tanh(2 * grid / D), rho, K)
        _, rate = es.eigenmodeVelocity(np.zeros(1), np.zeros(1), D, LAM, 1000, 2000)
        self.assertAlmostEqual(rate, expected, places=9)
        self.assertTrue(8 < rate < 11, rate)  # 9.4 1/s: below the vortex sheet's 17.8


class Script(unittest.TestCase):
    def makeRun(self, root, fmt):
        for d in ("0", "system", "constant"):
            os.makedirs(os.path.join(root, d))
        with open(os.path.join(root, "system", "runParameters"), "w") as fh:
            fh.write("dp 0.01;\ndivergenceFree 0;\nlayerThickness %g;\neigenmodeStart 1;\n" % D)
        with open(os.path.join(root, "system", "sphParticlesDict"), "w") as fh:
            fh.write("lambda      %.16g;\n\ndomain\n{\n    min         (-0.5 -0.25 0);\n"
                     "    max         (0.5 0.25 0);\n    periodic    (x);\n}\n" % LAM)
        with open(os.path.join(root, "constant", "phaseProperties"), "w") as fh:
            fh.write("light\n{\n    rho0        [kg/m^3] 1000;\n}\n\nheavy\n{\n    rho0        [kg/m^3] 2000;\n}\n")
        rng = np.random.default_rng(1)
        n = 60
        x = np.column_stack((rng.uniform(-0.5, 0.5, n), rng.uniform(-0.25, 0.25, n), np.zeros(n)))
        kind = np.where(np.arange(n) < 50, 0, 2)
        U = np.column_stack((0.5 * np.tanh(2 * x[:, 1] / D), 0.01 * np.ones(n), np.zeros(n)))
        U[kind == 2, 0] = 0.5
        fieldFile(os.path.join(root, "0", "position"), "vectorField", fmt, x)
        fieldFile(os.path.join(root, "0", "U"), "vectorField", fmt, U)
        fieldFile(os.path.join(root, "0", "kind"), "labelField", fmt, kind)
        return x, U, kind

    def run_script(self, root):
        return subprocess.run([sys.executable, "-B", os.path.join(here, "eigenmodeStart.py"), root],
                              capture_output=True, text=True)

    def testRewritesFluidVelocitiesOnlyKeepingFormat(self):
        # each script call solves the 999-point eigenproblem (some seconds):
        # the ascii file once, the binary one twice (idempotence)
        for fmt in ("ascii", "binary"):
            with tempfile.TemporaryDirectory() as root:
                x, U, kind = self.makeRun(root, fmt)
                r = self.run_script(root)
                self.assertEqual(r.returncode, 0, r.stderr)
                path = os.path.join(root, "0", "U")
                self.assertIn(b"format      %s;" % fmt.encode(), readBytes(path)[:200])
                got = sphFields.readField(path)
                fluid = kind == 0
                uv, _ = es.eigenmodeVelocity(x[fluid, 0], x[fluid, 1], D, LAM, 1000, 2000)
                self.assertLess(np.abs(got[fluid, :2] - uv).max(), 1e-12, fmt)
                self.assertTrue(np.array_equal(got[~fluid], U[~fluid]), fmt)   # walls untouched
                self.assertTrue(np.array_equal(got[:, 2], U[:, 2]), fmt)
                self.assertFalse(os.path.exists(path + ".tmp"))
                if fmt == "binary":
                    once = readBytes(path)
                    self.assertEqual(self.run_script(root).returncode, 0)
                    self.assertEqual(readBytes(path), once)          # idempotent

    def testAmplitudeAndWallsComeFromTheRun(self):
        # Allrun -amplitude A -half-height H: runParameters' amplitude and
        # the domain's y range are the script's, not Table 6's defaults
        with tempfile.TemporaryDirectory() as root:
            x, U, kind = self.makeRun(root, "binary")
            with open(os.path.join(root, "system", "runParameters"), "a") as fh:
                fh.write("amplitude 0.005;\n")
            path = os.path.join(root, "system", "sphParticlesDict")
            with open(path) as fh:
                text = fh.read().replace("-0.25 0)", "-0.125 0)").replace("0.5 0.25 0)", "0.5 0.125 0)")
            with open(path, "w") as fh:
                fh.write(text)
            fluid = (kind == 0) & (np.abs(x[:, 1]) < 0.125)
            r = self.run_script(root)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("amplitude 0.005 m/s", r.stdout)
            got = sphFields.readField(os.path.join(root, "0", "U"))
            uv, _ = es.eigenmodeVelocity(x[fluid, 0], x[fluid, 1], D, LAM, 1000, 2000, 0.005, walls=(-0.125, 0.125))
            self.assertLess(np.abs(got[fluid, :2] - uv).max(), 1e-12)
            on = es.eigenmodeVelocity(np.array([-0.5 + LAM / 4]), np.zeros(1), D, LAM, 1000, 2000, 0.005,
                                      walls=(-0.125, 0.125))[0]
            self.assertAlmostEqual(on[0, 1], 0.005 * math.sin(-K * LAM / 4), places=9)

    def testSheetIsRefused(self):
        with tempfile.TemporaryDirectory() as root:
            self.makeRun(root, "binary")
            with open(os.path.join(root, "system", "runParameters"), "w") as fh:
                fh.write("layerThickness 0;\n")
            before = readBytes(os.path.join(root, "0", "U"))
            r = self.run_script(root)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no smooth layer", r.stderr)
            self.assertEqual(readBytes(os.path.join(root, "0", "U")), before)


if __name__ == "__main__":
    unittest.main()
