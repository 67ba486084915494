#!/usr/bin/env python3
"""Bulk solid fraction of a settled bed, from a LIGGGHTS/LAMMPS text dump.

Usage: bedProfile.py DUMP [--slab 0.25] [--edge 2.0] [--profile]

The dump names its columns in the "ITEM: ATOMS" line; z and radius are
needed, c_contacts (contacts per sphere) is used when present. The bed is
periodic in x and y: a horizontal slab spans the whole box section. The
solid volume in a slab is the exact volume of every sphere cap inside it,
so the profile has no sampling noise.

  slab phi(z)  in slabs of --slab diameters
  reference    phi in [edge, edge + 3] diameters above the box floor
  bed height H the highest slab centre with phi >= reference / 2
  bulk         phi in [edge, H - edge] diameters: away from the layering at
               the wall and from the rough surface (edge = 2 by default)

Prints the lines bench/benchTable.py collects (prefixed PHI by the caller).
bench::bedProfile (bench/BenchSupport.cpp) computes the same for magDEM.
"""
import argparse
import math

import liggghtsDump


def readDump(path):
    box, column, rows = liggghtsDump.readDump(path)
    contacts = column.get("c_contacts", column.get("c_cn"))
    spheres = [(float(r[column["z"]]), float(r[column["radius"]]),
                float(r[contacts]) if contacts is not None else math.nan) for r in rows]
    return box, spheres


def capVolume(zc, r, z1, z2):
    """Volume of the sphere (centre height zc, radius r) between z1 and z2."""
    a, b = max(z1, zc - r), min(z2, zc + r)
    if b <= a:
        return 0.0
    return math.pi * (r * r * (b - a) - ((b - zc) ** 3 - (a - zc) ** 3) / 3.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--slab", type=float, default=0.25, help="slab thickness, diameters")
    parser.add_argument("--edge", type=float, default=2.0, help="bulk margin, diameters")
    parser.add_argument("--profile", action="store_true", help="also print phi(z)")
    args = parser.parse_args()

    box, spheres = readDump(args.dump)
    (xlo, xhi), (ylo, yhi), (zlo, _) = box
    section = (xhi - xlo) * (yhi - ylo)
    d = 2.0 * sum(r for _, r, _ in spheres) / len(spheres)

    def fraction(z1, z2):
        return sum(capVolume(z, r, z1, z2) for z, r, _ in spheres) / (section * (z2 - z1))

    dz = args.slab * d
    slabs = int(math.ceil((max(z + r for z, r, _ in spheres) - zlo) / dz)) + 1
    volume = [0.0] * slabs
    for z, r, _ in spheres:
        for k in range(max(0, int((z - r - zlo) / dz)), min(slabs - 1, int((z + r - zlo) / dz)) + 1):
            volume[k] += capVolume(z, r, zlo + k * dz, zlo + (k + 1) * dz)
    profile = [(zlo + (k + 0.5) * dz, v / (section * dz)) for k, v in enumerate(volume)]

    reference = fraction(zlo + args.edge * d, zlo + (args.edge + 3.0) * d)
    height = max(z for z, phi in profile if phi >= 0.5 * reference) - zlo
    z1, z2 = zlo + args.edge * d, zlo + height - args.edge * d
    bulk = fraction(z1, z2)
    bulkContacts = [c for z, _, c in spheres if z1 <= z <= z2]
    solid = sum(4.0 / 3.0 * math.pi * r ** 3 for _, r, _ in spheres)

    print(f"N={len(spheres)} d={d:.6g} Lx={xhi - xlo:.6g} Ly={yhi - ylo:.6g}")
    print(f"bed_height_H/d={height / d:.3f}  (mean height = V_solid/(A*phi_bulk) = "
          f"{solid / section / bulk / d:.3f} d)")
    print(f"phi_bulk={bulk:.4f}  over z/d in [{args.edge:.1f}, {height / d - args.edge:.2f}]"
          f"  ({len(bulkContacts)} centres)")
    print(f"phi_[{args.edge:.0f}d,{args.edge + 3:.0f}d]={reference:.4f}")
    meanContacts = sum(bulkContacts) / len(bulkContacts) if bulkContacts else math.nan
    print(f"coordination_bulk={meanContacts:.3f}")
    if args.profile:
        print("# z/d  phi")
        for z, phi in profile:
            print(f"{(z - zlo) / d:7.3f} {phi:.4f}")


if __name__ == "__main__":
    main()
