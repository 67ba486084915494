"""The particle states of a decomposed run, for the parallel case tests.

    parallelStates.py merge <case> <time> <out>    every processor's beads in one
        state (processor*/<time>/uniform/magDEM/particles.dat), ordered by id;
        fails if an id is held by two processors
    parallelStates.py compare <a> <b> <Lx> <Ly> <tol>    the same ids, and every
        bead's position within tol [m] (x, y by minimum image over the periodic
        box Lx, Ly [m]); prints the largest difference
    parallelStates.py ballistic <start> <end> <t> <Lx> <Ly> <tol>    every bead of
        <end> at x0 + v0 t of <start>, wrapped into the box, within tol [m]
    parallelStates.py slabs <case> <time> <margin> <x_0> ... <x_N>    each
        processor's beads have their centre in its slab [x_r, x_r+1) widened by
        margin [m] on each side (beads migrate at list builds only)
    parallelStates.py momentum <a> <b> <tol>    the sum of the velocities
        (equal masses) of both states within tol [m/s]

Rows: id x y z vx vy vz d [wx wy wz] (magDEM/io/ParticleState.hpp).
"""
import glob
import os
import sys


def read(path):
    beads = {}
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = line.split()
            beads[int(v[0])] = [float(x) for x in v[1:]]
    return beads


def processorStates(case, time):
    states = sorted(glob.glob(os.path.join(case, 'processor*', time, 'uniform', 'magDEM',
                                           'particles.dat')),
                    key=lambda p: int(p.split('processor')[-1].split(os.sep)[0]))
    if not states:
        sys.exit('no processor states at time %s in %s' % (time, case))
    return states


def fail(message):
    print('FAILED: ' + message)
    sys.exit(1)


def image(d, L):
    return d - L * round(d / L) if L > 0 else d


def merge(case, time, out):
    merged = {}
    for path in processorStates(case, time):
        for i, row in read(path).items():
            if i in merged:
                fail('id %d held by two processors (%s)' % (i, path))
            merged[i] = row
    with open(out, 'w') as f:
        f.write('# merged from the processors: id x y z vx vy vz d ...\n')
        for i in sorted(merged):
            f.write('%d %s\n' % (i, ' '.join('%.17g' % x for x in merged[i])))
    print('%d beads, each id once' % len(merged))


def compare(a, b, Lx, Ly, tol):
    A, B = read(a), read(b)
    if sorted(A) != sorted(B):
        fail('the ids differ: %d and %d beads' % (len(A), len(B)))
    worst = max(max(abs(image(A[i][0] - B[i][0], Lx)), abs(image(A[i][1] - B[i][1], Ly)),
                    abs(A[i][2] - B[i][2])) for i in A)
    print('%d beads, largest position difference %.3e m (tolerance %.1e)' % (len(A), worst, tol))
    if not worst <= tol:
        fail('positions differ by %.3e m > %.1e' % (worst, tol))


def ballistic(start, end, t, Lx, Ly, tol):
    S, E = read(start), read(end)
    if sorted(S) != sorted(E):
        fail('the ids differ: %d and %d beads' % (len(S), len(E)))
    worst = 0.0
    for i, s in S.items():
        expected = [s[a] + s[3 + a] * t for a in range(3)]
        worst = max(worst, abs(image(E[i][0] - expected[0], Lx)),
                    abs(image(E[i][1] - expected[1], Ly)), abs(E[i][2] - expected[2]))
    print('%d beads, largest distance from x0 + v0 t %.3e m (tolerance %.1e)'
          % (len(S), worst, tol))
    if not worst <= tol:
        fail('a bead is %.3e m from its ballistic position' % worst)


def slabs(case, time, margin, bounds):
    states = processorStates(case, time)
    if len(states) != len(bounds) - 1:
        fail('%d processors, %d slabs' % (len(states), len(bounds) - 1))
    for r, path in enumerate(states):
        for i, row in read(path).items():
            if not bounds[r] - margin <= row[0] < bounds[r + 1] + margin:
                fail('processor %d holds bead %d at x = %g, outside [%g, %g)'
                     % (r, i, row[0], bounds[r], bounds[r + 1]))
    print('every processor holds the beads of its slab only (to %g m)' % margin)


def momentum(a, b, tol):
    sums = []
    for path in (a, b):
        beads = read(path).values()
        sums.append([sum(row[3 + k] for row in beads) for k in range(3)])
    worst = max(abs(p - q) for p, q in zip(*sums))
    print('sum of velocities %s and %s, largest difference %.3e m/s' % (sums[0], sums[1], worst))
    if not worst <= tol:
        fail('momentum changed by %.3e m/s per bead mass' % worst)


if __name__ == '__main__':
    command, args = sys.argv[1], sys.argv[2:]
    if command == 'merge':
        merge(*args)
    elif command == 'compare':
        compare(args[0], args[1], *map(float, args[2:]))
    elif command == 'ballistic':
        ballistic(args[0], args[1], *map(float, args[2:]))
    elif command == 'slabs':
        slabs(args[0], args[1], float(args[2]), [float(x) for x in args[3:]])
    elif command == 'momentum':
        momentum(args[0], args[1], float(args[2]))
    else:
        sys.exit('unknown command ' + command)
