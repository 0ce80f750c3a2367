#!/usr/bin/env python3
"""The stability suite of issue 7 (docs/stability.md): every scheme preset under stress.

    python3 scripts/stability/run_stability.py [--exe build/mpsflow] [--work /tmp/stab/runs]
        [--only courant tank20 jitter dambreak5 spillway] [--schemes NAME ...]
        [--results docs/figures/stability]

Parts (docs/stability.md says what each measures and what "stable" means):
  courant    dam break, l0 = 8 mm, 1 s, walls raised to 1.5 m, dt_max 5 ms: 4 steps of geometric
             bisection of the largest stable time.courant in [0.025, 1.6] (for the acoustic
             schemes scheme.acoustic_courant in [0.25, 1])
  tank20     hydrostatic tank, l0 = 10 mm, time.dt 2 ms, 20 s: the preset as it is, and with
             scheme.negative_pressure clamp
  jitter     the tank with initial.jitter 0.2 l0 (seed 1), 2 s, dt 2 ms, clamp
  dambreak5  the dam-break case (clamp, collisions 0.2, courant 0.2) to 5 s, walls 1.5 m
  spillway   cases/spillway at Hd/l0 = 10, inlet velocity x 3, keep against clamp, 2.5 s
Each run goes to WORK/NAME (log WORK/NAME.log); a finished run of the same request is reused.
Results: RESULTS/<part>.json (one record per run, with the figures of docs/stability.md).
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import mpsflow_metrics as metrics  # noqa: E402
import stability_metrics as sm  # noqa: E402
import stability_runs as sr  # noqa: E402

SCHEMES = ['original', 'single-layer', 'single-layer-paper', 'khayyer-gotoh',
           'quasi-compressible', 'tanaka-masunaga', 'kondo-koshizuka', 'wc-mps']
ACOUSTIC = {'quasi-compressible', 'wc-mps'}   # the step is bound by c dt / l0
RHO, G = 1000.0, 9.81
TALL_WALLS = 'geometry.walls[0].points=[[0,1.5],[0,0],[0.584,0],[0.584,1.5]]'

# --- "stable" on the dam break (docs/stability.md, "Definitions") -----------------------------
VOLUME_BOUND = 0.03      # |interior PND / n0 - 1| at the last frame
NOISE_BOUND = 1.0        # high-frequency bed-probe noise / rho g H0 (H0 = 0.292 m, the column)
NOISE_WINDOW = (0.5, 1.0)


def base_record(r):
    s = r['summary']
    p = s.get('particles', {})
    return {
        'run': r['name'], 'rc': r['rc'], 'status': s.get('status', 'none'),
        'sim_time': s.get('sim_time', 0.0), 'steps': s.get('steps', 0),
        'wall_time_s': s.get('wall_time_s', 0.0), 'penetrations': s.get('penetrations'),
        'leaked': p.get('leaked'), 'fluid_initial': p.get('fluid_initial'),
        'fluid_final': p.get('fluid_final'), 'injected': p.get('injected'),
        'removed': p.get('removed'), 'message': r['message'],
        'commit': s.get('provenance', {}).get('commit', ''),
    }


def hf_noise(t, p, t0, t1):
    """noise above the 20 ms running mean: sqrt(raw^2 - filtered^2) (mpsflow_metrics.noise)."""
    f = metrics.noise(t, p, t0, t1)
    return math.sqrt(max(f['noise_raw'] ** 2 - f['noise_filtered'] ** 2, 0.0)), f


# --- courant ----------------------------------------------------------------------------------
def dambreak_trial(args, scheme, value):
    key = 'scheme.acoustic_courant' if scheme in ACOUSTIC else 'time.courant'
    sets = ['scheme=' + scheme, 'time.end=1.0', 'time.dt_max=0.005', 'output.interval=0.1',
            TALL_WALLS, '%s=%.4g' % (key, value)]
    name = 'courant_%s_%s%.4g' % (scheme, 'ca' if scheme in ACOUSTIC else 'c', value)
    r = sr.run(args.exe, args.work, name, 'cases/dambreak/dambreak.yaml', sets)
    rec = base_record(r)
    rec.update({'scheme': scheme, 'key': key, 'value': value})
    info = sr.check_json(args.exe, 'cases/dambreak/dambreak.yaml', sets)
    fig = sm.run_figures(r['dir'], info['n0'], info['spacing'])
    rec['pnd_last'] = fig.get('pnd_last', float('nan'))
    rec['y_max'] = fig.get('y_max', float('nan'))
    rec['min_distance_l0'] = fig.get('min_distance_l0', float('nan'))
    ref = RHO * G * 0.292
    rec['noise_hf'] = float('nan')
    if rec['status'] == 'completed':
        pr = metrics.read_probes(r['dir'])
        hf, _ = hf_noise(pr['time'], pr['bed'], *NOISE_WINDOW)
        rec['noise_hf'] = hf / ref
    reasons = []
    if rec['status'] != 'completed':
        reasons.append('%s at %.3f s' % (rec['status'], rec['sim_time']))
    if rec['penetrations']:
        reasons.append('%d penetrations' % rec['penetrations'])
    if rec['leaked']:
        reasons.append('%d leaked' % rec['leaked'])
    if rec['status'] == 'completed' and not abs(rec['pnd_last'] - 1) <= VOLUME_BOUND:
        reasons.append('interior PND %.3f n0' % rec['pnd_last'])
    if rec['status'] == 'completed' and not rec['noise_hf'] <= NOISE_BOUND:
        reasons.append('bed noise %.2f rho g H0' % rec['noise_hf'])
    rec['stable'] = not reasons
    rec['why'] = '; '.join(reasons)
    return rec


def courant_part(args):
    out = []
    for scheme in args.schemes:
        # geometric bisection from the middle: 0.2 = the dam-break case's courant; 0.5 = the
        # quasi-compressible preset's acoustic_courant (scheme.acoustic_courant is at most 1)
        lo, hi = (0.25, 1.0) if scheme in ACOUSTIC else (0.025, 1.6)
        trials = []
        good, bad = None, None
        a, b = lo, hi
        for _ in range(4):
            mid = math.sqrt(a * b)
            rec = dambreak_trial(args, scheme, mid)
            trials.append(rec)
            if rec['stable']:
                good = mid if good is None else max(good, mid)
                a = mid
            else:
                bad = mid if bad is None else min(bad, mid)
                b = mid
        out.append({'scheme': scheme, 'key': trials[0]['key'], 'largest_stable': good,
                    'smallest_unstable': bad, 'trials': trials, 'commit': trials[0]['commit']})
        save(args, 'courant', out)
    return out


# --- tank20 and jitter -------------------------------------------------------------------------
def tank_record(args, r, sets, t_window):
    rec = base_record(r)
    info = sr.check_json(args.exe, 'cases/hydrostatic/hydrostatic.yaml', sets)
    l0 = info['spacing']
    fig = sm.run_figures(r['dir'], info['n0'], l0)
    ref, h = metrics.hydrostatic_reference(RHO, G, rec['fluid_initial'] or 0, l0, 0.4, 0.02)
    rec.update({'h_ref': h, 'p_ref': ref, 'min_distance_l0': fig.get('min_distance_l0'),
                'close_pairs_max': fig.get('close_pairs_max'), 'y_max': fig.get('y_max'),
                'pnd_last': fig.get('pnd_last'),
                'flying': sum(1 for fr in fig['frames'] if fr['y_max'] > h + 3 * l0)})
    walls = [sm.wall_column_excess(p, l0, 0.4) for p in sm.frame_paths(r['dir'])]
    if walls:
        worst = max(walls, key=lambda w: w[1])
        rec.update({'wall_excess_max': worst[1], 'wall_excess_max_t': worst[0],
                    'wall_excess_last': walls[-1][1]})
    pr = metrics.read_probes(r['dir'])
    t = pr['time']
    t_end = t[-1] if t else 0.0
    # first and last second that the run has (the first from 0.5 s, after the start-up)
    for tag, (t0, t1) in (('early', (0.5, 1.5)), ('late', (t_end - 1.0, t_end))):
        if t1 - t0 < 0.5 or t0 < 0.5 - 1e-9:
            rec['surface_' + tag] = rec['A_' + tag] = float('nan')
            continue
        rec['surface_' + tag] = metrics.noise(t, pr['surface'], t0, t1)['mean']
        a = metrics.noise(t, pr['A'], t0, t1)
        rec['A_' + tag] = a['mean']
        rec['A_noise_raw_' + tag] = a['noise_raw'] / ref
        rec['A_noise_filtered_' + tag] = a['noise_filtered'] / ref
        rec['A_lag1_' + tag] = a['lag1']
    rec['surface_drift'] = rec['surface_late'] - rec['surface_early']
    rec['A_drift'] = (rec['A_late'] - rec['A_early']) / ref
    rec['A_error_late'] = (rec['A_late'] - ref) / ref
    rec['surface_error_late'] = rec['surface_late'] - h
    return rec


def tank_sets(scheme, end, extra, dt=0.002):
    return ['scheme=' + scheme, 'time.dt=%g' % dt, 'time.end=%g' % end] + extra


def tank20_part(args):
    out = []
    for scheme in args.schemes:
        variants = [('preset', [])]
        if scheme not in ACOUSTIC:   # their presets clamp already
            variants.append(('clamp', ['scheme.negative_pressure=clamp']))
        for tag, extra in variants:
            sets = tank_sets(scheme, args.tank_end, ['output.interval=0.5'] + extra, args.tank_dt)
            name = 'tank20_%s_%s' % (scheme, tag)
            if args.tank_dt != 0.002:
                name += '_dt%g' % args.tank_dt
            r = sr.run(args.exe, args.work, name, 'cases/hydrostatic/hydrostatic.yaml', sets)
            rec = tank_record(args, r, sets, None)
            rec.update({'scheme': scheme, 'variant': tag if args.tank_dt == 0.002 else
                        '%s, dt %g ms' % (tag, 1000 * args.tank_dt)})
            out.append(rec)
            save(args, 'tank20', out)
    return out


def jitter_part(args):
    out = []
    for scheme in args.schemes:
        for amp in args.jitter:
            sets = tank_sets(scheme, 2.0, ['output.interval=0.1', 'scheme.negative_pressure=clamp',
                                           'initial.jitter=%g' % amp, 'initial.seed=1'])
            r = sr.run(args.exe, args.work, 'jitter_%s_%g' % (scheme, amp),
                       'cases/hydrostatic/hydrostatic.yaml', sets)
            rec = tank_record(args, r, sets, None)
            rec.update({'scheme': scheme, 'jitter': amp})
            out.append(rec)
            save(args, 'jitter', out)
    return out


# --- dambreak5 ---------------------------------------------------------------------------------
def dambreak5_part(args):
    out = []
    for scheme in args.schemes:
        sets = ['scheme=' + scheme, 'time.end=5.0', 'output.interval=0.05', TALL_WALLS]
        r = sr.run(args.exe, args.work, 'dambreak5_' + scheme, 'cases/dambreak/dambreak.yaml', sets)
        rec = base_record(r)
        info = sr.check_json(args.exe, 'cases/dambreak/dambreak.yaml', sets)
        fig = sm.run_figures(r['dir'], info['n0'], info['spacing'])
        rec.update({'scheme': scheme, 'pnd_last': fig.get('pnd_last'),
                    'y_max': fig.get('y_max'), 'min_distance_l0': fig.get('min_distance_l0'),
                    'close_pairs_max': fig.get('close_pairs_max')})
        pr = metrics.read_probes(r['dir'])
        if pr['time'] and pr['time'][-1] > 0.3:
            fe = metrics.dambreak_metrics(r['dir'])['front_error']
            rec['front_error'] = fe
        h = (rec['fluid_initial'] or 0) * info['spacing'] ** 2 / 0.584
        ref = RHO * G * (h - 0.016)
        if pr['time'] and pr['time'][-1] >= 4.9:
            b = metrics.noise(pr['time'], pr['bed'], 4.0, 5.0)
            rec['bed_late_error'] = (b['mean'] - ref) / ref
            hf, _ = hf_noise(pr['time'], pr['bed'], 4.0, 5.0)
            rec['bed_late_noise_hf'] = hf / ref
        out.append(rec)
        save(args, 'dambreak5', out)
    return out


# --- spillway ----------------------------------------------------------------------------------
def spillway_part(args):
    out = []
    window = (1.5, 2.5)
    q_in = 3 * 0.1025 * 0.24384
    for scheme in args.spillway_schemes:
        for policy in ('keep', 'clamp'):
            sets = ['scheme=' + scheme, 'geometry.inlets[0].velocity=0.3075', 'time.end=2.5',
                    'output.interval=0.1', 'scheme.negative_pressure=' + policy,
                    'spillway.window=[%g,%g]' % window]
            if scheme == 'khayyer-gotoh':   # eq. 14 refuses the case's Wendland kernel
                sets.append('scheme.kernel=standard')
            r = sr.run(args.exe, args.work, 'spillway3x_%s_%s' % (scheme, policy),
                       'cases/spillway/spillway.yaml', sets)
            rec = base_record(r)
            s = r['summary']
            rec.update({'scheme': scheme, 'policy': policy, 'q_in': q_in,
                        'spillway': s.get('spillway', {})})
            pr = metrics.read_probes(r['dir'])
            t = pr['time']
            crest = sorted(k for k in pr if k.startswith('crest.'))
            # over the whole run after the first 0.1 s (a stopped run has no window)
            run_lows = [v for k in crest for tt, v in zip(t, pr[k]) if tt >= 0.1 and v == v]
            rec['crest_min_run'] = min(run_lows) if run_lows else float('nan')
            if t and t[-1] >= window[1] - 1e-6:
                means = {k: metrics.noise(t, pr[k], *window)['mean'] for k in crest}
                lows = {k: min(v for tt, v in zip(t, pr[k]) if window[0] <= tt <= window[1])
                        for k in crest}
                rec['crest_mean'] = means
                rec['crest_mean_min'] = min(means.values())
                rec['crest_min'] = min(lows.values())
                for q in ('q_reservoir', 'q_crest', 'q_outlet'):
                    rec[q] = metrics.noise(t, pr[q], *window)['mean']
            if s:
                p = s['particles']
                rec['count_balance'] = (p['fluid_initial'] + p['injected'] - p['removed'] -
                                        p['leaked'] - p['fluid_final'])
            out.append(rec)
            save(args, 'spillway', out)
    return out


def save(args, part, records):
    """Merge `records` into RESULTS/<part>.json (a record replaces the one of the same run, or
    for the courant part of the same scheme), kept in SCHEMES order."""
    os.makedirs(args.results, exist_ok=True)
    path = os.path.join(args.results, part + '.json')
    key = 'scheme' if part == 'courant' else 'run'
    merged = {}
    if os.path.exists(path):
        with open(path) as f:
            merged = {r[key]: r for r in json.load(f)['records']}
    merged.update({r[key]: r for r in records})
    rows = sorted(merged.values(), key=lambda r: (SCHEMES.index(r['scheme']), r.get('run', '')))
    with open(path, 'w') as f:
        json.dump({'part': part, 'records': rows}, f, indent=1, default=float)


PARTS = {'courant': courant_part, 'tank20': tank20_part, 'jitter': jitter_part,
         'dambreak5': dambreak5_part, 'spillway': spillway_part}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(sr.ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default='/tmp/stab/runs')
    ap.add_argument('--results', default=os.path.join(sr.ROOT, 'docs', 'figures', 'stability'))
    ap.add_argument('--only', nargs='+', default=list(PARTS), choices=list(PARTS))
    ap.add_argument('--schemes', nargs='+', default=SCHEMES, choices=SCHEMES)
    ap.add_argument('--spillway-schemes', nargs='+', default=['single-layer'], choices=SCHEMES)
    ap.add_argument('--jitter', nargs='+', type=float, default=[0.2])
    ap.add_argument('--tank-end', type=float, default=20.0)
    ap.add_argument('--tank-dt', type=float, default=0.002, help='tank20 step (default 2 ms)')
    args = ap.parse_args()
    args.exe = os.path.abspath(args.exe)
    for part in args.only:
        PARTS[part](args)


if __name__ == '__main__':
    main()
