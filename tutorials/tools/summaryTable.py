#!/usr/bin/env python3
"""The measured table of a sweep's README from its summary.csv: one row per
flux density (and loading, when the summary's first column is that:
loadingSummary.py), every value as mean ± the half-width of its 95 %
confidence interval over the seeds (sweepSummary.py, ensembleStats.py), in
the units of the header. The resistances are given with two significant digits, the
filtration time in ms below 0.1 s, else in s.

Usage: summaryTable.py SUMMARY.csv > table.md
"""
import csv
import math
import sys

# (heading, summary column, scale, digits after the point); the scale None is
# chosen from the values (units()), digits None: two significant digits
COLUMNS = [
    ("h_c [µm]", "cakeHeight_m", 1e6, 1),
    ("ε", "porosity", 1.0, 3),
    ("ε_bulk", "bulkPorosity", 1.0, 3),
    ("τ", "tortuosity", 1.0, 2),
    ("τ_geo", "geometricTortuosity", 1.0, 3),
    ("r_c [1/m²]", "specificResistance_per_m2", 1.0, None),
    ("r_c,bulk [1/m²]", "bulkSpecificResistance_per_m2", 1.0, None),
    ("agglomerate [beads]", "meanAgglomerateSize", 1.0, 0),
    ("E_S", "E_S", 1.0, 2),
    ("filtration [{}]", "filtrationTime_s", None, 2),
]


def largest(rows, column):
    values = [abs(float(row[f"{column}_mean"])) for row in rows]
    finite = [v for v in values if math.isfinite(v)]
    return max(finite) if finite else 0.0


def units(rows):
    """(heading, column, scale, digits) of every column for these rows."""
    milliseconds = largest(rows, "filtrationTime_s") < 0.1
    resolved = []
    for heading, column, scale, digits in COLUMNS:
        if column == "filtrationTime_s":
            heading = heading.format("ms" if milliseconds else "s")
            scale, digits = (1e3, 2) if milliseconds else (1.0, 3)
        resolved.append((heading, column, scale, digits))
    return resolved


def cell(row, column, scale, digits):
    mean, ci95 = float(row[f"{column}_mean"]), float(row[f"{column}_ci95"])
    if math.isinf(mean):
        return "∞"
    form = ".2g" if digits is None else f".{digits}f"
    text = f"{mean * scale:{form}}"
    return text if math.isnan(ci95) else f"{text} ± {ci95 * scale:{form}}"


def main(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    columns = units(rows)
    loading = rows and next(iter(rows[0])) == "loading"
    first = "| loading | B [T] | " if loading else "| B [T] | "
    print(first + " | ".join(heading for heading, *_ in columns) + " |")
    print("| --- " * (len(columns) + 1 + bool(loading)) + "|")
    for row in rows:
        cells = [cell(row, column, scale, digits) for _, column, scale, digits in columns]
        lead = f"| {row['loading']} | {float(row['B_T']):g} | " if loading else \
            f"| {float(row['B_T']):g} | "
        print(lead + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
