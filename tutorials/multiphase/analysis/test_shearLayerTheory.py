#!/usr/bin/python3
"""Checks shearLayerTheory's Rayleigh-equation solver for a sampled profile
(profileGrowthRate, which the Kelvin-Helmholtz analysis applies to each
run's measured x-averaged profile) against what is known in closed form or
tabulated: Rayleigh's broken line, the broken line with a density jump (the
module's own 6 x 6 matching solution), Michalke's (1964) tanh layer, the
vortex sheet as the layer thins, and a profile without shear (CTest:
analysis_test_shearLayerTheory)."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shearLayerTheory as slt  # noqa: E402

K = 2 * math.pi * 6      # the Kelvin-Helmholtz tutorial's lambda = 1/6 m


def grid(n=401, half=0.15):
    return np.linspace(-half, half, n)


def densityJump(y, rhoBelow, rhoAbove):
    rho = np.where(y < 0, rhoBelow, rhoAbove).astype(float)
    rho[np.abs(y) < 1e-12] = 0.5 * (rhoBelow + rhoAbove)
    return rho


class ProfileGrowthRate(unittest.TestCase):
    def testBrokenLineOneDensity(self):
        for d in (0.01, 0.02):
            y = grid()
            rate = slt.profileGrowthRate(y, np.clip(y / d, -0.5, 0.5), np.full(len(y), 1000.0), K)
            kd = K * d
            rayleigh = math.sqrt(math.exp(-2 * kd) - (1 - kd) ** 2) / (2 * d)
            self.assertAlmostEqual(rate / rayleigh, 1.0, delta=2e-3, msg="d = %g" % d)

    def testBrokenLineDensityJump(self):
        # the jump sits on a grid point: first order in the spacing, 0.7 % at 401 points
        y = grid()
        rate = slt.profileGrowthRate(y, np.clip(y / 0.02, -0.5, 0.5), densityJump(y, 1000, 2000), K)
        self.assertAlmostEqual(rate / slt.growthRate(K, 1.0, 0.02, 1000, 2000), 1.0, delta=0.01)

    def testMichalkeTanh(self):
        # U = U0 tanh(y/delta): the largest rate 0.1897 U0/delta at k delta = 0.4446
        delta = 0.4446 / K
        y = grid(801)
        rate = slt.profileGrowthRate(y, 0.5 * np.tanh(y / delta), np.full(len(y), 1000.0), K)
        self.assertAlmostEqual(rate * delta / 0.5, 0.1897, delta=0.002)

    def testThinLayerTendsToTheVortexSheet(self):
        sheet = K * math.sqrt(1000 * 2000) / 3000
        rates = []
        for delta in (0.004, 0.002, 0.001):
            y = grid(801)
            rates.append(slt.profileGrowthRate(y, 0.5 * np.tanh(y / delta), 1500 - 500 * np.tanh(y / delta), K))
        self.assertTrue(rates[0] < rates[1] < rates[2] < sheet, rates)
        self.assertGreater(rates[2] / sheet, 0.9)

    def testNoShearIsStable(self):
        y = grid(201)
        self.assertLess(slt.profileGrowthRate(y, np.full(len(y), 0.3), densityJump(y, 1000, 2000), K), 1e-9)


if __name__ == "__main__":
    unittest.main()
