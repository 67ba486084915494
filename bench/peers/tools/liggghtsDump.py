"""Reads a LIGGGHTS/LAMMPS text dump (one frame): the box bounds, the
column of each per-atom field, and the atom rows (as strings)."""


def readDump(path):
    with open(path) as dump:
        lines = dump.read().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: BOX BOUNDS"):
            box = [tuple(float(v) for v in lines[k + axis].split()[:2]) for axis in (1, 2, 3)]
        elif line.startswith("ITEM: ATOMS"):
            column = {name: j for j, name in enumerate(line.split()[2:])}
            rows = [row.split() for row in lines[k + 1:] if row.strip()]
            break
    return box, column, rows
