#!/usr/bin/env python3
"""Unit test of tutorials/tools/sweepSummary.py on synthetic run folders: an
ensemble of three seeds at B = 0 (runs/B_0/seed_<k>/, one of them restarted)
and a single run at B = 0.1 T (runs/B_0.1/), each with the tables the
summary reads. summary.csv must give the hand-computed means, 95 %
intervals and cake fractions."""
import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SWEEP_SUMMARY = os.path.join(HERE, "..", "..", "tutorials", "tools", "sweepSummary.py")
SUMMARY_TABLE = os.path.join(HERE, "..", "..", "tutorials", "tools", "summaryTable.py")
T_975_2DOF = 4.303  # Student t quantile of 0.975, 2 degrees of freedom, tabulated
Z_975 = 1.959964
AREA = 1.6e-9  # m^2, cross section of the synthetic column
TOP = 1.2e-4   # m, initial liquid surface

PROPERTIES = """FoamFile {{ version 2.0; format ascii; class dictionary; object magDEMProperties; }}
ruth1DProps {{ pressureDifference 60000; mediumResistance 1e9; }}
material {{ solidDensity 1400; liquidDensity 1000; viscosity 1e-3; }}
magneticField {{ B {B}; gradB 0; }}
magnetisation {{ saturation 22.6; initialSusceptibility 1; }}
particles {{ diameter 5e-6; seed {seed}; }}
"""
CAKE_HEADER = ("# time_s cakeHeight_m porosity tortuosity specificResistance_per_m2 E_S meanAgglomerateSize"
               " bulkPorosity bulkSpecificResistance_per_m2 geometricTortuosity depositParticles\n")
FLOW_HEADER = "# time_s filtrateVelocity_m_per_s filtrateVolume_m3 liquidSurface_m cakeHeight_m\n"
# the provenance lines of a table (caseTable.H): revision and resolved settings
PROVENANCE = ("# magFiltFoam revision 1a2b3c4-dirty\n"
              "# settings flowModel ruth1D;"
              " ruth1DProps {{ pressureDifference 60000; loading {loading}; }} contactProps {{ forceScale 2.5e-09; }} integration {{ integrator exponentialVerlet;"
              " timeStep 1e-07; gapStepFraction 0.1; }} particles {{ seed {seed}; }}\n")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def table_text(header, rows):
    return header + "".join(" ".join(f"{v:.12g}" for v in row) + "\n" for row in rows)


def write_table(run, name, header, rows, restart_at):
    """postProcessing/<name>/<start>/<file> ('name' = '<name>/{}/<file>'); with
    restart_at, split as a restart writes it: the first table runs on with a
    stale last row that the restarted table supersedes."""
    path = lambda start: os.path.join(run, "postProcessing", name.format(f"{start:g}"))
    if restart_at is None:
        write(path(0), table_text(header, rows))
        return
    stale = (rows[-1][0],) + (9.0,) * (len(rows[-1]) - 1)
    write(path(0), table_text(header, [r for r in rows if r[0] < restart_at] + [stale]))
    write(path(restart_at), table_text(header, [r for r in rows if r[0] >= restart_at]))


def write_run(run, B, seed, final, onset, end, restart_at=None, loading="source"):
    """A run whose last analysis (time end) gives the values final (FINAL
    order) and whose cake appears at onset; an earlier analysis gives other
    values. Its filtration.dat records the provenance of the loading."""
    write(os.path.join(run, "constant", "magDEMProperties"), PROPERTIES.format(B=B, seed=seed))
    early = 0.5 * end
    cake_rows = [(early, 1e-5, 0.9, 1.1, 1e12, 7.0, 2.0, 0.8, 2e12, 1.05, 100.0), (end,) + final]
    flow_rows = []
    for t in (early, onset, end):
        volume = 2e-13 * t / end
        flow_rows.append((t, 0.05, volume, TOP - volume / AREA, final[0] if t >= onset else 0.0))
    write_table(run, "cake/{}/cake.dat", CAKE_HEADER, cake_rows, restart_at)
    header = PROVENANCE.format(loading=loading, seed=seed) + FLOW_HEADER
    write_table(run, "ruth1D/{}/filtration.dat", header, sorted(flow_rows), restart_at)


FINAL = ("cakeHeight_m", "porosity", "tortuosity", "specificResistance_per_m2", "E_S", "meanAgglomerateSize",
         "bulkPorosity", "bulkSpecificResistance_per_m2", "geometricTortuosity", "depositParticles")
SEEDS_AT_0 = [
    # (final values, cake onset, end of filtration)
    ((2e-5, 0.40, 1.40, 4e13, math.inf, 30.0, 0.38, 4.4e13, 1.12, 300.0), 1e-3, 4e-3),
    ((3e-5, 0.44, 1.50, 5e13, math.inf, 40.0, 0.42, 5.3e13, 1.15, 450.0), 1.5e-3, 4e-3),
    ((4e-5, 0.48, 1.60, 6e13, math.inf, 50.0, 0.47, 6.1e13, 1.19, 610.0), 3.8e-3, 4e-3),  # cake only after 90 % of the time
]
SETTINGS = {"revision": "1a2b3c4-dirty", "integrator": "exponentialVerlet", "loading": "source",
            "forceScale_N": "2.5e-09", "timeStep_s": "1e-07", "gapStepFraction": "0.1",
            "seedList": "1 2 3"}
SINGLE_AT_0_1 = ((2.5e-5, 0.46, 1.45, 4.5e13, 1.5, 600.0, 0.45, 4.6e13, 1.1, 380.0), 3.9e-3, 4e-3)


def t_interval(values):
    """Mean and 95 % half-width of three values, written out."""
    mean = sum(values) / 3
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / 2)
    return mean, T_975_2DOF * sd / math.sqrt(3)


class SweepSummaryOfSyntheticRuns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        runs = os.path.join(cls.tmp.name, "runs")
        for seed, (final, onset, end) in enumerate(SEEDS_AT_0, start=1):
            write_run(os.path.join(runs, "B_0", f"seed_{seed}"), 0, seed, final, onset, end,
                      restart_at=3e-3 if seed == 2 else None)
        final, onset, end = SINGLE_AT_0_1
        write_run(os.path.join(runs, "B_0.1"), 0.1, 1, final, onset, end)
        subprocess.run([sys.executable, SWEEP_SUMMARY, "runs", "summary.csv"], cwd=cls.tmp.name,
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(cls.tmp.name, "summary.csv")) as f:
            cls.texts = list(csv.DictReader(f))
        cls.rows = [{k: float(v) for k, v in row.items() if k not in SETTINGS}
                    for row in cls.texts]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_one_row_per_field_with_its_seeds(self):
        self.assertEqual([(r["B_T"], r["seeds"]) for r in self.rows], [(0.0, 3.0), (0.1, 1.0)])

    def test_mean_and_interval_over_the_seeds(self):
        row = self.rows[0]
        for k, name in enumerate(FINAL):
            if name == "E_S":
                continue
            mean, ci95 = t_interval([s[0][k] for s in SEEDS_AT_0])
            self.assertAlmostEqual(row[f"{name}_mean"], mean, delta=1e-7 * abs(mean), msg=name)
            self.assertAlmostEqual(row[f"{name}_ci95"], ci95, delta=2e-4 * ci95, msg=name)
        mean, ci95 = t_interval([s[1] for s in SEEDS_AT_0])
        self.assertAlmostEqual(row["cakeOnset_s_mean"], mean, delta=1e-7 * mean)
        self.assertAlmostEqual(row["cakeOnset_s_ci95"], ci95, delta=2e-4 * ci95)
        self.assertEqual(row["E_S_mean"], math.inf)
        self.assertTrue(math.isnan(row["E_S_ci95"]))

    def test_cake_fraction_with_its_wilson_interval(self):
        row = self.rows[0]
        self.assertAlmostEqual(row["cakeFormsDuringFiltration_fraction"], 2 / 3, delta=1e-7)
        n, k, z2 = 3, 2, Z_975 ** 2
        centre = (k + z2 / 2) / (n + z2)
        half = Z_975 * math.sqrt(k * (n - k) / n + z2 / 4) / (n + z2)
        self.assertAlmostEqual(row["cakeFormsDuringFiltration_low95"], centre - half, delta=1e-6)
        self.assertAlmostEqual(row["cakeFormsDuringFiltration_high95"], centre + half, delta=1e-6)
        self.assertEqual(self.rows[1]["cakeFormsDuringFiltration_fraction"], 0.0)

    def test_single_run_without_interval(self):
        row = self.rows[1]
        self.assertAlmostEqual(row["porosity_mean"], SINGLE_AT_0_1[0][1], delta=1e-12)
        self.assertTrue(math.isnan(row["porosity_ci95"]))

    def test_markdown_table_of_the_summary(self):
        """summaryTable.py: the porosity of B = 0 as mean ± ci95 (three
        digits), the single run at 0.1 T without an interval."""
        table = subprocess.run([sys.executable, SUMMARY_TABLE, "summary.csv"], cwd=self.tmp.name,
                               check=True, capture_output=True, text=True).stdout.splitlines()
        self.assertEqual(len(table), 4)
        mean, ci95 = t_interval([s[0][1] for s in SEEDS_AT_0])
        self.assertEqual(table[2].split(" | ")[2], f"{mean:.3f} ± {ci95:.3f}")
        self.assertEqual(table[3].split(" | ")[2], f"{SINGLE_AT_0_1[0][1]:.3f}")

    def test_provenance_of_the_first_run_in_every_row(self):
        """The last columns: the first run's key settings, the seeds of all."""
        for row in self.texts:
            self.assertEqual(list(row)[-len(SETTINGS):], list(SETTINGS))
            self.assertEqual({k: row[k] for k in SETTINGS}, SETTINGS)

    def test_filter_area_and_critical_field(self):
        for row in self.rows:
            self.assertAlmostEqual(row["filterArea_m2"], AREA, delta=1e-9 * AREA)
            # a cake in 2 of 3 seeds at 0 T, in none at 0.1 T
            self.assertEqual(row["Bcrit_simulation_T"], 0.1)
        for name in ("cakeHeight.png", "cakeVsField.png", "filtrationCurves.png", "phaseDiagram.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.tmp.name, name)), 0)


class BeadDiameterOfTheForceBalance(unittest.TestCase):
    """particles/diameter, else a distribution's median or mean; a table: no
    force balance (nan), not a critical field of infinity."""

    def test_diameter_median_mean_or_none(self):
        sys.path.insert(0, os.path.dirname(SWEEP_SUMMARY))
        import sweepSummary
        self.assertEqual(sweepSummary.bead_diameter({"diameter": 5e-6}), 5e-6)
        self.assertEqual(sweepSummary.bead_diameter({"median": 4e-6, "geometricSd": 1.2}), 4e-6)
        self.assertEqual(sweepSummary.bead_diameter({"mean": 6e-6, "sd": 1e-7}), 6e-6)
        table = {"solidDensity": 1400.0, "liquidDensity": 1000.0, "viscosity": 1e-3,
                 "saturation": 22.6, "initialSusceptibility": 1.0}
        self.assertTrue(math.isnan(sweepSummary.bead_diameter(table)))
        self.assertTrue(math.isnan(sweepSummary.critical_field(table, 1e-4, 38.2)))


if __name__ == "__main__":
    unittest.main()
