"""Read magFiltFoam's tables postProcessing/<name>/<startTime>/<file>.

A run and its restarts each write a table under their start time; read_table
joins them in time order (the rows of an earlier table from the next start
time on are superseded) and returns the columns by the names of the header,
the last comment line before the data ('# time_s filtrateVelocity_m_per_s ...').
Above it, every table records its provenance ('# magFiltFoam revision <rev>',
'# settings <the resolved settings in dictionary syntax>'), read by provenance.
"""
import glob
import os
import re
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


def parse_dictionary(text):
    """An OpenFOAM dictionary on one line as nested dicts; each value the
    string of its tokens ('1e-06', '(0 0 -9.81)')."""
    tokens = re.findall(r"[{}();]|[^\s{}();]+", text)

    def entries(k):
        d = {}
        while k < len(tokens) and tokens[k] != "}":
            key, k = tokens[k], k + 1
            if tokens[k] == "{":
                d[key], k = entries(k + 1)
                k += 1
                continue
            value = []
            while tokens[k] != ";":
                value.append(tokens[k])
                k += 1
            d[key] = " ".join(value).replace("( ", "(").replace(" )", ")")
            k += 1
        return d, k

    return entries(0)[0]


def provenance(path):
    """(revision, settings dict) of a table's header lines; (None, {}) for a
    table without them (an older version's)."""
    revision, settings = None, {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            if line.startswith("# magFiltFoam revision "):
                revision = line.split()[3]
            elif line.startswith("# settings "):
                settings = parse_dictionary(line[len("# settings "):])
    return revision, settings


def key_settings(case, name, file):
    """The key settings of a run, from the provenance of its first table:
    revision, integrator, loading, forceScale_N, timeStep_s, gapStepFraction,
    seed (empty strings for a table without provenance)."""
    revision, s = provenance(table_files(case, name, file)[0])

    def get(sub, key):
        return s.get(sub, {}).get(key, "")

    return {"revision": revision or "", "integrator": get("integration", "integrator"),
            "loading": get(f"{s.get('flowModel', '')}Props", "loading"),
            "forceScale_N": get("contactProps", "forceScale"),
            "timeStep_s": get("integration", "timeStep"),
            "gapStepFraction": get("integration", "gapStepFraction"),
            "seed": get("particles", "seed")}


# the provenance columns of a summary of runs (summary_settings)
SUMMARY_SETTINGS = ("revision", "integrator", "loading", "forceScale_N", "timeStep_s",
                    "gapStepFraction", "seedList")


def summary_settings(runs):
    """The SUMMARY_SETTINGS of runs (their key_settings): the first run's,
    and the seeds of every run, space-separated."""
    values = dict(runs[0])
    values["seedList"] = " ".join(dict.fromkeys(r["seed"] for r in runs))
    return {c: values[c] for c in SUMMARY_SETTINGS}
