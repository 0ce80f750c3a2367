#!/usr/bin/env python3
"""Pressure and particle number density layer by layer below the free surface, against
hydrostatics: does the fluid just under a free surface carry a pressure it should not?

    surface_layers.py RUN [--window T0 T1] [--x X0 X1] [--layers N] [--json]

In the strip X0 < x < X1 (metres) of every frame in the window, the fluid is cut into columns
2 l0 wide; a column's surface is the highest particle with two others within 2.5 l0 below it
(so a splash or a lone droplet above the water does not count), plus l0/2. Each fluid particle
is put in layer k = round(depth / l0 - 1/2) (layer 0: the surface row). Per layer the script
prints the mean depth, the mean pressure in rho g l0 (hydrostatics in still water: the depth in
l0) and the mean PND over n0 (summary.json `constants.n0`; the written `pnd` is the PND at the
end of the step without the missing-wall PND, so keep the strip away from walls). Needs
`position`, `kind`, `flags`, `pressure` and `pnd` in the frames (the default output fields).

In a stream or a still tank the pressure must rise by rho g l0 per layer from about 0 at the
surface; in a jet whose pressure is atmospheric everywhere it must stay about 0.
"""
import argparse
import glob
import json
import os

import numpy as np
import yaml

FLUID = 0
SURFACE_BIT = 1


def case_of(run):
    with open(os.path.join(run, 'summary.json')) as f:
        s = json.load(f)
    case = yaml.safe_load(s['provenance']['case'])
    return (float(case['spacing']), float(case['physics']['density']),
            -float(case['physics']['gravity'][1]), float(s['constants']['n0']))


def column_depths(x, y, l0):
    """Depth below its column's surface of each particle (NaN in a column of fewer than 3)."""
    depth = np.full(len(x), np.nan)
    col = np.floor(x / (2 * l0)).astype(np.int64)
    for c in np.unique(col):
        m = np.where(col == c)[0]
        if len(m) < 3:
            continue
        ys = np.sort(y[m])
        ok = np.where(ys[2:] - ys[:-2] < 2.5 * l0)[0]
        if len(ok) == 0:
            continue
        top = ys[ok[-1] + 2] + 0.5 * l0
        depth[m] = top - y[m]
    return depth


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run')
    ap.add_argument('--window', nargs=2, type=float, default=None, metavar=('T0', 'T1'),
                    help='frames with T0 <= t <= T1 (default: the last second of frames)')
    ap.add_argument('--x', nargs=2, type=float, default=[-np.inf, np.inf], metavar=('X0', 'X1'))
    ap.add_argument('--layers', type=int, default=12, help='layers printed (default 12)')
    ap.add_argument('--json', action='store_true')
    a = ap.parse_args()
    l0, rho, g, n0 = case_of(a.run)
    paths = sorted(glob.glob(os.path.join(a.run, 'particles_*.h5')))
    import h5py
    times = []
    for p in paths:
        with h5py.File(p, 'r') as h:
            times.append(float(h.attrs['time']))
    t0, t1 = a.window if a.window else (max(times) - 1.0, max(times))
    acc = {}
    used = 0
    for path, t in zip(paths, times):
        if not t0 <= t <= t1:
            continue
        with h5py.File(path, 'r') as h:
            pos, kind, flags = h['position'][()], h['kind'][()], h['flags'][()]
            pres, pnd = h['pressure'][()], h['pnd'][()]
        m = np.where((kind == FLUID) & (pos[:, 0] > a.x[0]) & (pos[:, 0] < a.x[1]))[0]
        depth = column_depths(pos[m, 0], pos[m, 1], l0)
        ok = np.isfinite(depth)
        layer = np.round(depth[ok] / l0 - 0.5).astype(int)
        for k, d, p, n, f in zip(layer, depth[ok], pres[m][ok], pnd[m][ok], flags[m][ok]):
            if 0 <= k < a.layers:
                r = acc.setdefault(int(k), [[], [], [], []])
                r[0].append(d / l0)
                r[1].append(p / (rho * g * l0))
                r[2].append(n / n0)
                r[3].append(f & SURFACE_BIT)
        used += 1
    if not used:
        raise SystemExit('no frame of %s in [%g, %g] s' % (a.run, t0, t1))
    rows = []
    for k in sorted(acc):
        d, p, n, s = (np.array(v, dtype=float) for v in acc[k])
        rows.append({'layer': k, 'samples': len(d), 'depth_over_l0': d.mean(),
                     'p_over_rho_g_l0': p.mean(), 'pnd_over_n0': n.mean(),
                     'surface_share': s.mean()})
    if a.json:
        print(json.dumps({'run': a.run, 'window': [t0, t1], 'frames': used, 'x': list(a.x),
                          'layers': rows}, indent=1))
        return
    print('%s: %d frames in [%.3f, %.3f] s, %g < x < %g m' % (a.run, used, t0, t1, *a.x))
    print('layer  depth/l0  p/(rho g l0)  p - hydrostatic  pnd/n0  surface share  samples')
    for r in rows:
        print('%5d  %8.2f  %12.2f  %15.2f  %6.4f  %13.2f  %7d' % (
            r['layer'], r['depth_over_l0'], r['p_over_rho_g_l0'],
            r['p_over_rho_g_l0'] - r['depth_over_l0'], r['pnd_over_n0'], r['surface_share'],
            r['samples']))


if __name__ == '__main__':
    main()
