#!/usr/bin/env python3
"""Compare the models run on the same scene at the same flux densities:
ruth1D with the source's loading (ruth1D), ruth1D with the load-consistent
loading (ruth1Dconsistent) and cfd3D, in RUNS_DIR/<model>/B_<T>/ (one run)
or RUNS_DIR/<model>/B_<T>/seed_<k>/ (an ensemble of seeds). COMPARISON.csv
has one row per model and field at the runs' final state: `seeds` (the runs
that went to the end), `stopped` (the runs whose log does not end with
'End', e.g. unstable: named on stderr and left out), then every value as
<name>_mean and <name>_ci95, the half-width of the 95 % confidence interval
of the mean over the seeds (ensembleStats.py; nan for one seed), last the
provenance of the runs (postProcessingTables.summary_settings).
differences.csv has one row per model other than cfd3D and field: the model's
value minus cfd3D's, seed by seed (the runs of one seed
start from the same particles), as <name>_diff_mean and <name>_diff_ci95
over the seeds both ran to the end; a paired difference, whose interval
leaves out the scatter the two models share. The plots:

  history_B_<T>.png  cake height, filtrate velocity, porosity, tortuosity
                     (path rule of the cake analysis; hydraulic, of the
                     resolved flow, for cfd3D only), specific resistance and
                     filtrate volume against time, every model, a curve per
                     seed, one field
  wallTime.png       mean wall time of the coupling steps per model and
                     field, split into its stages (DEM, mapping, liquid
                     solve, analysis for cfd3D; DEM, flow model for ruth1D),
                     with cfd3D/ruth1D

The cake values (h_c, eps, tau, r_c, E_S, agglomerates) are those of the
cakeAnalysis function object (postProcessing/cake/), the same analysis for
both models; the filtrate velocity is the model's (ruth1D: the Ruth law,
cfd3D: the superficial velocity through the medium). ruth1D resolves no flow:
its hydraulic tortuosity is written as nan (not available). A ruth1D run
must name the loading of its model in filtration.dat ('# loading ...').

wallTime_s is the wall time of the coupling steps (DEM and flow model, the
total of postProcessing/<model>/<start>/timing.dat; wallTimePerStep_s per
coupling step); start-up, function objects and output are outside it.
runClockTime_s and runCpuTime_s are the ClockTime and ExecutionTime of the
whole run from log.magFiltFoam (CPU time depends less on other jobs on the
machine).

Usage: compareFlowModels.py RUNS_DIR COMPARISON.csv
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from ensembleStats import estimate  # noqa: E402
from postProcessingTables import (SUMMARY_SETTINGS, key_settings, read_table,  # noqa: E402
                                  summary_settings, table_files)
from sweepSummary import seed_runs  # noqa: E402

MODELS = ("ruth1D", "ruth1Dconsistent", "cfd3D")
# the flow model of each model and, for ruth1D, its loading
FLOW_MODEL = {"ruth1D": "ruth1D", "ruth1Dconsistent": "ruth1D", "cfd3D": "cfd3D"}
LOADING = {"ruth1D": "source", "ruth1Dconsistent": "consistent"}
# the flow model's table and its column of the filtrate (superficial) velocity
FLOW_TABLE = {
    "ruth1D": ("filtration.dat", "filtrateVelocity_m_per_s"),
    "cfd3D": ("flow.dat", "superficialVelocity_m_per_s"),
}
STAGES = ("DEM", "mapping", "solve", "analysis", "flowModel")
# the stages that make up a model's wall time (timing.dat)
MODEL_STAGES = {"ruth1D": ("DEM", "flowModel"), "cfd3D": ("DEM", "mapping", "solve", "analysis")}
STAGE_COLOURS = dict(zip(STAGES, ("C0", "C1", "C2", "C3", "C4")))
MODEL_COLOURS = {"ruth1D": "C0", "ruth1Dconsistent": "C2", "cfd3D": "C1"}
# the values of a run, each reported as <name>_mean and <name>_ci95
QUANTITIES = [
    "cakeHeight_m", "filtrateVelocity_m_per_s", "porosity",
    "tortuosityPath", "tortuosityHydraulic", "specificResistance_per_m2", "wallTime_s",
    "time_s", "filtrateVolume_m3", "E_S", "meanAgglomerateSize",
    "couplingSteps", "wallTimePerStep_s",
] + [f"{stage}_s" for stage in STAGES] + ["runClockTime_s", "runCpuTime_s", "bulkPorosity",
                                          "tortuosityGeometric", "depositParticles"]
COLUMNS = (["model", "B_T", "seeds", "stopped"]
           + [f"{q}_{s}" for q in QUANTITIES for s in ("mean", "ci95")] + list(SUMMARY_SETTINGS))
# the values compared seed by seed with cfd3D (differences.csv)
DIFFERENCES = ["time_s", "cakeHeight_m", "filtrateVelocity_m_per_s", "porosity", "bulkPorosity",
               "tortuosityPath", "tortuosityGeometric", "specificResistance_per_m2",
               "filtrateVolume_m3", "depositParticles"]
DIFFERENCE_COLUMNS = ["model", "reference", "B_T", "seeds"] + [
    f"{q}_diff_{s}" for q in DIFFERENCES for s in ("mean", "ci95")]


def field_dirs(runs_dir):
    """(model, B, directory of the field) of every model and field, by model then B."""
    found = []
    for model in MODELS:
        dirs = glob.glob(os.path.join(runs_dir, model, "B_*"))
        for d in sorted(dirs, key=lambda d: float(os.path.basename(d)[2:])):
            found.append((model, float(os.path.basename(d)[2:]), d))
    if not found:
        sys.exit(f"no runs {runs_dir}/<{'|'.join(MODELS)}>/B_<T>/")
    return found


def check_loading(model, case):
    """Exits unless a ruth1D run names the loading of its model."""
    if model not in LOADING:
        return
    with open(table_files(case, "ruth1D", "filtration.dat")[0]) as f:
        named = [line.split()[2] for line in f if line.startswith("# loading ")]
    if named != [LOADING[model]]:
        sys.exit(f"{case}: model {model} needs loading {LOADING[model]}, the run names {named}")


def run_times(case):
    """(ClockTime, ExecutionTime) of the last step in log.magFiltFoam [s]: the
    whole run's wall and CPU time (nan without a log)."""
    log = os.path.join(case, "log.magFiltFoam")
    found = re.findall(r"ExecutionTime = (\S+) s  ClockTime = (\S+) s",
                       open(log).read()) if os.path.exists(log) else []
    if not found:
        return math.nan, math.nan
    cpu, clock = found[-1]
    return float(clock), float(cpu)


def read_run(model, case):
    """The run's final values and its histories."""
    check_loading(model, case)
    flow_model = FLOW_MODEL[model]
    cake = read_table(case, "cake", "cake.dat")
    flow_file, velocity_column = FLOW_TABLE[flow_model]
    flow = read_table(case, flow_model, flow_file)
    timing = read_table(case, flow_model, "timing.dat")
    hydraulic = flow["hydraulicTortuosity"] if flow_model == "cfd3D" else None

    stage_seconds = {s: timing[f"{s}_s"][-1] if f"{s}_s" in timing else math.nan for s in STAGES}
    if flow_model == "cfd3D":
        # the flow model's share: everything but the DEM
        stage_seconds["flowModel"] = timing["total_s"][-1] - stage_seconds["DEM"]
    clock, cpu = run_times(case)
    values = {
        "cakeHeight_m": cake["cakeHeight_m"][-1],
        "filtrateVelocity_m_per_s": flow[velocity_column][-1],
        "porosity": cake["porosity"][-1],
        "tortuosityPath": cake["pathTortuosity"][-1],
        "tortuosityHydraulic": hydraulic[-1] if hydraulic is not None else math.nan,
        "specificResistance_per_m2": cake["specificResistance_per_m2"][-1],
        "wallTime_s": timing["total_s"][-1],
        "time_s": flow["time_s"][-1],
        "filtrateVolume_m3": flow["filtrateVolume_m3"][-1],
        "E_S": cake["E_S"][-1],
        "meanAgglomerateSize": cake["meanAgglomerateSize"][-1],
        "couplingSteps": len(timing["time_s"]),
        "wallTimePerStep_s": timing["total_s"][-1] / len(timing["time_s"]),
        "runClockTime_s": clock,
        "runCpuTime_s": cpu,
        "bulkPorosity": cake["bulkPorosity"][-1],
        "tortuosityGeometric": cake["geometricTortuosity"][-1],
        "depositParticles": cake["depositParticles"][-1],
    }
    values.update({f"{s}_s": v for s, v in stage_seconds.items()})
    history = {
        "cake": cake, "flow": flow, "velocity": flow[velocity_column], "hydraulic": hydraulic,
    }
    return values, history


def stopped(case):
    """True if the run's log.magFiltFoam exists and does not end with 'End'
    (it stopped early, e.g. unstable)."""
    log = os.path.join(case, "log.magFiltFoam")
    if not os.path.exists(log):
        return False
    lines = [line.strip() for line in open(log) if line.strip()]
    return not lines or lines[-1] != "End"


def field_ensemble(model, B, field_dir):
    """The row of one model and field, mean and ci95 over the seeds that ran
    to the end, their values by seed folder and their histories; None if
    none did."""
    cases = seed_runs(field_dir)
    for case in filter(stopped, cases):
        print(f"{case}: the run stopped early (see its log.magFiltFoam), left out",
              file=sys.stderr)
    finished = [case for case in cases if not stopped(case)]
    if not finished:
        return None, {}, []
    runs = [read_run(model, case) for case in finished]
    row = {"model": model, "B_T": B, "seeds": len(runs), "stopped": len(cases) - len(runs)}
    for key in QUANTITIES:
        mean, _, ci95, _ = estimate([values[key] for values, _ in runs])
        row[f"{key}_mean"], row[f"{key}_ci95"] = mean, ci95
    flow_model = FLOW_MODEL[model]
    row.update(summary_settings([key_settings(case, flow_model, FLOW_TABLE[flow_model][0])
                                 for case in finished]))
    by_seed = {os.path.basename(case): values for case, (values, _) in zip(finished, runs)}
    return row, by_seed, [history for _, history in runs]


def paired_differences(values, reference="cfd3D"):
    """Rows of DIFFERENCE_COLUMNS: each model minus the reference model at
    every field, seed by seed (the same initial state), mean and ci95 over
    the seeds both ran to the end. values: {(model, B): {seed: values}}."""
    rows = []
    for (model, B), seeds in values.items():
        ref = values.get((reference, B), {})
        common = sorted(set(seeds) & set(ref))
        if model == reference or not common:
            continue
        row = {"model": model, "reference": reference, "B_T": B, "seeds": len(common)}
        for key in DIFFERENCES:
            mean, _, ci95, _ = estimate([seeds[k][key] - ref[k][key] for k in common])
            row[f"{key}_diff_mean"], row[f"{key}_diff_ci95"] = mean, ci95
        rows.append(row)
    return rows


def write_csv(rows, path, columns):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([row[c] if isinstance(row[c], (str, int)) else f"{row[c]:.8g}"
                             for c in columns])
    print(f"wrote {path}")


def plot_history(axes, model, h, label):
    """One run's histories on the six panels, labelled if label."""
    tc, tf = h["cake"]["time_s"] * 1e3, h["flow"]["time_s"] * 1e3
    style = {"color": MODEL_COLOURS[model], "lw": 1}
    name = lambda text: text if label else None
    axes[0, 0].plot(tc, h["cake"]["cakeHeight_m"] * 1e6, label=name(model), **style)
    axes[0, 1].plot(tf, h["velocity"], label=name(model), **style)
    axes[0, 2].plot(tc, h["cake"]["porosity"], label=name(model), **style)
    axes[1, 0].plot(tc, h["cake"]["tortuosity"], label=name(f"{model}, path rule"), **style)
    if h["hydraulic"] is not None:
        axes[1, 0].plot(tf, h["hydraulic"], "--", label=name(f"{model}, hydraulic"), **style)
    axes[1, 1].plot(tc, h["cake"]["specificResistance_per_m2"], label=name(model), **style)
    axes[1, 2].plot(tf, h["flow"]["filtrateVolume_m3"] * 1e12, label=name(model), **style)


def plot_histories(B, runs, out):
    """runs: {model: [history of every seed]} at one field."""
    fig, axes = plt.subplots(2, 3, figsize=(14, 7))
    panels = [
        (axes[0, 0], "cake height h_c [µm]"),
        (axes[0, 1], "filtrate velocity v∞ [m/s]"),
        (axes[0, 2], "cake porosity ε"),
        (axes[1, 0], "tortuosity τ"),
        (axes[1, 1], "specific resistance r_c [1/m²]"),
        (axes[1, 2], "filtrate volume V [nl]"),
    ]
    for model, seeds in runs.items():
        for k, h in enumerate(seeds):
            plot_history(axes, model, h, k == 0)
    for ax, label in panels:
        ax.set_xlabel("time [ms]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(f"{', '.join(runs)} from the same initial states, a curve per seed, B = {B:g} T")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def row_means(row):
    """The model, the field and the mean of every value of a row."""
    return {"model": row["model"], "B_T": row["B_T"],
            **{key: row[f"{key}_mean"] for key in QUANTITIES}}


def plot_wall_times(rows, out):
    """Left: mean wall time of every model and field over its seeds,
    cfd3D/ruth1D per field (total and per coupling step; wall and CPU time).
    Right: every stage, log scale."""
    rows = [row_means(r) for r in rows]
    fields = sorted({r["B_T"] for r in rows})
    runs = [(B, m, r) for B in fields for m in MODELS for r in rows
            if r["B_T"] == B and r["model"] == m]
    x = [k + 0.5 * fields.index(B) for k, (B, _, _) in enumerate(runs)]
    labels = [f"{m}\nB = {B:g} T" for B, m, _ in runs]
    fig, (total, split) = plt.subplots(1, 2, figsize=(6 + 2.6 * len(fields), 4.4))

    total.bar(x, [r["wallTime_s"] for _, _, r in runs],
              color=[MODEL_COLOURS[m] for _, m, _ in runs])
    for B in fields:
        at = {m: r for b, m, r in runs if b == B}
        if not {"ruth1D", "cfd3D"} <= at.keys():
            continue
        ratio = lambda key: at["cfd3D"][key] / at["ruth1D"][key]
        per_step_cpu = ((at["cfd3D"]["runCpuTime_s"] / at["cfd3D"]["couplingSteps"])
                        / (at["ruth1D"]["runCpuTime_s"] / at["ruth1D"]["couplingSteps"]))
        centre = sum(xk for xk, (b, _, _) in zip(x, runs) if b == B) / len(at)
        total.text(centre, 1.02 * max(r["wallTime_s"] for r in at.values()),
                   f"cfd3D/ruth1D\nwall {ratio('wallTime_s'):.2f}, CPU {ratio('runCpuTime_s'):.2f}\n"
                   f"per step: wall {ratio('wallTimePerStep_s'):.2f}, CPU {per_step_cpu:.2f}",
                   ha="center", fontsize="small")
    total.set_ylim(0, 1.35 * max(r["wallTime_s"] for r in rows))
    total.set_ylabel("wall time of the coupling steps [s], mean over the seeds")

    width = 0.8 / len(STAGES)
    for k, stage in enumerate(STAGES):
        split.bar([xk + (k - (len(STAGES) - 1) / 2) * width for xk in x],
                  [r[f"{stage}_s"] if stage in MODEL_STAGES[FLOW_MODEL[m]] else 0 for _, m, r in runs],
                  width, color=STAGE_COLOURS[stage], label=stage)
    split.set_yscale("log")
    split.set_ylim(top=50 * max(r["DEM_s"] for r in rows))
    split.set_ylabel("wall time of the stage [s]")
    split.legend(fontsize="small", ncol=len(STAGES), loc="upper center")
    for ax in (total, split):
        ax.set_xticks(x)
        ax.set_xticklabels(labels)
        ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs")
    parser.add_argument("csv")
    args = parser.parse_args()
    rows, values, histories = [], {}, {}
    for model, B, field_dir in field_dirs(args.runs):
        row, by_seed, seeds = field_ensemble(model, B, field_dir)
        if row is not None:
            rows.append(row)
            values[(model, B)] = by_seed
            histories.setdefault(B, {})[model] = seeds
    write_csv(rows, args.csv, COLUMNS)
    out_dir = os.path.dirname(os.path.abspath(args.csv))
    write_csv(paired_differences(values), os.path.join(out_dir, "differences.csv"),
              DIFFERENCE_COLUMNS)
    for B, runs in histories.items():
        plot_histories(B, runs, os.path.join(out_dir, f"history_B_{B:g}.png"))
    plot_wall_times(rows, os.path.join(out_dir, "wallTime.png"))


if __name__ == "__main__":
    main()
