#!/usr/bin/env python3
"""The scaling table of bench/parallel/runParallelScaling.

    scalingTable.py results.tsv ranks.tsv memory_np1.tsv memory_np2.tsv ...

Per scene and configuration (1 thread, 2 threads, 2 ranks; LIGGGHTS on 1
and 2 ranks where it ran): the median
particle-steps/s over the rounds and its spread (min-max), the speed-up
over 1 thread as the median of the per-round ratios with their range; the
weak-scaling efficiency (2 ranks at 1e5 against 1 thread at 5e4, per
round); the same two ratios from the ranks' work (CPU time outside the
communicator; the slowest rank's); each rank's resident memory, owned beads
and ghosts, bytes sent per step.
"""
import csv
import statistics
import sys
from collections import defaultdict


def rank_work(path):
    """(scene, config) -> per run, the largest work_cpu_s of its ranks."""
    work = defaultdict(list)
    for line in open(path):
        cells = line.rstrip('\n').split('\t')
        fields = dict(kv.split('=') for kv in cells[3:])
        key = tuple(cells[0].split('/'))
        if fields['rank'] == '0':
            work[key].append(0.0)
        work[key][-1] = max(work[key][-1], float(fields['work_cpu_s']))
    return work


def spread(values):
    return f'{statistics.median(values):.2f} ({min(values):.2f}-{max(values):.2f})'


def main():
    rows = list(csv.DictReader(open(sys.argv[1]), delimiter='\t'))
    work = rank_work(sys.argv[2])
    rate = defaultdict(list)  # (scene, config) -> per round
    size = {}
    for r in rows:
        scene, config = r['config'].split('/')
        rate[(scene, config)].append(float(r['particle_steps_per_s']))
        size[scene] = int(r['N'])
    peers = sorted({s for s, _ in rate if s.endswith('peer')})
    scenes = sorted({s for s, _ in rate if not s.endswith('peer')}, key=lambda s: (s.startswith('dense'), size[s]))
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
    if peers:
        print('\n| LIGGGHTS scene | N | 1 rank [1e6 p-steps/s] | 2 ranks | 2 ranks / 1 rank |')
        print('|---|---|---|---|---|')
        for s in peers:
            one, two = rate[(s, 'LIGGGHTS1rank')], rate[(s, 'LIGGGHTS2ranks')]
            r = [b / a for a, b in zip(one, two)]
            print(f'| {s[:-4]} | {size[s]} | {statistics.median(one) / 1e6:.1f} ({min(one) / 1e6:.1f}-{max(one) / 1e6:.1f}) | '
                  f'{statistics.median(two) / 1e6:.1f} ({min(two) / 1e6:.1f}-{max(two) / 1e6:.1f}) | '
                  f'{statistics.median(r):.2f} ({min(r):.2f}-{max(r):.2f}) |')
    if ('fall5e4', '1thread') in rate and ('fall1e5', '2ranks') in rate:
        # the same work per rank: efficiency = (t / N) on 1 rank over (t / (N/2)) on 2,
        # in particle-steps/s rate(2 ranks) / (2 rate(1 rank))
        eff = [b / (2.0 * a) for a, b in zip(rate[('fall5e4', '1thread')], rate[('fall1e5', '2ranks')])]
        print(f'\nWeak scaling (falling beds, 5e4 beads per rank): efficiency {statistics.median(eff):.2f}'
              f' ({min(eff):.2f}-{max(eff):.2f})')
    print('\nThe ranks\' work (CPU seconds outside the communicator, the slowest rank;'
          ' speed-up = 1 thread / 2 ranks, per round):\n')
    print('| scene | N | 1 thread [s] | 2 ranks [s] | work speed-up |')
    print('|---|---|---|---|---|')
    for s in scenes:
        one, two = work[(s, '1thread')], work[(s, '2ranks')]
        if one and two:
            print(f'| {s} | {size[s]} | {statistics.median(one):.3g} | {statistics.median(two):.3g} | '
                  f'{spread([a / b for a, b in zip(one, two)])} |')
    if work[('fall5e4', '1thread')] and work[('fall1e5', '2ranks')]:
        eff = [a / b for a, b in zip(work[('fall5e4', '1thread')], work[('fall1e5', '2ranks')])]
        print(f'\nWeak scaling by the work (5e4 beads per rank): efficiency {spread(eff)}')
    if len(sys.argv) > 3:
        print('\n| ranks | rank | resident MB | owned | ghosts | bytes sent per step |')
        print('|---|---|---|---|---|---|')
    for path in sys.argv[3:]:
        for line in open(path):
            f = dict(kv.split('=') for kv in line.split('\t')[3:])
            print(f"| {f['processors']} | {f['rank']} | {float(f['resident_MB']):.0f} | {f['owned']} | "
                  f"{f['ghosts']} | {f['sent_bytes_per_step'].strip()} |")


if __name__ == '__main__':
    main()
