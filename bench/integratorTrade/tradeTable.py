#!/usr/bin/env python3
"""The speed/accuracy trade table of the time integrators, as Markdown.

The runs are WORK/<scene>/<method>/B_<B>/ (one run, seed 1) or
WORK/<scene>/<method>/B_<B>/seed_<k>/ (an ensemble of seeds k = 1..M). A run
without its tables postProcessing/ruth1D/*/filtration.dat, timing.dat and
postProcessing/cake/*/cake.dat, or whose log.magFiltFoam does not end with
End (still running or stopped), did not finish and is left out (a note on
stderr).

Per scene and B, seed 1 of every method is compared with seed 1 of the
reference method, exponentialVerlet (its own row: no error, ratio 1):
  - wall time ratio: the run's wall time (timing.dat, total_s) over the
    reference's;
  - h_c(t), V(t): the RMS over the reference's times in the common time range
    of the run's curve (filtration.dat, interpolated onto these times) minus
    the reference's, in % of the reference's final h_c or V;
  - duration: the relative difference of the last time of filtration.dat;
  - the final cake (the last row of cake.dat): the signed difference of ε,
    ε bulk, τ (path tortuosity) and τ geometric, the relative one of r_c
    and of the mean (per particle) and the largest agglomerate.
A method with two or more finished seeds also gives a scatter row: the
sample standard deviation over its seeds of the duration and of the final
values, and for h_c(t) and V(t) the RMS over the time range common to the
seeds of the curves' sample standard deviation at each time; each is
normalised as the errors are (by the reference's value for the relative
ones). Under every table, one line per method names the final values and
the duration whose error is more than twice the largest scatter of the
table.

Usage: tradeTable.py WORK [--output FILE]
"""
import argparse
import glob
import os
import re
import shlex
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials", "tools"))
from ensembleStats import t_quantile  # noqa: E402
from postProcessingTables import read_table  # noqa: E402

REFERENCE = "exponentialVerlet"
TABLES = (("ruth1D", "filtration.dat"), ("ruth1D", "timing.dat"), ("cake", "cake.dat"))
# (column of the run's values, column of filtration.dat) of the curves
CURVES = (("h_c(t)", "cakeHeight_m"), ("V(t)", "filtrateVolume_m3"))
# (column of cake.dat, heading, relative difference) of the final cake
FINALS = (
    ("porosity", "ε", False),
    ("bulkPorosity", "ε bulk", False),
    ("tortuosity", "τ", False),
    ("geometricTortuosity", "τ geometric", False),
    ("specificResistance_per_m2", "r_c", True),
    ("particleMeanAgglomerateSize", "mean agglomerate", True),
    ("largestAgglomerate", "largest agglomerate", True),
)
SCALARS = (("duration", "duration", True),) + FINALS
HEADINGS = (["method", "seeds", "wall time ratio"] + [c for c, _ in CURVES]
            + [heading for _, heading, _ in SCALARS])
LEGEND = (f"Errors against `{REFERENCE}`, seed 1, of the same scene and B: h_c(t) and V(t) "
          "RMS difference over the common time range in % of the reference's final value; "
          "duration, r_c and the agglomerate sizes relative difference; ε and τ signed "
          "difference. The sd rows: sample standard deviation over the seeds, normalised the "
          "same way. The ensemble rows (both methods with two seeds or more): the difference "
          "of the seeds' means ± the half-width of its 95 % confidence interval (Welch).")


def note(text):
    print(f"tradeTable: {text}", file=sys.stderr)


def log_ends(path):
    """False if the run has a log.magFiltFoam whose last words do not hold End."""
    log = os.path.join(path, "log.magFiltFoam")
    if not os.path.isfile(log):
        return True
    with open(log, "rb") as f:
        f.seek(max(0, os.path.getsize(log) - 256))
        return b"End" in f.read().split()[-3:]


def load_run(path):
    """The curves, wall time, duration and final cake of a finished run; None
    (with a note) for a run without its tables or still running."""
    missing = [f"{name}/{file}" for name, file in TABLES
               if not glob.glob(os.path.join(path, "postProcessing", name, "*", file))]
    if missing or not log_ends(path):
        reason = f"no {', '.join(missing)}" if missing else "log.magFiltFoam does not end with End"
        note(f"{path}: {reason}, left out (not finished)")
        return None
    flow = read_table(path, "ruth1D", "filtration.dat")
    cake = read_table(path, "cake", "cake.dat")
    run = {"time": flow["time_s"], "duration": float(flow["time_s"][-1]),
           "wall": float(read_table(path, "ruth1D", "timing.dat")["total_s"][-1]),
           "cakeHeight_m": float(cake["cakeHeight_m"][-1])}
    run.update({curve: flow[column] for curve, column in CURVES})
    run.update({column: float(cake[column][-1]) for column, _, _ in FINALS})
    run["cake"] = cake
    return run


def at_time(run, t):
    """The run with its cake values those of the last analysis at or before t."""
    cake = run["cake"]
    k = max(int(np.searchsorted(cake["time_s"], t, side="right")) - 1, 0)
    view = dict(run, duration=t)
    view.update({column: float(cake[column][k]) for column, _, _ in FINALS})
    return view


def seed_dirs(b_dir):
    """{seed: run directory} of one method and B: its seed_<k>/, else {1: B_<B>/}."""
    seeds = {}
    for path in glob.glob(os.path.join(b_dir, "seed_*")):
        match = re.fullmatch(r"seed_(\d+)", os.path.basename(path))
        if match and os.path.isdir(path):
            seeds[int(match.group(1))] = path
    return seeds or {1: b_dir}


def layout(work):
    """{(scene, B): {method: {seed: finished run}}} of the work directory."""
    cases = {}
    for b_dir in sorted(glob.glob(os.path.join(work, "*", "*", "B_*"))):
        if not os.path.isdir(b_dir):
            continue
        scene, method, b = os.path.normpath(b_dir).split(os.sep)[-3:]
        runs = {k: load_run(path) for k, path in sorted(seed_dirs(b_dir).items())}
        cases.setdefault((scene, b[2:]), {})[method] = {k: r for k, r in runs.items() if r}
    return cases


def natural_key(name):
    """Sort key of a name with numbers in it: overdamped_0.25 before overdamped_1."""
    parts = re.split(r"(\d+(?:\.\d+)?)", name)
    return [float(p) if i % 2 else p for i, p in enumerate(parts)]


def method_key(method):
    return (method != REFERENCE, natural_key(method))


def common_times(runs):
    """The times of the first run within the time range common to all."""
    start = max(r["time"][0] for r in runs)
    end = min(r["time"][-1] for r in runs)
    times = runs[0]["time"]
    return times[(times >= start) & (times <= end)]


def curve_at(run, curve, times):
    return np.interp(times, run["time"], run[curve])


def rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


def per(value, reference):
    """value in units of |reference|; nan for a zero reference."""
    return value / abs(reference) if reference else float("nan")


def difference(value, reference, relative):
    """value - reference, relative to the reference if asked."""
    return per(value - reference, reference) if relative else value - reference


def errors(run, ref):
    """{column: error} of a run against the reference."""
    times = common_times([ref, run])
    cells = {"wall": run["wall"] / ref["wall"]}
    for curve, _ in CURVES:
        deviation = curve_at(run, curve, times) - curve_at(ref, curve, times)
        cells[curve] = per(rms(deviation), ref[curve][-1])
    for key, _, relative in SCALARS:
        cells[key] = difference(run[key], ref[key], relative)
    return cells


def scatter(seeds, ref):
    """{column: sample sd over the seeds}, normalised as the errors are."""
    times = common_times(seeds)
    cells = {}
    for curve, _ in CURVES:
        curves = np.array([curve_at(s, curve, times) for s in seeds])
        cells[curve] = per(rms(curves.std(axis=0, ddof=1)), ref[curve][-1])
    for key, _, relative in SCALARS:
        sd = float(np.std([s[key] for s in seeds], ddof=1))
        cells[key] = per(sd, ref[key]) if relative else sd
    return cells


def mean_difference(seeds, references):
    """{scalar: (difference of the means, 95 % half-width)}, Welch's interval."""
    cells = {}
    for key, _, relative in SCALARS:
        a = np.array([s[key] for s in seeds])
        b = np.array([r[key] for r in references])
        va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
        dof = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1)) if va + vb else 1
        half = t_quantile(0.975, dof) * np.sqrt(va + vb)
        scale = abs(b.mean()) if relative else 1.0
        cells[key] = ((a.mean() - b.mean()) / scale, half / scale)
    return cells


def ensemble_row(method, n, n_ref, cells):
    row = [f"mean difference, `{method}` ({n} seeds) − `{REFERENCE}` ({n_ref})", "–", "–"]
    row += ["–" for _ in CURVES]
    row += [f"{number(d, relative, True)} ± {number(h, relative, False)}"
            for (key, _, relative) in SCALARS for d, h in [cells[key]]]
    return "| " + " | ".join(row) + " |"


def number(x, relative, signed):
    """x with two significant digits (all digits from 100 on), in % if relative;
    '–' for nan, '0' for zero."""
    if np.isnan(x):
        return "–"
    if x == 0:
        return "0"
    value = 100 * x if relative else x
    text = f"{value:{'+' if signed else ''}{'.0f' if abs(value) >= 100 else '.2g'}}"
    return f"{text} %" if relative else text


def scientific(x):
    """x with three significant digits as 1.23e12."""
    mantissa, exponent = f"{x:.2e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def table_row(method, seeds, cells, signed):
    wall = f"{cells['wall']:.3g}" if "wall" in cells else "–"
    row = [method, seeds, wall] + [number(cells[c], True, False) for c, _ in CURVES]
    row += [number(cells[key], relative, signed) for key, _, relative in SCALARS]
    return "| " + " | ".join(row) + " |"


def reference_line(ref):
    r_c = scientific(ref["specificResistance_per_m2"])
    return (f"Reference `{REFERENCE}`, seed 1: wall time {ref['wall']:.3g} s, duration "
            f"{ref['duration']:.4g} s, final h_c {1e6 * ref['cakeHeight_m']:.3g} µm, "
            f"ε {ref['porosity']:.3f}, τ {ref['tortuosity']:.3f}, r_c {r_c} /m².")


def beyond_scatter(cells, scatters):
    """Headings of the scalars whose error exceeds twice the largest scatter."""
    headings = []
    for key, heading, _ in SCALARS:
        sds = [s[key] for s in scatters if not np.isnan(s[key])]
        if sds and abs(cells[key]) > 2 * max(sds):
            headings.append(heading)
    return headings


def check_lines(compared, scatters):
    """One line per method compared with the reference: its errors beyond the scatter."""
    if not scatters:
        return ["No method has two finished seeds: no scatter to compare the errors with."]
    lines = ["More than twice the largest sd over seeds (duration and final values):"]
    for method, cells in compared:
        if method != REFERENCE:
            lines.append(f"- `{method}`: {', '.join(beyond_scatter(cells, scatters)) or 'none'}")
    return lines


def section(scene, b, methods):
    """The Markdown section of one scene and B; None without the reference's seed 1.
    A second table compares the cakes at the earliest end of the section's runs:
    where the end itself scatters, the final values also differ by the time
    they are taken at."""
    ref = methods.get(REFERENCE, {}).get(1)
    if ref is None:
        note(f"{scene}, B = {b}: no finished {REFERENCE} seed 1, left out")
        return None
    earliest = min(run["duration"] for runs in methods.values() for run in runs.values())
    common = {m: {k: at_time(r, earliest) for k, r in runs.items()} for m, runs in methods.items()}
    lines = [f"### {scene}, B = {b} T", "", reference_line(ref), ""]
    lines += comparison(scene, b, methods)
    lines += ["", f"At t = {earliest:.4g} s, the earliest end of these runs (duration: 0):", ""]
    return lines + comparison(scene, b, common)


def comparison(scene, b, methods):
    """The table of every method against the reference seed 1, its scatter and
    ensemble rows, and the check lines."""
    ref = methods[REFERENCE][1]
    compared, scatters = [], []
    for method in sorted(methods, key=method_key):
        runs = methods[method]
        if 1 in runs:
            compared.append((method, errors(runs[1], ref)))
        else:
            note(f"{scene}, B = {b}, {method}: no finished seed 1, no error row")
        if len(runs) >= 2:
            scatters.append((method, len(runs), scatter(list(runs.values()), ref)))
    lines = ["| " + " | ".join(HEADINGS) + " |", "|" + "---|" * len(HEADINGS)]
    lines += [table_row(f"`{m}`", "1", cells, True) for m, cells in compared]
    lines += [table_row(f"sd over {n} seeds (`{m}`)", str(n), cells, False)
              for m, n, cells in scatters]
    references = list(methods[REFERENCE].values())
    if len(references) >= 2:
        lines += [ensemble_row(m, len(runs), len(references),
                               mean_difference(list(runs.values()), references))
                  for m, runs in sorted(methods.items(), key=lambda item: method_key(item[0]))
                  if m != REFERENCE and len(runs) >= 2]
    return lines + [""] + check_lines(compared, [cells for _, _, cells in scatters])


def report(work, command):
    """The Markdown page of the work directory."""
    cases = layout(work)
    order = sorted(cases, key=lambda case: (natural_key(case[0]), float(case[1])))
    sections = [s for s in (section(scene, b, cases[(scene, b)]) for scene, b in order) if s]
    if not sections:
        sys.exit(f"tradeTable: no scene with a finished {REFERENCE} run in {work}")
    lines = [f"Generated by `{command}`.", "", LEGEND]
    for lines_of_section in sections:
        lines += [""] + lines_of_section
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description="Speed/accuracy trade table of the time "
                                     "integrators from finished magFiltFoam runs, as Markdown.")
    parser.add_argument("work", help="work directory WORK/<scene>/<method>/B_<B>[/seed_<k>]")
    parser.add_argument("--output", help="Markdown file to write (default: stdout)")
    args = parser.parse_args()
    command = shlex.join(["bench/integratorTrade/tradeTable.py"] + sys.argv[1:])
    text = report(args.work, command)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
