#!/usr/bin/env python3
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


def plot_column(ax_volume, ax_height, t_ms, V, hc, zs):
    """The batch filter's column: filtrate volume, cake height and liquid
    surface against time (both flow models write these columns)."""
    ax_volume.plot(t_ms, V * 1e12)
    ax_volume.set_ylabel("filtrate volume V [nl]")
    ax_height.plot(t_ms, hc * 1e6, label="cake height")
    ax_height.plot(t_ms, zs * 1e6, label="liquid surface")
    ax_height.set_ylabel("height [µm]")
    ax_height.legend()


def save(fig, axes, out):
    """Time axes, grid, and the figure written to out."""
    for ax in axes:
        ax.set_xlabel("time [ms]")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else f"{case}/filtration.png"
    table = read_table(case, "ruth1D", "filtration.dat")
    t = table["time_s"] * 1e3
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    axes[0].plot(t, table["filtrateVelocity_m_per_s"])
    axes[0].set_ylabel("filtrate velocity v∞ [m/s]")
    plot_column(axes[1], axes[2], t, table["filtrateVolume_m3"],
                table["cakeHeight_m"], table["liquidSurface_m"])
    save(fig, axes, out)


if __name__ == "__main__":
    main()
