#!/usr/bin/env python3
"""The table of a trade study (tradeStudy): one row per value of the knob,
the cost and the error against the reference value's runs of the same seed.

The runs are WORK/<value>/seed_<k>/ with time.txt (wall, user, system s),
log.<application>, the last time's uniform/magDEM/particles.dat and, for a
filtration model, its table (FLOW_TABLES) and postProcessing/cake/*/
cake.dat and agglomerateSizes.dat.

Cost: the median over the seeds of the wall and CPU (user + system) time,
of the CPU time over the reference's of the same seed, and of the
particle-steps per CPU second (particles x DEM steps / CPU s).
Error, against the reference's run of the same seed, the mean over the seeds:
  - positions: the RMS over the particles (by id) of |x - x_ref| at the end;
  - h_c(t), V(t): the RMS over the reference's times (the range common to
    both) of the run's curve (interpolated) minus the reference's, in % of
    the reference's last value;
  - the cake (postProcessing/cake/*/cake.dat and agglomerateSizes.dat) at
    the latest analysis time common to the run and the reference
    (common_cakes): the porosity eps of the whole deposit and eps_bulk of its
    bulk, the path tortuosity tau and the geometric tau_geo, their
    difference; r_c and E_S (with a field) relative, in %; these signed changes with the 95 % half-width of
    their mean over the seeds (ensembleStats.estimate), paired by seed;
  - sizes W1: the Wasserstein distance of the particle-weighted
    agglomerate-size distributions at that time, in % of the reference's
    mean size (size_distance).
A run that stopped (its diagnosis in stopped.txt) is left out of its
value's row, whose last column names its seed and diagnosis.
The row "seed scatter" is the reference's seed-to-seed standard deviation
(ensembleStats.estimate) of the same quantities: of the cake at the latest
analysis time common to the reference's seeds, and
for h_c(t) and V(t) the RMS over the common times of the curves' standard
deviation, in % of the mean last value; for the sizes, the mean distance
between two seeds' distributions. A value's error below it is not resolved
by the seeds.

Usage: tradeStudyTable.py WORK --entry ENTRY --reference VALUE
"""
import argparse
import glob
import math
import os
import re
import statistics
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ensembleStats import estimate  # noqa: E402


def rows_of(path):
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in f
                if line.strip() and not line.startswith("#")]


def one(pattern):
    found = sorted(glob.glob(pattern))
    return found[0] if found else None


def last_state(run):
    times = [d for d in os.listdir(run) if re.fullmatch(r"[0-9.eE+-]+", d)
             and os.path.isfile(os.path.join(run, d, "uniform", "magDEM", "particles.dat"))]
    latest = max(times, key=float)
    positions = {}
    for row in rows_of(os.path.join(run, latest, "uniform", "magDEM", "particles.dat")):
        positions[int(row[0])] = np.array(row[1:4])
    return positions


def load_run(run):
    with open(os.path.join(run, "time.txt")) as f:
        wall, user, system = (float(x) for x in f.read().split()[-3:])
    log = open(one(os.path.join(run, "log.*Foam")) or one(os.path.join(run, "log.magFiltFoam"))).read()
    particles = int(re.search(r"^magDEM: (\d+) particles in box", log, re.M).group(1))
    steps = int(re.findall(r"^magDEM: t = \S+ s, steps (\d+),", log, re.M)[-1])
    run_data = {"wall": wall, "cpu": user + system, "rate": particles * steps / (user + system),
                "positions": last_state(run)}
    for table_file, height_column in FLOW_TABLES:
        flow = one(os.path.join(run, "postProcessing", table_file))
        if flow:
            table = np.array(rows_of(flow))
            run_data["h_c(t)"] = (table[:, 0], table[:, height_column])
            run_data["V(t)"] = (table[:, 0], table[:, 2])
    cake = one(os.path.join(run, "postProcessing", "cake", "*", "cake.dat"))
    if cake:
        run_data["cake"] = {time_key(row[0]): dict(zip(CAKE_COLUMNS, row)) for row in rows_of(cake)}
        sizes = agglomerate_sizes(os.path.join(os.path.dirname(cake), "agglomerateSizes.dat"))
        for t, histogram in sizes.items():
            if t in run_data["cake"]:
                run_data["cake"][t]["sizes"] = histogram
    return run_data


# cake.dat's columns (doc/userGuide/magDEMProperties.md) that the table compares
CAKE_COLUMNS = ("time", "h_c", "ε", "τ", "r_c", "R_c", "liquid speed", "E_S", "agglomerates",
                "mean agglomerate", "particle mean agglomerate", "largest agglomerate",
                "ε_bulk", "r_c bulk", "τ_geo")


def time_key(t):
    """An analysis time as a key common to runs of other steps (1e-9 s)."""
    return round(t, 9)


def common_cakes(runs):
    """The cake analyses of the runs at the latest analysis time they all
    have. A run ends when its liquid is gone, and at that analysis the last
    beads may still be settling onto the cake (doc/theory/cakeAnalysis.md,
    the deposit); the runs compared end at other times, so their cakes are
    compared at a time common to all (the last analysis before the end of
    the earliest, or the common end)."""
    times = set.intersection(*(set(r["cake"]) for r in runs))
    if not times:
        raise KeyError("no common analysis time")
    t = max(times)
    return [r["cake"][t] for r in runs]


def cake_change(key, relative=False):
    """The change of a cake value against the reference's at their common time."""
    def change(run, ref):
        value, reference = (c[key] for c in common_cakes([run, ref]))
        if not (math.isfinite(value) and math.isfinite(reference)):
            raise KeyError(key + " is not finite")
        return 100.0 * (value - reference) / reference if relative else value - reference
    return change


# the flow model's table (under postProcessing) and its cake height's column;
# the filtrate volume is the third column of both
FLOW_TABLES = [("ruth1D/*/filtration.dat", 4), ("cfd3D/*/flow.dat", 7)]


def agglomerate_sizes(path):
    """{time: {particles per agglomerate: agglomerates}} of the table."""
    sizes = {}
    for t, size, count in rows_of(path):
        sizes.setdefault(time_key(t), {})[int(size)] = count
    return sizes


def size_distance(run, ref):
    """Wasserstein (earth mover's) distance of the particle-weighted
    agglomerate-size distributions, in % of the reference's particle-weighted
    mean size: 100 sum over s of |F(s) - F_ref(s)| / sum s p_ref(s), F(s) the
    fraction of the particles in agglomerates of at most s particles, p(s)
    the fraction in agglomerates of s. A cake of one agglomerate of 650
    particles against one of 690 is 6 % apart (a Kolmogorov-Smirnov
    distance would call them disjoint)."""
    def weights(sizes):
        total = float(sum(s * n for s, n in sizes.items()))
        return {s: s * n / total for s, n in sizes.items()}
    p, p_ref = weights(run), weights(ref)
    distance, f, f_ref = 0.0, 0.0, 0.0
    for s in range(1, max(set(p) | set(p_ref)) + 1):
        f += p.get(s, 0.0)
        f_ref += p_ref.get(s, 0.0)
        distance += abs(f - f_ref)
    return 100.0 * distance / sum(s * w for s, w in p_ref.items())


def curve_error(run, ref):
    """RMS of run - ref over ref's times in the common range, % of ref's last value."""
    (t, y), (t_ref, y_ref) = run, ref
    keep = (t_ref >= max(t[0], t_ref[0])) & (t_ref <= min(t[-1], t_ref[-1]))
    difference = np.interp(t_ref[keep], t, y) - y_ref[keep]
    return 100.0 * math.sqrt(np.mean(difference ** 2)) / abs(y_ref[-1])


def position_error(run, ref):
    ids = sorted(set(run) & set(ref))
    return math.sqrt(sum(float(np.sum((run[i] - ref[i]) ** 2)) for i in ids) / len(ids))


ERRORS = [  # (heading, signed, error of a run against the reference run)
    ("positions RMS [m]", False, lambda r, f: position_error(r["positions"], f["positions"])),
    ("h_c(t) RMS [%]", False, lambda r, f: curve_error(r["h_c(t)"], f["h_c(t)"])),
    ("V(t) RMS [%]", False, lambda r, f: curve_error(r["V(t)"], f["V(t)"])),
    ("Δε", True, cake_change("ε")),
    ("Δε_bulk", True, cake_change("ε_bulk")),
    ("Δτ", True, cake_change("τ")),
    ("Δτ_geo", True, cake_change("τ_geo")),
    ("Δr_c [%]", True, cake_change("r_c", relative=True)),
    ("ΔE_S [%]", True, cake_change("E_S", relative=True)),
    ("sizes W1 [%]", False, lambda r, f: size_distance(*(c["sizes"] for c in common_cakes([r, f])))),
]


def error_cell(errors, signed):
    """The mean over the seeds; a signed change with its 95 % half-width."""
    mean = estimate(errors)
    if signed and math.isfinite(mean.ci95):
        return "{:+.3g} ± {:.2g}".format(mean.mean, mean.ci95)
    return cell(mean.mean)


def curve_scatter(curves):
    """RMS over the first curve's times (common range) of the curves' sd, % of the mean last value."""
    t0 = curves[0][0]
    keep = (t0 >= max(t[0] for t, _ in curves)) & (t0 <= min(t[-1] for t, _ in curves))
    values = np.array([np.interp(t0[keep], t, y) for t, y in curves])
    sd = values.std(axis=0, ddof=1)
    return 100.0 * math.sqrt(np.mean(sd ** 2)) / abs(np.mean([y[-1] for _, y in curves]))


def scatter(references):
    """The reference's seed-to-seed standard deviation, per error column ("" if unknown)."""
    if len(references) < 2:
        return [""] * len(ERRORS)
    cells = ["–"]
    for curve in ("h_c(t)", "V(t)"):
        cells.append(cell(curve_scatter([r[curve] for r in references]))
                     if all(curve in r for r in references) else "–")
    try:
        cakes = common_cakes(references)
    except KeyError:
        return cells + ["–"] * 7
    for key, relative in (("ε", False), ("ε_bulk", False), ("τ", False), ("τ_geo", False),
                          ("r_c", True), ("E_S", True)):
        values = [c.get(key, math.nan) for c in cakes]
        if not all(math.isfinite(v) for v in values):
            cells.append("–")
            continue
        sd = estimate(values).sd
        cells.append(cell(100.0 * sd / abs(statistics.mean(values)) if relative else sd))
    pairs = [(a["sizes"], b["sizes"]) for i, a in enumerate(cakes) for b in cakes[i + 1:]]
    cells.append(cell(statistics.mean(size_distance(a, b) for a, b in pairs)))
    return cells


def seed_of(run):
    return int(run.rsplit("_", 1)[1])


def stopped_reason(run):
    """The diagnosis of a run that stopped (tradeStudy's stopped.txt), or ""."""
    path = os.path.join(run, "stopped.txt")
    return (open(path).read().strip() or "stopped") if os.path.isfile(path) else ""


def stopped_cell(reasons):
    """The seeds that stopped and the first one's diagnosis (shortened)."""
    if not reasons:
        return "–"
    # the case's files named from the case, the table's separator escaped
    first = re.sub(r'"?/\S*/seed_\d+/', '"', reasons[min(reasons)]).replace("|", "/")
    return "seeds {}: {}".format(" ".join(str(s) for s in sorted(reasons)),
                                 first if len(first) <= 200 else first[:197] + "...")


def cell(x):
    return "{:.4g}".format(x)


def value_key(value):
    try:
        return (0, float(value))
    except ValueError:
        return (1, value)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("work")
    parser.add_argument("--entry", required=True)
    parser.add_argument("--reference", required=True)
    args = parser.parse_args()
    runs, stopped = {}, {}
    for value in os.listdir(args.work):
        seeds = sorted(glob.glob(os.path.join(args.work, value, "seed_*")))
        if seeds:
            runs[value] = {seed_of(s): load_run(s) for s in seeds if not stopped_reason(s)}
            stopped[value] = {seed_of(s): stopped_reason(s) for s in seeds if stopped_reason(s)}
    if not runs.get(args.reference):
        sys.exit("tradeStudyTable: no finished runs of the reference value {} in {}".format(
            args.reference, args.work))
    reference = runs[args.reference]
    header = [args.entry, "seeds", "wall s", "CPU s", "CPU / ref", "particle-steps/s"] + \
             [h for h, _, _ in ERRORS] + ["stopped"]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    values = [args.reference] + sorted((v for v in runs if v != args.reference), key=value_key)
    for value in values:
        these = runs[value]
        seeds = sorted(set(these) & set(reference))
        if not seeds:
            print("| {} | 0 |{} {} |".format(value, " – |" * (len(header) - 3),
                                             stopped_cell(stopped[value])))
            continue
        cells = [value + (" (reference)" if value == args.reference else ""), str(len(seeds)),
                 cell(statistics.median(these[s]["wall"] for s in seeds)),
                 cell(statistics.median(these[s]["cpu"] for s in seeds)),
                 cell(statistics.median(these[s]["cpu"] / reference[s]["cpu"] for s in seeds)),
                 cell(statistics.median(these[s]["rate"] for s in seeds))]
        for _, signed, error in ERRORS:
            try:
                errors = [error(these[s], reference[s]) for s in seeds]
                cells.append(cell(0) if value == args.reference else error_cell(errors, signed))
            except KeyError:
                cells.append("–")
        cells.append(stopped_cell(stopped[value]))
        print("| " + " | ".join(cells) + " |")
    print("| seed scatter | {} | | | | | {} | |".format(
        len(reference), " | ".join(scatter([reference[s] for s in sorted(reference)]))))


if __name__ == "__main__":
    main()
