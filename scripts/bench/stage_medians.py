#!/usr/bin/env python3
"""Median stage seconds (summary.json `stages`) of groups of run directories, as a markdown
table, with the ratio of each group to the first.

    python3 scripts/bench/stage_medians.py --group base 'RUNS/wa_base_*/db_0.002_np1' \
        --group new 'RUNS/wa_new_*/db_0.002_np1' [--json OUT.json]

Each --group takes a label and a glob of run directories; every directory must hold a
summary.json. The rows are the stages that ran in any run, then `total` (the sum of the
stages, i.e. the time of the steps without set-up and output) and `steps`.
"""
import argparse
import glob
import json
import os
import statistics
import sys


def load(pattern):
    dirs = sorted(glob.glob(pattern))
    if not dirs:
        sys.exit('no run directory matches %r' % pattern)
    runs = []
    for d in dirs:
        path = os.path.join(d, 'summary.json')
        try:
            with open(path) as f:
                runs.append(json.load(f))
        except OSError as e:
            sys.exit('%s: %s' % (path, e))
    return dirs, runs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--group', nargs=2, action='append', metavar=('LABEL', 'GLOB'), required=True)
    ap.add_argument('--json', help='write the per-run stages and the medians here')
    args = ap.parse_args()
    groups = []
    for label, pattern in args.group:
        dirs, runs = load(pattern)
        groups.append((label, dirs, runs))
    stages = []
    for _, _, runs in groups:
        for s in runs:
            for k in s.get('stages', {}):
                if k not in stages:
                    stages.append(k)
    rows = stages + ['total', 'steps']

    def values(runs, key):
        if key == 'steps':
            return [s['steps'] for s in runs]
        if key == 'total':
            return [sum(s.get('stages', {}).values()) for s in runs]
        return [s.get('stages', {}).get(key, 0.0) for s in runs]

    med = {label: {k: statistics.median(values(runs, k)) for k in rows} for label, _, runs in groups}
    first = groups[0][0]
    head = ['stage'] + ['%s [s] (%d runs)' % (label, len(runs)) for label, _, runs in groups]
    head += ['%s / %s' % (label, first) for label, _, _ in groups[1:]]
    print('| ' + ' | '.join(head) + ' |')
    print('|' + '---|' * len(head))
    for k in rows:
        cells = [k] + ['%.2f' % med[label][k] if k != 'steps' else '%d' % med[label][k]
                       for label, _, _ in groups]
        for label, _, _ in groups[1:]:
            base = med[first][k]
            cells.append('%.2f' % (med[label][k] / base) if base else '-')
        print('| ' + ' | '.join(cells) + ' |')
    if args.json:
        out = {'medians': med, 'runs': {label: [{'dir': d, 'stages': s.get('stages', {}),
                                                  'steps': s['steps'],
                                                  'commit': s.get('provenance', {}).get('commit')}
                                                 for d, s in zip(dirs, runs)]
                                        for label, dirs, runs in groups}}
        with open(args.json, 'w') as f:
            json.dump(out, f, indent=1)


if __name__ == '__main__':
    main()
