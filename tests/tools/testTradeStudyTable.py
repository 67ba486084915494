#!/usr/bin/env python3
"""Unit test of tutorials/tools/tradeStudyTable.py on synthetic runs: a
reference of three seeds (ruth1D's table), a value "2" whose runs carry
cfd3D's table and known changes, a value "3" whose first seed stopped and a
value "4" whose seeds all stopped, a value "5" whose runs end earlier. The table must give the hand-computed cost,
errors (the signed ones with their 95 % half-width, t_{0.975,2} = 4.303),
the Wasserstein distance of the agglomerate sizes, the seed scatter and the
stopped runs' seeds and diagnoses."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(HERE, "..", "..", "tutorials", "tools", "tradeStudyTable.py")
REFERENCE_POROSITY = {1: 0.50, 2: 0.52, 3: 0.54}
POROSITY_CHANGE = {1: 0.01, 2: 0.03, 3: 0.02}   # value "2": mean 0.02, sd 0.01


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_run(run, porosity, cpu, flow_model="ruth1D", height_offset=0.0, shift=0.0,
              sizes=((1, 10), (2, 5)), end=0.001):
    """10 beads, 100 steps, cpu s of CPU (user cpu - 1, system 1); cake height
    1e-5 m/ms t + height_offset, filtrate 1e-12 m^3/ms t; the cake analysed at
    0.5 ms (ε = ε_bulk = porosity + 0.1) and at the end (porosity, or
    porosity + 0.5 when the run ends before 1 ms), τ 1.5, τ_geo 1.1, r_c 1e12,
    E_S 2; the beads at
    (i, 0, 0) um + (3, 4, 0) um * shift."""
    write(os.path.join(run, "time.txt"), "{} {} 1\n".format(cpu, cpu - 1))
    write(os.path.join(run, "log.magFiltFoam"),
          "magDEM: 10 particles in box\nmagDEM: t = 0.001 s, steps 100, pairs 3\nEnd\n")
    write(os.path.join(run, "0.001", "uniform", "magDEM", "particles.dat"), "".join(
        "{} {!r} {!r} 0 5e-6\n".format(i, 1e-6 * i + 3e-6 * shift, 4e-6 * shift) for i in range(10)))
    flow = []
    for k in range(1, 11):
        t = 1e-4 * k
        height, volume = 1e-2 * t + height_offset, 1e-9 * t
        if flow_model == "ruth1D":    # time v V z_s h_c ...
            flow.append("{!r} 0.1 {!r} 1e-4 {!r} 0.5 1.5 1e12 0\n".format(t, volume, height))
        else:                         # time v V z_s dp dp_col dp_m h_c ...
            flow.append("{!r} 0.1 {!r} 1e-4 6e4 1 1 {!r} 0.5 1.5\n".format(t, volume, height))
    table = "filtration.dat" if flow_model == "ruth1D" else "flow.dat"
    write(os.path.join(run, "postProcessing", flow_model, "0", table), "# time_s\n" + "".join(flow))
    final = porosity if end == 0.001 else porosity + 0.5
    write(os.path.join(run, "postProcessing", "cake", "0", "cake.dat"),
          "# time_s ...\n0.0005 1e-5 {0!r} 1.5 1e12 1e7 0.1 2 3 1 1 2 {0!r} 1e12 1.1\n"
          "{1} 1e-5 {2!r} 1.5 1e12 1e7 0.1 2 3 1 1 2 {2!r} 1e12 1.1\n".format(porosity + 0.1, end, final))
    write(os.path.join(run, "postProcessing", "cake", "0", "agglomerateSizes.dat"),
          "# time_s particlesPerAgglomerate agglomerates\n0.0005 1 20\n"
          + "".join("{} {} {}\n".format(end, s, n) for s, n in sizes))


def rows_of(markdown):
    """{first cell: cells} of the table's rows."""
    rows = {}
    for line in markdown.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        rows[cells[0]] = cells
    return rows


class TradeStudyTable(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp()
        for seed, porosity in REFERENCE_POROSITY.items():
            write_run(os.path.join(self.work, "1", "seed_{}".format(seed)), porosity, cpu=10)
            write_run(os.path.join(self.work, "2", "seed_{}".format(seed)),
                      porosity + POROSITY_CHANGE[seed], cpu=5, flow_model="cfd3D",
                      height_offset=1e-6, shift=1.0, sizes=((1, 20),))
            write_run(os.path.join(self.work, "3", "seed_{}".format(seed)), porosity, cpu=20)
            write_run(os.path.join(self.work, "5", "seed_{}".format(seed)), porosity, cpu=10,
                      end=0.0008)
            write(os.path.join(self.work, "4", "seed_{}".format(seed), "stopped.txt"),
                  "--> FOAM FATAL ERROR: unstable at step 7 | in {}/4/seed_{}/log".format(
                      self.work, seed))
        os.remove(os.path.join(self.work, "3", "seed_1", "time.txt"))
        write(os.path.join(self.work, "3", "seed_1", "stopped.txt"), "unstable at step 12")
        out = subprocess.run([sys.executable, TABLE, self.work, "--entry", "knob",
                              "--reference", "1"], capture_output=True, text=True, check=True)
        self.rows = rows_of(out.stdout)
        self.header = self.rows["knob"]

    def column(self, row, heading):
        return self.rows[row][self.header.index(heading)]

    def test_cost_against_the_reference(self):
        self.assertEqual(self.column("2", "CPU s"), "5")
        self.assertEqual(self.column("2", "CPU / ref"), "0.5")
        self.assertEqual(self.column("2", "particle-steps/s"), "200")   # 10 * 100 / 5
        self.assertEqual(self.column("3", "seeds"), "2")

    def test_errors_against_the_reference_of_the_same_seed(self):
        self.assertAlmostEqual(float(self.column("2", "positions RMS [m]")), 5e-6, delta=1e-12)
        # cfd3D's height column against ruth1D's: 1e-6 m on a last value of 1e-5 m
        self.assertAlmostEqual(float(self.column("2", "h_c(t) RMS [%]")), 10.0, delta=1e-6)
        self.assertEqual(self.column("2", "V(t) RMS [%]"), "0")
        self.assertEqual(self.column("2", "Δε"), "+0.02 ± 0.025")     # 4.303 * 0.01 / sqrt(3)
        self.assertEqual(self.column("2", "Δε_bulk"), "+0.02 ± 0.025")
        self.assertEqual(self.column("2", "Δτ"), "+0 ± 0")
        self.assertEqual(self.column("2", "Δτ_geo"), "+0 ± 0")
        self.assertEqual(self.column("2", "ΔE_S [%]"), "+0 ± 0")
        # particle-weighted sizes: F(1) = 0.5 (reference) against 1, F(2) = 1 both,
        # over the reference's mean size 1.5
        self.assertEqual(self.column("2", "sizes W1 [%]"), "33.33")

    def test_a_run_ending_earlier_is_compared_at_the_common_analysis_time(self):
        self.assertEqual(self.column("5", "Δε"), "+0 ± 0")          # at 0.5 ms, not its end
        self.assertEqual(self.column("5", "sizes W1 [%]"), "0")

    def test_seed_scatter(self):
        self.assertAlmostEqual(float(self.column("seed scatter", "Δε")), 0.02, delta=1e-12)
        self.assertEqual(self.column("seed scatter", "sizes W1 [%]"), "0")

    def test_stopped_runs_are_named_with_their_diagnosis(self):
        self.assertEqual(self.column("1 (reference)", "left out"), "–")
        self.assertEqual(self.column("3", "left out"), "seeds 1: unstable at step 12")
        self.assertEqual(self.rows["4"][1], "0")
        self.assertEqual(self.rows["4"][-1],
                         "seeds 1 2 3: --> FOAM FATAL ERROR: unstable at step 7 / in log")


class SizeDistance(unittest.TestCase):
    def test_one_agglomerate_against_a_larger_one(self):
        sys.path.insert(0, os.path.dirname(TABLE))
        from tradeStudyTable import size_distance
        self.assertAlmostEqual(size_distance({650: 1}, {690: 1}), 100.0 * 40 / 690, places=10)
        self.assertAlmostEqual(size_distance({1: 4, 4: 1}, {1: 4, 4: 1}), 0.0, places=12)


if __name__ == "__main__":
    unittest.main()
