#!/usr/bin/python3
"""Checks interfaceSnapshots.py on a hand-written run: it picks the fluid
particles near y = 0 with their phase and pressure, writes the PNG, and a time
the run lacks is an error naming it (CTest: analysis_test_interfaceSnapshots)."""

import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import interfaceSnapshots  # noqa: E402


def writeAscii(path, cls, values):
    body = "\n".join("(%r %r %r)" % tuple(v) if np.ndim(v) else repr(v) for v in values)
    with open(path, "w") as fh:
        fh.write("FoamFile\n{\n    format ascii;\n    class %s;\n    object %s;\n}\n%d\n(\n%s\n)\n\n"
                 % (cls, os.path.basename(path), len(values), body))


class InterfaceSnapshots(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run = os.path.join(self.tmp.name, "standard")
        d = os.path.join(self.run, "0.01")
        os.makedirs(d)
        # four fluid particles (two within 6 mm of y = 0), one wall particle on the line
        y = [0.001, -0.002, 0.02, -0.03, 0.0]
        writeAscii(os.path.join(d, "position"), "vectorField", [(0.1 * i, yi, 0.0) for i, yi in enumerate(y)])
        writeAscii(os.path.join(d, "kind"), "labelField", [0, 0, 0, 0, 2])
        writeAscii(os.path.join(d, "phase"), "labelField", [0, 1, 0, 1, 1])
        writeAscii(os.path.join(d, "p"), "scalarField", [10.0, -20.0, 30.0, 40.0, 50.0])

    def tearDown(self):
        self.tmp.cleanup()

    def testKeepsFluidNearTheLine(self):
        x, y, phase, p = interfaceSnapshots.nearInterface(self.run, "0.01", 0.006)
        np.testing.assert_allclose(y, [0.001, -0.002])
        self.assertEqual(list(phase), [0, 1])
        np.testing.assert_allclose(p, [10.0, -20.0])

    def testWritesThePicture(self):
        out = os.path.join(self.tmp.name, "snap.png")
        r = subprocess.run([sys.executable, "-B", os.path.join(HERE, "interfaceSnapshots.py"), "--times", "0.01",
                            "--output", out, self.run], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out, "rb") as fh:
            self.assertEqual(fh.read(8), b"\x89PNG\r\n\x1a\n")

    def testMissingTimeIsAnErrorNamingIt(self):
        out = os.path.join(self.tmp.name, "snap.png")
        r = subprocess.run([sys.executable, "-B", os.path.join(HERE, "interfaceSnapshots.py"), "--times", "0.5",
                            "--output", out, self.run], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("0.5", r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
