#!/usr/bin/env python3
"""Tests of makeInterFoam.py: the initial heavy fraction fills half the tank
with the interface where Table 5 puts it, the case has what interFoam
reads, the tips come from a written field, and bad arguments are refused."""
import os
import subprocess
import sys
import tempfile
import unittest

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import makeInterFoam as mif  # noqa: E402


def internalValues(path):
    text = open(path).read()
    body = text[text.index("(", text.index("List<scalar>")) + 1:text.index(")", text.index("List<scalar>"))]
    return [float(v) for v in body.split()]


class MakeInterFoamTest(unittest.TestCase):
    def test_theHeavyFluidFillsHalfTheTankAboveTheSine(self):
        with tempfile.TemporaryDirectory() as d:
            nx, ny = 20, 40
            mif.makeCase(nx, ny, 1e-4, d)
            a = internalValues(os.path.join(d, "0", "alpha.heavy"))
            self.assertEqual(len(a), nx * ny)
            # the sine averages to zero over the width: half of the 2 m^2 is heavy
            self.assertAlmostEqual(sum(a) / len(a), 0.5, delta=1e-3)
            # heavy at the top, light at the bottom, and at x = 0.25 the interface is at 0.85 m
            self.assertEqual(a[(ny - 1) * nx], 1.0)
            self.assertEqual(a[0], 0.0)
            column = [a[j * nx + 5] for j in range(ny)]  # x = 0.275 m: interface at 1 - 0.15 sin(0.55 pi) = 0.852
            crossing = next(j for j, v in enumerate(column) if v > 0.5)
            self.assertAlmostEqual((crossing + 0.5) * 2.0 / ny, 0.875, delta=2.0 / ny)
            for f in ("system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
                      "constant/transportProperties", "constant/g", "0/U", "0/p_rgh"):
                self.assertTrue(os.path.exists(os.path.join(d, f)), f)
            self.assertIn("(20 40 1)", open(os.path.join(d, "system/blockMeshDict")).read())
            self.assertIn("rho 1800", open(os.path.join(d, "constant/transportProperties")).read())

    def test_tipsAreTheExtremeCellsOfEachPhase(self):
        with tempfile.TemporaryDirectory() as d:
            nx, ny = 2, 4
            mif.makeCase(nx, ny, 1e-4, d)
            os.makedirs(os.path.join(d, "1.5"))
            # rows from the bottom: light, heavy spike in column 0, light bubble in column 1, heavy
            values = [0, 0, 1, 0, 1, 0, 1, 1]
            with open(os.path.join(d, "1.5", "alpha.heavy"), "w") as f:
                f.write("internalField nonuniform List<scalar> 8\n(\n%s\n);\n" % "\n".join(str(v) for v in values))
            out = subprocess.run([sys.executable, os.path.join(here, "makeInterFoam.py"), "--tips", d],
                                 capture_output=True, text=True, check=True).stdout.split("\n")
            # t = 0 first: the 0.15 m sine covers under half of a 0.5 m row, so the rows
            # split at y = 1: the lowest heavy row is above the highest light one
            t, spike, bubble = out[1].split()
            self.assertEqual((t, float(spike), float(bubble)), ("0", 1.25, 0.75))
            t, spike, bubble = out[2].split()
            self.assertEqual(t, "1.5")
            self.assertAlmostEqual(float(spike), 0.75)   # row 1 holds the lowest heavy cell
            self.assertAlmostEqual(float(bubble), 1.25)  # row 2 holds the highest light cell
            # a case without a written field, or not a case at all: a message, exit 1
            r = subprocess.run([sys.executable, os.path.join(here, "makeInterFoam.py"), "--tips",
                                os.path.join(d, "none")], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("makeInterFoam.py:", r.stderr)

    def test_badArgumentsAreRefusedWithoutWriting(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "case")
            for args in (["0", "10", "1e-4", out], ["10", "x", "1e-4", out], ["10", "10", "-1", out]):
                r = subprocess.run([sys.executable, os.path.join(here, "makeInterFoam.py")] + args,
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 1, args)
                self.assertIn("must be positive", r.stderr)
                self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
