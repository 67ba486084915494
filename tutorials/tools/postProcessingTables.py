"""Read magFiltFoam's tables postProcessing/<name>/<startTime>/<file>.

A run and its restarts each write a table under their start time; read_table
joins them in time order (the rows of an earlier table from the next start
time on are superseded) and returns the columns by the names of the header,
the last comment line before the data ('# time_s filtrateVelocity_m_per_s ...').
"""
import glob
import os
import sys

import numpy as np


def table_files(case, name, file):
    """The tables of every start time, earliest first; exits if there are none."""
    files = glob.glob(os.path.join(case, "postProcessing", name, "*", file))
    if not files:
        sys.exit(f"no postProcessing/{name}/*/{file} in {case}")
    return sorted(files, key=lambda f: float(os.path.basename(os.path.dirname(f))))


def header(path):
    """Column names of a table."""
    names = None
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            names = line[1:].split()
    if not names:
        sys.exit(f"{path}: no header line")
    return names


def read_table(case, name, file):
    """{column name: numpy array} of the joined tables."""
    files = table_files(case, name, file)
    names = header(files[0])
    parts = []
    for i, path in enumerate(files):
        rows = np.loadtxt(path, ndmin=2, comments="#").reshape(-1, len(names))
        if i + 1 < len(files):
            next_start = float(os.path.basename(os.path.dirname(files[i + 1])))
            rows = rows[rows[:, 0] < next_start]
        parts.append(rows)
    data = np.vstack(parts)
    return {n: data[:, k] for k, n in enumerate(names)}
