#!/usr/bin/env python3
"""A settled bed, periodic in x and y, repeated kx times along x and ky times
along y, as a LIGGGHTS data file for ../liggghts/in.dense.

Usage: tileBed.py DUMP KX KY DATAFILE [--density 2500]

DUMP is a text dump of ../liggghts/in.settle (columns id x y z vx vy vz
radius, in any order). As the bed is periodic in x and y, its copies side by
side are a settled bed of kx * ky times as many spheres. The data file has
the granular atom style's sections: Atoms (id type diameter density x y z)
and Velocities (id vx vy vz, angular velocities zero).
"""
import argparse

import liggghtsDump


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("kx", type=int)
    parser.add_argument("ky", type=int)
    parser.add_argument("datafile")
    parser.add_argument("--density", type=float, default=2500.0, help="kg/m^3")
    args = parser.parse_args()

    box, column, rows = liggghtsDump.readDump(args.dump)
    (xlo, xhi), (ylo, yhi), (zlo, zhi) = box
    lx, ly = xhi - xlo, yhi - ylo
    shifts = [(i * lx, j * ly) for i in range(args.kx) for j in range(args.ky)]
    count = len(rows) * len(shifts)

    with open(args.datafile, "w") as out:
        out.write(f"settled bed tiled {args.kx} x {args.ky}\n\n{count} atoms\n1 atom types\n\n")
        out.write(f"{xlo} {xlo + args.kx * lx} xlo xhi\n{ylo} {ylo + args.ky * ly} ylo yhi\n"
                  f"{zlo} {zhi} zlo zhi\n\nAtoms\n\n")
        atom = 0
        for sx, sy in shifts:
            for r in rows:
                atom += 1
                out.write(f"{atom} 1 {2.0 * float(r[column['radius']]):.9g} {args.density:g} "
                          f"{float(r[column['x']]) + sx:.9g} {float(r[column['y']]) + sy:.9g} "
                          f"{r[column['z']]}\n")
        out.write("\nVelocities\n\n")
        atom = 0
        for _ in shifts:
            for r in rows:
                atom += 1
                out.write(f"{atom} {r[column['vx']]} {r[column['vy']]} {r[column['vz']]} 0 0 0\n")
    print(f"tileBed: {count} spheres, box {args.kx * lx:g} x {args.ky * ly:g} x {zhi - zlo:g}")


if __name__ == "__main__":
    main()
