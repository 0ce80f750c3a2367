"""Running mpsflow for the stability suite: one run directory per request, reused when the
request (executable version, case, --set list) is unchanged and the run finished.

    run(exe, work, name, case, sets) -> dict with the summary, exit code, log tail, run dir
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MPIRUN = os.path.join(ROOT, 'scripts', 'mpirun.sh')
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
from mpsflow_cli import check_json, env, version  # noqa: E402,F401  (sr.check_json in run_stability.py)


def guard_message(log_path):
    """The last line of the log that names a guard or an error (the reason of a stop)."""
    if not os.path.exists(log_path):
        return ''
    with open(log_path, errors='replace') as f:
        lines = [ln.strip() for ln in f if ln.strip()]
    keys = ('guard', 'error', 'stopped', 'failed', 'nan', 'diverged')
    hits = [ln for ln in lines if any(k in ln.lower() for k in keys) and 'retries 0' not in ln]
    return hits[-1] if hits else ''


def run(exe, work, name, case, sets, np=1, force=False):
    """Run CASE with the --set list into WORK/NAME (skipped when a finished run of the same
    request is there). Returns {'name', 'dir', 'rc', 'summary', 'message', 'elapsed_s'}."""
    out = os.path.join(work, name)
    log = out + '.log'
    meta_path = out + '.run.json'
    request = {'exe': version(exe), 'case': case, 'sets': list(sets), 'np': np}
    if not force and os.path.exists(meta_path) and os.path.exists(os.path.join(out, 'summary.json')):
        with open(meta_path) as f:
            meta = json.load(f)
        if meta.get('request') == request:
            return result(name, out, meta['rc'], log, meta['elapsed_s'])
    os.makedirs(work, exist_ok=True)
    cmd = ['nice', '-n', '5', MPIRUN, '-n', str(np), exe, 'run', os.path.join(ROOT, case),
           '--out', out, '--overwrite']
    for s in sets:
        cmd += ['--set', s]
    t0 = time.time()
    with open(log, 'w') as f:
        f.write(' '.join(cmd) + '\n')
        f.flush()
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=env()).returncode
    elapsed = time.time() - t0
    with open(meta_path, 'w') as f:
        json.dump({'request': request, 'rc': rc, 'elapsed_s': elapsed,
                   'loadavg': os.getloadavg()}, f, indent=1)
    print('%-40s rc %d  %.0f s' % (name, rc, elapsed), flush=True)
    return result(name, out, rc, log, elapsed)


def result(name, out, rc, log, elapsed):
    path = os.path.join(out, 'summary.json')
    summary = {}
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    msg = summary.get('message', '') or (guard_message(log) if rc != 0 else '')
    return {'name': name, 'dir': out, 'rc': rc, 'summary': summary, 'message': msg,
            'elapsed_s': elapsed}
