#!/usr/bin/env python3
"""Summarise a field sweep of ruth1D runs: summary.csv, one row per flux
density, and the plots

  cakeHeight.png        cake height against time, one colour per B, one
                        curve per seed
  cakeVsField.png       porosity, tortuosity, specific resistance and mean
                        agglomerate size against B, mean and 95 % interval
  filtrationCurves.png  extended Ruth law (S20), t/V against V, scaled up to a
                        filter area and suspension volume (--area, --volume)
                        with the seeds' mean kappa and r_c
  phaseDiagram.png      structural phase diagram over (v, B): E_S iso-lines
                        (S19) and the region where the field holds the beads,
                        with the runs of the sweep marked

The runs are those of runFieldSweep: RUNS_DIR/B_<T>/ (one run per B) or
RUNS_DIR/B_<T>/seed_<k>/ (an ensemble of seeds per B). Values are those of
the last analysis of each run (the cake when the liquid is gone). Every
value of a run is reported over the seeds of its B as <name>_mean and
<name>_ci95, the half-width of the 95 % confidence interval of the mean
(ensembleStats.py; nan for one seed), and `seeds` counts them. A cake "forms
during filtration" when it appears before 90 % of the filtration time
(later, the descending liquid surface only sets down beads the field held
up); that flag is reported as the fraction of seeds with its 95 % Wilson
interval. B_crit is reported twice (doc/theory/filtration.md): from the
simulations, the smallest B of the sweep at which a cake forms during
filtration in fewer than half of the seeds; and from the force balance of
the magnetic gradient force against gravity and the Stokes drag at the
clean-medium velocity. phi_m of (S20) uses the force-balance value; it and
filterArea_m2 (the column's cross section) are the same for every seed.

--time t takes the cake's values (those of cake.dat) at the analysis nearest
t instead of the last, e.g. to compare runs that have not all ended; the
filtration values stay those of the end.

Usage: sweepSummary.py RUNS_DIR SUMMARY.csv [--gradient-per-tesla 1/m]
                       [--area m2] [--volume m3] [--time s]
"""
import argparse
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ensembleStats import estimate, fraction  # noqa: E402
from postProcessingTables import (SUMMARY_SETTINGS, key_settings, read_table,  # noqa: E402
                                  summary_settings)

MU0 = 1.25663706212e-6
# the values of one run that are reported as mean and ci95 over the seeds
CAKE_COLUMNS = ("cakeHeight_m", "porosity", "tortuosity", "specificResistance_per_m2", "E_S",
                "meanAgglomerateSize", "bulkPorosity", "bulkSpecificResistance_per_m2",
                "geometricTortuosity", "depositParticles")
QUANTITIES = list(CAKE_COLUMNS) + ["cakeOnset_s", "filtrationTime_s", "filtrateVolume_m3",
                                   "finalFiltrateVelocity_m_per_s", "cakeVolumePerFiltrateVolume"]
FLAG = "cakeFormsDuringFiltration"
ERROR_BARS = "mean and 95 % confidence interval of the mean (none for one seed)"


def entries(path):
    """Scalar entries 'key value;' of an OpenFOAM dictionary, last one wins."""
    text = re.sub(r"//.*", "", open(path).read())
    return {k: float(v) for k, v in re.findall(r"(\w+)\s+([-+0-9.eE]+)\s*;", text)}


def langevin(B, saturation, chi0, rho):
    x = 3.0 * chi0 * (B / MU0) / (rho * saturation)
    return saturation * (1.0 / math.tanh(x) - 1.0 / x) if x > 1e-6 else saturation * x / 3.0


def magnetisation(p, B):
    return langevin(B, p["saturation"], p["initialSusceptibility"], p["solidDensity"])


def bead_diameter(p):
    """The bead diameter of the force balance: particles/diameter, or of a
    particles/distribution its median (lognormal) or mean (normal); nan for
    a tabulated one (doc/models/polydispersity.md)."""
    for key in ("diameter", "median", "mean"):
        if key in p:
            return p[key]
    return math.nan


def holding_speed(p, B, gradient_per_tesla):
    """Liquid speed at which the magnetic force balances drag and gravity:
    rho_s M(B) gradB = 18 eta v / d^2 + (rho_s - rho_l) g (per particle volume)."""
    lift = p["solidDensity"] * magnetisation(p, B) * gradient_per_tesla * B
    weight = (p["solidDensity"] - p["liquidDensity"]) * 9.81
    return max(0.0, (lift - weight) * bead_diameter(p) ** 2 / (18.0 * p["viscosity"]))


def critical_field(p, speed, gradient_per_tesla):
    """Smallest B whose holding speed reaches the liquid speed (inf above 100 T)."""
    holds = lambda B: holding_speed(p, B, gradient_per_tesla) >= speed
    if math.isnan(bead_diameter(p)):
        return math.nan
    if not holds(100.0):
        return math.inf
    lo, hi = 0.0, 100.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if holds(mid) else (mid, hi)
    return hi


def structuring(p, v, B):
    m = magnetisation(p, B)
    return math.inf if m <= 0 else 432 * p["viscosity"] * v / (MU0 * p["solidDensity"] ** 2 * m ** 2 * bead_diameter(p))


def filter_area(flow):
    """Cross section of the column: filtrate volume per descent of the liquid
    surface between the first and the last row (nan without a descent)."""
    descent = flow["liquidSurface_m"][0] - flow["liquidSurface_m"][-1]
    volume = flow["filtrateVolume_m3"][-1] - flow["filtrateVolume_m3"][0]
    return volume / descent if descent > 0 else math.nan


def run_summary(run, time=None):
    """The values of one run; the cake's at its last analysis, or at the
    analysis nearest a time [s]."""
    cake = read_table(run, "cake", "cake.dat")
    flow = read_table(run, "ruth1D", "filtration.dat")
    onsets = flow["time_s"][flow["cakeHeight_m"] > 0]
    area = filter_area(flow)
    volume = flow["filtrateVolume_m3"][-1]
    k = -1 if time is None else int(np.abs(cake["time_s"] - time).argmin())
    summary = {key: cake[key][k] for key in CAKE_COLUMNS}
    summary.update({
        "cakeOnset_s": onsets[0] if len(onsets) else math.inf,
        "filtrationTime_s": flow["time_s"][-1],
        "filtrateVolume_m3": volume,
        "finalFiltrateVelocity_m_per_s": flow["filtrateVelocity_m_per_s"][-1],
        "cakeVolumePerFiltrateVolume": summary["cakeHeight_m"] * area / volume if volume > 0 else 0.0,
        "filterArea_m2": area,
        "params": entries(os.path.join(run, "constant", "magDEMProperties")),
        "settings": key_settings(run, "ruth1D", "filtration.dat"),
        "cakeSeries": (cake["time_s"], cake["cakeHeight_m"]),
        "filtrateSeries": (flow["time_s"], flow["filtrateVolume_m3"]),
    })
    summary[FLAG] = summary["cakeOnset_s"] < 0.9 * summary["filtrationTime_s"]
    return summary


def seed_runs(field_dir):
    """The runs of one flux density: its seed_<k>/ folders, or the folder itself."""
    seeds = glob.glob(os.path.join(field_dir, "seed_*"))
    return sorted(seeds, key=lambda d: int(os.path.basename(d)[5:])) if seeds else [field_dir]


def field_ensemble(field_dir, time=None):
    """The flux density, the runs' summaries and their statistics."""
    runs = [run_summary(run, time) for run in seed_runs(field_dir)]
    row = {"B_T": runs[0]["params"]["B"], "seeds": len(runs)}
    for key in QUANTITIES:
        mean, _, ci95, _ = estimate([r[key] for r in runs])
        row[f"{key}_mean"], row[f"{key}_ci95"] = mean, ci95
    flags = fraction([r[FLAG] for r in runs])
    row[f"{FLAG}_fraction"], row[f"{FLAG}_low95"], row[f"{FLAG}_high95"] = flags[:3]
    row["filterArea_m2"] = runs[0]["filterArea_m2"]
    return {"row": row, "runs": runs, "params": runs[0]["params"]}


def sweep(runs_dir, time=None):
    """The ensembles of every B_<T>/ of a sweep, by B."""
    fields = [field_ensemble(d, time) for d in glob.glob(os.path.join(runs_dir, "B_*"))]
    if not fields:
        raise SystemExit(f"no runs in {runs_dir}")
    return sorted(fields, key=lambda f: f["row"]["B_T"])


def forms_cake(field):
    """Whether a cake forms during filtration in at least half of the seeds."""
    return field["row"][f"{FLAG}_fraction"] >= 0.5


def add_critical_fields(fields, gradient):
    """phi_m and both B_crit (module docstring) in every row; returns the
    clean-medium velocity."""
    p = fields[0]["params"]
    clean_speed = p["pressureDifference"] / (p["viscosity"] * p["mediumResistance"])
    b_crit = critical_field(p, clean_speed, gradient)
    held = [f["row"]["B_T"] for f in fields if not forms_cake(f)]
    for f in fields:
        row = f["row"]
        row["phi_m"] = 1.0 if not math.isfinite(b_crit) else \
            max(0.0, 1.0 - (row["B_T"] * magnetisation(p, row["B_T"])) / (b_crit * magnetisation(p, b_crit)))
        row["Bcrit_simulation_T"] = min(held) if held else math.inf
        row["Bcrit_forceBalance_T"] = b_crit
    return clean_speed


def columns():
    return (["B_T", "seeds"] + [f"{key}_{stat}" for key in QUANTITIES for stat in ("mean", "ci95")]
            + [f"{FLAG}_{stat}" for stat in ("fraction", "low95", "high95")]
            + ["filterArea_m2", "phi_m", "Bcrit_simulation_T", "Bcrit_forceBalance_T"])


PROVENANCE = list(SUMMARY_SETTINGS)


def provenance_line(fields, names=PROVENANCE):
    """The last columns of summary.csv, the same in every row: the
    postProcessingTables.summary_settings of all the runs."""
    values = summary_settings([r["settings"] for f in fields for r in f["runs"]])
    return ",".join(values[c] for c in names)


def csv_line(row):
    """The values of columns() of a row, as a line of summary.csv."""
    return ",".join(f"{float(row[c]):.8g}" for c in columns())


def write_summary(path, fields):
    with open(path, "w") as f:
        f.write(",".join(columns() + PROVENANCE) + "\n")
        for field in fields:
            f.write(f"{csv_line(field['row'])},{provenance_line(fields)}\n")


def save_figure(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_seed_curves(ax, field, series, scale, **style):
    """One curve per seed of a flux density: the runs' series (time, value),
    time in ms and the value times scale; only the first curve is labelled."""
    for run in field["runs"]:
        t, value = run[series]
        ax.plot(t * 1e3, value * scale, alpha=0.6, **style)
        style.pop("label", None)


def plot_cake_heights(fields):
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, field in enumerate(fields):
        plot_seed_curves(ax, field, "cakeSeries", 1e6, color=f"C{k % 10}",
                         label=f"B = {field['row']['B_T']:g} T")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("cake height [µm]")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, "cakeHeight.png")


def plot_against_field(ax, fields, key, **style):
    """Mean and 95 % interval (none where it is not known) of a quantity against B."""
    B = [f["row"]["B_T"] for f in fields]
    mean = [f["row"][f"{key}_mean"] for f in fields]
    ci95 = [np.nan_to_num(f["row"][f"{key}_ci95"]) for f in fields]
    ax.errorbar(B, mean, yerr=ci95, capsize=3, **style)


def seeds_note(fields):
    """The numbers of seeds per B of a sweep."""
    return f"seeds per B: {', '.join(map(str, sorted({f['row']['seeds'] for f in fields})))}"


def plot_cake_against_field(fields):
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    for ax, key, label in [(axes[0, 0], "porosity", "cake porosity ε"),
                           (axes[0, 1], "tortuosity", "tortuosity τ"),
                           (axes[1, 0], "specificResistance_per_m2", "specific resistance r_c [1/m²]"),
                           (axes[1, 1], "meanAgglomerateSize", "mean agglomerate size [particles]")]:
        plot_against_field(ax, fields, key, fmt="o-")
        ax.set_xlabel("B [T]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.suptitle(f"{ERROR_BARS}; {seeds_note(fields)}", fontsize=9)
    save_figure(fig, "cakeVsField.png")


def plot_filtration_curves(fields, area, volume):
    """(S20) scaled up with kappa (cake volume per filtrate volume) and r_c
    of the simulations, the seeds' means."""
    fig, ax = plt.subplots(figsize=(6, 4))
    V = np.linspace(volume / 100, volume, 100)
    for field in fields:
        row, p = field["row"], field["params"]
        t_over_v = (p["viscosity"] * row["cakeVolumePerFiltrateVolume_mean"]
                    * row["specificResistance_per_m2_mean"] * row["phi_m"] * V
                    / (2 * area ** 2 * p["pressureDifference"])
                    + p["viscosity"] * p["mediumResistance"] / (area * p["pressureDifference"]))
        ax.plot(V * 1e3, t_over_v, label=f"B = {row['B_T']:g} T")
    ax.set_xlabel("filtrate volume V [l]")
    ax.set_ylabel("t / V [s/m³]")
    ax.set_title(f"scale-up: A = {area:g} m²")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, "filtrationCurves.png")


def phase_diagram(p, b_largest, gradient):
    """The structural phase diagram over (v, B) up to beyond the largest B of
    the runs, without the runs: figure and axes."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    b_axis = np.linspace(1e-3, max(0.12, 1.2 * b_largest), 200)
    v_axis = np.logspace(-5, -1, 200)
    es = np.array([[structuring(p, v, b) for b in b_axis] for v in v_axis])
    cs = ax.contour(b_axis, v_axis, es, levels=[1, 10], colors=["tab:blue", "tab:orange"])
    ax.clabel(cs, fmt={1: "E_S = 1", 10: "E_S = 10"})
    hold = [holding_speed(p, b, gradient) for b in b_axis]
    ax.fill_between(b_axis, 1e-5, np.maximum(hold, 1e-5), color="tab:green", alpha=0.2,
                    label="field holds the beads (no cake)")
    ax.set_yscale("log")
    ax.set_xlabel("B [T]")
    ax.set_ylabel("filtrate velocity v [m/s]")
    ax.set_title(f"grad B = {gradient:g} 1/m · B; ordered below E_S = 1, unstructured above 10", fontsize=9)
    return fig, ax


def plot_phase_diagram(fields, clean_speed, gradient):
    """The phase diagram with the runs of the sweep; a run marks a cake when
    it forms in at least half of the seeds."""
    fig, ax = phase_diagram(fields[0]["params"], max(f["row"]["B_T"] for f in fields), gradient)
    for f in fields:
        ax.plot(f["row"]["B_T"], clean_speed, "ko" if forms_cake(f) else "kx")
    ax.plot([], [], "ko", label="run: cake forms")
    ax.plot([], [], "kx", label="run: no cake during filtration")
    ax.legend(fontsize=8, loc="lower right")
    save_figure(fig, "phaseDiagram.png")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("summary")
    ap.add_argument("--gradient-per-tesla", type=float, default=38.2,
                    help="grad B / B of the apparatus, 1/m")
    ap.add_argument("--area", type=float, default=0.01, help="filter area of the scale-up, m^2")
    ap.add_argument("--volume", type=float, default=1e-3, help="filtrate volume of the scale-up, m^3")
    ap.add_argument("--time", type=float, default=None,
                    help="the cake values at the analysis nearest this time, s (default: the last)")
    args = ap.parse_args()
    fields = sweep(args.runs, args.time)
    clean_speed = add_critical_fields(fields, args.gradient_per_tesla)
    write_summary(args.summary, fields)
    row = fields[0]["row"]
    print(f"wrote {args.summary}: B_crit = {row['Bcrit_simulation_T']:g} T (simulations), "
          f"{row['Bcrit_forceBalance_T']:g} T (force balance)")
    plot_cake_heights(fields)
    plot_cake_against_field(fields)
    plot_filtration_curves(fields, args.area, args.volume)
    plot_phase_diagram(fields, clean_speed, args.gradient_per_tesla)
    print("wrote cakeHeight.png cakeVsField.png filtrationCurves.png phaseDiagram.png")


if __name__ == "__main__":
    main()
