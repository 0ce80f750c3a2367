#!/usr/bin/env python3
"""A restarted run equals the uninterrupted one (issue 8, items 1 and 5). Same harness as regress.py:
    regress_restart.py --exe build/mpsflow --mpirun mpirun --work DIR CHECK

Checks:
  restart_dambreak  the dam break (dummy rows, original scheme) to 0.1 s with a checkpoint at
                    0.05 s, restarted from it on 1 rank (written on 1), on 2 (written on 2) and on
                    1 (written on 2); then the finished run extended with --set time.end.
  restart_schemes   kondo-koshizuka (its N^{k-1} history), wc-mps and single-layer, 2 -> 2.
  restart_inlet     the channel (single-layer walls, an inlet with 4 rows, an outlet) the same
                    way on 2 -> 2 and 2 -> 1 ranks: inlet rows, their travelled distance, the id
                    counter and the injected/removed totals continue.
  restart_sigterm   a 2-rank run sent SIGTERM through mpirun mid-way writes a checkpoint before
                    mpirun kills it; restarted from it, it reaches the end, and its probes.csv
                    and frames continue without duplicates or gaps.
  restart_sigterm_direct  SIGTERM and SIGINT to a 1-rank process: exit code 4, summary
                    'interrupted'.

Tolerances. On the rank count that wrote the checkpoint every rank gets its rows back in their
order and the decomposition is the stored one, so the continued run repeats the same floating
point operations: the frames and probes.csv must be identical (bitwise). On another rank count
the sums run in another order and the PPE stops at another iterate: the difference is bounded by
the solver tolerance (rtol 1e-8 here), which after a few dozen steps gives positions within
1e-6 l0 and pressures within 1e-4 rho g H (measured 2026-12-16: 3.5e-11 l0 / 2.2e-5 rho g H on
the dam break, 2.4e-11 l0 / 3e-9 rho g H on the channel).
"""
import csv
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import regress as R  # noqa: E402  (run, check, summary, case, FAILURES)

RHO, G = 1000.0, 9.81
FIELDS = ('id', 'kind', 'flags', 'position', 'velocity', 'pressure')


def frame(path):
    import h5py
    with h5py.File(path, 'r') as f:
        order = f['id'][:].argsort()
        return {k: f[k][:][order] for k in FIELDS}


def frames(out):
    return sorted(glob.glob(os.path.join(out, 'particles_*.h5')))


def checkpoint_at(out, step):
    path = os.path.join(out, 'checkpoint_%06d.h5' % step)
    R.check(os.path.exists(path), 'checkpoint %s written' % os.path.basename(path))
    return path


def fork(full, name):
    """A copy of the finished run directory, to restart in (the checkpoints say where they were
    written, but the restart continues in the directory that holds the checkpoint)."""
    out = full + '_' + name
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(full, out)
    return out


def restart(args, np, ckpt, sets=()):
    cmd = ['run', '--restart', ckpt]
    for s in sets:
        cmd += ['--set', s]
    return R.run(args, args.exe, np=np, extra=cmd)


def compare(label, a_dir, b_dir, l0, p_scale, exact):
    fa, fb = frames(a_dir), frames(b_dir)
    R.check([os.path.basename(f) for f in fa] == [os.path.basename(f) for f in fb],
            '%s: the same frame files (%d)' % (label, len(fa)))
    a, b = frame(fa[-1]), frame(fb[-1])
    R.check(a['id'].shape == b['id'].shape and (a['id'] == b['id']).all(),
            '%s: the same particle ids in the last frame' % label)
    if a['id'].shape != b['id'].shape:
        return
    dx = abs(a['position'] - b['position']).max() / l0
    du = abs(a['velocity'] - b['velocity']).max()
    dp = abs(a['pressure'] - b['pressure']).max() / p_scale
    flags = int((a['flags'] != b['flags']).sum())
    print('%s: max |dx| = %.3e l0, |du| = %.3e m/s, |dP| = %.3e rho g H, flag differences %d'
          % (label, dx, du, dp, flags))
    pa = open(os.path.join(a_dir, 'probes.csv')).read()
    pb = open(os.path.join(b_dir, 'probes.csv')).read()
    if exact:
        R.check(dx == 0 and du == 0 and dp == 0 and flags == 0,
                '%s: last frame bitwise equal' % label)
        R.check(pa == pb, '%s: probes.csv identical' % label)
    else:
        R.check(dx < 1e-6, '%s: positions within 1e-6 l0' % label)
        R.check(dp < 1e-4, '%s: pressures within 1e-4 rho g H' % label)
        ra, rb = list(csv.reader(pa.splitlines())), list(csv.reader(pb.splitlines()))
        R.check(len(ra) == len(rb) and [r[0] for r in ra] == [r[0] for r in rb],
                '%s: probes.csv has the same sample times (%d rows)' % (label, len(ra)))
    sa, sb = R.summary(a_dir), R.summary(b_dir)
    R.check(sa['particles'] == sb['particles'],
            '%s: summary particle counts equal: %s' % (label, sb['particles']))
    R.check(sb.get('restarts') == 1, '%s: summary counts the restart' % label)


def restart_dambreak(args):
    l0, scale = 0.016, RHO * G * 0.292
    sets = ['spacing=%g' % l0, 'time.end=0.1', 'output.interval=0.01',
            'output.checkpoint_interval=0.05']
    full = {}
    for np in (1, 2):
        full[np] = os.path.join(args.work, 'restart_dambreak_np%d' % np)
        R.run(args, args.exe, np=np, out=full[np], extra=['run', R.case('dambreak')], sets=sets)
    for label, written, np in (('1->1', 1, 1), ('2->2', 2, 2), ('2->1', 2, 1)):
        ckpts = sorted(glob.glob(os.path.join(full[written], 'checkpoint_*.h5')))
        R.check(len(ckpts) == 2, '%s: a periodic and a final checkpoint (%d)' % (label, len(ckpts)))
        out = fork(full[written], label.replace('->', 'to'))
        ckpt = os.path.join(out, os.path.basename(ckpts[0]))   # the one at 0.05 s
        p = restart(args, np, ckpt)
        R.check('removed' in p.stdout + p.stderr, '%s: the log says what was truncated' % label)
        compare('dambreak ' + label, full[written], out, l0, scale, exact=(written == np))
    # A finished run is extended from its final checkpoint with --set time.end.
    out = fork(full[1], 'extend')
    final = sorted(glob.glob(os.path.join(out, 'checkpoint_*.h5')))[-1]
    restart(args, 1, final, sets=['time.end=0.12'])
    s = R.summary(out)
    R.check(s['status'] == 'completed' and abs(s['sim_time'] - 0.12) < 1e-12,
            'extended with --set time.end=0.12: sim_time %.6g' % s['sim_time'])
    R.check(len(frames(out)) == 13, 'extended run: frames 0..12 (%d)' % len(frames(out)))


def restart_schemes(args):
    """Schemes with state beyond the particles restart exactly too: kondo-koshizuka (N^{k-1} of
    eq. 16, stored by particle id), wc-mps (explicit, acoustic step limit) and single-layer
    (n^t at r^n, XSPH), on 2 ranks written and read."""
    l0, scale = 0.016, RHO * G * 0.292
    sets = ['spacing=%g' % l0, 'time.end=0.06', 'output.interval=0.01',
            'output.checkpoint_interval=0.03']
    for scheme in ('kondo-koshizuka', 'wc-mps', 'single-layer'):
        full = os.path.join(args.work, 'restart_scheme_' + scheme)
        R.run(args, args.exe, np=2, out=full, extra=['run', R.case('dambreak')],
              sets=sets + ['scheme=' + scheme])
        out = fork(full, 'restarted')
        ckpt = os.path.join(out, os.path.basename(
            sorted(glob.glob(os.path.join(full, 'checkpoint_*.h5')))[0]))
        restart(args, 2, ckpt)
        compare(scheme + ' 2->2', full, out, l0, scale, exact=True)


def restart_inlet(args):
    l0, scale = 0.005, RHO * G * 0.05
    sets = ['time.end=0.3', 'output.interval=0.1', 'output.checkpoint_interval=0.15']
    full = os.path.join(args.work, 'restart_inlet_np2')
    R.run(args, args.exe, np=2, out=full, extra=['run', R.case('channel')], sets=sets)
    s = R.summary(full)
    R.check(s['particles']['injected'] > 0 and s['particles']['removed'] > 0,
            'the channel injects and removes particles: %s' % s['particles'])
    for label, np in (('2->2', 2), ('2->1', 1)):
        out = fork(full, label.replace('->', 'to'))
        restart(args, np, checkpoint_at(out, 150))
        compare('channel ' + label, full, out, l0, scale, exact=(np == 2))


def restart_sigterm(args):
    out = os.path.join(args.work, 'restart_sigterm')
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    # Long enough that the signal, sent once probes.csv has 30 rows, lands well before the end
    # on an idle machine too (0.4 s of simulated time once finished before it arrived).
    end, interval = 2.0, 0.1
    cmd = [args.mpirun, '-n', '2', '--oversubscribe', args.exe, 'run', R.case('dambreak'),
           '--out', out, '--set', 'spacing=0.016', '--set', 'time.end=%g' % end,
           '--set', 'output.interval=%g' % interval]
    print('+ ' + ' '.join(cmd), flush=True)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.time() + 120
    csv_path = os.path.join(out, 'probes.csv')
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(csv_path) and sum(1 for _ in open(csv_path)) > 30:
            break
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    stdout, stderr = p.communicate(timeout=120)
    # mpirun forwards SIGTERM to the ranks and then ends itself: its own exit code is not the
    # ranks' 4 (Open MPI 4.1 returns 1; SIGUSR1, which it only forwards, keeps the 4 and is the
    # signal to ask a scheduler for, see regress.py signal_checkpoint). What must hold is that
    # the ranks finished the step and wrote the checkpoint before mpirun's SIGKILL.
    R.check(p.returncode != 0, 'mpirun exits nonzero after SIGTERM (got %d)' % p.returncode)
    R.check('interrupted by SIGTERM' in stdout + stderr, 'the log says: interrupted by SIGTERM')
    s = R.summary(out)
    R.check(s['status'] == 'interrupted', 'summary status interrupted')
    ckpts = sorted(glob.glob(os.path.join(out, 'checkpoint_*.h5')))
    R.check(len(ckpts) == 1, 'one checkpoint: %s' % ckpts)
    if not ckpts:
        return
    R.check(s['sim_time'] < end, 'interrupted before the end (t = %.4g s)' % s['sim_time'])
    R.run(args, args.exe, np=2, extra=['run', '--restart', ckpts[0]])
    s = R.summary(out)
    R.check(s['status'] == 'completed' and abs(s['sim_time'] - end) < 1e-12,
            'restarted run completed at t = %.6g s' % s['sim_time'])
    rows = list(csv.DictReader(open(csv_path)))
    times = [float(r['time']) for r in rows]
    R.check(all(b > a for a, b in zip(times, times[1:])),
            'probes.csv times strictly increase across the restart (%d rows)' % len(times))
    R.check(len(frames(out)) == int(round(end / interval)) + 1,
            'frames 0..%d, none duplicated or missing (%d)' % (round(end / interval),
                                                               len(frames(out))))


def restart_sigterm_direct(args):
    """SIGTERM and SIGINT to the process itself (what srun, a plain batch script or Ctrl-C
    deliver): exit code 4, summary 'interrupted' naming the checkpoint."""
    for sig in (signal.SIGTERM, signal.SIGINT):
        name = signal.Signals(sig).name
        out = os.path.join(args.work, 'restart_direct_' + name)
        shutil.rmtree(out, ignore_errors=True)
        cmd = [args.exe, 'run', R.case('dambreak'), '--out', out, '--set', 'spacing=0.016',
               '--set', 'time.end=5']
        print('+ ' + ' '.join(cmd), flush=True)
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        csv_path = os.path.join(out, 'probes.csv')
        deadline = time.time() + 120
        while time.time() < deadline and p.poll() is None:
            if os.path.exists(csv_path) and sum(1 for _ in open(csv_path)) > 30:
                break
            time.sleep(0.05)
        p.send_signal(sig)
        p.communicate(timeout=120)
        R.check(p.returncode == 4, 'exit code 4 after %s (got %d)' % (name, p.returncode))
        s = R.summary(out)
        R.check(s['status'] == 'interrupted' and name in s.get('message', '') and
                'checkpoint' in s.get('message', ''),
                '%s: summary interrupted, naming the signal and the checkpoint: %s'
                % (name, s.get('message', '')))

if __name__ == '__main__':
    R.main(globals())
