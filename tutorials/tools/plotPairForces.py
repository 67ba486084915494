#!/usr/bin/env python3
"""Plot postProcessing/interactions/pairForces.csv (written by
magDEMInteractions): pair forces of two beads against their surface gap.

Usage: plotPairForces.py [case directory] [output.png]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else f"{case}/pairForces.png"
    c = read_columns(f"{case}/postProcessing/interactions/pairForces.csv")
    gap_um = [g * 1e6 for g in c["gap_m"]]
    total = [sum(v) for v in zip(c["vdW_N"], c["doubleLayer_N"], c["dipoleHeadToTail_N"], c["contact_N"])]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, label in [("vdW_N", "van der Waals"), ("doubleLayer_N", "double layer"),
                       ("dipoleHeadToTail_N", "dipole, head to tail"),
                       ("dipoleSideBySide_N", "dipole, side by side"), ("contact_N", "contact")]:
        ax.plot(gap_um, c[key], label=label)
    ax.plot(gap_um, total, "k--", label="sum along the field")
    ax.set_xscale("symlog", linthresh=1e-3)
    ax.set_yscale("symlog", linthresh=1e-15)
    ax.set_xlabel("surface gap h [µm]")
    ax.set_ylabel("force along the centre line [N] (> 0 repulsive)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
