"""One mpsflow run on one rank, timed by CPU (os.wait4: user + system of the run's process) and
wall time; shared by bench_skips.py and bench_pc_refresh.py.

The run is started directly (MPI singleton, no mpirun), with its output in a log file beside
the run directory (a pipe could fill and block a long run).
"""
import json
import os
import statistics
import subprocess
import time


def run_once(exe, case, out, sets=(), petsc=()):
    """Run `case` into `out`; returns (summary dict, cpu seconds, wall seconds)."""
    cmd = [exe, 'run', case, '--out', out, '--overwrite']
    for s in sets:
        cmd += ['--set', s]
    cmd += list(petsc)
    env = dict(os.environ, OMP_NUM_THREADS='1')
    os.makedirs(os.path.dirname(out.rstrip('/')) or '.', exist_ok=True)
    log = out.rstrip('/') + '.log'
    t0 = time.monotonic()
    with open(log, 'w') as f:
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env)
        _, status, usage = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        with open(log) as f:
            raise SystemExit('%s\nexit %d: %s' % (' '.join(cmd), code, f.read()[-2000:]))
    with open(os.path.join(out, 'summary.json')) as f:
        summary = json.load(f)
    return summary, usage.ru_utime + usage.ru_stime, wall


def median(xs):
    return statistics.median(xs) if xs else float('nan')
