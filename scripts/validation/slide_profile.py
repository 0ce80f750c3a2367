#!/usr/bin/env python3
"""Velocity and pressure profiles of a cases/slide run: a uniform inviscid stream over a flat
bed, which should keep its inflow speed at every height (cases/slide/README.md).

    slide_profile.py RUN... [--window T0 T1] [--stations X...] [--layers N] [--json FILE]

For each station x (a band x +- 10 l0 wide) and each layer of height l0 above the bed surface
(y = 0), the mean streamwise velocity and pressure of the fluid particles over the frames in
the window. Prints, per run, the layer speeds over the inflow speed U and the bed layer's
speed at the last station over U (the figure the README's table quotes), and writes them all
with --json.
"""
import argparse
import glob
import json
import os

import h5py
import numpy as np
import yaml

FLUID = 0


def load_case(run):
    with open(os.path.join(run, 'summary.json')) as f:
        s = json.load(f)
    case = yaml.safe_load(s['provenance']['case'])
    return case, s['provenance'].get('commit', '')


def profile(run, window, stations, layers):
    case, commit = load_case(run)
    l0 = float(case['spacing'])
    U = float(case['geometry']['inlets'][0]['velocity'])
    end = float(case['time']['end'])
    t0, t1 = window if window else (end - 0.4, end)
    sums = {}
    frames = 0
    for path in sorted(glob.glob(os.path.join(run, 'particles_*.h5'))):
        with h5py.File(path, 'r') as h:
            t = float(h.attrs['time'])
            if not t0 <= t <= t1:
                continue
            kind, x = h['kind'][()], h['position'][()]
            u, p = h['velocity'][()][:, 0], h['pressure'][()]
        frames += 1
        fluid = kind == FLUID
        for xs in stations:
            band = fluid & (np.abs(x[:, 0] - xs) < 10 * l0)
            for k in range(layers):
                m = band & (x[:, 1] >= k * l0) & (x[:, 1] < (k + 1) * l0)
                if m.any():
                    s = sums.setdefault((xs, k), [0.0, 0.0, 0])
                    s[0] += u[m].sum()
                    s[1] += p[m].sum()
                    s[2] += int(m.sum())
    if frames == 0:
        raise SystemExit('%s: no frame in [%g, %g] s' % (run, t0, t1))
    out = {'run': run, 'commit': commit, 'window': [t0, t1], 'frames': frames, 'l0': l0, 'U': U,
           'stations': {}}
    for xs in stations:
        rows = []
        for k in range(layers):
            s = sums.get((xs, k))
            if s:
                rows.append({'layer': k, 'u_over_U': s[0] / s[2] / U, 'p': s[1] / s[2],
                             'samples': s[2]})
        out['stations'][repr(xs)] = rows
    last = out['stations'][repr(stations[-1])]
    out['bed_layer_u_over_U_last_station'] = last[0]['u_over_U'] if last else None
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--window', nargs=2, type=float, metavar=('T0', 'T1'),
                    help='time window [s]; default the last 0.4 s of the run')
    ap.add_argument('--stations', nargs='+', type=float, default=[0.1, 0.25, 0.4],
                    help='x of the stations [m] (default 0.1 0.25 0.4)')
    ap.add_argument('--layers', type=int, default=10, help='layers above the bed (default 10)')
    ap.add_argument('--json', help='write the profiles to this file')
    a = ap.parse_args()
    results = [profile(r, a.window, a.stations, a.layers) for r in a.runs]
    for res in results:
        print('%s (%d frames in [%g, %g] s): bed layer at x = %g m: %.3f U' % (
            res['run'], res['frames'], res['window'][0], res['window'][1], a.stations[-1],
            res['bed_layer_u_over_U_last_station']))
        for xs, rows in res['stations'].items():
            print('  x = %s m, u/U by layer from the bed: %s' % (
                xs, ' '.join('%.3f' % r['u_over_U'] for r in rows)))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(results, f, indent=1)


if __name__ == '__main__':
    main()
