#!/usr/bin/env python3
"""Shape of the fluctuating pressure over a run's frames (issue 5: the spillway's reservoir):

    python3 scripts/validation/pressure_mode_shape.py RUN_DIR [--from T]
        [--box X0 X1 Y0 Y1] [--x-bands ...] [--y-bands ...] [--json OUT]

Reads the particle frames RUN_DIR/particles_*.h5 written at or after T (write them every
step: `--set output.interval=` below the step, e.g. from a restart), keeps the fluid particles
present in all of them, and takes each particle's deviation from its own time mean. The mode's
amplitude a(t) is the mean deviation over the particles inside --box (default: the spillway's
reservoir interior, x in [-0.38, -0.1] m, y in [0.03, 0.15] m); each particle's "shape" is the
regression coefficient of its deviation on a(t) (1: moves with the box, 0: does not). Printed
per band of x (all depths) and of y (x < --box's X1): the particles, the median shape and the
rms of the deviation. Particles move during the frames; over a short window (0.05 s) the
reservoir's move less than l0, so the per-particle series is a fixed-point one to that extent.
"""
import argparse
import glob
import json
import os

import h5py
import numpy as np

FLUID = 0  # Kind::fluid (include/mpsflow/core/types.hpp)


def load(run_dir, t_from):
    frames = []
    for path in sorted(glob.glob(os.path.join(run_dir, 'particles_*.h5'))):
        with h5py.File(path, 'r') as h:
            if h.attrs['time'] < t_from:
                continue
            kind, ids = h['kind'][()], h['id'][()]
            m = kind == FLUID
            frames.append((h.attrs['time'], ids[m], h['pressure'][()][m], h['position'][()][m]))
    if len(frames) < 3:
        raise SystemExit('%s: %d frames at or after t = %g s; need at least 3'
                         % (run_dir, len(frames), t_from))
    common = set(frames[0][1].tolist())
    for _, ids, _, _ in frames[1:]:
        common &= set(ids.tolist())
    keep = np.array(sorted(common))
    P = []
    for _, ids, p, _ in frames:
        order = np.argsort(ids)
        P.append(p[order][np.searchsorted(ids[order], keep)])
    _, ids0, _, x0 = frames[0]
    order = np.argsort(ids0)
    xy = x0[order][np.searchsorted(ids0[order], keep)]
    return np.array([f[0] for f in frames]), np.array(P), xy


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run')
    ap.add_argument('--from', dest='t_from', type=float, default=0.0)
    ap.add_argument('--box', nargs=4, type=float, default=[-0.38, -0.1, 0.03, 0.15])
    ap.add_argument('--x-bands', nargs='+', type=float,
                    default=[-0.42, -0.3, -0.2, -0.1, -0.02, 0.03, 0.1, 0.2, 0.4])
    ap.add_argument('--y-bands', nargs='+', type=float,
                    default=[0.0, 0.05, 0.1, 0.15, 0.2, 0.23, 0.26])
    ap.add_argument('--json')
    a = ap.parse_args()
    t, P, xy = load(a.run, a.t_from)
    dev = P - P.mean(0)
    x, y = xy[:, 0], xy[:, 1]
    x0, x1, y0, y1 = a.box
    box = (x >= x0) & (x < x1) & (y >= y0) & (y < y1)
    amp = dev[:, box].mean(1)
    shape = (dev * amp[:, None]).sum(0) / (amp * amp).sum()
    out = {'run': a.run, 'frames': len(t), 'window': [float(t[0]), float(t[-1])],
           'particles': int(len(x)), 'amplitude_rms': float(amp.std()), 'x_bands': [], 'y_bands': []}
    print('%d frames, %.4f-%.4f s, %d particles; box amplitude rms %.0f Pa'
          % (len(t), t[0], t[-1], len(x), amp.std()))
    for name, coord, edges, extra in (('x', x, a.x_bands, np.ones_like(box)),
                                      ('y', y, a.y_bands, x < x1)):
        for lo, hi in zip(edges, edges[1:]):
            s = extra & (coord >= lo) & (coord < hi)
            if not s.any():
                continue
            row = {'lo': lo, 'hi': hi, 'particles': int(s.sum()),
                   'shape_median': float(np.median(shape[s])), 'deviation_rms': float(dev[:, s].std())}
            out[name + '_bands'].append(row)
            print('%s in [%.3f, %.3f): %5d particles, shape %.2f, deviation rms %.0f Pa'
                  % (name, lo, hi, row['particles'], row['shape_median'], row['deviation_rms']))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(out, f, indent=1)


if __name__ == '__main__':
    main()
