#!/usr/bin/env python3
"""Unit test of bench/integratorTrade/tradeTable.py on synthetic run folders
of one scene: the reference exponentialVerlet and overdamped_0.25 as single
runs at B = 0, overdamped_1 as seeds at B = 0 (two finished, one without its
cake table, one whose log does not end) and alone at B = 0.1. The Markdown
must give the hand-computed errors and scatter, methods in order, and leave
out the unfinished runs and the B without reference."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TRADE_TABLE = os.path.join(HERE, "..", "..", "bench", "integratorTrade", "tradeTable.py")

FLOW_HEADER = ("# time_s filtrateVelocity_m_per_s filtrateVolume_m3 liquidSurface_m cakeHeight_m"
               " porosity tortuosity specificResistance_per_m2 particleDragZ_N\n")
CAKE_HEADER = ("# cake: the deposit\n# time_s cakeHeight_m porosity tortuosity"
               " specificResistance_per_m2 particleMeanAgglomerateSize largestAgglomerate"
               " bulkPorosity geometricTortuosity pathTortuosity\n")
TIMING = "# wall time\n# time_s DEM_s flowModel_s total_s\n0.1 0.5 0.5 1\n{end} 1 1 {wall}\n"
REFERENCE_CAKE = dict(eps=0.5, rc=1e12)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_run(run, end=1.0, wall=10.0, offset=0.0, eps=0.5, rc=1e12, tables=("cake",),
              log="End"):
    """A run with h_c(t) = 1e-4 m/s t + offset and V(t) = 1e-13 m³/s t (+ 5e-15 m³
    with an offset), rows every 0.1 s up to end; the final cake ε and r_c."""
    rows = []
    for k in range(1, round(10 * end) + 1):
        t = 0.1 * k
        volume = 1e-13 * t + (5e-15 if offset else 0.0)
        rows.append(f"{t:.1f} 1e-4 {volume!r} 1e-4 {1e-4 * t + offset!r} 0.5 1.5 1e12 0\n")
    post = os.path.join(run, "postProcessing")
    write(os.path.join(post, "ruth1D", "0", "filtration.dat"), FLOW_HEADER + "".join(rows))
    write(os.path.join(post, "ruth1D", "0", "timing.dat"), TIMING.format(end=end, wall=wall))
    if "cake" in tables:
        write(os.path.join(post, "cake", "0", "cake.dat"),
              CAKE_HEADER + "0.1 1e-5 0.9 1.1 1e11 1 2 0.9 1.0 1.1\n"
              f"{end} 1e-4 {eps} 1.5 {rc} 10 100 0.48 1.1 1.5\n")
    write(os.path.join(run, "log.magFiltFoam"), f"Time = {end}\n{log}\n")


def build(root):
    scene = os.path.join(root, "scene")
    write_run(os.path.join(scene, "exponentialVerlet", "B_0"))
    write_run(os.path.join(scene, "overdamped_0.25", "B_0"), wall=5.0)
    seeds = os.path.join(scene, "overdamped_1", "B_0")
    write_run(os.path.join(seeds, "seed_1"), end=1.1, wall=2.5, offset=2e-6, eps=0.52, rc=1.1e12)
    write_run(os.path.join(seeds, "seed_2"), end=1.1, wall=3.0, offset=4e-6, eps=0.51, rc=1.2e12)
    write_run(os.path.join(seeds, "seed_3"), tables=())
    write_run(os.path.join(seeds, "seed_4"), eps=0.9, log="Time = 1.1")
    write_run(os.path.join(scene, "overdamped_1", "B_0.1"))
    ensemble = os.path.join(root, "ensemble")
    for k, (inertial, overdamped) in enumerate(((0.50, 0.53), (0.52, 0.55)), start=1):
        write_run(os.path.join(ensemble, "exponentialVerlet", "B_0", f"seed_{k}"), eps=inertial)
        write_run(os.path.join(ensemble, "overdamped_1", "B_0", f"seed_{k}"), eps=overdamped)


def table(lines):
    """{first cell: {heading: cell}} of the Markdown table in lines."""
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in lines
            if line.startswith("| ")]
    return {row[0]: dict(zip(rows[0], row)) for row in rows[1:]}


def first_table(lines):
    """The lines of the first Markdown table in lines."""
    start = next(k for k, line in enumerate(lines) if line.startswith("| "))
    end = next((k for k in range(start, len(lines)) if not lines[k].startswith("|")), len(lines))
    return lines[start:end]


class TradeTableTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        work = os.path.join(cls.tmp.name, "work")
        build(work)
        cls.output = os.path.join(cls.tmp.name, "trade.md")
        result = subprocess.run([sys.executable, TRADE_TABLE, work], check=True,
                                capture_output=True, text=True)
        cls.text, cls.notes = result.stdout, result.stderr
        cls.lines = cls.text.splitlines()
        scene = cls.lines[cls.lines.index("### scene, B = 0 T"):]
        cls.rows = table(first_table(scene))
        cls.common_rows = table(first_table(scene[scene.index(next(
            line for line in scene if line.startswith("At t = "))):]))
        subprocess.run([sys.executable, TRADE_TABLE, work, "--output", cls.output], check=True,
                       capture_output=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_sections_and_left_out_runs(self):
        self.assertEqual([line for line in self.lines if line.startswith("###")],
                         ["### ensemble, B = 0 T", "### scene, B = 0 T"])
        command = "Generated by `bench/integratorTrade/tradeTable.py "
        self.assertTrue(self.lines[0].startswith(command))
        for text in ("seed_3: no cake/cake.dat", "seed_4: log.magFiltFoam does not end",
                     "scene, B = 0.1: no finished exponentialVerlet"):
            self.assertIn(text, self.notes)

    def test_difference_of_ensemble_means(self):
        # eps 0.53, 0.55 against 0.50, 0.52: +0.03; Welch: sqrt(1e-4 + 1e-4) t(0.975, 2)
        # = 0.01414 * 4.303 = 0.061
        key = "mean difference, `overdamped_1` (2 seeds) − `exponentialVerlet` (2)"
        row = table(first_table(self.lines[self.lines.index("### ensemble, B = 0 T"):]))[key]
        self.assertEqual(row["ε"], "+0.03 ± 0.061")
        self.assertEqual(row["r_c"], "0 ± 0")

    def test_cakes_at_the_earliest_end(self):
        # the runs end at 1 s and 1.1 s: at 1 s every run's last analysis is its
        # final one but for the seeds ending at 1.1 s, whose row at 1 s is the
        # first (0.1 s, eps 0.9); the durations are all 1 s
        self.assertIn("At t = 1 s, the earliest end of these runs (duration: 0):", self.lines)
        row = self.common_rows["`overdamped_1`"]
        self.assertEqual((row["duration"], row["ε"]), ("0", "+0.4"))
        self.assertEqual(self.common_rows["`overdamped_0.25`"]["ε"], "0")

    def test_reference_line(self):
        self.assertIn("Reference `exponentialVerlet`, seed 1: wall time 10 s, duration 1 s, final"
                      " h_c 100 µm, ε 0.500, τ 1.500, r_c 1.00e12 /m².", self.lines)

    def test_rows_in_order(self):
        self.assertEqual(list(self.rows), ["`exponentialVerlet`", "`overdamped_0.25`",
                                           "`overdamped_1`", "sd over 2 seeds (`overdamped_1`)"])
        reference = self.rows["`exponentialVerlet`"]
        self.assertEqual(reference["wall time ratio"], "1")
        self.assertEqual(set(reference.values()) - {"`exponentialVerlet`", "1"}, {"0"})
        self.assertEqual(self.rows["`overdamped_0.25`"]["wall time ratio"], "0.5")

    def test_errors_of_seed_1(self):
        row = self.rows["`overdamped_1`"]
        expected = {"seeds": "1", "wall time ratio": "0.25", "h_c(t)": "2 %", "V(t)": "5 %",
                    "duration": "+10 %", "ε": "+0.02", "ε bulk": "0", "τ": "0",
                    "τ geometric": "0", "r_c": "+10 %", "mean agglomerate": "0",
                    "largest agglomerate": "0"}
        self.assertEqual({k: row[k] for k in expected}, expected)

    def test_scatter_of_two_seeds(self):
        # two seeds a and b: s = |a - b|/sqrt(2); h_c(t) differs by 2e-6 m at every time
        row = self.rows["sd over 2 seeds (`overdamped_1`)"]
        expected = {"seeds": "2", "wall time ratio": "–", "h_c(t)": "1.4 %", "V(t)": "0",
                    "duration": "0", "ε": "0.0071", "r_c": "7.1 %", "largest agglomerate": "0"}
        self.assertEqual({k: row[k] for k in expected}, expected)

    def test_errors_beyond_the_scatter(self):
        self.assertIn("- `overdamped_0.25`: none", self.lines)
        self.assertIn("- `overdamped_1`: duration, ε", self.lines)

    def test_output_file(self):
        with open(self.output) as f:
            written = f.read()
        self.assertEqual(written.splitlines()[2:], self.lines[2:])
        self.assertIn("--output", written.splitlines()[0])


if __name__ == "__main__":
    unittest.main()
