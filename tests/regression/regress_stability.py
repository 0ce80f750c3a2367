#!/usr/bin/env python3
"""Short versions of the stability suite (docs/stability.md). Same harness as regress.py:
    regress_stability.py --exe build/mpsflow --mpirun mpirun --work DIR CHECK

Checks:
  stability_jitter  the hydrostatic tank (l0 = 0.01 m) started from a lattice jittered by
                    initial.jitter = 0.2 l0 (seed 1), SCHEME with negative pressures clamped,
                    time.dt 2 ms, END s. The jitter must be in the first frame (every fluid
                    particle within 0.2 l0 per axis of its lattice centre, and displaced), and
                    the tank must settle as the unjittered one does: completed, no penetration,
                    no particle lost, no pair of fluid particles closer than 0.3 l0 in any frame
                    (clustering), free surface within l0 of h and probe A within 5 % of
                    rho g (h - 0.02 m).

  stability_jitter_sl  the same with the single-layer preset, whose density-invariance term
                    stopped it in the third step before scheme.gamma_limit (docs/stability.md,
                    defect 4).
  startup_pulse     the tank at rest, gravity 0, one step of 1 ms, original scheme: the pressure
                    the PND source puts on a lattice that nothing moves. |P| dt^2 at the bed
                    must stay below 1e-3 Pa s^2 (2026-12-21: -3.0e-4 after the wall-sampling fix,
                    +5.2e-3 with the side walls off the fluid lattice; docs/stability.md defect 1).

The clustering bound was first 0.5 l0; the original scheme keeps one pair near 0.48-0.50 l0 in
this run (frames at 0.25-1.75 s) and 0.50 l0 on the unjittered dam break, so 0.5 l0 measured the
scheme's ordinary closest approach, not clustering: 0.3 l0 is what a collapsing pair crosses.
"""
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), '..', 'scripts', 'stability'))
import regress as R  # noqa: E402  (run, check, summary, case, FAILURES)
from regress import metrics  # noqa: E402
import stability_metrics as sm  # noqa: E402

RHO, G, L0 = 1000.0, 9.81, 0.01
SCHEME = 'original'
JITTER = 0.2
END = 2.0


def stability_jitter(args):
    jittered_tank(args, SCHEME, 'stability_jitter')


def stability_jitter_sl(args):
    jittered_tank(args, 'single-layer', 'stability_jitter_sl')


def startup_pulse(args):
    import h5py
    import numpy as np
    out = os.path.join(args.work, 'startup_pulse')
    dt = 0.001
    R.run(args, args.exe, out=out, extra=['run', R.case('hydrostatic')],
          sets=['scheme=original', 'physics.gravity=[0,0]', 'initial.pressure=zero',
                'time.dt=%g' % dt, 'time.end=%g' % dt, 'output.interval=%g' % dt])
    with h5py.File(os.path.join(out, 'particles_000001.h5'), 'r') as f:
        kind, xy, p = f['kind'][:], f['position'][:], f['pressure'][:]
    bed = (kind == 0) & (xy[:, 1] < L0) & (np.abs(xy[:, 0] - 0.2) < 0.1)
    R.check(bed.sum() > 0, 'bed row found (%d particles)' % bed.sum())
    pulse = float(np.abs(p[bed]).mean()) * dt * dt
    R.check(pulse < 1e-3, 'lattice at rest: |P| dt^2 at the bed %.2e Pa s^2 (bound 1e-3)' % pulse)


def jittered_tank(args, scheme, name):
    import h5py
    import numpy as np
    out = os.path.join(args.work, name)
    R.run(args, args.exe, out=out, extra=['run', R.case('hydrostatic')],
          sets=['scheme=' + scheme, 'scheme.negative_pressure=clamp', 'time.dt=0.002',
                'time.end=%g' % END, 'output.interval=0.25', 'initial.jitter=%g' % JITTER,
                'initial.seed=1'])
    s = R.summary(out)
    R.check(s['status'] == 'completed' and abs(s['sim_time'] - END) < 1e-9,
            'ran to %g s (%s at %.3f s)' % (END, s['status'], s['sim_time']))
    frames = sm.frame_paths(out)
    with h5py.File(frames[0], 'r') as f:
        xy = f['position'][:][f['kind'][:] == 0]
    # the tank's fluid box starts at (0, 0): lattice centres (i + 1/2) l0
    off = xy / L0 - 0.5 - np.round(xy / L0 - 0.5)
    R.check(np.abs(off).max() <= JITTER + 1e-9,
            'frame 0: every fluid particle within %.2f l0 of its lattice centre (max %.3f)'
            % (JITTER, np.abs(off).max()))
    R.check(np.abs(off).max() > 0.5 * JITTER and (np.abs(off).sum(axis=1) > 0).all(),
            'frame 0: the lattice is jittered (largest offset %.3f l0)' % np.abs(off).max())
    p = s['particles']
    R.check(s['penetrations'] == 0, 'no penetrations (%d)' % s['penetrations'])
    R.check(p['leaked'] == 0 and p['fluid_final'] == p['fluid_initial'],
            'no fluid particle lost (%d -> %d, leaked %d)'
            % (p['fluid_initial'], p['fluid_final'], p['leaked']))
    closest = min(sm.min_pair_distance(_fluid(path), 0.5 * L0)[0] for path in frames) / L0
    R.check(closest >= 0.3, 'no fluid pair closer than 0.3 l0 in any frame (closest %.2f l0)'
            % closest)
    ref, h = metrics.hydrostatic_reference(RHO, G, p['fluid_initial'], L0, 0.4, 0.02)
    pr = metrics.read_probes(out)
    t0 = END - 0.5
    a = metrics.noise(pr['time'], pr['A'], t0, END)['mean']
    surf = metrics.noise(pr['time'], pr['surface'], t0, END)['mean']
    # the unjittered tank's bounds (regress.py hydrostatic: 3 %, l0) widened to 5 % for the
    # clamp, which the original scheme's tank carries +3.4 % high (docs/case-format.md); the
    # same bounds for the single-layer scheme
    R.check(abs(a - ref) / ref < 0.05, 'A over [%g, %g] s: %.1f Pa vs %.1f Pa (%+.2f %%)'
            % (t0, END, a, ref, 100 * (a - ref) / ref))
    R.check(abs(surf - h) < L0, 'free surface %.4f m vs h = %.4f m (within l0)' % (surf, h))


def _fluid(path):
    import h5py
    with h5py.File(path, 'r') as f:
        return f['position'][:][f['kind'][:] == 0]


if __name__ == '__main__':
    R.main(globals())
