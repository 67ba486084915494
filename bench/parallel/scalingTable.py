#!/usr/bin/env python3
"""The scaling table of bench/parallel/runParallelScaling.

    scalingTable.py results.tsv memory_np1.tsv memory_np2.tsv ...

Per scene and configuration (1 thread, 2 threads, 2 ranks): the median
particle-steps/s over the rounds and its spread (min-max), the speed-up
over 1 thread as the median of the per-round ratios with their range; the
weak-scaling efficiency (2 ranks at 1e5 against 1 thread at 5e4, per
round); each rank's resident memory, owned beads and ghosts, bytes sent per
step.
"""
import csv
import statistics
import sys
from collections import defaultdict


def main():
    rows = list(csv.DictReader(open(sys.argv[1]), delimiter='\t'))
    rate = defaultdict(list)  # (scene, config) -> per round
    size = {}
    for r in rows:
        scene, config = r['config'].split('/')
        rate[(scene, config)].append(float(r['particle_steps_per_s']))
        size[scene] = int(r['N'])
    scenes = sorted({s for s, _ in rate}, key=lambda s: (s.startswith('dense'), size[s]))
    print('| scene | N | 1 thread [1e6 p-steps/s] | 2 threads | 2 ranks | 2 threads / 1 thread | 2 ranks / 1 thread |')
    print('|---|---|---|---|---|---|---|')
    for s in scenes:
        cells = []
        for c in ('1thread', '2threads', '2ranks'):
            v = rate[(s, c)]
            cells.append(f'{statistics.median(v) / 1e6:.1f} ({min(v) / 1e6:.1f}-{max(v) / 1e6:.1f})')
        ratios = []
        for c in ('2threads', '2ranks'):
            r = [a / b for a, b in zip(rate[(s, c)], rate[(s, '1thread')])]
            ratios.append(f'{statistics.median(r):.2f} ({min(r):.2f}-{max(r):.2f})')
        print(f'| {s} | {size[s]} | ' + ' | '.join(cells + ratios) + ' |')
    if ('fall5e4', '1thread') in rate and ('fall1e5', '2ranks') in rate:
        # the same work per rank: efficiency = (t / N) on 1 rank over (t / (N/2)) on 2,
        # in particle-steps/s rate(2 ranks) / (2 rate(1 rank))
        eff = [b / (2.0 * a) for a, b in zip(rate[('fall5e4', '1thread')], rate[('fall1e5', '2ranks')])]
        print(f'\nWeak scaling (falling beds, 5e4 beads per rank): efficiency {statistics.median(eff):.2f}'
              f' ({min(eff):.2f}-{max(eff):.2f})')
    print('\n| ranks | rank | resident MB | owned | ghosts | bytes sent per step |')
    print('|---|---|---|---|---|---|')
    for path in sys.argv[2:]:
        for line in open(path):
            f = dict(kv.split('=') for kv in line.split('\t')[3:])
            print(f"| {f['processors']} | {f['rank']} | {float(f['resident_MB']):.0f} | {f['owned']} | "
                  f"{f['ghosts']} | {f['sent_bytes_per_step'].strip()} |")


if __name__ == '__main__':
    main()
