#!/usr/bin/python3
"""Plot a ruth1D run: filtrate velocity, filtrate volume and cake height
against time, from postProcessing/ruth1D/<startTime>/filtration.dat.

Usage: plotFiltration.py [case directory] [output.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from postProcessingTables import read_table  # noqa: E402


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else f"{case}/filtration.png"
    table = read_table(case, "ruth1D", "filtration.dat")
    t, v, V = table["time_s"], table["filtrateVelocity_m_per_s"], table["filtrateVolume_m3"]
    zs, hc = table["liquidSurface_m"], table["cakeHeight_m"]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    axes[0].plot(t * 1e3, v)
    axes[0].set_ylabel("filtrate velocity v∞ [m/s]")
    axes[1].plot(t * 1e3, V * 1e12)
    axes[1].set_ylabel("filtrate volume V [nl]")
    axes[2].plot(t * 1e3, hc * 1e6, label="cake height")
    axes[2].plot(t * 1e3, zs * 1e6, label="liquid surface")
    axes[2].set_ylabel("height [µm]")
    axes[2].legend()
    for ax in axes:
        ax.set_xlabel("time [ms]")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
