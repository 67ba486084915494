#!/usr/bin/env python3
"""Unit test of tutorials/tools/loadingSummary.py on synthetic field sweeps of
two loadings, two seeds per B (the run folders of testSweepSummary.py, one
of them restarted): at 0.1 T the field keeps the medium free for `source`
(its cakes appear after 90 % of the filtration time) but not for
`consistent`. summary.csv must give a row per loading and B with the
hand-computed means and 95 % intervals, B_crit per loading, the rows of
sweepSummary.py for each loading's sweep; the plots go to the folder of
summary.csv."""
import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from testSweepSummary import FINAL, write_run  # noqa: E402

TOOLS = os.path.join(HERE, "..", "..", "tutorials", "tools")
LOADING_SUMMARY = os.path.join(TOOLS, "loadingSummary.py")
SWEEP_SUMMARY = os.path.join(TOOLS, "sweepSummary.py")
T_975_1DOF = 12.706  # Student t quantile of 0.975, 1 degree of freedom, tabulated
MU0 = 1.25663706212e-6
PLOTS = ("cakeVsField.png", "cakeHeight.png", "filtrateVolume.png", "phaseDiagram.png")
CHECKED = ("cakeHeight_m", "porosity", "tortuosity", "specificResistance_per_m2", "bulkPorosity",
           "geometricTortuosity")


def final(h, eps, tau, rc, bulk, geo):
    """The last analysis of a run in the order of testSweepSummary.FINAL."""
    return (h, eps, tau, rc, 5.0, 30.0, bulk, 1.1 * rc, geo, 500.0)


# {loading: {B: [(last analysis, cake onset, end of filtration) per seed]}}
RUNS = {
    "source": {
        0.0: [(final(2e-5, 0.40, 1.40, 4e13, 0.38, 1.10), 1e-3, 4e-3),
              (final(3e-5, 0.44, 1.50, 5e13, 0.42, 1.14), 1.5e-3, 4e-3)],
        0.1: [(final(1e-5, 0.50, 1.30, 3e13, 0.48, 1.08), 3.7e-3, 4e-3),  # cakes after 90 %
              (final(1.2e-5, 0.54, 1.36, 2.6e13, 0.51, 1.09), 3.8e-3, 4e-3)],
    },
    "consistent": {
        0.0: [(final(2.4e-5, 0.36, 1.60, 6e13, 0.34, 1.20), 1e-3, 5e-3),
              (final(2.8e-5, 0.38, 1.70, 7e13, 0.35, 1.25), 1.2e-3, 5e-3)],
        0.1: [(final(2.2e-5, 0.42, 1.55, 5e13, 0.40, 1.18), 2e-3, 5e-3),
              (final(2.6e-5, 0.45, 1.62, 5.5e13, 0.43, 1.20), 2.5e-3, 5e-3)],
    },
}
B_CRIT_SIMULATION = {"source": 0.1, "consistent": math.inf}


def two_seed_interval(a, b):
    """Mean and 95 % half-width of two values, written out: s = |a - b| / sqrt(2)."""
    return 0.5 * (a + b), T_975_1DOF * abs(a - b) / math.sqrt(2) / math.sqrt(2)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def summarise(cwd, summary, *options):
    """loadingSummary.py on both sweeps; its printed lines."""
    runs = [f"--runs={loading}=runs/{loading}" for loading in RUNS]
    return subprocess.run([sys.executable, LOADING_SUMMARY, summary, *runs, *options], cwd=cwd,
                          check=True, capture_output=True, text=True).stdout.splitlines()


class LoadingSummaryOfSyntheticRuns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        for loading, fields in RUNS.items():
            for B, seeds in fields.items():
                for seed, (values, onset, end) in enumerate(seeds, start=1):
                    run = os.path.join(cls.tmp.name, "runs", loading, f"B_{B:g}", f"seed_{seed}")
                    restart = 3e-3 if (loading, B, seed) == ("consistent", 0.0, 2) else None
                    write_run(run, B, seed, values, onset, end, restart_at=restart,
                              loading=loading)
        cls.printed = summarise(cls.tmp.name, os.path.join("study", "summary.csv"))
        cls.rows = read_csv(os.path.join(cls.tmp.name, "study", "summary.csv"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def rows_of(self, loading):
        return [r for r in self.rows if r["loading"] == loading]

    def test_a_row_per_loading_and_field(self):
        self.assertEqual([(r["loading"], float(r["B_T"]), float(r["seeds"])) for r in self.rows],
                         [(loading, B, 2.0) for loading in RUNS for B in (0.0, 0.1)])

    def test_mean_and_interval_of_two_seeds(self):
        for loading, fields in RUNS.items():
            for row, seeds in zip(self.rows_of(loading), fields.values()):
                for name in CHECKED:
                    k = FINAL.index(name)
                    mean, ci95 = two_seed_interval(seeds[0][0][k], seeds[1][0][k])
                    what = f"{loading} B = {row['B_T']} {name}"
                    self.assertAlmostEqual(float(row[f"{name}_mean"]), mean, delta=1e-7 * mean,
                                           msg=what)
                    self.assertAlmostEqual(float(row[f"{name}_ci95"]), ci95, delta=1e-4 * ci95,
                                           msg=what)
                end = seeds[0][2]
                self.assertAlmostEqual(float(row["filtrationTime_s_mean"]), end, delta=1e-9 * end)

    def test_provenance_of_each_loading_in_its_rows(self):
        """The last columns: the key settings of the loading's first run,
        without a second `loading` column."""
        for row in self.rows:
            self.assertEqual(list(row)[-6:], ["revision", "integrator", "forceScale_N",
                                              "timeStep_s", "gapStepFraction", "seedList"])
            self.assertEqual((row["revision"], row["forceScale_N"], row["seedList"]),
                             ("1a2b3c4-dirty", "2.5e-09", "1 2"))

    def test_critical_fields_per_loading(self):
        """From the simulations: the smallest B without a cake in half of the
        seeds; from the force balance: the same for both loadings, printed
        with both."""
        force_balance = {float(r["Bcrit_forceBalance_T"]) for r in self.rows}
        self.assertEqual(len(force_balance), 1)
        force_balance = force_balance.pop()
        for loading, b_crit in B_CRIT_SIMULATION.items():
            for row in self.rows_of(loading):
                self.assertEqual(float(row["Bcrit_simulation_T"]), b_crit)
            self.assertIn(f"{loading}: B_crit = {b_crit:g} T (simulations), "
                          f"{force_balance:g} T (force balance)", self.printed)

    def test_force_balance_at_the_critical_field(self):
        """rho_s M(B) 38.2 B = 18 eta v / d^2 + (rho_s - rho_l) g at the clean
        medium's v = dp / (eta R_m), with the Langevin M of testSweepSummary.py's
        properties written out."""
        B = float(self.rows[0]["Bcrit_forceBalance_T"])
        x = 3.0 * 1.0 * (B / MU0) / (1400 * 22.6)
        lift = 1400 * 22.6 * (1 / math.tanh(x) - 1 / x) * 38.2 * B
        v = 60000 / (1e-3 * 1e9)
        load = 18 * 1e-3 * v / 5e-6 ** 2 + 400 * 9.81
        self.assertAlmostEqual(lift / load, 1.0, delta=1e-6)

    def test_the_rows_of_sweep_summary(self):
        """Each loading's rows are those sweepSummary.py writes for its sweep."""
        for loading in RUNS:
            subprocess.run([sys.executable, SWEEP_SUMMARY, f"runs/{loading}", "sweep.csv"],
                           cwd=self.tmp.name, check=True, stdout=subprocess.DEVNULL)
            sweep = read_csv(os.path.join(self.tmp.name, "sweep.csv"))
            # the sweep's `loading` (of its provenance) is the first column here
            self.assertEqual([r["loading"] for r in sweep], [loading] * len(sweep))
            columns = [c for c in sweep[0] if c != "loading"]
            self.assertEqual(list(self.rows[0]), ["loading"] + columns)
            self.assertEqual([{k: v for k, v in r.items() if k != "loading"}
                              for r in self.rows_of(loading)],
                             [{k: v for k, v in r.items() if k != "loading"} for r in sweep])

    def test_plots_beside_the_summary(self):
        for name in PLOTS:
            self.assertGreater(os.path.getsize(os.path.join(self.tmp.name, "study", name)), 0)

    def test_cake_values_at_a_time(self):
        """--time 0: the first analysis of every run (porosity 0.9 in testSweepSummary.py)."""
        with tempfile.TemporaryDirectory() as out:
            summarise(self.tmp.name, os.path.join(out, "early.csv"), "--time", "0")
            for row in read_csv(os.path.join(out, "early.csv")):
                self.assertAlmostEqual(float(row["porosity_mean"]), 0.9, delta=1e-12)


if __name__ == "__main__":
    unittest.main()
