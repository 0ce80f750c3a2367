#!/usr/bin/env python3
"""Dam-break benchmark (issue 3): l0 = 0.008, 0.004, 0.002 m on 1 and 2 ranks, to T = 3
(t = 3 / sqrt(2 g / L)), Courant 0.2, PPE rtol 1e-8 for every run. For each run: particles,
steps, wall time, microseconds per fluid-particle-step, the PPE's share of the step, mean PPE
iterations, and the front error against Martin & Moyce (1952). Each configuration is run
--repeat times and the median wall time is reported (the machine is shared and noisy).

    python3 scripts/bench/bench_dambreak.py [--repeat 3] [--spacings 0.008 0.004 0.002] [--ranks 1 2]
                                      [--csv docs/data/bench_dambreak.csv] [--set KEY=VALUE ...]

--set passes case overrides to every run (e.g. --set solver.pc_radius=2.5); they are written
into the CSV's `sets` column.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rows_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.dirname(HERE)
ROOT = os.path.dirname(SCRIPTS)
sys.path.insert(0, SCRIPTS)
import mpsflow_metrics as metrics  # noqa: E402

L, G = 0.146, 9.81


def run_once(exe, np, l0, out, courant, rtol, sets=()):
    t_end = 3.0 / math.sqrt(2 * G / L) + 0.005
    cmd = [os.path.join(SCRIPTS, 'mpirun.sh'), '-n', str(np), exe, 'run',
           os.path.join(ROOT, 'cases', 'dambreak', 'dambreak.yaml'), '--out', out, '--overwrite',
           '--set', 'spacing=%g' % l0, '--set', 'time.end=%g' % t_end,
           '--set', 'time.courant=%g' % courant, '--set', 'solver.rtol=%g' % rtol,
           '--set', 'output.interval=%g' % t_end]
    for kv in sets:
        cmd += ['--set', kv]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, 'summary.json')) as f:
        s = json.load(f)
    pr = metrics.read_probes(out)
    front, _ = metrics.mm_tables()
    e = metrics.front_error(pr['time'], pr['front'], L, G, front['T'], front['Z'], 3.0)
    return s, e


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--spacings', type=float, nargs='+', default=[0.008, 0.004, 0.002])
    ap.add_argument('--ranks', type=int, nargs='+', default=[1, 2])
    ap.add_argument('--courant', type=float, default=0.2)
    ap.add_argument('--rtol', type=float, default=1e-8)
    ap.add_argument('--work', default=os.path.join(ROOT, 'runs', 'bench'))
    ap.add_argument('--csv', default=None)
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='case override for every run (repeatable)')
    args = ap.parse_args()
    rows = []
    for l0 in args.spacings:
        for np in args.ranks:
            walls, last = [], None
            for r in range(args.repeat):
                out = os.path.join(args.work, 'db_%g_np%d' % (l0, np))
                s, e = run_once(args.exe, np, l0, out, args.courant, args.rtol, args.set)
                walls.append(s['wall_time_s'])
                last = (s, e)
                print('l0 %g np %d run %d: %.2f s' % (l0, np, r, s['wall_time_s']), file=sys.stderr)
            s, e = last
            wall = statistics.median(walls)
            stages = s['stages']
            step_time = sum(stages.values())
            ppe = stages.get('ppe_setup', 0) + stages.get('ppe_solve', 0)
            fluid = s['particles']['fluid_initial']
            rows.append({
                'l0': l0, 'ranks': np, 'fluid': fluid,
                'particles': fluid + s['particles']['wall'] + s['particles']['dummy'],
                'steps': s['steps'], 'wall_s': round(wall, 3),
                'wall_min_s': round(min(walls), 3), 'wall_max_s': round(max(walls), 3),
                'us_per_fluid_particle_step': round(1e6 * wall / (fluid * s['steps']), 3),
                'ppe_share': round(ppe / step_time, 3) if step_time else 0,
                'ppe_solve_share': round(stages.get('ppe_solve', 0) / step_time, 3) if step_time else 0,
                'ppe_iterations_mean': round(s['ppe']['iterations_mean'], 2),
                'front_error_unshifted': round(e['unshifted'], 4),
                'front_error_shifted': round(e['shifted'], 4), 'front_shift': e['shift'],
                'commit': s['provenance']['commit'],
                'sets': ' '.join(args.set),
            })
    rows_csv.write_rows(None, rows)
    if args.csv:
        rows_csv.write_rows(args.csv, rows)


if __name__ == '__main__':
    main()
