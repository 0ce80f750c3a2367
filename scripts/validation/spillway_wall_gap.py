#!/usr/bin/env python3
"""How far the fluid keeps from the crest wall in a spillway run (issue 5: the effective crest):

    python3 scripts/validation/spillway_wall_gap.py RUN_DIR... [--window T0 T1]
        [--x -0.25 0.5] [--json OUT]

For every frame in the window (default the summary's spillway window) and every fluid particle
over the crest (x between the two `--x` values in units of the design head Hd, from 0.1 Hd below
to 0.3 Hd above the crest level), the distance to the nearest wall particle, in spacings l0.
A fluid particle stands for the square of side l0 around it, so the fluid's edge is about
l0/2 nearer the wall than the first layer: the first layer's distance minus l0/2 is the
thickness of the gap between the wall and the fluid, by which the crest is raised for the flow.
Prints the 5th, 25th and 50th percentiles and the histogram's mode below 1.4 l0 (the first
layer). rho, l0 and Hd come from the run's summary.json (provenance.case).
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spillway_run  # noqa: E402


def gap(run, xs, window):
    c = spillway_run.load(run)
    l0, hd, crest = c['l0'], c['Hd'], c['crest']
    t0, t1 = window if window else c['window']
    d_all, frames = [], 0
    for _, f in spillway_run.frames(run, t0, t1, ('kind', 'position')):
        frames += 1
        x, kind = f['position'], f['kind']
        fluid, wall = x[kind == 0], x[kind == 1]
        fluid = fluid[(fluid[:, 0] > xs[0] * hd) & (fluid[:, 0] < xs[1] * hd) &
                      (fluid[:, 1] > crest - 0.1 * hd) & (fluid[:, 1] < crest + 0.3 * hd)]
        wall = wall[(wall[:, 0] > xs[0] * hd - 3 * l0) & (wall[:, 0] < xs[1] * hd + 3 * l0) &
                    (wall[:, 1] > crest - 0.1 * hd - 3 * l0)]
        for p in fluid:
            d_all.append(np.sqrt(((wall - p) ** 2).sum(axis=1)).min() / l0)
    if frames == 0:
        sys.exit('%s: no frame in [%g, %g] s' % (run, t0, t1))
    d = np.array(d_all)
    hist, edges = np.histogram(d[d < 1.4], bins=np.arange(0.5, 1.41, 0.05))
    mode = 0.5 * (edges[hist.argmax()] + edges[hist.argmax() + 1])
    return {'run': run, 'Hd_over_l0': hd / l0, 'window': [t0, t1], 'frames': frames,
            'samples': int(len(d)), 'x_over_Hd': xs,
            'p5_l0': float(np.percentile(d, 5)), 'p25_l0': float(np.percentile(d, 25)),
            'median_l0': float(np.median(d)), 'first_layer_mode_l0': float(mode),
            'gap_l0': float(mode - 0.5), 'gap_over_Hd': float((mode - 0.5) * l0 / hd)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--x', type=float, nargs=2, default=[-0.25, 0.5])
    ap.add_argument('--json')
    args = ap.parse_args()
    rows = [gap(r, args.x, args.window) for r in args.runs]
    print('| run | Hd/l0 | frames | p5 [l0] | p25 [l0] | median [l0] | first layer [l0] | '
          'gap [l0] | gap / Hd |')
    print('|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        print('| %s | %.0f | %d | %.2f | %.2f | %.2f | %.3f | %.3f | %.4f |' % (
            os.path.basename(r['run'].rstrip('/')), r['Hd_over_l0'], r['frames'], r['p5_l0'],
            r['p25_l0'], r['median_l0'], r['first_layer_mode_l0'], r['gap_l0'],
            r['gap_over_Hd']))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(rows, f, indent=1)


if __name__ == '__main__':
    main()
