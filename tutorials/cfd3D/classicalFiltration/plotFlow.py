#!/usr/bin/python3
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
from postProcessingTables import read_table  # noqa: E402


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = sys.argv[2] if len(sys.argv) > 2 else f"{case}/filtration.png"
    table = read_table(case, "cfd3D", "flow.dat")
    t = table["time_s"] * 1e3
    v, V = table["superficialVelocity_m_per_s"], table["filtrateVolume_m3"]
    zs, hc = table["liquidSurface_m"], table["cakeHeight_m"]
    tau_path, tau_hyd = table["pathTortuosity"], table["hydraulicTortuosity"]
    v_ruth = table["ruthVelocity_m_per_s"]
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    axes[0].plot(t, v, label="cfd3D, at the medium")
    axes[0].plot(t, v_ruth, "--", label="Ruth law of the analysed cake")
    axes[0].set_ylabel("superficial velocity [m/s]")
    axes[0].legend()
    axes[1].plot(t, V * 1e12)
    axes[1].set_ylabel("filtrate volume V [nl]")
    axes[2].plot(t, hc * 1e6, label="cake height")
    axes[2].plot(t, zs * 1e6, label="liquid surface")
    axes[2].set_ylabel("height [µm]")
    axes[2].legend()
    axes[3].plot(t, tau_path, label="path rule (drag law)")
    axes[3].plot(t, tau_hyd, label="hydraulic, resolved flow")
    axes[3].set_ylabel("tortuosity")
    axes[3].legend()
    for ax in axes:
        ax.set_xlabel("time [ms]")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
