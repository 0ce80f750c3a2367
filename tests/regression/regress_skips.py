#!/usr/bin/env python3
"""Skipped stages change nothing but the cost (issue 7, item 4). Same harness as regress.py:
    regress_skips.py --exe build/mpsflow --mpirun mpirun --work DIR dry_walls|pipeline

Checks:
  dry_walls  the coarse dam break (l0 = 0.016 m, fixed dt 1 ms, 120 steps, PPE rtol 1e-10) with
             solver.dry_wall_rows skip and keep, with the AMG rebuilt every solve and reused for
             5 (-ppe_pc_refresh 5, where the rows of dry wall particles differ), and skip on 2
             ranks: the fluid's pressures, positions and every probe equal the keep run on 1
             rank; summary.json counts the dry wall particles of skip runs only.
  pipeline   summary.json `pipeline`: every stage timer that ran is a listed stage, the skipped
             ones carry their reason; a viscous run has the `viscosity` stage, an inviscid none.
  pc_sparsify  the same coarse dam break with the AMG built from the full PPE matrix
             (solver.pc_radius 0) and from the sparser one (the default 2.5 l0, also on 2
             ranks): pressures, positions and probes agree within the PPE tolerance; the
             default drops entries and needs no fallback, radius 0 drops none.
"""
import csv
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import regress as R  # noqa: E402

RHO, G, H = 1000.0, 9.81, 0.292   # pressure scale rho g H of the dam break
L0, DT, STEPS = 0.016, 1e-3, 120
SETS = ['spacing=%g' % L0, 'time={end: %g, dt: %g}' % (DT * STEPS, DT),
        'output.interval=%g' % (DT * STEPS), 'solver.rtol=1e-10']


def last_frame(out):
    import h5py
    last = sorted(glob.glob(os.path.join(out, 'particles_*.h5')))[-1]
    with h5py.File(last, 'r') as f:
        order = f['id'][:].argsort()
        return {k: f[k][:][order] for k in ('id', 'position', 'pressure', 'kind', 'flags')}


def probe_rows(out):
    with open(os.path.join(out, 'probes.csv')) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def differences(label, frame, probes, ref, ref_probes, fluid):
    """Largest fluid pressure (in rho g H), position (in l0) and probe differences (probes in
    l0 or rho g H) of a run against the reference run, after checking that both have the same
    probe rows and particles (None if not)."""
    import numpy as np
    (h, rows), (head, ref_rows) = probes, ref_probes
    same_rows = h == head and len(rows) == len(ref_rows)
    R.check(same_rows, '%s: the same probe rows' % label)
    same_ids = frame['id'].shape == ref['id'].shape and bool((frame['id'] == ref['id']).all())
    R.check(same_ids, '%s: the same particles' % label)
    if not (same_rows and same_ids):
        return None
    dp = float(np.abs(frame['pressure'][fluid] - ref['pressure'][fluid]).max()) / (RHO * G * H)
    dx = float(np.abs(frame['position'][fluid] - ref['position'][fluid]).max()) / L0
    a, b = np.array(rows), np.array(ref_rows)
    scale = np.array([1.0] + [L0 if c in ('front', 'height') else RHO * G * H for c in head[1:]])
    return dp, dx, float((np.abs(a - b) / scale).max())


def dry_walls(args):
    runs = [('keep_np1', 1, 'keep', 1), ('skip_np1', 1, 'skip', 1),
            ('keep_np1_r5', 1, 'keep', 5), ('skip_np1_r5', 1, 'skip', 5),
            ('skip_np2', 2, 'skip', 1)]
    data = {}
    for label, np_, mode, refresh in runs:
        out = os.path.join(args.work, 'skips_dry_walls_' + label)
        R.run(args, args.exe, np=np_, out=out,
              extra=['run', R.case('dambreak'), '-ppe_pc_refresh', str(refresh)],
              sets=SETS + ['solver.dry_wall_rows=' + mode])
        data[label] = (last_frame(out), probe_rows(out), R.summary(out))
    ref, ref_probes, _ = data['keep_np1']
    fluid = ref['kind'] == 0
    for label, _, mode, refresh in runs[1:]:
        frame, probes, s = data[label]
        found = differences(label, frame, probes, ref, ref_probes, fluid)
        if found is None:
            continue
        dp, dx, dprobe = found
        print('%s vs keep_np1: fluid |dP| = %.2e rho g H, |dx| = %.2e l0, probes %.2e; '
              'dry walls per solve %.1f, unknowns dropped %d, AMG set-ups %s of %d solves'
              % (label, dp, dx, dprobe, s['ppe']['dry_walls_mean'],
                 s['ppe']['dry_wall_unknowns_dropped'], s['ppe']['pc_setups'], s['ppe']['solves']))
        # Every dry wall particle of this case is already a Dirichlet particle (no unknown is
        # dropped), so with the AMG rebuilt every solve the matrix is the keep run's, entry for
        # entry: equal to round-off. A reused AMG (or 2 ranks) changes the iterates within the
        # PPE tolerance 1e-10; 1e-6 still catches a dry wall that lost its Dirichlet
        # contribution to a wet wall's row (measured: 1e-3 rho g H and more).
        exact = refresh == 1 and label.endswith('np1')
        tol = 1e-12 if exact else 1e-6
        R.check(dp < tol, '%s: fluid pressures agree to %g rho g H' % (label, tol))
        R.check(dx < tol, '%s: fluid positions agree to %g l0' % (label, tol))
        R.check(dprobe < tol, '%s: probes agree to %g' % (label, tol))
        if mode == 'keep':
            R.check(s['ppe']['dry_walls_mean'] == 0 and
                    'dry_wall_rows' in s['pipeline']['stages'],
                    '%s: no dry wall counted, dry_wall_rows listed as a stage' % label)
            continue
        R.check(s['ppe']['dry_walls_mean'] > 0, '%s: counts dry wall particles' % label)
        R.check(s['ppe']['dry_wall_unknowns_dropped'] == 0,
                '%s: no unknown of the surface test was dropped' % label)
        R.check('dry_wall_rows' in s['pipeline']['skipped'], '%s: dry_wall_rows skipped' % label)
    s_keep = data['keep_np1'][2]
    R.check(s_keep['ppe']['dry_walls_mean'] == 0 and 'dry_wall_rows' in s_keep['pipeline']['stages'],
            'keep: no dry wall counted, dry_wall_rows listed as a stage')
    R.check(data['skip_np1_r5'][2]['ppe']['pc_setups'] < data['skip_np1_r5'][2]['ppe']['solves'],
            'skip with -ppe_pc_refresh 5 reuses the AMG hierarchy')


def pipeline(args):
    for label, extra_sets in (('inviscid', []), ('viscous', ['physics.viscosity=1e-6'])):
        out = os.path.join(args.work, 'skips_pipeline_' + label)
        R.run(args, args.exe, out=out, extra=['run', R.case('dambreak')],
              sets=SETS[:1] + ['time={end: 0.01, dt: 0.001}', 'output.interval=0.01'] + extra_sets)
        s = R.summary(out)
        p = s['pipeline']
        for timer in s['stages']:
            R.check(timer in p['stages'], '%s: stage timer %s is a listed stage' % (label, timer))
        for stage, timer in p['timed_under'].items():
            if stage in p['stages']:
                R.check(timer in s['stages'], '%s: %s is timed under %s, which ran'
                        % (label, stage, timer))
        for stage, reason in p['skipped'].items():
            R.check(stage not in p['stages'] and reason, '%s: %s skipped with a reason: %s'
                    % (label, stage, reason))
            R.check(stage not in s['stages'], '%s: skipped %s has no timer' % (label, stage))
        viscous = label == 'viscous'
        R.check(('viscosity' in s['stages']) == viscous, '%s: viscosity timer iff nu > 0' % label)
        R.check(('viscosity' in p['stages']) == viscous, '%s: viscosity stage iff nu > 0' % label)
        R.check(p['skipped'].get('viscosity', '') == ('' if viscous else 'physics.viscosity = 0'),
                '%s: the reason for skipping viscosity' % label)
        R.check(('neighbors_start' in p['stages']) == viscous,
                '%s: a neighbour list at r^n only for the viscous term' % label)


def pc_sparsify(args):
    runs = [('full_np1', 1, 0.0), ('sparse_np1', 1, None), ('sparse_np2', 2, None)]
    data = {}
    for label, np_, radius in runs:
        out = os.path.join(args.work, 'skips_pc_sparsify_' + label)
        extra_sets = [] if radius is None else ['solver.pc_radius=%g' % radius]
        R.run(args, args.exe, np=np_, out=out, extra=['run', R.case('dambreak')],
              sets=SETS + extra_sets)
        data[label] = (last_frame(out), probe_rows(out), R.summary(out))
    ref, ref_probes, s_full = data['full_np1']
    R.check(s_full['ppe']['pc_entries_dropped'] == 0 and s_full['ppe']['pc_radius'] == 0,
            'pc_radius 0: nothing dropped')
    fluid = ref['kind'] == 0
    for label, _, _ in runs[1:]:
        frame, probes, s = data[label]
        p = s['ppe']
        found = differences(label, frame, probes, ref, ref_probes, fluid)
        if found is None:
            continue
        dp, dx, dprobe = found
        kept, dropped = p['pc_entries_kept'], p['pc_entries_dropped']
        print('%s vs full_np1: fluid |dP| = %.2e rho g H, |dx| = %.2e l0, probes %.2e; '
              'PPE iterations %.2f against %.2f; AMG matrix %d entries, %d dropped (%.0f %%); '
              'fallbacks %d' % (label, dp, dx, dprobe, p['iterations_mean'],
                                s_full['ppe']['iterations_mean'], kept, dropped,
                                100.0 * dropped / max(kept + dropped, 1), p['pc_fallbacks']))
        # CG solves the same matrix to rtol 1e-10 with either preconditioner, so the iterates
        # differ within that tolerance only; a wrong operator (not the preconditioner) would
        # move pressures by 1e-3 rho g H and more.
        R.check(dp < 1e-6, '%s: fluid pressures agree to 1e-6 rho g H' % label)
        R.check(dx < 1e-6, '%s: fluid positions agree to 1e-6 l0' % label)
        R.check(dprobe < 1e-6, '%s: probes agree to 1e-6' % label)
        R.check(p['pc_radius'] == 2.5 and dropped > 0.3 * (kept + dropped),
                '%s: the default 2.5 l0 drops a third or more of the entries' % label)
        R.check(p['pc_fallbacks'] == 0, '%s: no fallback to the full matrix' % label)


if __name__ == '__main__':
    R.main(globals())
