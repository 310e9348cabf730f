#!/usr/bin/python3
"""Checks the Kelvin-Helmholtz analysis's rate fits on synthetic series
with known rates: the fixed-interval rate (windowRates.csv) and the
eightfold fit window (validation.csv) (CTest: analysis_test_kelvinHelmholtz)."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kelvinHelmholtz as kh  # noqa: E402


class WindowRate(unittest.TestCase):
    def testExponentialGivesItsRate(self):
        t = np.arange(0, 0.1, 4.4e-4)
        a = 0.025 * np.exp(16.4 * t)
        for t0, t1 in ((0, 0.02), (0.02, 0.04), (0, 0.08)):
            self.assertAlmostEqual(kh.windowRate(t, a, t0, t1), 16.4, places=9)

    def testRateIsTheIntervalsNotTheSeries(self):
        # 16 1/s to 0.02 s, then a stall: the first interval's rate is 16,
        # the second's 0, the whole one's between
        t = np.arange(0, 0.06, 5e-4)
        a = np.where(t < 0.02, np.exp(16 * t), math.exp(16 * 0.02))
        self.assertAlmostEqual(kh.windowRate(t, a, 0, 0.0195), 16, places=6)
        self.assertAlmostEqual(kh.windowRate(t, a, 0.025, 0.05), 0, places=9)
        self.assertTrue(0 < kh.windowRate(t, a, 0, 0.05) < 16)

    def testIntervalBeyondTheRunIsLeftOut(self):
        t = np.arange(0, 0.05, 5e-4)
        a = np.exp(10 * t)
        self.assertTrue(math.isnan(kh.windowRate(t, a, 0, 0.08)))       # the run ended at 0.05 s
        self.assertTrue(math.isnan(kh.windowRate(t[:3], a[:3], 0, 0.001)))  # too few samples


class FitGrowth(unittest.TestCase):
    def testEightfoldWindowOfAGrowingMode(self):
        # a transient dip, growth at 9 1/s to saturation: the fit takes the growth
        t = np.arange(0, 0.6, 4e-3)
        a = 0.02 * np.exp(9 * np.maximum(t - 0.05, 0)) * (1 - 0.3 * np.exp(-t / 0.01))
        a = np.minimum(a, 0.3)
        sigma, (t0, t1) = kh.fitGrowth(t, a)
        self.assertAlmostEqual(sigma, 9, delta=0.05)
        self.assertTrue(0.05 <= t0 < t1 <= 0.6)


if __name__ == "__main__":
    unittest.main()
