#!/usr/bin/env python3
"""Summarise a field study over the loadings of the bed's drag
(ruth1DProps/loading, doc/theory/filtration.md (F3s), (F3c)): a field sweep
of ruth1D runs per loading (runFieldSweep), each summarised as by
sweepSummary.py. Writes SUMMARY.csv (its folder made if need be), one row
per loading and flux density: `loading`, then the columns of sweepSummary.py
(every value as <name>_mean and <name>_ci95 over the seeds, `seeds`, both
B_crit of the loading, ...), and into the folder of SUMMARY.csv the plots

  cakeVsField.png      porosity (whole and bulk), tortuosity (path rule and
                       geometric) and specific resistance against B, mean and
                       95 % interval, a colour per loading
  cakeHeight.png       cake height against time, a colour per B, a line
                       style per loading, a curve per seed
  filtrateVolume.png   filtrate volume against time, likewise
  phaseDiagram.png     sweepSummary.py's structural phase diagram with the
                       runs of every loading, a marker per loading

and prints both B_crit of every loading. --time t takes the cake's values
at the analysis nearest t (sweepSummary.py).

Usage: loadingSummary.py SUMMARY.csv --runs LOADING=RUNS_DIR [--runs ...]
                         [--gradient-per-tesla 1/m] [--time s]
e.g.   loadingSummary.py summary.csv --runs source=runs/source
                         --runs consistent=runs/consistent
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweepSummary import (ERROR_BARS, PROVENANCE, add_critical_fields,  # noqa: E402
                          columns, csv_line, forms_cake, phase_diagram, plot_against_field,
                          plot_seed_curves, provenance_line, save_figure, seeds_note, sweep)

# the provenance columns; the loading is the first column
SETTINGS = [c for c in PROVENANCE if c != "loading"]

# the style of the k-th loading of the command line
COLOURS = ("k", "tab:red", "tab:purple", "tab:brown")
LINE_STYLES = ("-", "--", ":", "-.")
MARKERS = ("o", "s", "^", "D")


def style(k):
    """Colour, line style and marker of the k-th loading."""
    return COLOURS[k % 4], LINE_STYLES[k % 4], MARKERS[k % 4]


def loading_runs(text):
    """LOADING=RUNS_DIR of --runs as (loading, folder)."""
    loading, equals, runs = text.partition("=")
    if not (loading and equals and runs):
        raise argparse.ArgumentTypeError(f"expected LOADING=RUNS_DIR, got '{text}'")
    return loading, runs


def study(runs, gradient, time=None):
    """{loading: (its fields by B as of sweepSummary.sweep, clean-medium velocity)}
    in the order of the command line."""
    loadings = {}
    for loading, runs_dir in runs:
        fields = sweep(runs_dir, time)
        loadings[loading] = (fields, add_critical_fields(fields, gradient))
    return loadings


def write_summary(path, loadings):
    """SUMMARY.csv: `loading`, then sweepSummary.py's columns, a row per loading
    and B; last the provenance of each loading's runs (SETTINGS)."""
    with open(path, "w") as f:
        f.write(",".join(["loading"] + columns() + SETTINGS) + "\n")
        for loading, (fields, _) in loadings.items():
            for field in fields:
                f.write(f"{loading},{csv_line(field['row'])},{provenance_line(fields, SETTINGS)}\n")


def plot_cake_against_field(loadings, path):
    """ε, τ and r_c against B, mean and 95 % interval, a colour per loading."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    panels = [(axes[0], "cake porosity ε", [("porosity", "ε"), ("bulkPorosity", "ε_bulk")]),
              (axes[1], "tortuosity τ", [("tortuosity", "τ (path rule)"),
                                         ("geometricTortuosity", "τ_geo")]),
              (axes[2], "specific resistance r_c [1/m²]", [("specificResistance_per_m2", "r_c")])]
    for ax, label, quantities in panels:
        for k, (loading, (fields, _)) in enumerate(loadings.items()):
            colour = style(k)[0]
            for (key, name), fmt in zip(quantities, ("o-", "s--")):
                plot_against_field(ax, fields, key, fmt=fmt, color=colour, alpha=0.8,
                                   label=f"{loading}: {name}")
        ax.set_xlabel("B [T]")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[2].set_yscale("log")  # r_c spans orders of magnitude over B
    notes = [f"{loading}: {seeds_note(fields)}" for loading, (fields, _) in loadings.items()]
    fig.suptitle("; ".join([ERROR_BARS] + notes), fontsize=9)
    save_figure(fig, path)


def plot_seed_series(loadings, series, scale, ylabel, path):
    """A quantity of every seed against time: a colour per B, a line style
    per loading."""
    fluxes = sorted({f["row"]["B_T"] for fields, _ in loadings.values() for f in fields})
    colour = {B: f"C{k % 10}" for k, B in enumerate(fluxes)}
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (fields, _) in enumerate(loadings.values()):
        for field in fields:
            plot_seed_curves(ax, field, series, scale, color=colour[field["row"]["B_T"]],
                             linestyle=style(k)[1])
    handles = [Line2D([], [], color=colour[B], label=f"B = {B:g} T") for B in fluxes]
    handles += [Line2D([], [], color="k", linestyle=style(k)[1], label=loading)
                for k, loading in enumerate(loadings)]
    ax.set_xlabel("time [ms]")
    ax.set_ylabel(ylabel)
    ax.legend(handles=handles, fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path)


def plot_phase_diagram(loadings, gradient, path):
    """sweepSummary.py's phase diagram (of the first loading's material) with
    the runs of every loading at its clean-medium velocity: filled where a
    cake forms in at least half of the seeds, open where it does not; the
    markers shrink from loading to loading so that all stay visible."""
    fields_all = [f for fields, _ in loadings.values() for f in fields]
    fig, ax = phase_diagram(fields_all[0]["params"], max(f["row"]["B_T"] for f in fields_all),
                            gradient)
    for k, (loading, (fields, clean_speed)) in enumerate(loadings.items()):
        colour, _, marker = style(k)
        size = max(4, 10 - 3 * k)
        for f in fields:
            ax.plot(f["row"]["B_T"], clean_speed, marker, ms=size, color=colour,
                    mfc=colour if forms_cake(f) else "none")
        ax.plot([], [], marker, ms=size, color=colour, label=f"{loading}: cake forms")
        ax.plot([], [], marker, ms=size, color=colour, mfc="none",
                label=f"{loading}: no cake during filtration")
    fig.set_size_inches(9, 4.5)  # the legend beside the diagram, off the runs
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1))
    save_figure(fig, path)


def print_critical_fields(loadings):
    """Both B_crit of every loading, a line each."""
    for loading, (fields, _) in loadings.items():
        row = fields[0]["row"]
        print(f"{loading}: B_crit = {row['Bcrit_simulation_T']:g} T (simulations), "
              f"{row['Bcrit_forceBalance_T']:g} T (force balance)")


def main():
    ap = argparse.ArgumentParser(description="Summary of a field study over loadings.")
    ap.add_argument("summary")
    ap.add_argument("--runs", type=loading_runs, action="append", required=True,
                    metavar="LOADING=RUNS_DIR", help="the field sweep of a loading (repeat)")
    ap.add_argument("--gradient-per-tesla", type=float, default=38.2,
                    help="grad B / B of the apparatus, 1/m")
    ap.add_argument("--time", type=float, default=None,
                    help="the cake values at the analysis nearest this time, s (default: the last)")
    args = ap.parse_args()
    names = [loading for loading, _ in args.runs]
    if len(set(names)) < len(names):
        ap.error(f"a loading given twice: {' '.join(names)}")
    loadings = study(args.runs, args.gradient_per_tesla, args.time)
    folder = os.path.dirname(os.path.abspath(args.summary))
    os.makedirs(folder, exist_ok=True)
    write_summary(args.summary, loadings)
    print(f"wrote {args.summary}")
    print_critical_fields(loadings)
    plot_cake_against_field(loadings, os.path.join(folder, "cakeVsField.png"))
    plot_seed_series(loadings, "cakeSeries", 1e6, "cake height [µm]",
                     os.path.join(folder, "cakeHeight.png"))
    plot_seed_series(loadings, "filtrateSeries", 1e12, "filtrate volume [nl]",
                     os.path.join(folder, "filtrateVolume.png"))
    plot_phase_diagram(loadings, args.gradient_per_tesla, os.path.join(folder, "phaseDiagram.png"))
    print(f"wrote cakeVsField.png cakeHeight.png filtrateVolume.png phaseDiagram.png in {folder}")


if __name__ == "__main__":
    main()
