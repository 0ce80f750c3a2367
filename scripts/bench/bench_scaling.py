#!/usr/bin/env python3
"""Dam-break size sweep (issue 6): cost per fluid-particle-step, stage shares, PPE iterations,
AMG set-up per solve, memory per particle and load balance from ~1e4 to ~1e6 fluid particles,
on 1 and 2 ranks.

    python3 scripts/bench/bench_scaling.py [--spacings 0.002 0.0011 0.00063 0.00035 0.0002]
        [--ranks 1 2] [--repeat 3] [--repeat-large 2] [--warmup 2] [--work 1.5e6]
        [--csv docs/data/bench_scaling.csv [--append]] [--exe build/mpsflow] [--set KEY=VALUE ...]

The case is cases/dambreak/dambreak.yaml as it stands (original scheme, clamping, collisions,
PPE CG + BoomerAMG at solver.rtol 1e-8 -- set explicitly, never loosened), refined by
`spacing`. Every run starts from the column at rest and makes a fixed number of steps of the
collapse: the case's adaptive step (time.courant 0.2) with time.dt_max = 0.2 l0 / sqrt(2 g H),
i.e. Courant 0.2 against the velocity scale sqrt(2 g H) of the collapse (H = 0.292 m). While the
fluid is still slow the step stays at dt_max, so every run makes exactly the steps asked for.

Set-up and warm-up are separated by differencing: each repeat runs the same case twice, back to
back, with W (--warmup) and W + n steps (n from --work: about work / fluid, at least 3). The
simulation is deterministic, so the first W steps of both runs are identical and every per-step
figure below is (run B - run A) / n: the stage timers of summary.json (`stages.*`, rank 0's
wall time), the process CPU time (user + sys of every rank, /usr/bin/time), PETSc's -log_view
events (PCSetUp = BoomerAMG set-up, KSPSolve) and the PPE iteration count. Geometry generation,
partitioning, the first matrix and AMG allocation, the frames and the final checkpoint cancel.
Peak RSS (/usr/bin/time, summed over ranks) of run B is divided by all particles. Each
configuration is repeated --repeat times (--repeat-large for >= 3e5 fluid particles) and the
median of each figure is reported with min and max of the per-step wall cost. The load average
(/proc/loadavg) is recorded before and after each configuration.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rows_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.dirname(HERE)
ROOT = os.path.dirname(SCRIPTS)
CASE = os.path.join(ROOT, 'cases', 'dambreak', 'dambreak.yaml')
G, H = 9.81, 0.292
STAGES = ['halo', 'neighbors', 'predictor', 'pnd', 'ppe_setup', 'ppe_solve', 'corrector',
          'collision']
# rank wrapper: per-rank /usr/bin/time record  "elapsed user sys maxrss_kB"
WRAP = 'exec /usr/bin/time -f "%e %U %S %M" -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"'


def loadavg():
    with open('/proc/loadavg') as f:
        return float(f.read().split()[0])


def parse_log_view(text):
    """Per-stage event table of -log_view: {(stage, event): (count, max_time_s)}."""
    events, stage = {}, None
    for line in text.splitlines():
        m = re.match(r'--- Event Stage \d+: (\S+)', line)
        if m:
            stage = m.group(1)
            continue
        if stage is None:
            continue
        if line.startswith('----') or line.startswith('Object Type'):
            if events:
                break   # end of the event table
            continue
        parts = line.split()
        if len(parts) >= 4 and re.match(r'^[A-Za-z]\w*$', parts[0]):
            try:
                events[(stage, parts[0])] = (int(parts[1]), float(parts[3]))
            except ValueError:
                pass
    return events


def run_once(exe, np, l0, steps, dt, out, sets=()):
    t_end = steps * dt
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    tbase = os.path.join(out, 'rusage')
    cmd = [os.path.join(SCRIPTS, 'mpirun.sh'), '-n', str(np), 'sh', '-c', WRAP, tbase, exe, 'run',
           CASE, '--out', out, '--overwrite',
           '--set', 'spacing=%g' % l0, '--set', 'time.courant=0.2',
           '--set', 'time.dt_max=%.17g' % dt, '--set', 'time.end=%.17g' % t_end,
           '--set', 'solver.rtol=1e-8', '--set', 'output.interval=0',
           '--set', 'output.fields=[position]', '--set', 'guards.max_particles=100000000',
           '-log_view']
    for kv in sets:
        cmd[-1:-1] = ['--set', kv]
    env = dict(os.environ, OMP_NUM_THREADS='1')
    p = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, env=env)
    with open(os.path.join(out, 'log.txt'), 'w') as f:
        f.write(p.stdout)
    with open(os.path.join(out, 'summary.json')) as f:
        s = json.load(f)
    if s['steps'] != steps:
        raise RuntimeError('%s: %d steps, expected %d (step left dt_max?)' % (out, s['steps'], steps))
    ru = []
    for r in range(np):
        with open('%s.%d' % (tbase, r)) as f:
            ru.append([float(x) for x in f.read().split()[-4:]])
    ev = parse_log_view(p.stdout)
    return {'s': s, 'cpu': sum(x[1] + x[2] for x in ru), 'rss_kb': sum(x[3] for x in ru),
            'ev': ev}


def per_step(a, b, n):
    """Figures of the n steps that run b made beyond run a."""
    sa, sb = a['s'], b['s']
    st = {k: (sb['stages'].get(k, 0) - sa['stages'].get(k, 0)) / n for k in
          set(sb['stages']) | set(sa['stages'])}
    it_a = sa['ppe']['iterations_mean'] * sa['ppe']['solves']
    it_b = sb['ppe']['iterations_mean'] * sb['ppe']['solves']
    solves = sb['ppe']['solves'] - sa['ppe']['solves']

    def ev(stage, name):
        ca, ta = a['ev'].get((stage, name), (0, 0.0))
        cb, tb = b['ev'].get((stage, name), (0, 0.0))
        return cb - ca, tb - ta

    n_pc, t_pc = ev('ppe_solve', 'PCSetUp')
    n_ksp, t_ksp = ev('ppe_solve', 'KSPSolve')
    n_mv, t_mv = ev('ppe_solve', 'MatMult')
    n_pa, t_pa = ev('ppe_solve', 'PCApply')
    return {
        'stages': st, 'stage_sum': sum(st.values()),
        'wall': (sb['wall_time_s'] - sa['wall_time_s']) / n,
        'cpu': (b['cpu'] - a['cpu']) / n,
        'iterations': (it_b - it_a) / solves if solves else float('nan'),
        'amg_setup': t_pc / n_pc if n_pc else float('nan'),
        'ksp_solve': t_ksp / n_ksp if n_ksp else float('nan'),
        'pc_apply': t_pa / n_pa if n_pa else float('nan'),
        'matmult': t_mv / n_mv if n_mv else float('nan'),
    }


def steps_for(fluid, work):
    return max(3, min(60, int(round(work / fluid))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--spacings', type=float, nargs='+',
                    default=[0.002, 0.0011, 0.00063, 0.00035, 0.0002])
    ap.add_argument('--ranks', type=int, nargs='+', default=[1, 2])
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--repeat-large', type=int, default=2, help='repeats at >= 3e5 fluid')
    ap.add_argument('--warmup', type=int, default=2, help='steps of run A (W)')
    ap.add_argument('--work', type=float, default=1.5e6,
                    help='timed fluid-particle-steps per run: n = work / fluid, in [3, 60]')
    ap.add_argument('--out', default=os.path.join('/tmp', 'mpsflow_bench_scaling'))
    ap.add_argument('--csv', default=None)
    ap.add_argument('--append', action='store_true',
                    help='keep the rows already in --csv (a sweep made in several parts)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='case override for every run (repeatable; in the CSV column sets)')
    args = ap.parse_args()
    rows = []
    if args.append and args.csv and os.path.exists(args.csv):
        with open(args.csv) as f:
            rows = list(csv.DictReader(f))
    for l0 in args.spacings:
        dt = 0.2 * l0 / math.sqrt(2 * G * H)
        for np in args.ranks:
            load0 = loadavg()
            t0 = time.time()
            figs, last_b, n = [], None, None
            repeat, r = None, 0
            while True:
                out = os.path.join(args.out, 'l%g_np%d' % (l0, np))
                a = run_once(args.exe, np, l0, args.warmup, dt, out + '_A', args.set)
                if n is None:
                    n = steps_for(a['s']['particles']['fluid_initial'], args.work)
                    big = a['s']['particles']['fluid_initial'] >= 3e5
                    repeat = args.repeat_large if big else args.repeat
                b = run_once(args.exe, np, l0, args.warmup + n, dt, out + '_B', args.set)
                f = per_step(a, b, n)
                figs.append(f)
                last_b = b
                print('l0 %g np %d run %d: %d timed steps, %.3f s/step wall, %.3f s/step CPU, '
                      '%.2f it, load %.2f' % (l0, np, r, n, f['stage_sum'], f['cpu'],
                                              f['iterations'], loadavg()),
                      file=sys.stderr, flush=True)
                r += 1
                if r >= repeat:
                    break
            load1 = loadavg()
            s = last_b['s']
            fluid = s['particles']['fluid_initial']
            total = fluid + s['particles']['wall'] + s['particles']['dummy']
            med = lambda key: statistics.median(f[key] for f in figs)  # noqa: E731
            per_stage = {k: statistics.median(f['stages'].get(k, 0) for f in figs) for k in STAGES}
            ssum = sum(per_stage.values())
            step_cost = [f['stage_sum'] for f in figs]
            d = s['decomposition']
            t_end = (args.warmup + n) * dt
            row = {
                'l0': l0, 'ranks': np, 'fluid': fluid, 'particles': total,
                'warmup_steps': args.warmup, 'timed_steps': n, 'repeats': len(figs),
                'dt_s': '%.4g' % dt, 'courant_nominal': 0.2,
                'courant_est_end': round(G * t_end * dt / l0, 4),
                'rtol': 1e-8,
                'us_per_fluid_particle_step': round(1e6 * ssum / fluid, 3),
                'us_min': round(1e6 * min(step_cost) / fluid, 3),
                'us_max': round(1e6 * max(step_cost) / fluid, 3),
                'us_wall_total': round(1e6 * med('wall') / fluid, 3),
                'us_cpu': round(1e6 * med('cpu') / fluid, 3),
            }
            for k in STAGES:
                row['share_' + k] = round(per_stage[k] / ssum, 4) if ssum else 0
            row.update({
                'ppe_iterations_mean': round(med('iterations'), 2),
                'amg_setup_ms_per_solve': round(1e3 * med('amg_setup'), 2),
                'ksp_solve_ms_per_solve': round(1e3 * med('ksp_solve'), 2),
                'pc_apply_ms': round(1e3 * med('pc_apply'), 3),
                'matmult_ms': round(1e3 * med('matmult'), 3),
                'peak_rss_mb': round(last_b['rss_kb'] / 1024, 1),
                'rss_bytes_per_particle': round(1024 * last_b['rss_kb'] / total, 0),
                'imbalance_now': round(d['imbalance']['now'], 4),
                'imbalance_worst': round(d['imbalance']['worst_check'], 4),
                'owned_max': d['owned']['max'], 'owned_mean': d['owned']['mean'],
                'ghosts_mean': d['ghosts']['mean'],
                'ghost_fraction': round(d['ghosts']['mean'] / d['owned']['mean'], 4)
                if d['owned']['mean'] else 0,
                'load_before': load0, 'load_after': load1,
                'config_wall_s': round(time.time() - t0, 1),
                'date': time.strftime('%Y-%m-%d'),
                'commit': s['provenance']['commit'],
                'sets': ' '.join(args.set),
            })
            rows.append(row)
            if args.csv:   # written after every configuration: a partial sweep is kept
                write_csv(args.csv, rows)
    write_csv(None, rows)


def write_csv(path, rows):
    rows_csv.write_rows(path, rows)


if __name__ == '__main__':
    main()
