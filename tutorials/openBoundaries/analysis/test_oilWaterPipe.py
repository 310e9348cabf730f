#!/usr/bin/python3
"""Checks the oil-water pipe analysis's drop count (oilWaterPipe.drops) on
lattices whose drops are known by construction: a layered pipe without
drops, drops of known sizes in each phase, a drop at the half's upstream
edge, and the same flow as cells of another spacing
(CTest: analysis_test_oilWaterPipe)."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oilWaterPipe as owp  # noqa: E402

D, L = 0.02, 0.4


def lattice(spacing):
    """Points at the centres of square cells of the pipe, water below D/2."""
    gx, gy = np.meshgrid((np.arange(int(round(L / spacing))) + 0.5) * spacing,
                         (np.arange(int(round(D / spacing))) + 0.5) * spacing)
    x = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    return x, x[:, 1] < 0.5 * D


def paint(x, water, centre, radius, toWater):
    """A round drop of the other phase."""
    inside = np.hypot(x[:, 0] - centre[0], x[:, 1] - centre[1]) < radius
    water = water.copy()
    water[inside] = toWater
    return water, int(inside.sum())


class Drops(unittest.TestCase):
    def test_layersHaveNoDrops(self):
        x, water = lattice(D / 20)
        m = owp.drops(x, water, D / 20, D, L)
        self.assertEqual((m["dropsWater"], m["dropsOil"]), (0, 0))
        self.assertEqual(m["dropDiameterMax_mm"], 0.0)

    def test_dropsOfEachPhaseAreCountedWithTheirSize(self):
        s = D / 20
        x, water = lattice(s)
        water, nOilDrop = paint(x, water, (0.25, 0.004), 0.002, False)    # oil in the water layer
        water, nWater1 = paint(x, water, (0.30, 0.016), 0.0015, True)     # water in the oil
        water, nWater2 = paint(x, water, (0.35, 0.015), 0.0025, True)
        upstream, _ = paint(x, water, (0.10, 0.004), 0.002, False)       # outside the downstream half
        m = owp.drops(x, upstream, s, D, L)
        self.assertEqual((m["dropsWater"], m["dropsOil"]), (2, 1))
        diameters = [math.sqrt(4 * n * s * s / math.pi) for n in (nOilDrop, nWater1, nWater2)]
        self.assertAlmostEqual(m["dropDiameterMax_mm"], round(1e3 * max(diameters), 3), places=9)
        self.assertAlmostEqual(m["dropDiameterMean_mm"], round(1e3 * np.mean(diameters), 3), places=9)

    def test_strayPointsAreNotDrops(self):
        s = D / 20
        x, water = lattice(s)
        one = np.argmin(np.hypot(x[:, 0] - 0.3025, x[:, 1] - 0.0175))
        two = np.argsort(np.hypot(x[:, 0] - 0.35, x[:, 1] - 0.003))[:2]
        water[one] = True
        water[two] = False
        m = owp.drops(x, water, s, D, L)
        self.assertEqual((m["dropsWater"], m["dropsOil"]), (0, 0))
        three = np.argsort(np.hypot(x[:, 0] - 0.25, x[:, 1] - 0.003))[:3]
        water[three] = False
        self.assertEqual(owp.drops(x, water, s, D, L)["dropsOil"], 1)

    def test_aDropTouchingTheHalfsEdgeIsStillADrop(self):
        s = D / 20
        x, water = lattice(s)
        water, _ = paint(x, water, (0.5 * L, 0.004), 0.002, False)
        self.assertEqual(owp.drops(x, water, s, D, L)["dropsOil"], 1)

    def test_aBrokenLayerIsDrops(self):
        # the oil layer cut into four patches: no oil spans the half
        s = D / 20
        x, water = lattice(s)
        for k in range(4):
            cut = (np.abs(x[:, 0] - (0.2 + 0.05 * (k + 1) - 0.5 * s)) < s) & ~water
            water[cut] = True
        m = owp.drops(x, water, s, D, L)
        self.assertEqual(m["dropsOil"], 4)
        self.assertEqual(m["dropsWater"], 0)

    def test_cellsOfAnotherSpacingGiveTheSameDrops(self):
        for s in (D / 16, D / 32):
            x, water = lattice(s)
            water, _ = paint(x, water, (0.3, 0.005), 0.003, False)
            m = owp.drops(x, water, s, D, L)
            self.assertEqual((m["dropsWater"], m["dropsOil"]), (0, 1), s)
            self.assertLess(abs(m["dropDiameterMax_mm"] - 6.0), 1.5, s)


if __name__ == "__main__":
    unittest.main()
