#!/usr/bin/env python3
"""The tank's first step (docs/stability.md, "The tank's start-up pulse"): how much pressure the
PPE puts on a fluid at rest, and how it scales with the time step.

    python3 scripts/stability/startup_pulse.py [--exe build/mpsflow] [--work /tmp/startup_pulse]
        [--schemes original single-layer] [--dts 0.002 0.001 0.0005]

Two runs of cases/hydrostatic per scheme and step, one step each, a frame after it:
  static   gravity 0, initial pressure 0: the particles stand on their lattice and nothing
           moves them, so any pressure is the source's answer to the lattice itself. A
           PND-error source gives P proportional to 1 / dt^2, so P dt^2 is printed [Pa s^2];
  gravity  the case as it is (hydrostatic initial pressure): P after the first step, probe A
           and the bed row, against rho g (h - y).
Rows are averaged over the middle half of the tank (0.1 < x < 0.3 m). Exit code 0 always: the
figures are the output.
"""
import argparse
import csv
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
from mpsflow_cli import env, version  # noqa: E402

CASE = os.path.join(ROOT, 'cases', 'hydrostatic', 'hydrostatic.yaml')
RHO, G, DEPTH = 1000.0, 9.81, 0.3


def run(exe, out, sets):
    cmd = [exe, 'run', CASE, '--out', out, '--overwrite']
    for s in sets:
        cmd += ['--set', s]
    p = subprocess.run(cmd, capture_output=True, text=True, env=env())
    if p.returncode != 0:
        raise SystemExit('%s\nexit %d\n%s' % (' '.join(cmd), p.returncode, p.stdout[-2000:]))


def rows(out, l0):
    """Mean fluid pressure of the bed row, the middle row and the second row from the top."""
    with h5py.File(os.path.join(out, 'particles_000001.h5')) as f:
        kind, x, p = f['kind'][:], f['position'][:], f['pressure'][:]
    row = np.floor(x[:, 1] / l0 + 1e-6).astype(int)
    mid = (kind == 0) & (np.abs(x[:, 0] - 0.2) < 0.1)
    top = row[kind == 0].max()
    pick = {'bed': 0, 'middle': top // 2, 'below_surface': top - 1}
    return {k: float(p[mid & (row == r)].mean()) for k, r in pick.items()}, \
        {k: float(x[mid & (row == r), 1].mean()) for k, r in pick.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--work', default='/tmp/startup_pulse')
    ap.add_argument('--schemes', nargs='+', default=['original', 'single-layer'])
    ap.add_argument('--dts', nargs='+', type=float, default=[0.002, 0.001, 0.0005])
    ap.add_argument('--spacing', type=float, default=0.01)
    args = ap.parse_args()
    exe = os.path.abspath(args.exe)
    print('binary: %s; case %s, l0 = %g m' % (version(exe), os.path.relpath(CASE, ROOT), args.spacing))
    print('%-13s %-8s | static: P dt^2 [Pa s^2] bed / middle / below surface | '
          'gravity: P after step 1 [Pa] probe A, bed row (rho g (h - y))' % ('scheme', 'dt [s]'))
    for scheme in args.schemes:
        for dt in args.dts:
            common = ['scheme=' + scheme, 'spacing=%g' % args.spacing, 'time.dt=%g' % dt,
                      'time.end=%g' % dt, 'output.interval=%g' % dt]
            s_out = os.path.join(args.work, 'static_%s_%g' % (scheme, dt))
            run(exe, s_out, common + ['physics.gravity=[0,0]', 'initial.pressure=zero'])
            static, _ = rows(s_out, args.spacing)
            g_out = os.path.join(args.work, 'gravity_%s_%g' % (scheme, dt))
            run(exe, g_out, common)
            grav, y = rows(g_out, args.spacing)
            with open(os.path.join(g_out, 'probes.csv')) as f:
                probe = [float(r['A']) for r in csv.DictReader(f)]
            print('%-13s %-8g | %10.2e %10.2e %10.2e | A %7.0f (t = 0: %5.0f), bed row %6.0f (%5.0f)'
                  % (scheme, dt, static['bed'] * dt * dt, static['middle'] * dt * dt,
                     static['below_surface'] * dt * dt, probe[1], probe[0], grav['bed'],
                     RHO * G * (DEPTH - y['bed'])))


if __name__ == '__main__':
    main()
