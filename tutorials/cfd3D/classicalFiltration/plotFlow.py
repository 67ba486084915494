#!/usr/bin/env python3
"""Plot a cfd3D run: superficial velocity at the medium (with the Ruth law
of the analysed cake), filtrate volume, cake height and liquid surface,
and the tortuosities, from postProcessing/cfd3D/<startTime>/flow.dat.

Usage: plotFlow.py [case directory] [output.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from plotFiltration import plot_column, save  # noqa: E402
from postProcessingTables import read_table  # noqa: E402


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else f"{case}/filtration.png"
    table = read_table(case, "cfd3D", "flow.dat")
    t = table["time_s"] * 1e3
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    axes[0].plot(t, table["superficialVelocity_m_per_s"], label="cfd3D, at the medium")
    axes[0].plot(t, table["ruthVelocity_m_per_s"], "--", label="Ruth law of the analysed cake")
    axes[0].set_ylabel("superficial velocity [m/s]")
    axes[0].legend()
    plot_column(axes[1], axes[2], t, table["filtrateVolume_m3"],
                table["cakeHeight_m"], table["liquidSurface_m"])
    axes[3].plot(t, table["pathTortuosity"], label="path rule (drag law)")
    axes[3].plot(t, table["hydraulicTortuosity"], label="hydraulic, resolved flow")
    axes[3].set_ylabel("tortuosity")
    axes[3].legend()
    save(fig, axes, out)


if __name__ == "__main__":
    main()
