#!/usr/bin/env python3
"""Unit test of bench/stiffness/stiffnessSummary.py on synthetic run folders:
setting F1e-9 with two finished seeds, setting E1e9 with one finished seed
and one that did not finish. The csv must give the hand-computed means, 95 %
intervals, medians and the largest overlap, softest setting first, and the
markdown one line per setting."""
import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SUMMARY = os.path.join(HERE, "..", "..", "bench", "stiffness", "stiffnessSummary.py")
T_975_1DOF = 12.706  # Student t quantile of 0.975, 1 degree of freedom, tabulated

LOG = """magDEM: integrator "exponentialVerlet", time step {step} s, contact force scale {scale} N
magDEM: t = 0.001 s, steps 10, pairs 5, rebuilds 1
magDEM: largest overlap so far 9 allowed overlaps (99 % of d for equal beads)
magDEM: t = 0.004 s, steps {steps}, pairs 5, rebuilds 2
magDEM: largest overlap so far {ratio} allowed overlaps ({overlap} % of d for equal beads)
{end}
"""
CAKE = ("# comment line\n# time_s cakeHeight_m porosity bulkPorosity pathTortuosity geometricTortuosity"
        " specificResistance_per_m2 bulkSpecificResistance_per_m2 depositParticles\n"
        "0.002 1e-5 0.9 0.9 1.1 1.1 1e12 1e12 10\n0.004 {h} {eps} {bulk} {tau} {geo} {rc} {bulk_rc} {n}\n")
FLOW = "# time_s filtrateVolume_m3\n0.002 1e-13\n{t} {volume}\n"
TIMING = "# wall time\n# time_s DEM_s total_s\n0.002 1 2\n{t} {wall} {wall}\n"

# (setting, seed, finished, log values, cake values, (end time, volume, wall time))
RUNS = [
    ("F1e-9", 1, True, dict(step=3e-7, scale=1e-9, steps=100, ratio=2, overlap=3),
     dict(h=4e-5, eps=0.44, bulk=0.42, tau=1.3, geo=1.1, rc=4e13, bulk_rc=3e13, n=600), (0.004, 4e-13, 20.0)),
    ("F1e-9", 2, True, dict(step=3e-7, scale=1e-9, steps=140, ratio=4, overlap=6),
     dict(h=6e-5, eps=0.48, bulk=0.44, tau=1.5, geo=1.2, rc=6e13, bulk_rc=5e13, n=640), (0.006, 6e-13, 30.0)),
    ("E1e9", 1, True, dict(step=1e-8, scale=3e-8, steps=5000, ratio=0.5, overlap=0.75),
     dict(h=5e-5, eps=0.47, bulk=0.45, tau=1.4, geo=1.15, rc=5e13, bulk_rc=4e13, n=650), (0.005, 5e-13, 600.0)),
    ("E1e9", 2, False, dict(step=1e-8, scale=3e-8, steps=99, ratio=9, overlap=50),
     dict(h=1, eps=1, bulk=1, tau=1, geo=1, rc=1, bulk_rc=1, n=1), (0.001, 1.0, 1.0)),
]


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_run(root, setting, seed, done, log, cake, flow):
    run = os.path.join(root, setting, f"seed_{seed}", "B_0")
    t, volume, wall = flow
    write(os.path.join(run, "log.magFiltFoam"), LOG.format(end="End" if done else "", **log))
    write(os.path.join(run, "postProcessing", "cake", "0", "cake.dat"), CAKE.format(**cake))
    write(os.path.join(run, "postProcessing", "ruth1D", "0", "filtration.dat"), FLOW.format(t=t, volume=volume))
    write(os.path.join(run, "postProcessing", "ruth1D", "0", "timing.dat"), TIMING.format(t=t, wall=wall))


class StiffnessSummaryTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        runs = os.path.join(cls.tmp.name, "runs")
        for run in RUNS:
            write_run(runs, *run)
        prefix = os.path.join(cls.tmp.name, "study")
        subprocess.run([sys.executable, SUMMARY, runs, prefix], check=True)
        with open(prefix + ".csv") as f:
            cls.rows = list(csv.DictReader(f))
        with open(prefix + ".md") as f:
            cls.markdown = f.read().splitlines()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_softest_first_unfinished_left_out(self):
        self.assertEqual([r["setting"] for r in self.rows], ["F1e-9", "E1e9"])
        self.assertEqual([r["seeds"] for r in self.rows], ["2", "1"])
        self.assertEqual(len(self.markdown), 4)

    def test_setting_values(self):
        soft, hertz = self.rows
        self.assertEqual(soft["stiffness"], "forceScale")
        self.assertTrue(math.isnan(float(soft["youngsModulus_Pa"])))
        self.assertEqual((hertz["stiffness"], float(hertz["youngsModulus_Pa"])), ("youngsModulus", 1e9))
        self.assertAlmostEqual(float(hertz["forceScale_N"]), 3e-8)
        self.assertAlmostEqual(float(soft["timeStep_s"]), 3e-7)

    def test_medians_and_largest_overlap(self):
        soft, hertz = self.rows
        self.assertAlmostEqual(float(soft["demSteps_median"]), 120.0)
        self.assertAlmostEqual(float(soft["wallTime_s_median"]), 25.0)
        self.assertAlmostEqual(float(soft["largestOverlap_pct_max"]), 6.0)
        self.assertAlmostEqual(float(hertz["largestOverlap_pct_max"]), 0.75)

    def test_mean_and_interval_over_seeds(self):
        soft, hertz = self.rows
        # two values a and b: mean (a + b)/2, s = |a - b|/sqrt(2), ci95 = t s/sqrt(2) = t |a - b|/2
        for name, a, b in (("cakeHeight_m", 40e-6, 60e-6), ("porosity", 0.44, 0.48),
                           ("specificResistance_per_m2", 4e13, 6e13), ("filtrationTime_s", 0.004, 0.006),
                           ("depositParticles", 600, 640),
                           ("filtrateVolume_m3", 4e-13, 6e-13)):
            self.assertAlmostEqual(float(soft[f"{name}_mean"]) / (0.5 * (a + b)), 1.0, places=6, msg=name)
            self.assertAlmostEqual(float(soft[f"{name}_ci95"]) / (T_975_1DOF * 0.5 * (b - a)), 1.0, places=4)
        self.assertAlmostEqual(float(hertz["pathTortuosity_mean"]), 1.4)
        self.assertTrue(math.isnan(float(hertz["pathTortuosity_ci95"])))


if __name__ == "__main__":
    unittest.main()
