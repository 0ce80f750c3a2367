#!/usr/bin/env python3
"""Run the comparison of the single-layer wall scheme with the original scheme (issue 4,
docs/validation.md): hydrostatic tank, dam break, surge front at three particle sizes.

    python3 scripts/validation/run_validation.py [--exe build/mpsflow] [--work runs/validation]
                                                 [--quick] [--only NAME ...] [--np 1] [--force]

Each run goes into WORK/NAME/ (mpsflow's run directory) with WORK/NAME.log (its output) and
WORK/NAME.run.json (the request, exit code, elapsed time and load average). A run is skipped when
its summary.json says `completed`, its request (case file contents, --set list, ranks) is the
same, its resolved case holds every requested value and its resolved scheme and particle counts
equal what `mpsflow check --json` resolves now; --force reruns it anyway. WORK/manifest.json
holds the plan and the mode's settings for plot_validation.py.

--quick runs the same pipeline at coarse resolution and short end times (default work directory
runs/validation_quick); its numbers test the scripts, they are not results.
--only takes run names or groups (hydrostatic, dambreak, front), shell patterns allowed.
"""
import argparse
import datetime
import fnmatch
import hashlib
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validation_plan as plan  # noqa: E402

sys.path.insert(0, plan.SCRIPTS)
from mpsflow_cli import check_json, env as mpsflow_env  # noqa: E402


def single_layer_xsph(exe):
    """The single-layer preset's xsph_eps in each case, as mpsflow resolves it."""
    return {group: check_json(exe, case, ['scheme=single-layer'])['scheme']['xsph_eps']
            for group, case in plan.CASES.items()}


def sha256(path):
    with open(path, 'rb') as f:
        return hashlib.sha256(f.read()).hexdigest()


def request_of(run, np):
    return {'case': run['case'], 'case_sha256': sha256(os.path.join(plan.ROOT, run['case'])),
            'sets': run['sets'], 'np': np}


def lookup(tree, path):
    """tree['a']['b'] for path 'a.b' (None if absent)."""
    for key in path.split('.'):
        if not isinstance(tree, dict) or key not in tree:
            return None
        tree = tree[key]
    return tree


def same_value(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b))
    return a == b


def resolved_mismatch(summary, sets):
    """The first requested --set value the run's resolved case does not hold, or None."""
    import yaml
    resolved = yaml.safe_load(summary['provenance']['case'])
    for s in sets:
        key, value = s.split('=', 1)
        want = yaml.safe_load(value)
        have = lookup(resolved, 'scheme.preset' if key == 'scheme' else key)
        if not same_value(have, want):
            return '%s: resolved %r, requested %r' % (key, have, want)
    return None


def up_to_date(work, run, np, check):
    """(True, '') if the run's outputs answer the request; else (False, why)."""
    d = plan.run_dir(work, run)
    try:
        with open(os.path.join(d, 'summary.json')) as f:
            summary = json.load(f)
        with open(plan.record_path(work, run)) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return False, 'no summary or record'
    if summary.get('status') != 'completed':
        return False, 'status %s' % summary.get('status')
    if record.get('request') != request_of(run, np):
        return False, 'request changed'
    why = resolved_mismatch(summary, run['sets'])
    if why:
        return False, why
    if summary.get('scheme') != check['scheme']:
        return False, 'resolved scheme differs from check --json'
    p, c = summary['particles'], check['particles']
    if (p['fluid_initial'], p['wall'], p['dummy']) != (c['fluid'], c['wall'], c['dummy']):
        return False, 'particle counts differ from check --json'
    return True, ''


class run_lock:
    """WORK/NAME.lock while a run is in progress, so two runners started with overlapping --only
    lists cannot both run into one directory (`--overwrite` would delete the other's open files).
    A lock whose process is gone is taken over; one whose process lives stops this runner."""

    def __init__(self, work, run):
        self.path = os.path.join(work, run['name'] + '.lock')

    def __enter__(self):
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            except FileExistsError:
                try:
                    with open(self.path) as f:
                        pid = int(f.read().strip() or 0)
                    os.kill(pid, 0)
                except (ValueError, ProcessLookupError, OSError):
                    os.unlink(self.path)   # stale: its runner is gone
                    continue
                raise SystemExit('%s: another runner (pid %d) is running this case'
                                 % (self.path, pid))
            os.write(fd, str(os.getpid()).encode())
            os.close(fd)
            return self
        raise SystemExit('%s: cannot take the lock' % self.path)

    def __exit__(self, *exc):
        os.unlink(self.path)
        return False


def execute(exe, work, run, np):
    """Run one case into its directory; returns the record written next to it."""
    d = plan.run_dir(work, run)
    cmd = [exe, 'run', os.path.join(plan.ROOT, run['case']), '--out', d, '--overwrite']
    for s in run['sets']:
        cmd += ['--set', s]
    if np > 1:
        cmd = [os.path.join(plan.SCRIPTS, 'mpirun.sh'), '-n', str(np)] + cmd
    record = {'request': request_of(run, np), 'command': cmd,
              'started': datetime.datetime.now().isoformat(timespec='seconds'),
              'loadavg_start': os.getloadavg()}
    t0 = time.monotonic()
    with run_lock(work, run):
        with open(plan.log_path(work, run), 'w') as log:
            p = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=mpsflow_env())
    record.update({'exit_code': p.returncode, 'elapsed_s': time.monotonic() - t0,
                   'loadavg_end': os.getloadavg()})
    with open(plan.record_path(work, run), 'w') as f:
        json.dump(record, f, indent=2)
    return record


def selected(run, only):
    if not only:
        return True
    return any(fnmatch.fnmatchcase(run['name'], pat) or fnmatch.fnmatchcase(run['group'], pat)
               for pat in only)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(plan.ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default=None,
                    help='default runs/validation (runs/validation_quick with --quick)')
    ap.add_argument('--quick', action='store_true', help='coarse and short: tests the pipeline')
    ap.add_argument('--only', nargs='+', default=None, metavar='NAME',
                    help='run names or groups (hydrostatic, dambreak, front); patterns allowed')
    ap.add_argument('--np', type=int, default=1, help='MPI ranks per run (default 1)')
    ap.add_argument('--force', action='store_true', help='rerun even if up to date')
    ap.add_argument('--list', action='store_true', help='print the plan and exit')
    args = ap.parse_args()
    exe = os.path.abspath(args.exe)
    work = os.path.abspath(args.work or os.path.join(
        plan.ROOT, 'runs', 'validation_quick' if args.quick else 'validation'))
    settings = plan.QUICK if args.quick else plan.FULL
    xsph = single_layer_xsph(exe)
    runs = plan.make_plan(settings, xsph)
    if args.list:
        for r in runs:
            print('%-40s %s' % (r['name'], ' '.join('--set ' + s for s in r['sets'])))
        return 0
    chosen = [r for r in runs if selected(r, args.only)]
    if args.only and not chosen:
        raise SystemExit('--only %s matches no run (see --list)' % ' '.join(args.only))
    os.makedirs(work, exist_ok=True)
    manifest = {'mode': 'quick' if args.quick else 'full', 'exe': exe, 'np': args.np,
                'written': datetime.datetime.now().isoformat(timespec='seconds'),
                'xsph_eps_single_layer': xsph, 'settings': settings, 'runs': runs}
    with open(plan.manifest_path(work), 'w') as f:
        json.dump(manifest, f, indent=2)

    t_start = time.monotonic()
    bad = []
    for k, run in enumerate(chosen, 1):
        check = check_json(exe, run['case'], run['sets'])
        fresh, why = (False, 'forced') if args.force else up_to_date(work, run, args.np, check)
        if fresh:
            print('[%d/%d] %s: up to date, skipped' % (k, len(chosen), run['name']), flush=True)
            continue
        print('[%d/%d] %s (%s; %d fluid, %d wall, %d dummy) ...'
              % (k, len(chosen), run['name'], why, check['particles']['fluid'],
                 check['particles']['wall'], check['particles']['dummy']), end=' ', flush=True)
        rec = execute(exe, work, run, args.np)
        status = '?'
        try:
            with open(os.path.join(plan.run_dir(work, run), 'summary.json')) as f:
                status = json.load(f).get('status', '?')
        except (OSError, ValueError):
            status = 'no summary'
        print('exit %d, %s, %.1f s' % (rec['exit_code'], status, rec['elapsed_s']), flush=True)
        if rec['exit_code'] != 0:
            bad.append('%s: exit %d (%s), see %s'
                       % (run['name'], rec['exit_code'], status, plan.log_path(work, run)))
    print('total %.1f s; work directory %s' % (time.monotonic() - t_start, work))
    for b in bad:
        print('not completed: ' + b)
    # Exit 3 (a guard stop) is a result the report shows; other failures are errors.
    return 1 if any(': exit 3 ' not in b for b in bad) else 0


if __name__ == '__main__':
    sys.exit(main())
