#!/usr/bin/env python3
"""The table of runForceModelsAuto (doc/tradeoffs.md, "forceModels auto"):
per scene and variant the models dropped, the cost against the full list
(CPU time, CPU time per DEM step and wall time: the median and the range of
the ratios of runs of the same seed and repeat, run one after the other)
and the error of the last cake analysis (h_c, eps, tau, r_c: the mean over
the seeds of the change against the full list's run of the same seed with
the half-width of its 95 % interval, beside the full list's mean and
seed-to-seed standard deviation; ensembleStats.estimate).

Usage: forceModelsAutoTable.py WORK > table.md
"""
import math
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "tutorials", "tools"))
from ensembleStats import estimate  # noqa: E402

MODELS = ["gravity", "drag", "magneticGradient", "vanDerWaals", "doubleLayer", "dipole",
          "contact"]
# (heading, cake.dat column (0: time), scale, format)
CAKE = [("h_c [µm]", 1, 1e6, "{:.2f}"), ("ε", 2, 1.0, "{:.4f}"), ("τ", 3, 1.0, "{:.4f}"),
        ("r_c [1/m²]", 4, 1.0, "{:.3g}")]


def read_run(folder):
    """(wall s, CPU s, the models kept, the last cake row, DEM steps) of a run folder."""
    with open(os.path.join(folder, "time.txt")) as f:
        wall, user, system = (float(x) for x in f.read().split()[-3:])
    with open(os.path.join(folder, "log.magFiltFoam")) as f:
        log = f.read()
    resolved = re.search(r"^forceModels auto resolved: \((.*)\)$", log, re.M)
    kept = resolved.group(1).split() if resolved else MODELS
    steps = int(re.findall(r"^magDEM: t = \S+ s, steps (\d+),", log, re.M)[-1])
    rows = []
    with open(os.path.join(folder, "postProcessing", "cake", "0", "cake.dat")) as f:
        rows = [line.split() for line in f if not line.startswith("#")]
    last = [float(x) for x in rows[-1][:5]]
    return wall, user + system, kept, last, steps


def runs_of(work, scene):
    """{variant: {(seed, repeat): run}}"""
    runs = {}
    for variant in sorted(os.listdir(os.path.join(work, scene))):
        if variant == "base":
            continue
        for seed_dir in os.listdir(os.path.join(work, scene, variant)):
            for repeat_dir in os.listdir(os.path.join(work, scene, variant, seed_dir)):
                key = (int(seed_dir.split("_")[1]), int(repeat_dir.split("_")[1]))
                runs.setdefault(variant, {})[key] = read_run(
                    os.path.join(work, scene, variant, seed_dir, repeat_dir))
    return runs


def ratio_cell(ratios):
    return "{:.3f} [{:.3f}, {:.3f}]".format(statistics.median(ratios), min(ratios), max(ratios))


def scene_rows(scene, runs):
    full = runs["full"]
    seeds = sorted({seed for seed, _ in full})
    spread = [estimate([full[(s, 1)][3][column] * scale for s in seeds]).sd
              for _, column, scale, _ in CAKE]
    rows = []
    for variant in ["full"] + [v for v in sorted(runs) if v != "full"]:
        these = runs[variant]
        pairs = sorted(set(these) & set(full))
        cpu = ratio_cell([these[k][1] / full[k][1] for k in pairs])
        per_step = ratio_cell([these[k][1] / these[k][4] / (full[k][1] / full[k][4]) for k in pairs])
        wall = ratio_cell([these[k][0] / full[k][0] for k in pairs])
        dropped = [m for m in MODELS if m not in these[pairs[0]][2]]
        cells = []
        for (heading, column, scale, fmt), sd in zip(CAKE, spread):
            if variant == "full":
                values = [full[(s, 1)][3][column] * scale for s in seeds]
                cells.append((fmt + " ± " + fmt).format(statistics.mean(values), sd))
            else:
                change = [(these[(s, 1)][3][column] - full[(s, 1)][3][column]) * scale
                          for s in seeds]
                mean_change = estimate(change)
                cells.append("{:+.2g} ± {:.2g}".format(mean_change.mean, mean_change.ci95)
                             if any(change) else "0 (identical)")
        cpu_full = [full[k][1] for k in pairs]
        rows.append([scene, variant, " ".join(dropped) or "–",
                     "{:.2f} [{:.2f}, {:.2f}]".format(statistics.median(cpu_full), min(cpu_full),
                                                      max(cpu_full)) if variant == "full" else "",
                     cpu, per_step, wall] + cells)
    return rows, len(seeds), max(r for _, r in full)


def main(work):
    header = ["scene", "variant", "dropped", "CPU s (full)", "CPU / full", "CPU per step / full",
              "wall / full"] + \
             [h for h, _, _, _ in CAKE]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    notes = []
    for scene in sorted(os.listdir(work)):
        if not os.path.isdir(os.path.join(work, scene)):
            continue
        rows, seeds, repeats = scene_rows(scene, runs_of(work, scene))
        for row in rows:
            print("| " + " | ".join(row) + " |")
        notes.append("{}: {} seeds x {} repeats".format(scene, seeds, repeats))
    print()
    print("Ratios: median [min, max] over the runs of the same seed and repeat. Cake values "
          "(the last analysis of the run): full: mean ± the seed-to-seed standard deviation; "
          "the others: the mean over the seeds of the change against the full list's run of "
          "the same seed ± the half-width of its 95 % interval ("
          + "; ".join(notes) + ").")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
