#!/usr/bin/env python3
"""Unit tests of tutorials/tools/ensembleStats.py: the Student t quantile
against tabulated critical values, the coverage of the 95 % confidence
interval on synthetic normal ensembles, and the Wilson interval of a flag."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials", "tools"))
import ensembleStats  # noqa: E402

# Upper critical values t_{1-alpha, dof} of Student's t distribution as
# printed in standard tables (e.g. NIST/SEMATECH e-Handbook of Statistical
# Methods, section 1.3.6.7.2), three decimals; dof None is the normal limit.
TAIL_AREAS = (0.10, 0.05, 0.025, 0.01, 0.005)
T_TABLE = {
    1: (3.078, 6.314, 12.706, 31.821, 63.657),
    2: (1.886, 2.920, 4.303, 6.965, 9.925),
    3: (1.638, 2.353, 3.182, 4.541, 5.841),
    4: (1.533, 2.132, 2.776, 3.747, 4.604),
    5: (1.476, 2.015, 2.571, 3.365, 4.032),
    6: (1.440, 1.943, 2.447, 3.143, 3.707),
    7: (1.415, 1.895, 2.365, 2.998, 3.499),
    8: (1.397, 1.860, 2.306, 2.896, 3.355),
    9: (1.383, 1.833, 2.262, 2.821, 3.250),
    10: (1.372, 1.812, 2.228, 2.764, 3.169),
    15: (1.341, 1.753, 2.131, 2.602, 2.947),
    20: (1.325, 1.725, 2.086, 2.528, 2.845),
    30: (1.310, 1.697, 2.042, 2.457, 2.750),
    60: (1.296, 1.671, 2.000, 2.390, 2.660),
    100: (1.290, 1.660, 1.984, 2.364, 2.626),
    None: (1.282, 1.645, 1.960, 2.326, 2.576),
}
TABLE_TOLERANCE = 1e-3
Z_975 = 1.959964  # normal quantile of 0.975, six decimals


def coverage(ensembles, mu, quantile):
    """Fraction of the ensembles (rows) whose interval mean +- q s / sqrt(M)
    holds mu, q = quantile(M)."""
    m = ensembles.shape[1]
    half_width = quantile(m) * ensembles.std(axis=1, ddof=1) / math.sqrt(m)
    return float(np.mean(np.abs(ensembles.mean(axis=1) - mu) <= half_width))


class TQuantile(unittest.TestCase):
    def test_tabulated_critical_values(self):
        for dof, row in T_TABLE.items():
            for tail, tabulated in zip(TAIL_AREAS, row):
                q = (ensembleStats.normal_quantile(1 - tail) if dof is None
                     else ensembleStats.t_quantile(1 - tail, dof))
                self.assertAlmostEqual(q, tabulated, delta=TABLE_TOLERANCE, msg=f"dof {dof}, tail {tail}")

    def test_closed_forms_for_one_and_two_degrees_of_freedom(self):
        for p in (0.001, 0.2, 0.5, 0.8, 0.975, 0.9995):
            self.assertAlmostEqual(ensembleStats.t_quantile(p, 1), math.tan(math.pi * (p - 0.5)),
                                   delta=1e-10 * max(1.0, abs(math.tan(math.pi * (p - 0.5)))))
            self.assertAlmostEqual(ensembleStats.t_quantile(p, 2), (2 * p - 1) / math.sqrt(2 * p * (1 - p)),
                                   delta=1e-10)

    def test_symmetric_about_the_median(self):
        for dof in (1, 4, 29.5):
            self.assertAlmostEqual(ensembleStats.t_quantile(0.1, dof), -ensembleStats.t_quantile(0.9, dof),
                                   delta=1e-12)
            self.assertAlmostEqual(ensembleStats.t_quantile(0.5, dof), 0.0, delta=1e-14)

    def test_rejects_probabilities_outside_the_open_interval(self):
        for p, dof in ((0.0, 3), (1.0, 3), (0.5, 0)):
            with self.assertRaises(ValueError):
                ensembleStats.t_quantile(p, dof)


class Estimate(unittest.TestCase):
    def test_hand_values(self):
        mean, sd, ci95, seeds = ensembleStats.estimate([1.0, 2.0, 3.0, 4.0, 5.0])
        self.assertEqual((mean, seeds), (3.0, 5))
        self.assertAlmostEqual(sd, math.sqrt(2.5), delta=1e-14)
        self.assertAlmostEqual(ci95, T_TABLE[4][2] * math.sqrt(2.5 / 5), delta=TABLE_TOLERANCE)

    def test_no_interval_from_one_seed_or_an_infinite_value(self):
        one = ensembleStats.estimate([0.44])
        self.assertEqual((one.mean, one.seeds), (0.44, 1))
        self.assertTrue(math.isnan(one.sd) and math.isnan(one.ci95))
        infinite = ensembleStats.estimate([math.inf, math.inf])
        self.assertEqual(infinite.mean, math.inf)
        self.assertTrue(math.isnan(infinite.ci95))
        with self.assertRaises(ValueError):
            ensembleStats.estimate([])

    def test_coverage_of_1000_normal_ensembles_of_five(self):
        mu, sigma, m = 3.0, 2.0, 5
        ensembles = np.random.default_rng(20240917).normal(mu, sigma, size=(1000, m))
        covered = np.mean([abs(e.mean - mu) <= e.ci95 for e in map(ensembleStats.estimate, ensembles)])
        self.assertAlmostEqual(covered, 0.95, delta=0.015)
        # the same check rejects the normal quantile in place of t (too narrow)
        too_narrow = coverage(ensembles, mu, lambda m: ensembleStats.normal_quantile(0.975))
        self.assertLess(too_narrow, 0.95 - 0.015)
        self.assertAlmostEqual(coverage(ensembles, mu, lambda m: ensembleStats.t_quantile(0.975, m - 1)),
                               covered, delta=1e-12)


class Fraction(unittest.TestCase):
    def wilson(self, k, n):
        """The 95 % Wilson score interval written out."""
        p, z2 = k / n, Z_975 ** 2
        centre = (k + z2 / 2) / (n + z2)
        half = Z_975 * math.sqrt(n * p * (1 - p) + z2 / 4) / (n + z2)
        return centre - half, centre + half

    def test_fraction_and_wilson_interval(self):
        flags = [True, True, False, True]
        result = ensembleStats.fraction(flags)
        self.assertEqual((result.fraction, result.seeds), (0.75, 4))
        low, high = self.wilson(3, 4)
        self.assertAlmostEqual(result.low95, low, delta=1e-6)
        self.assertAlmostEqual(result.high95, high, delta=1e-6)

    def test_all_or_none_of_the_seeds(self):
        none, every = ensembleStats.fraction([0, 0, 0]), ensembleStats.fraction([1, 1, 1])
        self.assertEqual(none.fraction, 0.0)
        self.assertAlmostEqual(none.low95, 0.0, delta=1e-12)
        self.assertAlmostEqual(none.high95, Z_975 ** 2 / (3 + Z_975 ** 2), delta=1e-6)
        self.assertEqual(every.fraction, 1.0)
        self.assertAlmostEqual(every.high95, 1.0, delta=1e-12)
        self.assertAlmostEqual(every.low95, 3 / (3 + Z_975 ** 2), delta=1e-6)
        with self.assertRaises(ValueError):
            ensembleStats.fraction([])


if __name__ == "__main__":
    unittest.main()
