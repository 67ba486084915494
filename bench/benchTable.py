#!/usr/bin/env python3
"""The comparison table of bench/runPeerComparison.

Usage: benchTable.py RESULTS.tsv [RESULTS.tsv ...] [--log LOG ...]

Every RESULTS file has the columns of the peer scripts' results.tsv
    code  part  N  ranks  steps  rep  loop_s  particle_steps_per_s
(magDEM's rows come from the bench executables' RESULT lines, the peers'
from their scripts; "ranks" is magDEM's thread count). Rows are grouped by
(code, part, N, ranks, steps); the table gives the median and the best run.
The ratio is magDEM's median over the peer's median for the same part and
steps and the same N (or, marked *, the nearest peer N within 15 %), against
the peer on 1 rank ("vs serial") and on as many ranks as magDEM has threads
("same cores"). Peer rows read from the peers' recorded results (a path
with /recorded/: bench/peers/recorded) are marked "(recorded)". PHI and MEMORY lines of the --log
files (the bench output) follow the table.
"""
import statistics
import sys

PEER = {"fall": "liggghts", "dense": "liggghts", "dipole": "lammps"}
SCENE = {"fall": "settle A (after insertion)", "dense": "settle B (settled bed)",
         "dipole": "dipoles", "filtration": "reference filtration"}


def read(paths):
    groups, recorded = {}, set()
    for path in paths:
        with open(path) as f:
            for line in f:
                c = line.rstrip("\n").split("\t")
                if len(c) < 8 or c[0] == "code":
                    continue
                key = (c[0], c[1], int(c[2]), int(c[3]), int(c[4]))
                groups.setdefault(key, []).append(float(c[6]))
                if "/recorded/" in path:
                    recorded.add(key)
    return groups, recorded


def rate(key, times):
    _, _, n, _, steps = key
    return n * steps / statistics.median(times), n * steps / min(times)


def main():
    args = sys.argv[1:]
    logs = args[args.index("--log") + 1:] if "--log" in args else []
    tsvs = args[:args.index("--log")] if "--log" in args else args
    groups, recorded = read(tsvs)
    peers = {}
    for key, t in groups.items():
        if key[0] != "magDEM":
            peers[(key[0], key[1], key[2], key[3], key[4])] = rate(key, t)[0]

    print("| scene | N | code | threads/ranks | steps | runs | particle-steps/s (median) | best "
          "| magDEM/peer vs serial | magDEM/peer same cores |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    order = {"fall": 0, "dense": 1, "dipole": 2, "filtration": 3}
    for key in sorted(groups, key=lambda k: (order.get(k[1], 9), k[2], k[0] != "magDEM", k[0], k[3])):
        code, part, n, ranks, steps = key
        med, best = rate(key, groups[key])
        serial = same = "-"
        if code == "magDEM" and part in PEER:
            near = [k for k in peers if k[0] == PEER[part] and k[1] == part and k[4] == steps
                    and abs(k[2] - n) <= 0.15 * n]
            if near:
                m = min((abs(k[2] - n), k[2]) for k in near)[1]
                mark = "" if m == n else "*"
                p1 = peers.get((PEER[part], part, m, 1, steps))
                pr = peers.get((PEER[part], part, m, ranks, steps))
                serial = f"{med / p1:.2f}{mark}" if p1 else "-"
                same = f"{med / pr:.2f}{mark}" if pr else "-"
        name = code + (" (recorded)" if key in recorded else "")
        print(f"| {SCENE.get(part, part)} | {n} | {name} | {ranks} | {steps} | {len(groups[key])} "
              f"| {med:.3g} | {best:.3g} | {serial} | {same} |")

    for path in logs:
        with open(path) as f:
            for line in f:
                if line.startswith(("PHI", "MEMORY")) or line.startswith("  PHI"):
                    print(line.rstrip())


if __name__ == "__main__":
    main()
