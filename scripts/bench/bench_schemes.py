#!/usr/bin/env python3
"""Run time against error (issue 7): the hydrostatic tank and the dam break, swept over
resolution x pressure scheme x kernel, one rank each. For every run it records the particles,
steps, wall and CPU time, microseconds per fluid-particle-step, the PPE's share and mean
iterations, and the errors (bench_measures.py): the tank's bed-pressure error, noise and surface
drift; the dam break's front_error (unshifted and shifted), residual_height_error; for both the
PND volume drift, penetrations and leaked particles. A run stopped by a guard is a row too, with
its status and the time it reached.

    python3 scripts/bench/bench_schemes.py [--cases hydrostatic dambreak]
        [--spacings 0.008 0.004 0.002] [--schemes original single-layer ...]
        [--kernels standard wendland] [--work /tmp/mpsflow_bench] [--csv docs/data/bench_schemes.csv]
    python3 scripts/bench/plot_bench.py     # plots and tables for docs/benchmarks.md

Runs whose directory already holds a summary.json of the same binary are not run again (so a
sweep can be done in parts); --rerun runs them anyway. The CSV keeps the rows of other runs and
replaces those of this invocation. Cost is CPU time (the process's user + system time, from
os.wait4): the machine is shared, and wall time also counts the time other jobs held the core.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bench_measures as bm  # noqa: E402
import rows_csv  # noqa: E402

sys.path.insert(0, os.path.dirname(HERE))
from mpsflow_cli import version  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))

SCHEMES = ['original', 'single-layer', 'single-layer-paper', 'khayyer-gotoh',
           'quasi-compressible', 'tanaka-masunaga', 'kondo-koshizuka', 'wc-mps',
           'khayyer-gotoh+qc', 'tanaka-masunaga+qc']
# A scheme name with '+qc' is its preset with eq. 13's term switched on
# (scheme.quasi_compressibility, docs/case-format.md): the combination that lets the printed
# khayyer-gotoh and tanaka-masunaga sources run past the first 0.1 s.
VARIANTS = {'qc': ['scheme.quasi_compressibility=true']}
KERNELS = ['standard', 'wendland']
STANDARD_ONLY = {'khayyer-gotoh', 'khayyer-gotoh+qc'}   # eq. 14 is derived for the standard kernel (refused otherwise)

# Simulated time and measuring windows. The tank is started hydrostatic and measured over its
# second half; the dam break runs to T = t sqrt(2 g / L) = 3, the end of Martin & Moyce's table
# that the front is compared with, so every scheme is judged on the same stretch.
CASES = {
    'hydrostatic': {'file': 'cases/hydrostatic/hydrostatic.yaml', 'end': 0.5,
                    'window': [0.25, 0.5], 'bed_probe': 'A', 'surface_probe': 'surface'},
    'dambreak': {'file': 'cases/dambreak/dambreak.yaml', 'end': bm.dambreak_end(3.0),
                 'T_end': 3.0},
}


def run_name(case, l0, scheme, kernel):
    return '%s_l0_%g_%s_%s' % (case, l0, scheme, kernel)


def plan(cases, spacings, schemes, kernels):
    runs = []
    for case in cases:
        for l0 in spacings:
            for scheme in schemes:
                for kernel in kernels:
                    if kernel != 'standard' and scheme in STANDARD_ONLY:
                        continue
                    runs.append({'case': case, 'l0': l0, 'scheme': scheme, 'kernel': kernel,
                                 'name': run_name(case, l0, scheme, kernel)})
    return runs


def command(exe, run):
    cfg = CASES[run['case']]
    preset, *variants = run['scheme'].split('+')
    extra = []
    for v in variants:
        for kv in VARIANTS[v]:
            extra += ['--set', kv]
    return [exe, 'run', os.path.join(ROOT, cfg['file']), '--overwrite',
            '--set', 'scheme=%s' % preset, '--set', 'scheme.kernel=%s' % run['kernel'],
            '--set', 'spacing=%g' % run['l0'], '--set', 'time.end=%.6g' % cfg['end'],
            '--set', 'output.interval=%.6g' % cfg['end']] + extra


def execute(exe, run, work):
    """Runs one case; returns the record (exit code, CPU and wall time, load average)."""
    out = os.path.join(work, run['name'])
    cmd = command(exe, run) + ['--out', out]
    os.makedirs(work, exist_ok=True)
    log = open(os.path.join(work, run['name'] + '.log'), 'w')
    load = os.getloadavg()
    t0 = time.time()
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    log.close()
    record = {'command': cmd, 'exit_code': proc.returncode, 'cpu_s': usage.ru_utime + usage.ru_stime,
              'wall_s': time.time() - t0, 'loadavg_start': load, 'loadavg_end': os.getloadavg(),
              'binary': version(exe)}
    with open(bm.record_path(work, run['name']), 'w') as f:
        json.dump(record, f, indent=1)
    return record


def up_to_date(exe, run, work):
    rec = bm.record_path(work, run['name'])
    if not os.path.isfile(rec) or not os.path.isfile(os.path.join(work, run['name'], 'summary.json')):
        return False
    with open(rec) as f:
        return json.load(f).get('binary') == version(exe)


def merge_rows(path, rows):
    """The CSV's rows of other runs, then this invocation's rows, ordered by name."""
    old = []
    if os.path.isfile(path):
        import csv
        with open(path) as f:
            old = [r for r in csv.DictReader(f)]
    names = {r['name'] for r in rows}
    kept = [r for r in old if r['name'] not in names]
    keys = list(rows[0].keys())
    merged = kept + rows
    for r in merged:
        for k in keys:
            r.setdefault(k, '')
    return sorted(merged, key=lambda r: (r['case'], -float(r['l0']), r['scheme'], r['kernel']))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--cases', nargs='+', default=list(CASES), choices=list(CASES))
    ap.add_argument('--spacings', nargs='+', type=float, default=[0.008, 0.004, 0.002])
    ap.add_argument('--schemes', nargs='+', default=SCHEMES, choices=SCHEMES)
    ap.add_argument('--kernels', nargs='+', default=KERNELS, choices=KERNELS)
    ap.add_argument('--work', default='/tmp/mpsflow_bench', help='run directories')
    ap.add_argument('--csv', default=os.path.join(ROOT, 'docs', 'data', 'bench_schemes.csv'))
    ap.add_argument('--rerun', action='store_true', help='run again even if up to date')
    ap.add_argument('--measure-only', action='store_true', help='no runs; measure what is there')
    args = ap.parse_args()
    exe = os.path.abspath(args.exe)
    rows = []
    for run in plan(args.cases, args.spacings, args.schemes, args.kernels):
        if not args.measure_only and (args.rerun or not up_to_date(exe, run, args.work)):
            print('run   %-55s' % run['name'], end='', flush=True)
            rec = execute(exe, run, args.work)
            print(' exit %d, %.1f s CPU' % (rec['exit_code'], rec['cpu_s']), flush=True)
        row = bm.measure(args.work, run, CASES[run['case']])
        if row is None:
            print('skip  %s: no summary.json' % run['name'])
            continue
        rows.append(row)
    if rows:
        rows_csv.write_rows(args.csv, merge_rows(args.csv, rows))
        print('wrote %s (%d rows of this invocation)' % (args.csv, len(rows)))


if __name__ == '__main__':
    main()
