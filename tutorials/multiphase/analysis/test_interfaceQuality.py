#!/usr/bin/python3
"""Checks the interface-quality numbers and the phase pictures of the
instability analyses on square lattices whose answers are known by counting:
a flat interface, a hole, a particle alone among the other phase, a
periodic box, and the pictures drawn from them (CTest: analysis_test_interfaceQuality)."""

import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import interfaceQuality as iq  # noqa: E402

DP = 2.0 ** -7   # exact in binary: the second row off a flat interface is exactly 2 dp away


def lattice(nx=40, ny=40):
    """Particles at the cell centres of an nx x ny box of cells of side DP,
    phase 1 (heavy) in the upper half."""
    gx, gy = np.meshgrid((np.arange(nx) + 0.5) * DP, (np.arange(ny) + 0.5) * DP)
    x = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    phase = (x[:, 1] > ny * DP / 2).astype(int)
    return x, phase, np.array([0.0, 0.0]), np.array([nx * DP, ny * DP])


class Measures(unittest.TestCase):
    def test_flatInterfaceOfTheLattice(self):
        x, phase, lo, hi = lattice()
        m = iq.measures(x, phase, DP, lo, hi)
        self.assertEqual(m["voids"], 0)
        self.assertEqual(m["isolatedShare"], 0.0)
        # nearest of the other phase and of its own: both one spacing
        self.assertAlmostEqual(m["gapRatio"], 1.0, places=12)
        # 3 unlike pairs within 1.5 dp per particle along the line, less the
        # two missing diagonals at the ends
        self.assertAlmostEqual(m["interfaceLength"], (3 * 40 - 2) * DP / 3, places=12)

    def test_aHoleIsCountedAsVoids(self):
        x, phase, lo, hi = lattice()
        # four particles out: the centre of their 2 x 2 block is 1.58 dp from the rest
        hole = (np.abs(x[:, 0] - 10 * DP) < DP) & (np.abs(x[:, 1] - 10 * DP) < DP)
        self.assertEqual(hole.sum(), 4)
        m = iq.measures(x[~hole], phase[~hole], DP, lo, hi)
        self.assertGreater(m["voids"], 0)
        self.assertAlmostEqual(m["voidArea"], m["voids"] * (DP / 2) ** 2, places=15)
        one = (np.abs(x[:, 0] - 10.5 * DP) < DP / 4) & (np.abs(x[:, 1] - 10.5 * DP) < DP / 4)
        self.assertEqual(iq.measures(x[~one], phase[~one], DP, lo, hi)["voids"], 0,
                         "one missing particle leaves no point farther than dp")

    def test_aParticleAmongTheOtherPhaseIsIsolated(self):
        x, phase, lo, hi = lattice()
        lone = np.argmin(np.hypot(x[:, 0] - 10.5 * DP, x[:, 1] - 30.5 * DP))
        phase[lone] = 0
        m = iq.measures(x, phase, DP, lo, hi)
        self.assertAlmostEqual(m["isolatedShare"], 1 / len(x), places=15)
        self.assertFalse(m["keep"][lone])
        self.assertEqual(m["keep"].sum(), len(x) - 1)

    def test_periodicBoxJoinsTheEnds(self):
        x, phase, lo, hi = lattice()
        # across the period the end columns are one spacing apart: no voids,
        # and the interface gains the pairs across the seam
        m = iq.measures(x, phase, DP, lo, hi, periodicX=hi[0])
        self.assertEqual(m["voids"], 0)
        self.assertAlmostEqual(m["interfaceLength"], 40 * DP, places=12)


class Pictures(unittest.TestCase):
    def image(self, x, heavy, lo, hi):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(2, 2))
        ax.set_aspect("equal")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        iq.drawParticles(fig, ax, x, heavy, DP)
        rgb = ax.get_images()[0].get_array()
        plt.close(fig)
        return np.asarray(rgb)

    def test_phasesFillTheirHalvesWithoutHairlines(self):
        x, phase, lo, hi = lattice()
        rgb = self.image(x, phase == 1, lo, hi)
        ny = rgb.shape[0]
        white = np.all(rgb == 1.0, axis=2)
        self.assertFalse(white.any(), "no white between the particles of a lattice")
        red = rgb[..., 0] > 0.5
        self.assertTrue(red[ny // 2 + 2:].all() and not red[:ny // 2 - 2].any())

    def test_aHoleIsWhite(self):
        x, phase, lo, hi = lattice()
        hole = np.hypot(x[:, 0] - 20 * DP, x[:, 1] - 10 * DP) < 3 * DP
        rgb = self.image(x[~hole], phase[~hole] == 1, lo, hi)
        ny, nx = rgb.shape[:2]
        white = np.all(rgb == 1.0, axis=2)
        self.assertTrue(white[ny // 4, nx // 2], "the hole's centre is white")
        self.assertFalse(white[:, : nx // 4].any(), "nothing white away from the hole")

    def test_givenColoursAndNoReachFillEveryPixel(self):
        # the pipe's interFoam cells: colours of their own, no voids in a mesh
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        x, phase, lo, hi = lattice()
        keep = np.hypot(x[:, 0] - 20 * DP, x[:, 1] - 10 * DP) >= 3 * DP
        green = np.tile([0.0, 1.0, 0.0], (keep.sum(), 1))
        fig, ax = plt.subplots(figsize=(4, 1))
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        iq.nearestImage(fig, ax, x[keep], green, np.inf)
        rgb = np.asarray(ax.get_images()[0].get_array())
        plt.close(fig)
        self.assertTrue(np.all(rgb == [0.0, 1.0, 0.0]))


if __name__ == "__main__":
    unittest.main()
