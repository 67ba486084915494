#!/usr/bin/python3
"""Summarise a field sweep of ruth1D runs (runs/B_<T>/): summary.csv, one row
per flux density, and the plots

  cakeHeight.png        cake height against time, one curve per B
  cakeVsField.png       porosity, tortuosity, specific resistance and mean
                        agglomerate size against B
  filtrationCurves.png  extended Ruth law (S20), t/V against V, scaled up to a
                        filter area and suspension volume (--area, --volume)

Values are those of the last analysis of each run (the cake when the liquid
is gone). B_crit is the force balance of the magnetic gradient force and the
Stokes drag at the clean-medium filtrate velocity (doc/theory/cakeAnalysis.md);
phi_m of (S20) follows from it.

Usage: sweepSummary.py RUNS_DIR SUMMARY.csv [--area m2] [--volume m3]
"""
import argparse
import glob
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MU0 = 1.25663706212e-6


def entries(path):
    """Scalar entries 'key value;' of an OpenFOAM dictionary, last one wins."""
    text = re.sub(r"//.*", "", open(path).read())
    return {k: float(v) for k, v in re.findall(r"(\w+)\s+([-+0-9.eE]+)\s*;", text)}


def table(path):
    return np.loadtxt(path, ndmin=2, comments="#")


def langevin(B, saturation, chi0, rho):
    x = 3.0 * chi0 * (B / MU0) / (rho * saturation)
    return saturation * (1.0 / math.tanh(x) - 1.0 / x) if x > 1e-6 else saturation * x / 3.0


def critical_field(p, speed):
    """B where rho_s V M(B) 38.2 B = 3 pi eta d v (per volume: rho_s M gradB = 18 eta v / d^2)."""
    need = 18.0 * p["viscosity"] * speed / p["diameter"] ** 2
    holds = lambda B: p["solidDensity"] * langevin(B, p["saturation"], p["initialSusceptibility"],
                                                   p["solidDensity"]) * 38.2 * B >= need
    if not holds(100.0):
        return math.inf
    lo, hi = 0.0, 100.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if holds(mid) else (mid, hi)
    return hi


def run_summary(run):
    p = entries(os.path.join(run, "constant", "magDEMProperties"))
    cake = table(glob.glob(os.path.join(run, "postProcessing", "cake", "*", "cake.dat"))[0])
    flow = table(glob.glob(os.path.join(run, "postProcessing", "ruth1D", "*", "filtration.dat"))[0])
    last = cake[-1]
    formed = flow[flow[:, 4] > 0]
    return {
        "B_T": p["B"],
        "cakeHeight_m": last[1],
        "porosity": last[2],
        "tortuosity": last[3],
        "specificResistance_per_m2": last[4],
        "E_S": last[7],
        "meanAgglomerateSize": last[9],
        "cakeOnset_s": formed[0, 0] if len(formed) else math.inf,
        "filtrationTime_s": flow[-1, 0],
        "filtrateVolume_m3": flow[-1, 2],
        "finalFiltrateVelocity_m_per_s": flow[-1, 1],
        "params": p,
        "cakeSeries": cake,
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("summary")
    ap.add_argument("--area", type=float, default=0.01, help="filter area of the scale-up, m^2")
    ap.add_argument("--volume", type=float, default=1e-3, help="filtrate volume of the scale-up, m^3")
    args = ap.parse_args()
    runs = sorted((run_summary(r) for r in glob.glob(os.path.join(args.runs, "B_*"))), key=lambda s: s["B_T"])
    if not runs:
        raise SystemExit(f"no runs in {args.runs}")
    p = runs[0]["params"]
    clean_speed = p["pressureDifference"] / (p["viscosity"] * p["mediumResistance"])
    b_crit = critical_field(p, clean_speed)
    columns = ["B_T", "cakeHeight_m", "porosity", "tortuosity", "specificResistance_per_m2", "E_S",
               "meanAgglomerateSize", "cakeOnset_s", "filtrationTime_s", "filtrateVolume_m3",
               "finalFiltrateVelocity_m_per_s", "phi_m", "Bcrit_forceBalance_T"]
    area_sim = 4e-5 * 4e-5
    with open(args.summary, "w") as f:
        f.write(",".join(columns) + "\n")
        for s in runs:
            m = langevin(s["B_T"], p["saturation"], p["initialSusceptibility"], p["solidDensity"])
            m_crit = langevin(b_crit, p["saturation"], p["initialSusceptibility"], p["solidDensity"]) \
                if math.isfinite(b_crit) else math.inf
            s["phi_m"] = 1.0 if not math.isfinite(b_crit) else max(0.0, 1.0 - (s["B_T"] * m) / (b_crit * m_crit))
            s["Bcrit_forceBalance_T"] = b_crit
            f.write(",".join(f"{s[c]:.8g}" for c in columns) + "\n")
    print(f"wrote {args.summary}")

    fig, ax = plt.subplots(figsize=(6, 4))
    for s in runs:
        c = s["cakeSeries"]
        ax.plot(c[:, 0] * 1e3, c[:, 1] * 1e6, label=f"B = {s['B_T']:g} T")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("cake height [µm]")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig("cakeHeight.png", dpi=120)

    B = [s["B_T"] for s in runs]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    for ax, key, label in [(axes[0, 0], "porosity", "cake porosity ε"),
                           (axes[0, 1], "tortuosity", "tortuosity τ"),
                           (axes[1, 0], "specificResistance_per_m2", "specific resistance r_c [1/m²]"),
                           (axes[1, 1], "meanAgglomerateSize", "mean agglomerate size [particles]")]:
        ax.plot(B, [s[key] for s in runs], "o-")
        ax.set_xlabel("B [T]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig("cakeVsField.png", dpi=120)

    # (S20) scaled up: kappa from the simulation (cake volume per filtrate volume)
    fig, ax = plt.subplots(figsize=(6, 4))
    V = np.linspace(args.volume / 100, args.volume, 100)
    for s in runs:
        kappa = s["cakeHeight_m"] * area_sim / s["filtrateVolume_m3"] if s["filtrateVolume_m3"] > 0 else 0
        t_over_v = (p["viscosity"] * kappa * s["specificResistance_per_m2"] * s["phi_m"] * V
                    / (2 * args.area ** 2 * p["pressureDifference"])
                    + p["viscosity"] * p["mediumResistance"] / (args.area * p["pressureDifference"]))
        ax.plot(V * 1e3, t_over_v, label=f"B = {s['B_T']:g} T")
    ax.set_xlabel("filtrate volume V [l]")
    ax.set_ylabel("t / V [s/m³]")
    ax.set_title(f"scale-up: A = {args.area:g} m²")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig("filtrationCurves.png", dpi=120)
    print("wrote cakeHeight.png cakeVsField.png filtrationCurves.png")


if __name__ == "__main__":
    main()
