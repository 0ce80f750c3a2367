#!/usr/bin/env python3
"""What each skipped stage saves (issue 7, item 4), measured as a ratio in one invocation: for
every skip the case runs with the skip on (A) and off (B), alternating A B A B ... so that a
change of the machine's load hits both alike; CPU time (user + system of the run's process,
os.wait4) is the figure to trust on a shared machine, wall time is reported beside it.

    python3 scripts/bench/bench_skips.py [--repeat 3] [--only NAME ...] [--exe build/mpsflow]
            [--work /tmp/skips/runs/bench_skips] [--csv docs/data/bench_skips.csv]

Per skip: the medians over the repeats of CPU and wall seconds of A and B, the ratios B / A
(> 1: the skip saves time), CPU per step, the skipped stage's own timer in B (summary.json
`stages`), and the PPE figures. The first row, `control`, runs the same case as A and B: its
ratio shows how far from 1 two identical runs land (the noise floor). Skips that cannot be switched off alone are measured as honestly
as possible and say so in `note`: viscosity (nu = 0 against nu = 1e-6, which also changes the
flow), dummy rows (the single-layer scheme against the original, different schemes), and the
open boundaries, which no case can drop (their stage's share of the step instead, `kind` share).
One rank (MPI singleton), every run short (a few seconds of CPU).
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from ab_runner import median, run_once  # noqa: E402


def case(name):
    return os.path.join(ROOT, 'cases', name, name + '.yaml')


DAMBREAK = ['spacing=0.004', 'time.end=0.15', 'output.interval=1']
HYDROSTATIC = ['time.end=0.5', 'output.interval=1']
CHANNEL = ['time.end=0.3', 'output.interval=1']

# name, case, common --set, (A sets, A petsc), (B sets, B petsc), stage timer of B, note.
# A = the skip on (the default), B = off.
COMPARISONS = [
    ('control', case('dambreak'), DAMBREAK, ([], []), ([], []), None,
     'A and B are the same run: the noise floor (and any A-before-B bias) of this bench'),
    ('dry_wall_rows', case('dambreak'), DAMBREAK,
     (['solver.dry_wall_rows=skip'], []), (['solver.dry_wall_rows=keep'], []), None,
     'solver.dry_wall_rows skip vs keep; AMG rebuilt every solve (unknowns layout)'),
    ('dry_wall_rows_pc_refresh_2', case('dambreak'), DAMBREAK,
     (['solver.dry_wall_rows=skip'], ['-ppe_pc_refresh', '2']),
     (['solver.dry_wall_rows=keep'], ['-ppe_pc_refresh', '2']), None,
     'the same with -ppe_pc_refresh 2 (particles layout: keep gives every dry wall a '
     'diagonal-only row)'),
    ('pc_setup', case('dambreak'), DAMBREAK,
     ([], ['-ppe_pc_refresh', '2']), ([], ['-ppe_pc_refresh', '1']), None,
     'AMG hierarchy reused for 2 solves (-ppe_pc_refresh 2) vs rebuilt every solve'),
    ('viscosity', case('dambreak'), DAMBREAK,
     (['physics.viscosity=0'], []), (['physics.viscosity=1e-6'], []), 'viscosity',
     'nu = 0 vs nu = 1e-6: no off switch, the viscous run is also a different flow '
     '(B adds the list at r^n and the viscous stage)'),
    ('viscosity_channel', case('channel'), CHANNEL,
     (['physics.viscosity=0'], []), (['physics.viscosity=1e-6'], []), 'viscosity',
     'channel (single-layer, inlet, outlet): nu = 0 vs its nu = 1e-6, also a different flow'),
    ('dummy_rows', case('hydrostatic'), HYDROSTATIC,
     (['scheme=single-layer'], []), (['scheme=original'], []), None,
     'hydrostatic tank l0 = 0.01 m: single-layer scheme vs original (dummy rows): different '
     'schemes, the ratio includes more than the dummy rows'),
]
# name, case, common --set, stage: the share of a stage that cannot be switched off.
SHARES = [
    ('open_boundaries', case('channel'), CHANNEL, 'open_boundaries',
     'channel: share of the open_boundaries stage in the step (inlet rows, outlet); no case '
     'runs without its open boundaries'),
]


def stage_total(s):
    return sum(s['stages'].values())


def measure(args, name, case_path, common, a, b, stage, note):
    res = {'A': {'cpu': [], 'wall': [], 's': None}, 'B': {'cpu': [], 'wall': [], 's': None}}
    for r in range(args.repeat):
        for label, (sets, petsc) in (('A', a), ('B', b)):
            out = os.path.join(args.work, '%s_%s' % (name, label))
            s, cpu, wall = run_once(args.exe, case_path, out, common + sets, petsc)
            res[label]['cpu'].append(cpu)
            res[label]['wall'].append(wall)
            res[label]['s'] = s
            print('%-28s %s repeat %d: cpu %.2f s wall %.2f s steps %d' %
                  (name, label, r, cpu, wall, s['steps']), flush=True)
    sa, sb = res['A']['s'], res['B']['s']
    ca, cb = median(res['A']['cpu']), median(res['B']['cpu'])
    wa, wb = median(res['A']['wall']), median(res['B']['wall'])
    return {
        'skip': name, 'kind': 'ratio', 'case': os.path.basename(case_path),
        'sets': ' '.join(common), 'A_skip_on': ' '.join(a[0] + a[1]) or '(default)',
        'B_skip_off': ' '.join(b[0] + b[1]), 'repeats': args.repeat,
        'cpu_A_s': round(ca, 3), 'cpu_B_s': round(cb, 3), 'cpu_ratio_B_over_A': round(cb / ca, 3),
        'wall_A_s': round(wa, 3), 'wall_B_s': round(wb, 3), 'wall_ratio_B_over_A': round(wb / wa, 3),
        'steps_A': sa['steps'], 'steps_B': sb['steps'],
        'cpu_per_step_ratio': round((cb / sb['steps']) / (ca / sa['steps']), 3),
        'stage_B_s': round(sb['stages'].get(stage, 0.0), 3) if stage else '',
        'stage_B_share': round(sb['stages'].get(stage, 0.0) / stage_total(sb), 4) if stage else '',
        'ppe_it_A': round(sa['ppe']['iterations_mean'], 2),
        'ppe_it_B': round(sb['ppe']['iterations_mean'], 2),
        'pc_setups_A': sa['ppe'].get('pc_setups', ''), 'pc_setups_B': sb['ppe'].get('pc_setups', ''),
        'dry_walls_mean_A': round(sa['ppe'].get('dry_walls_mean', 0.0), 1),
        'particles_A': sa['particles']['fluid_final'] + sa['particles']['wall'] + sa['particles']['dummy'],
        'particles_B': sb['particles']['fluid_final'] + sb['particles']['wall'] + sb['particles']['dummy'],
        'commit': sa['provenance']['commit'], 'note': note,
    }


def share(args, name, case_path, common, stage, note):
    shares, cpus, walls, s = [], [], [], None
    for r in range(args.repeat):
        out = os.path.join(args.work, name)
        s, cpu, wall = run_once(args.exe, case_path, out, common)
        shares.append(s['stages'].get(stage, 0.0) / stage_total(s))
        cpus.append(cpu)
        walls.append(wall)
        print('%-28s repeat %d: cpu %.2f s, %s share %.4f' % (name, r, cpu, stage, shares[-1]),
              flush=True)
    return {
        'skip': name, 'kind': 'share', 'case': os.path.basename(case_path), 'sets': ' '.join(common),
        'A_skip_on': '', 'B_skip_off': '(as the case is)', 'repeats': args.repeat,
        'cpu_B_s': round(median(cpus), 3), 'wall_B_s': round(median(walls), 3),
        'steps_B': s['steps'], 'stage_B_s': round(s['stages'].get(stage, 0.0), 3),
        'stage_B_share': round(median(shares), 4),
        'ppe_it_B': round(s['ppe']['iterations_mean'], 2),
        'particles_B': s['particles']['fluid_final'] + s['particles']['wall'] + s['particles']['dummy'],
        'commit': s['provenance']['commit'], 'note': note,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--only', nargs='*', default=None, help='names of the skips to measure')
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default='/tmp/skips/runs/bench_skips')
    ap.add_argument('--csv', default=os.path.join(ROOT, 'docs', 'data', 'bench_skips.csv'))
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    rows = []
    for c in COMPARISONS:
        if args.only is None or c[0] in args.only:
            rows.append(measure(args, *c))
    for c in SHARES:
        if args.only is None or c[0] in args.only:
            rows.append(share(args, *c))
    load1 = os.getloadavg()[0]
    fields = ['skip', 'kind', 'case', 'sets', 'A_skip_on', 'B_skip_off', 'repeats', 'cpu_A_s',
              'cpu_B_s', 'cpu_ratio_B_over_A', 'wall_A_s', 'wall_B_s', 'wall_ratio_B_over_A',
              'steps_A', 'steps_B', 'cpu_per_step_ratio', 'stage_B_s', 'stage_B_share',
              'ppe_it_A', 'ppe_it_B', 'pc_setups_A', 'pc_setups_B', 'dry_walls_mean_A',
              'particles_A', 'particles_B', 'commit', 'load_before', 'load_after', 'note']
    for r in rows:
        r['load_before'], r['load_after'] = round(load0, 2), round(load1, 2)
    os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    with open(args.csv, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=fields, restval='')
        w.writeheader()
        w.writerows(rows)
    w = csv.DictWriter(sys.stdout, fieldnames=fields, restval='')
    w.writeheader()
    w.writerows(rows)


if __name__ == '__main__':
    main()
