#!/usr/bin/env python3
"""Summarise a stiffness study (runStiffnessStudy): one row per contact
setting, written to PREFIX.csv and PREFIX.md.

The runs are RUNS_DIR/<setting>/seed_<k>/B_0/, <setting> F<F_max> (mode
forceScale, Fauto the scene's automatic scale) or E<E> (mode youngsModulus).
Only finished runs (the log ends with 'End') count. Per setting: F_max (the
contact force scale of the log, the resolved value for Fauto), E, the
automatic DEM time step, the median over the seeds of the DEM steps and of
the wall time of the coupling steps (timing.dat total_s), the largest
overlap over the seeds in % of d, and the mean and the half-width of the
95 % confidence interval over the seeds (ensembleStats.py; nan for one seed)
of the cake values of the last analysis and of the filtration time and the
filtrate volume (the flow model's table, its last row). depositParticles,
the beads the last analysis counts in the cake, shows when beads still
moving at the end are left out of it.

Usage: stiffnessSummary.py RUNS_DIR PREFIX
"""
import glob
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials", "tools"))
from ensembleStats import estimate  # noqa: E402
from postProcessingTables import read_table  # noqa: E402

# (column of the csv, table, its column, markdown heading, scale of the markdown)
QUANTITIES = (
    ("cakeHeight_m", "cake", "cakeHeight_m", "h_c [µm]", 1e6),
    ("porosity", "cake", "porosity", "ε", 1.0),
    ("bulkPorosity", "cake", "bulkPorosity", "ε_bulk", 1.0),
    ("pathTortuosity", "cake", "pathTortuosity", "τ (path)", 1.0),
    ("geometricTortuosity", "cake", "geometricTortuosity", "τ_geo", 1.0),
    ("specificResistance_per_m2", "cake", "specificResistance_per_m2", "r_c [1e13/m²]", 1e-13),
    ("bulkSpecificResistance_per_m2", "cake", "bulkSpecificResistance_per_m2",
     "bulk r_c [1e13/m²]", 1e-13),
    ("depositParticles", "cake", "depositParticles", "N_deposit", 1.0),
    ("filtrationTime_s", "flow", "time_s", "t_f [ms]", 1e3),
    ("filtrateVolume_m3", "flow", "filtrateVolume_m3", "V [pL]", 1e15),
)
FLOW_TABLES = (("ruth1D", "filtration.dat"), ("cfd3D", "flow.dat"))
NUMBER = r"([-+0-9.eE]+)"


def finished(run):
    log = os.path.join(run, "log.magFiltFoam")
    return os.path.isfile(log) and "End" in open(log).read().split()[-3:]


def log_values(run):
    """Time step, force scale, DEM steps and largest overlap (% of d) of a log."""
    text = open(os.path.join(run, "log.magFiltFoam")).read()
    step, scale = re.search(rf"time step {NUMBER} s, contact force scale {NUMBER} N", text).groups()
    steps = re.findall(rf"magDEM: t = {NUMBER} s, steps (\d+)", text)[-1][1]
    overlap = re.findall(rf"allowed overlaps \({NUMBER} % of d", text)[-1]
    return {"timeStep_s": float(step), "forceScale_N": float(scale),
            "demSteps": int(steps), "largestOverlap_pct": float(overlap)}


def flow_table(run):
    for name, file in FLOW_TABLES:
        if glob.glob(os.path.join(run, "postProcessing", name, "*", file)):
            return name, read_table(run, name, file)
    sys.exit(f"{run}: no flow table {FLOW_TABLES}")


def run_values(run):
    """The values of one run: its log, the last cake analysis, the end of
    the filtration and the wall time."""
    values = log_values(run)
    model, flow = flow_table(run)
    tables = {"cake": read_table(run, "cake", "cake.dat"), "flow": flow}
    values["wallTime_s"] = float(read_table(run, model, "timing.dat")["total_s"][-1])
    for name, table, column, _, _ in QUANTITIES:
        values[name] = float(tables[table][column][-1])
    return values


def setting_runs(setting_dir):
    """The finished runs of one setting, seed by seed."""
    runs = glob.glob(os.path.join(setting_dir, "seed_*", "B_0"))
    runs = sorted(runs, key=lambda r: int(os.path.basename(os.path.dirname(r))[5:]))
    return [r for r in runs if finished(r)]


def setting_row(setting, runs):
    values = [run_values(r) for r in runs]
    youngs = setting.startswith("E")
    row = {"setting": setting, "stiffness": "youngsModulus" if youngs else "forceScale",
           "forceScale_N": values[0]["forceScale_N"],
           "youngsModulus_Pa": float(setting[1:]) if youngs else math.nan,
           "timeStep_s": values[0]["timeStep_s"], "seeds": len(values),
           "demSteps_median": float(np.median([v["demSteps"] for v in values])),
           "wallTime_s_median": float(np.median([v["wallTime_s"] for v in values])),
           "largestOverlap_pct_max": max(v["largestOverlap_pct"] for v in values)}
    for name, *_ in QUANTITIES:
        mean, _, ci95, _ = estimate([v[name] for v in values])
        row[f"{name}_mean"], row[f"{name}_ci95"] = mean, ci95
    return row


def stiffness_key(row):
    """Softest first: forceScale by F_max, then youngsModulus by E."""
    return (row["stiffness"] == "youngsModulus", row["youngsModulus_Pa"], row["forceScale_N"])


def study(runs_dir):
    rows = []
    for setting_dir in glob.glob(os.path.join(runs_dir, "*")):
        runs = setting_runs(setting_dir)
        if runs:
            rows.append(setting_row(os.path.basename(setting_dir), runs))
    return sorted(rows, key=stiffness_key)


def columns():
    return (["setting", "stiffness", "forceScale_N", "youngsModulus_Pa", "timeStep_s", "seeds",
             "demSteps_median", "wallTime_s_median", "largestOverlap_pct_max"]
            + [f"{name}_{stat}" for name, *_ in QUANTITIES for stat in ("mean", "ci95")])


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write(",".join(columns()) + "\n")
        for row in rows:
            cells = (v if isinstance(v, str) else f"{v:.8g}" for v in map(row.get, columns()))
            f.write(",".join(cells) + "\n")


def with_interval(mean, ci95, scale):
    text = f"{mean * scale:.4g}"
    return text if math.isnan(ci95) else f"{text} ± {ci95 * scale:.2g}"


def markdown_line(row):
    modulus = "–" if math.isnan(row["youngsModulus_Pa"]) else f"{row['youngsModulus_Pa']:.3g}"
    cells = [row["setting"], f"{row['forceScale_N']:.3g}", modulus, f"{row['timeStep_s']:.3g}",
             str(row["seeds"]), f"{row['demSteps_median']:.4g}", f"{row['wallTime_s_median']:.4g}",
             f"{row['largestOverlap_pct_max']:.3g}"]
    cells += [with_interval(row[f"{name}_mean"], row[f"{name}_ci95"], scale)
              for name, _, _, _, scale in QUANTITIES]
    return "| " + " | ".join(cells) + " |"


def write_markdown(path, rows):
    heads = ["setting", "F_max [N]", "E [Pa]", "Δt [s]", "seeds", "DEM steps", "wall [s]",
             "overlap [% d]"]
    heads += [head for _, _, _, head, _ in QUANTITIES]
    with open(path, "w") as f:
        f.write("| " + " | ".join(heads) + " |\n")
        f.write("|" + "---|" * len(heads) + "\n")
        for row in rows:
            f.write(markdown_line(row) + "\n")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs_dir, prefix = sys.argv[1:]
    rows = study(runs_dir)
    if not rows:
        sys.exit(f"no finished runs in {runs_dir}")
    write_csv(f"{prefix}.csv", rows)
    write_markdown(f"{prefix}.md", rows)


if __name__ == "__main__":
    main()
