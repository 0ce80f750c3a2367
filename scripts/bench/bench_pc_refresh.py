#!/usr/bin/env python3
"""Reusing the AMG hierarchy across steps (-ppe_pc_refresh N): CPU time, PPE iterations and the
front error of the dam break for several N, the runs of all N interleaved (N1 N2 ... N1 N2 ...)
so that a change of the machine's load hits every N alike.

    python3 scripts/bench/bench_pc_refresh.py [--refresh 1 2 5 10] [--repeat 2]
            [--set spacing=0.004 --set time.end=0.2] [--exe build/mpsflow]
            [--work /tmp/skips/runs/pc_refresh] [--csv docs/data/bench_pc_refresh.csv]

One rank (the preconditioner is reused on one rank only: on several ranks the PPE rows follow
the unknowns and every solve rebuilds it, ppe/pressure_solver.hpp). Reported per N: median CPU
and wall seconds, the CPU ratio to N = 1, mean PPE iterations, AMG set-ups (summary.json
ppe.pc_setups when the binary reports it), front_error (scripts/mpsflow_metrics.py).
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
from ab_runner import median, run_once  # noqa: E402
import mpsflow_metrics  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--case', default=os.path.join(ROOT, 'cases', 'dambreak', 'dambreak.yaml'))
    ap.add_argument('--refresh', type=int, nargs='+', default=[1, 2, 5, 10])
    ap.add_argument('--repeat', type=int, default=2)
    ap.add_argument('--set', dest='sets', action='append', default=None, metavar='KEY=VALUE')
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default='/tmp/skips/runs/pc_refresh')
    ap.add_argument('--csv', default=None)
    args = ap.parse_args()
    sets = args.sets or ['spacing=0.004', 'time.end=0.2', 'output.interval=1']
    res = {n: {'cpu': [], 'wall': [], 'summary': None, 'front': None} for n in args.refresh}
    load0 = os.getloadavg()[0]
    for r in range(args.repeat):
        for n in args.refresh:
            out = os.path.join(args.work, 'refresh_%d' % n)
            s, cpu, wall = run_once(args.exe, args.case, out, sets, ['-ppe_pc_refresh', str(n)])
            res[n]['cpu'].append(cpu)
            res[n]['wall'].append(wall)
            res[n]['summary'] = s
            res[n]['front'] = mpsflow_metrics.dambreak_metrics(out)['front_error']
            print('repeat %d  N=%-3d cpu %.2f s  wall %.2f s  it %.2f' %
                  (r, n, cpu, wall, s['ppe']['iterations_mean']), flush=True)
    load1 = os.getloadavg()[0]
    base = median(res[args.refresh[0]]['cpu'])
    rows = []
    for n in args.refresh:
        s = res[n]['summary']
        fe = res[n]['front']
        rows.append({
            'refresh': n, 'repeats': args.repeat,
            'cpu_s': round(median(res[n]['cpu']), 3),
            'wall_s': round(median(res[n]['wall']), 3),
            'cpu_ratio': round(median(res[n]['cpu']) / base, 3),
            'steps': s['steps'],
            'ppe_iterations_mean': round(s['ppe']['iterations_mean'], 3),
            'ppe_iterations_max': s['ppe']['iterations_max'],
            'pc_setups': s['ppe'].get('pc_setups', ''),
            'ppe_solve_s': round(s['stages'].get('ppe_solve', 0.0), 3),
            'ppe_setup_s': round(s['stages'].get('ppe_setup', 0.0), 3),
            'front_error': round(fe['unshifted'], 5) if isinstance(fe, dict) and 'unshifted' in fe
                           else fe,
            'front_error_shifted': round(fe['shifted'], 5) if isinstance(fe, dict) and 'shifted' in fe
                                   else '',
            'commit': s['provenance']['commit'],
            'sets': ' '.join(sets), 'load_before': round(load0, 2), 'load_after': round(load1, 2),
        })
    w = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    if args.csv:
        with open(args.csv, 'w', newline='') as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == '__main__':
    main()
