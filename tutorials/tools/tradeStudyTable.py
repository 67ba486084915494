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
  - positions: the RMS over the particles (by id) of |x - x_ref| in the
    last written state of each (the runs' ends, which may differ);
  - h_c(t), V(t): the RMS over the reference's times (the range common to
    both) of the run's curve (interpolated) minus the reference's, in % of
    the reference's last value;
  - the cake (cake.dat, agglomerateSizes.dat) at the latest analysis time
    common to the run and the reference (common_cakes): the porosity eps of
    the whole deposit and eps_bulk of its bulk, the tortuosity tau of r_c
    (the rule of cakeAnalysisProps/resistanceTortuosity) and the geometric
    tau_geo, their difference; r_c and E_S (with a field) relative, in %;
    these signed changes with the 95 % half-width of their mean over the
    seeds (ensembleStats.estimate), paired by seed;
  - sizes W1: the Wasserstein distance of the particle-weighted
    agglomerate-size distributions at that time, in % of the reference's
    mean size (size_distance).
A run that stopped (its diagnosis in stopped.txt) or did not finish (no
time.txt) is left out of its value's row, whose last column names its seed
and why. A value whose error cannot be formed (no common analysis time, a
zero r_c, a missing table) has "–" in that column.
The row "seed scatter" is the reference's seed-to-seed standard deviation
(ensembleStats.estimate) of the same quantities: of the cake at the latest
analysis time common to the reference's seeds, and for h_c(t) and V(t) the
RMS over the common times of the curves' standard deviation, in % of the
mean last value; for the sizes, the mean distance between two seeds'
distributions. A value's error below it is not resolved by the seeds.

Usage: tradeStudyTable.py WORK --entry ENTRY --reference NAME
                          [--values NAME ...] [--seeds N]
(--values and --seeds: only these runs; by default every WORK/*/seed_*)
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

# an error that cannot be formed for a run: its cell is "–"
NOT_FORMED = (KeyError, ValueError, ZeroDivisionError, OSError)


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


# the flow model's table (under postProcessing) and its cake height's column;
# the filtrate volume is the third column of both
FLOW_TABLES = [("ruth1D/*/filtration.dat", 4), ("cfd3D/*/flow.dat", 7)]

# cake.dat's columns (their names: the header written by
# src/couplingLib/functionObjects/cakeAnalysis/cakeAnalysisFunctionObject.C)
CAKE_COLUMNS = ("time", "h_c", "ε", "τ", "r_c", "R_c", "liquid speed", "E_S", "agglomerates",
                "mean agglomerate", "particle mean agglomerate", "largest agglomerate",
                "ε_bulk", "r_c bulk", "τ_geo")


def load_run(run):
    with open(os.path.join(run, "time.txt")) as f:
        wall, user, system = (float(x) for x in f.read().split()[-3:])
    with open(one(os.path.join(run, "log.*Foam"))) as f:
        log = f.read()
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
        sizes_table = os.path.join(os.path.dirname(cake), "agglomerateSizes.dat")
        if os.path.isfile(sizes_table):
            for t, histogram in agglomerate_sizes(sizes_table).items():
                if t in run_data["cake"]:
                    run_data["cake"][t]["sizes"] = histogram
    return run_data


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


def curve_scatter(curves):
    """RMS over the first curve's times (common range) of the curves' sd, % of the mean last value."""
    t0 = curves[0][0]
    keep = (t0 >= max(t[0] for t, _ in curves)) & (t0 <= min(t[-1] for t, _ in curves))
    values = np.array([np.interp(t0[keep], t, y) for t, y in curves])
    sd = values.std(axis=0, ddof=1)
    return 100.0 * math.sqrt(np.mean(sd ** 2)) / abs(np.mean([y[-1] for _, y in curves]))


def position_error(run, ref):
    ids = sorted(set(run) & set(ref))
    return math.sqrt(sum(float(np.sum((run[i] - ref[i]) ** 2)) for i in ids) / len(ids))


class Positions:
    heading, signed = "positions RMS [m]", False

    def error(self, run, ref):
        return position_error(run["positions"], ref["positions"])

    def scatter(self, references):
        return "–"


class Curve:
    signed = False

    def __init__(self, name):
        self.name, self.heading = name, name + " RMS [%]"

    def error(self, run, ref):
        return curve_error(run[self.name], ref[self.name])

    def scatter(self, references):
        return cell(curve_scatter([r[self.name] for r in references]))


class CakeChange:
    """The change of a cake value against the reference's at their common time."""
    signed = True

    def __init__(self, key, relative=False):
        self.key, self.relative = key, relative
        self.heading = "Δ{}{}".format(key, " [%]" if relative else "")

    def error(self, run, ref):
        value, reference = (finite(c[self.key]) for c in common_cakes([run, ref]))
        return 100.0 * (value - reference) / reference if self.relative else value - reference

    def scatter(self, references):
        values = [finite(c[self.key]) for c in common_cakes(references)]
        sd = estimate(values).sd
        return cell(100.0 * sd / abs(statistics.mean(values)) if self.relative else sd)


class Sizes:
    heading, signed = "sizes W1 [%]", False

    def error(self, run, ref):
        return size_distance(*(c["sizes"] for c in common_cakes([run, ref])))

    def scatter(self, references):
        cakes = common_cakes(references)
        pairs = [(a["sizes"], b["sizes"]) for i, a in enumerate(cakes) for b in cakes[i + 1:]]
        return cell(statistics.mean(size_distance(a, b) for a, b in pairs))


def finite(x):
    if not math.isfinite(x):
        raise ValueError("not finite")
    return x


ERRORS = [Positions(), Curve("h_c(t)"), Curve("V(t)"), CakeChange("ε"), CakeChange("ε_bulk"),
          CakeChange("τ"), CakeChange("τ_geo"), CakeChange("r_c", relative=True),
          CakeChange("E_S", relative=True), Sizes()]


def error_cell(quantity, runs, references):
    """The mean over the seeds of a run's error against the reference of its
    seed; a signed change with its 95 % half-width."""
    try:
        mean = estimate([quantity.error(r, f) for r, f in zip(runs, references)])
    except NOT_FORMED:
        return "–"
    if quantity.signed and math.isfinite(mean.ci95):
        return "{:+.3g} ± {:.2g}".format(mean.mean, mean.ci95)
    return cell(mean.mean)


def scatter_cell(quantity, references):
    """The reference's seed-to-seed scatter of a quantity."""
    if len(references) < 2:
        return ""
    try:
        return quantity.scatter(references)
    except NOT_FORMED:
        return "–"


def seed_of(run):
    return int(run.rsplit("_", 1)[1])


def left_out_reason(run):
    """Why a run is not in the table (its stopped.txt, or no time.txt), or ""."""
    stopped = os.path.join(run, "stopped.txt")
    if os.path.isfile(stopped):
        with open(stopped) as f:
            return f.read().strip() or "stopped"
    if not os.path.isfile(os.path.join(run, "time.txt")):
        return "unfinished (no time.txt)"
    return ""


def left_out_cell(reasons):
    """The seeds left out and the first one's reason (shortened)."""
    if not reasons:
        return "–"
    # the case's files named from the case, the table's separator escaped
    first = re.sub(r"/\S*/seed_\d+/", "", reasons[min(reasons)]).replace("|", "/")
    return "seeds {}: {}".format(" ".join(str(s) for s in sorted(reasons)),
                                 first if len(first) <= 200 else first[:197] + "...")


def cell(x):
    return "{:.4g}".format(x)


def value_key(value):
    try:
        return (0, float(value))
    except ValueError:
        return (1, value)


def read_study(work, names, seeds):
    """{name: {seed: run}} of the finished runs and {name: {seed: reason}} of the others."""
    if names is None:
        names = [v for v in os.listdir(work) if glob.glob(os.path.join(work, v, "seed_*"))]
    runs, left_out = {}, {}
    for name in names:
        folders = sorted(glob.glob(os.path.join(work, name, "seed_*")))
        if seeds is not None:
            folders = [f for f in folders if seed_of(f) <= seeds]
        reasons = {seed_of(f): left_out_reason(f) for f in folders}
        runs[name] = {seed_of(f): load_run(f) for f in folders if not reasons[seed_of(f)]}
        left_out[name] = {s: why for s, why in reasons.items() if why}
    return runs, left_out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("work")
    parser.add_argument("--entry", required=True)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--values", nargs="*")
    parser.add_argument("--seeds", type=int)
    args = parser.parse_args()
    names = None if args.values is None else [args.reference] + args.values
    runs, left_out = read_study(args.work, names, args.seeds)
    if not runs.get(args.reference):
        sys.exit("tradeStudyTable: no finished runs of the reference value {} in {}".format(
            args.reference, args.work))
    reference = runs[args.reference]
    header = [args.entry, "seeds", "wall s", "CPU s", "CPU / ref", "particle-steps/s"] + \
             [q.heading for q in ERRORS] + ["left out"]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    values = [args.reference] + sorted((v for v in runs if v != args.reference), key=value_key)
    for value in values:
        these = runs[value]
        reasons = dict(left_out[value])
        for s in set(these) - set(reference):
            reasons[s] = "its reference stopped"
        seeds = sorted(set(these) & set(reference))
        if not seeds:
            print("| {} | 0 |{} {} |".format(value, " – |" * (len(header) - 3),
                                             left_out_cell(reasons)))
            continue
        cells = [value + (" (reference)" if value == args.reference else ""), str(len(seeds)),
                 cell(statistics.median(these[s]["wall"] for s in seeds)),
                 cell(statistics.median(these[s]["cpu"] for s in seeds)),
                 cell(statistics.median(these[s]["cpu"] / reference[s]["cpu"] for s in seeds)),
                 cell(statistics.median(these[s]["rate"] for s in seeds))]
        for quantity in ERRORS:
            cell_ = error_cell(quantity, [these[s] for s in seeds], [reference[s] for s in seeds])
            cells.append("0" if value == args.reference and cell_ != "–" else cell_)
        cells.append(left_out_cell(reasons))
        print("| " + " | ".join(cells) + " |")
    references = [reference[s] for s in sorted(reference)]
    print("| seed scatter | {} | | | | | {} | |".format(
        len(reference), " | ".join(scatter_cell(q, references) for q in ERRORS)))


if __name__ == "__main__":
    main()
