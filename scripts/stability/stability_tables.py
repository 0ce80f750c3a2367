#!/usr/bin/env python3
"""Markdown tables of docs/stability.md from the results of run_stability.py.

    python3 scripts/stability/stability_tables.py [--results docs/figures/stability]
"""
import argparse
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load(results, part):
    path = os.path.join(results, part + '.json')
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return json.load(f)['records']


def num(v, fmt='%.3g'):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return '–'
    return fmt % v


def done(r, v, fmt='%.3g'):
    """A figure of the run's frames, shown for runs that completed (a stopped run's last frame
    is the state before the stop, not its end)."""
    return num(v, fmt) if r['status'] == 'completed' else '–'


def outcome(r):
    if r['status'] == 'completed':
        return 'ran to %g s' % r['sim_time']
    return '**%s at %.3f s**' % ('stop' if r['rc'] == 3 else r['status'], r['sim_time'])


def table(head, rows):
    out = ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    out += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(out)


def short(msg, n=110):
    msg = (msg or '').replace('|', '/')
    return msg if len(msg) <= n else msg[:n - 1] + '…'


def courant(results):
    rows = []
    for s in load(results, 'courant'):
        key = 'C_a' if s['key'] == 'scheme.acoustic_courant' else 'C'
        best = num(s['largest_stable'], '%.3g') if s['largest_stable'] else \
            '< %.3g' % min(t['value'] for t in s['trials'])
        if s['largest_stable'] and not s['smallest_unstable']:
            best = '≥ %.3g' % s['largest_stable']
        trials = '; '.join('%.3g: %s' % (t['value'], 'stable' if t['stable'] else t['why'])
                           for t in sorted(s['trials'], key=lambda t: t['value']))
        good = [t for t in s['trials'] if t['stable']]
        g = max(good, key=lambda t: t['value']) if good else None
        rows.append(['`%s`' % s['scheme'], key, best, num(s['smallest_unstable']),
                     num(g['noise_hf'], '%.2f') if g else '–',
                     num(g['pnd_last'], '%.3f') if g else '–', trials])
    return table(['scheme', 'bisected', 'largest stable', 'smallest unstable',
                  'bed noise (hf) at largest', 'interior PND/n0 at 1 s', 'trials (value: result)'],
                 rows)


def tank(results, part):
    rows = []
    order = lambda r: (SCHEMES.index(r['scheme']), 'clamp' in r['run'], 'dt' in r['run'],
                       r.get('jitter', 0))
    for r in sorted(load(results, part), key=order):
        tag = r.get('variant', 'jitter %g' % r.get('jitter', 0))
        rows.append(['`%s`' % r['scheme'], tag, outcome(r), r['penetrations'], r['leaked'],
                     num(1000 * r.get('surface_drift', float('nan')), '%+.2f'),
                     num(1000 * r.get('surface_error_late', float('nan')), '%+.1f'),
                     num(100 * r.get('A_drift', float('nan')), '%+.2f'),
                     num(100 * r.get('A_error_late', float('nan')), '%+.2f'),
                     num(100 * r.get('A_noise_raw_late', float('nan')), '%.1f'),
                     num(100 * r.get('A_noise_filtered_late', float('nan')), '%.1f'),
                     done(r, r.get('min_distance_l0'), '%.2f'), done(r, r.get('close_pairs_max'), '%d'),
                     done(r, r.get('flying'), '%d'),
                     done(r, 1000 * r.get('wall_excess_max', float('nan')), '%.1f'),
                     short(r['message'])])
    return table(['scheme', 'run', 'outcome', 'pen.', 'leaked', 'surface drift [mm]',
                  'surface − h, last 1 s [mm]', 'A drift [% ρgh]', 'A error, last 1 s [%]',
                  'A noise raw [%]', 'filtered [%]', 'min pair dist. [l0]', 'pairs < l0/2',
                  'frames with flying', 'side-wall columns above mid-tank, max [mm]',
                  'stop message'], rows)


def dambreak5(results):
    rows = []
    for r in load(results, 'dambreak5'):
        fe = r.get('front_error') or {}
        rows.append(['`%s`' % r['scheme'], outcome(r), r['steps'], r['penetrations'],
                     r['leaked'], done(r, r.get('pnd_last'), '%.3f'), done(r, r.get('y_max'), '%.2f'),
                     done(r, r.get('min_distance_l0'), '%.2f'), done(r, r.get('close_pairs_max'), '%d'),
                     num(100 * fe['unshifted'], '%.1f') if 'unshifted' in fe else '–',
                     num(100 * r.get('bed_late_error', float('nan')), '%+.1f'),
                     num(100 * r.get('bed_late_noise_hf', float('nan')), '%.0f'),
                     short(r['message'])])
    return table(['scheme', 'outcome', 'steps', 'pen.', 'leaked', 'interior PND/n0, last frame',
                  'highest fluid y [m]', 'min pair dist. [l0]', 'pairs < l0/2',
                  'front error [%]', 'bed probe 4–5 s vs ρg(h−y) [%]', 'bed hf noise [%]',
                  'stop message'], rows)


def spillway(results):
    rows = []
    for r in load(results, 'spillway'):
        sp = r.get('spillway') or {}
        rows.append(['`%s`' % r['scheme'], r['policy'], outcome(r), r['penetrations'],
                     r['leaked'], num(r.get('crest_min_run'), '%.0f'), num(r.get('crest_min'), '%.0f'),
                     num(r.get('crest_mean_min'), '%.0f'),
                     num(r.get('q_reservoir'), '%.4f'), num(r.get('q_crest'), '%.4f'),
                     num(r.get('q_outlet'), '%.4f'), '%.4f' % r['q_in'],
                     num(sp.get('C'), '%.3f'), num(sp.get('head'), '%.4f'),
                     r.get('count_balance', '–'), short(r['message'])])
    return table(['scheme', 'negative P', 'outcome', 'pen.', 'leaked',
                  'crest P min, t ≥ 0.1 s [Pa]', 'crest P min, 1.5–2.5 s [Pa]',
                  'lowest crest mean P [Pa]', 'q reservoir', 'q crest', 'q outlet',
                  'q inlet [m²/s]', 'C', 'head h [m]', 'count balance', 'stop message'], rows)


SCHEMES = ['original', 'single-layer', 'single-layer-paper', 'khayyer-gotoh',
           'quasi-compressible', 'tanaka-masunaga', 'kondo-koshizuka', 'wc-mps']


def brief(r):
    """One cell: the outcome of a run, with its main figure."""
    if r is None:
        return 'not run'
    if r['status'] != 'completed':
        return '**stop %.3g s**' % r['sim_time']
    extra = []
    if r.get('penetrations'):
        extra.append('%d pen.' % r['penetrations'])
    if r.get('leaked'):
        extra.append('%d leaked' % r['leaked'])
    if 'A_error_late' in r and r['A_error_late'] == r['A_error_late']:
        extra.append('A %+.1f %%' % (100 * r['A_error_late']))
    if 'surface_drift' in r and r['surface_drift'] == r['surface_drift']:
        extra.append('surf. %+.1f mm' % (1000 * r['surface_drift']))
    return '%g s' % r['sim_time'] + (' (' + ', '.join(extra) + ')' if extra else '')


def overview(results):
    cour = {s['scheme']: s for s in load(results, 'courant')}
    tank = {(r['scheme'], r['variant']): r for r in load(results, 'tank20')}
    jit = {(r['scheme'], r['jitter']): r for r in load(results, 'jitter')}
    db = {r['scheme']: r for r in load(results, 'dambreak5')}
    rows = []
    for sch in SCHEMES:
        c = cour.get(sch)
        if c is None:
            cc = 'not run'
        else:
            key = 'C_a ' if c['key'] == 'scheme.acoustic_courant' else ''
            cc = key + ('%.3g' % c['largest_stable'] if c['largest_stable'] else
                        '< %.3g' % min(t['value'] for t in c['trials']))
            if c['largest_stable'] and not c['smallest_unstable']:
                cc = key + '≥ %.3g' % c['largest_stable']
        acoustic = sch in ('quasi-compressible', 'wc-mps')
        rows.append(['`%s`' % sch, cc, brief(tank.get((sch, 'preset'))),
                     '(= preset)' if acoustic else brief(tank.get((sch, 'clamp'))),
                     brief(jit.get((sch, 0.1))), brief(jit.get((sch, 0.2))),
                     brief(db.get(sch))])
    return table(['scheme', 'largest stable Courant (dam break)', 'tank, preset',
                  'tank, clamp', 'jitter 0.1 l0 (2 s)', 'jitter 0.2 l0 (2 s)',
                  'dam break to 5 s'], rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--results', default=os.path.join(ROOT, 'docs', 'figures', 'stability'))
    a = ap.parse_args()
    for title, text in (('overview', overview(a.results)), ('courant', courant(a.results)), ('tank20', tank(a.results, 'tank20')),
                        ('jitter', tank(a.results, 'jitter')),
                        ('dambreak5', dambreak5(a.results)), ('spillway', spillway(a.results))):
        print('<!-- %s -->' % title)
        print(text)
        print()


if __name__ == '__main__':
    main()
