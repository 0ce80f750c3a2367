#!/usr/bin/env python3
"""Energy along a spillway run (issue 5: where the discharge coefficient is lost), from frames:

    python3 scripts/validation/spillway_energy.py RUN_DIR... [--window T0 T1] [--layer 0.25]
        [--stations -8 -6 -5 -4 -3 -2 -1 -0.5 0 0.25 0.5 1] [--profile-x 0] [--json OUT]

For each bin of x between two stations (in units of the design head Hd, crest axis at 0) and
each frame in the window (default the summary's spillway window), over the fluid particles of
the bin within `--layer` Hd of its highest one (the top of the flow, where the streamlines come
from the reservoir's surface):
- surface: the highest particle + l0/2 above the crest (as the head probes read it);
- U: the magnitude of the layer's mean velocity; U^2/2g its velocity head;
- piezometric: the layer's mean of p/(rho g) + y above the crest;
- H = piezometric + U^2/2g, the total head of the layer (Bernoulli: constant along a loss-free
  streamline).
All time means over the frames, divided by Hd. Then per run: H at the bin before the head
probes' stations (-4..-3 Hd), at the crest bin (0..0.25 Hd), their difference (head lost on
the way), and C_H = q / H^1.5 at the crest bin with the summary's q. rho, g, l0 and Hd come
from the run's summary.json (provenance.case).

The profile: at |x - profile_x| < 0.05 Hd (default the crest axis), the fluid particles by
height above the crest level in bins of l0/2, time means of the speed |u|, of p / (rho g Hd)
and of each particle's total head p/(rho g) + y + |u|^2/2g (over Hd). Without losses every
streamline from the reservoir would carry the same total head.
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spillway_run  # noqa: E402


def energy(run, stations, layer, window, profile_x):
    c = spillway_run.load(run)
    sp, rho, g, l0, hd, crest = c['spillway'], c['rho'], c['g'], c['l0'], c['Hd'], c['crest']
    t0, t1 = window if window else c['window']
    edges = np.array(stations) * hd
    nb = len(edges) - 1
    per_bin = [[] for _ in range(nb)]
    profile = {}
    frames = 0
    for _, f in spillway_run.frames(run, t0, t1):
        frames += 1
        fluid = f['kind'] == 0
        x, y = f['position'][fluid, 0], f['position'][fluid, 1]
        u, p = f['velocity'][fluid], f['pressure'][fluid]
        near = np.abs(x - profile_x * hd) < 0.05 * hd
        for yk, uk, pk in zip(y[near], u[near], p[near]):
            speed = float(np.hypot(uk[0], uk[1]))
            h_total = pk / (rho * g) + yk - crest + speed ** 2 / (2 * g)
            profile.setdefault(int(np.floor((yk - crest) / (0.5 * l0))), []).append(
                (speed, pk / (rho * g * hd), h_total / hd))
        b = np.digitize(x, edges) - 1
        for k in range(nb):
            m = b == k
            if not m.any():
                continue
            top = m & (y > y[m].max() - layer * hd)
            ux, uy = u[top, 0].mean(), u[top, 1].mean()
            per_bin[k].append((y[m].max() + 0.5 * l0 - crest, np.hypot(ux, uy),
                               (p[top] / (rho * g) + y[top]).mean() - crest))
    if frames == 0:
        sys.exit('%s: no frame in [%g, %g] s' % (run, t0, t1))
    bins = []
    for k in range(nb):
        a = np.array(per_bin[k])
        if len(a) == 0:
            continue
        surface, speed, piezo = a.mean(axis=0)
        vh = speed ** 2 / (2 * g)
        bins.append({'x0_over_Hd': stations[k], 'x1_over_Hd': stations[k + 1],
                     'surface_over_Hd': surface / hd, 'U': speed, 'velocity_head_over_Hd': vh / hd,
                     'piezometric_over_Hd': piezo / hd, 'H_over_Hd': (piezo + vh) / hd})

    def at(x0):
        for r in bins:
            if abs(r['x0_over_Hd'] - x0) < 1e-9:
                return r['H_over_Hd']
        return None
    h_up, h_crest = at(-4.0), at(0.0)
    prof = []
    for k in sorted(profile):
        a = np.array(profile[k])
        prof.append({'height_l0': (k + 0.5) * 0.5, 'samples': int(len(a)),
                     'speed': float(a[:, 0].mean()), 'p_over_rho_g_Hd': float(a[:, 1].mean()),
                     'H_over_Hd': float(a[:, 2].mean())})
    row = {'run': run, 'Hd_over_l0': hd / l0, 'window': [t0, t1], 'frames': frames,
           'layer_over_Hd': layer, 'bins': bins, 'q': sp['discharge'],
           'He_over_Hd_summary': sp['He'] / hd, 'C_summary': sp['C'],
           'H_upstream_over_Hd': h_up, 'H_crest_over_Hd': h_crest,
           'profile_x_over_Hd': profile_x, 'profile': prof}
    if h_up is not None and h_crest is not None:
        row['head_lost_over_Hd'] = h_up - h_crest
        row['C_H_crest'] = sp['discharge'] / (h_crest * hd) ** 1.5
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--layer', type=float, default=0.25)
    ap.add_argument('--stations', type=float, nargs='+',
                    default=[-8, -6, -5, -4, -3, -2, -1, -0.5, 0, 0.25, 0.5, 1])
    ap.add_argument('--profile-x', type=float, default=0.0)
    ap.add_argument('--json')
    args = ap.parse_args()
    rows = [energy(r, args.stations, args.layer, args.window, args.profile_x) for r in args.runs]
    for r in rows:
        print('%s: Hd/l0 %.0f, %d frames in [%g, %g] s, top %.2f Hd of the flow' % (
            r['run'], r['Hd_over_l0'], r['frames'], r['window'][0], r['window'][1],
            r['layer_over_Hd']))
        print('| x/Hd | surface/Hd | U [m/s] | U²/2g /Hd | piezometric/Hd | H/Hd |')
        print('|---|---|---|---|---|---|')
        for b in r['bins']:
            print('| %g..%g | %.4f | %.3f | %.4f | %.4f | %.4f |' % (
                b['x0_over_Hd'], b['x1_over_Hd'], b['surface_over_Hd'], b['U'],
                b['velocity_head_over_Hd'], b['piezometric_over_Hd'], b['H_over_Hd']))
        if 'C_H_crest' in r:
            print('H at -4..-3 Hd %.4f, at 0..0.25 Hd %.4f, lost %.4f Hd; He/Hd (summary) %.4f; '
                  'C %.3f (summary), q / H_crest^1.5 = %.3f' % (
                      r['H_upstream_over_Hd'], r['H_crest_over_Hd'], r['head_lost_over_Hd'],
                      r['He_over_Hd_summary'], r['C_summary'], r['C_H_crest']))
        print('profile at x = %g Hd: | height [l0] | particles | |u| [m/s] | p/ρgHd | H/Hd |'
              % r['profile_x_over_Hd'])
        for b in r['profile']:
            print('| %.2f | %d | %.3f | %.3f | %.3f |' % (
                b['height_l0'], b['samples'], b['speed'], b['p_over_rho_g_Hd'], b['H_over_Hd']))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(rows, f, indent=1)


if __name__ == '__main__':
    main()
