#!/usr/bin/env python3
"""How much the fluid of a spillway run is expanded or compressed where it flows, region by
region: the number of particles within R (default 3 l0) of each interior fluid particle,
relative to the same count in the reservoir's bulk, and the mean pressure of those particles.

    spillway_density.py RUN... [--window T0 T1] [--radius R_OVER_L0]

Only particles whose whole circle of radius R + l0/2 holds fluid are counted (no free-surface,
wall or other particle within it), so the count measures the fluid's own spacing and not a
boundary. A count below the reservoir's means the fluid there fills more area than its
particles' volume l0^2 each: it has dilated. The count is independent of the MPS kernel, so it
also tells whether a particle number density n = n0 (what the PPE enforces) still means the
incompressible spacing in a disordered flow. Regions, in design heads Hd from the crest axis
(x) and the apex (y):
    reservoir  x < -4,                 y < -1 (bed side of the reservoir, 3.8 Hd deep)
    approach   -2 < x < -0.4,          y > 0
    crest      0 < x < 1,              y > -0.4
    chute      1.4 < x < 2.4           (the straight 60-degree chute)
    bed        4.3 < x < 6.9           (downstream of the toe)
Prints one row per run and region, and JSON with --json.
"""
import argparse
import json

import numpy as np

from spillway_run import frames, load

REGIONS = [('reservoir', lambda x, y: (x < -4) & (y < -1)),
           ('approach', lambda x, y: (x > -2) & (x < -0.4) & (y > 0)),
           ('crest', lambda x, y: (x > 0) & (x < 1) & (y > -0.4)),
           ('chute', lambda x, y: (x > 1.4) & (x < 2.4)),
           ('bed', lambda x, y: (x > 4.3) & (x < 6.9))]
FLUID, WALL = 0, 1
SURFACE_BIT = 1


def counts_in_frame(f, l0, Hd, crest, radius):
    """{region: (list of counts, list of pressures)} of one frame."""
    x, kind, flags = f['position'], f['kind'], f['flags']
    fluid = kind == FLUID
    surface = fluid & ((flags & SURFACE_BIT) != 0)
    boundary = surface | ~fluid          # wall, inlet, anything that is not interior fluid
    R = radius * l0
    keys = np.floor(x / R).astype(np.int64)
    cells = {}
    for i, c in enumerate(map(tuple, keys)):
        cells.setdefault(c, []).append(i)
    xs, ys = x[:, 0] / Hd, (x[:, 1] - crest) / Hd
    out = {}
    for name, inside in REGIONS:
        n, p = [], []
        for i in np.where(fluid & ~surface & inside(xs, ys))[0]:
            cx, cy = keys[i]
            near = np.array([j for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                             for j in cells.get((cx + dx, cy + dy), [])])
            d = np.hypot(*(x[near] - x[i]).T)
            if boundary[near[d < R + 0.5 * l0]].any():
                continue
            n.append(int((d < R).sum()))
            p.append(float(f['pressure'][i]))
        out[name] = (n, p)
    return out


def measure(run, window, radius):
    m = load(run)
    l0, Hd, crest = m['l0'], m['Hd'], m['crest']
    t0, t1 = window if window else m['window']
    acc = {name: ([], []) for name, _ in REGIONS}
    nframes = 0
    for _, f in frames(run, t0, t1, fields=('kind', 'position', 'pressure', 'flags')):
        nframes += 1
        for name, (n, p) in counts_in_frame(f, l0, Hd, crest, radius).items():
            acc[name][0].extend(n)
            acc[name][1].extend(p)
    if nframes == 0:
        raise SystemExit('%s: no frame in [%g, %g] s' % (run, t0, t1))
    ref = np.mean(acc['reservoir'][0]) if acc['reservoir'][0] else float('nan')
    rows = {}
    for name, (n, p) in acc.items():
        rows[name] = {'samples': len(n),
                      'density_over_reservoir': float(np.mean(n) / ref) if n else None,
                      'pressure_over_rho_g_Hd':
                          float(np.mean(p) / (m['rho'] * m['g'] * Hd)) if p else None,
                      'negative_fraction': float(np.mean(np.array(p) < 0)) if p else None}
    return {'run': run, 'window': [t0, t1], 'frames': nframes, 'l0': l0, 'Hd': Hd,
            'radius_over_l0': radius,
            'reservoir_count': float(ref), 'regions': rows}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--window', nargs=2, type=float, metavar=('T0', 'T1'),
                    help='time window [s]; default: the run summary\'s spillway window')
    ap.add_argument('--radius', type=float, default=3.0,
                    help='counting radius in units of l0 (default 3)')
    ap.add_argument('--json', help='write the figures to this file')
    a = ap.parse_args()
    results = [measure(r, a.window, a.radius) for r in a.runs]
    print('%-28s %-10s %8s %10s %10s %8s' % ('run', 'region', 'samples', 'density', 'p/rgHd',
                                             'p<0'))
    for res in results:
        for name, r in res['regions'].items():
            if r['samples'] == 0:
                print('%-28s %-10s %8d %10s %10s %8s' % (res['run'][-28:], name, 0, '-', '-', '-'))
                continue
            print('%-28s %-10s %8d %10.4f %10.3f %8.2f' % (
                res['run'][-28:], name, r['samples'], r['density_over_reservoir'],
                r['pressure_over_rho_g_Hd'], r['negative_fraction']))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(results, f, indent=1)


if __name__ == '__main__':
    main()
