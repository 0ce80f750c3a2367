#!/usr/bin/env python3
"""Cost of two schemes on one case, as a ratio measured in the same time window: the runs of the
two schemes alternate (A B A B ...), so a change of the machine's load hits both alike.

    python3 scripts/bench/scheme_ratio.py CASE [--schemes single-layer original] [--repeat 3]
            [--set KEY=VALUE ...] [--exe build/mpsflow] [--work runs/scheme_ratio]

For each scheme: the median wall time and the median CPU time (user + system of the run's
process, from os.wait4) over the repeats, the particle counts and the steps; then the ratios
A / B of the medians. CPU time is the figure to trust on a loaded machine (a preempted run's wall
time grows, its CPU time much less); both are printed, with the load average.
"""
import argparse
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import ab_runner  # noqa: E402  (one CPU-timed run, shared with bench_skips.py)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('case')
    ap.add_argument('--schemes', nargs=2, default=['single-layer', 'original'])
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--set', dest='sets', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default=os.path.join(ROOT, 'runs', 'scheme_ratio'))
    args = ap.parse_args()
    res = {s: {'wall': [], 'cpu': []} for s in args.schemes}
    load0 = os.getloadavg()[0]
    for r in range(args.repeat):
        for scheme in args.schemes:
            out = os.path.join(args.work, scheme)
            s, cpu, _ = ab_runner.run_once(args.exe, args.case, out,
                                           ['scheme=' + scheme] + list(args.sets))
            res[scheme]['wall'].append(s['wall_time_s'])
            res[scheme]['cpu'].append(cpu)
            res[scheme]['summary'] = s
            print('run %d %-14s wall %.2f s  cpu %.2f s' % (r + 1, scheme, s['wall_time_s'], cpu),
                  file=sys.stderr, flush=True)
    load1 = os.getloadavg()[0]
    a, b = args.schemes
    med = {s: (statistics.median(res[s]['wall']), statistics.median(res[s]['cpu']))
           for s in args.schemes}
    print('| scheme | fluid | wall | dummy | steps | PPE it. | median wall [s] | median CPU [s] |')
    print('|---|---|---|---|---|---|---|---|')
    for s in args.schemes:
        sm = res[s]['summary']
        p = sm['particles']
        print('| %s | %d | %d | %d | %d | %.1f | %.2f | %.2f |' % (
            s, p['fluid_initial'], p['wall'], p['dummy'], sm['steps'], sm['ppe']['iterations_mean'],
            med[s][0], med[s][1]))
    print('\n%s / %s: wall %.3f, CPU %.3f (median of %d alternating runs each; load average %.1f '
          'at the start, %.1f at the end; commit %s)' % (
              a, b, med[a][0] / med[b][0], med[a][1] / med[b][1], args.repeat, load0, load1,
              res[a]['summary']['provenance']['commit']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
