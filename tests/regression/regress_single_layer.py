#!/usr/bin/env python3
"""Regression checks of the single-layer wall scheme (issue 4, METHOD.md sections 6 and 9) against
analytic references and against the issue's targets. Same harness as regress.py:
    regress_single_layer.py --exe build/mpsflow --mpirun mpirun --work DIR CHECK

Checks:
  sl_presets     the resolved components of single-layer and single-layer-paper (check --json)
  sl_hydrostatic the tank of cases/hydrostatic_sl for 1 s with single-layer walls, and the
                 original scheme on the same case for the noise comparison
  sl_basin       water at rest in the semicircular basin of cases/basin (curved single-layer wall)
  sl_dambreak    the dam break with single-layer walls to 4 s: settled bed pressure, no penetration
  sl_ranks       50 steps of the single-layer tank on 2 ranks equal the 1-rank run
  sl_ranks_gradient_correction  the same with scheme.gradient_correction: all
  sl_surface_value  the tank with the gradient correction, with and without the free-surface
                 Dirichlet value (scheme.surface_depth): the value takes the pressure back to
                 hydrostatic
  sl_ranks_surface_value  sl_ranks with the gradient correction and the surface value
"""
import glob
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import regress as R  # noqa: E402  (run, check, summary, case, FAILURES)
from regress import metrics  # noqa: E402

RHO, G = 1000.0, 9.81


def spacing_of(summary):
    for line in summary['provenance']['case'].splitlines():
        if line.startswith('spacing:'):
            return float(line.split(':', 1)[1])
    raise SystemExit('no spacing in the resolved case')


def frame(path):
    import h5py
    with h5py.File(path, 'r') as f:
        return f['position'][:], f['kind'][:]


def near_bed_pnd(pos, kind, l0, x_lo, x_hi):
    """Mean PND (standard kernel, r_e = 2.1 l0, computed here from the positions of every particle
    in the frame) of the fluid particles within 2.5 l0 of the bed line y = 0, x_lo < x < x_hi."""
    import numpy as np
    re = 2.1 * l0
    sel = np.where((kind == 0) & (pos[:, 1] < 2.5 * l0) & (pos[:, 0] > x_lo) & (pos[:, 0] < x_hi))[0]
    out = []
    for i in sel:
        d = np.hypot(pos[:, 0] - pos[i, 0], pos[:, 1] - pos[i, 1])
        m = (d > 0) & (d < re)
        out.append((re / d[m] - 1.0).sum())
    return float(np.mean(out))


def surface_level(pos, kind, l0, x_lo, x_hi):
    """Mean over the columns of width l0 between x_lo and x_hi of the highest fluid particle's
    height: the free-surface level with the sloshing averaged out (a standing wave moves the
    surface up on one side and down on the other; a drift moves it everywhere)."""
    import numpy as np
    sel = (kind == 0) & (pos[:, 0] > x_lo) & (pos[:, 0] < x_hi)
    col = np.floor((pos[sel, 0] - x_lo) / l0).astype(int)
    top = {}
    for c, y in zip(col, pos[sel, 1]):
        top[c] = max(top.get(c, -1e30), y)
    return float(np.mean(list(top.values())))


# ---------------------------------------------------------------------------------------------
def sl_presets(args):
    """The presets resolve to the documented components (check --json)."""
    import json
    expect = {
        'single-layer-paper': {'wall': 'single-layer', 'source': 'pnd-difference', 'relaxation': 1.0,
                               'gamma': 0.0, 'xsph_eps': 0.0, 'beta_wall': 0.5, 'surface': 'two-pnd',
                               'gradient': 'original'},
        'single-layer': {'wall': 'single-layer', 'source': 'pnd-difference', 'relaxation': 0.5,
                         'gamma': 0.1, 'xsph_eps': 0.05, 'beta_wall': 0.5, 'surface': 'two-pnd-both',
                         'gradient': 'original'},
    }
    for preset, comps in expect.items():
        p = R.run(args, args.exe, extra=['check', R.case('hydrostatic_sl'), '--json', '--set',
                                         'scheme=' + preset])
        j = json.loads(p.stdout)
        for k, v in comps.items():
            R.check(j['scheme'][k] == v, '%s: %s = %r (expected %r)' % (preset, k, j['scheme'][k], v))
        R.check(j['particles']['dummy'] == 0, '%s: no dummy particles' % preset)


def sl_hydrostatic(args):
    """Water at rest, single-layer walls, l0 = 0.01 m, 1 s; the original scheme for comparison."""
    end, t0 = 1.0, 0.5
    outs = {}
    for scheme in ('single-layer', 'original'):
        out = os.path.join(args.work, 'sl_hydrostatic_' + scheme)
        R.run(args, args.exe, out=out, extra=['run', R.case('hydrostatic_sl')],
              sets=['scheme=' + scheme, 'time.end=%g' % end, 'output.interval=%g' % end])
        outs[scheme] = out
    out = outs['single-layer']
    s = R.summary(out)
    l0 = spacing_of(s)
    n_fluid = s['particles']['fluid_initial']
    ref, h = metrics.hydrostatic_reference(RHO, G, n_fluid, l0, 0.4, 0.02)
    pr = metrics.read_probes(out)
    f = metrics.noise(pr['time'], pr['A'], t0, end)
    po = metrics.read_probes(outs['original'])
    fo = metrics.noise(po['time'], po['A'], t0, end)
    rel = (f['mean'] - ref) / ref
    print('single-layer: mean %.1f Pa (ref %.1f, %+.2f %%), noise_raw %.1f, noise_filtered %.1f, lag1 %.2f'
          % (f['mean'], ref, 100 * rel, f['noise_raw'], f['noise_filtered'], f['lag1']))
    print('original:     mean %.1f Pa, noise_raw %.1f, noise_filtered %.1f, lag1 %.2f'
          % (fo['mean'], fo['noise_raw'], fo['noise_filtered'], fo['lag1']))
    # Issue 4 targets (window [0.5, 1] s instead of [1, 2] s to keep the test short):
    # mean within 1 % of rho g (h - y_A) (the issue asks it at l0 <= h/40; this is h/30).
    R.check(abs(rel) < 0.01, 'A: mean within 1 %% of rho g (h - 0.02): %+.2f %%' % (100 * rel))
    # noise_filtered (20 ms running mean) at least 3 times below the original's, noise_raw no
    # larger than the original's, lag-1 autocorrelation >= 0 (no odd-even mode).
    R.check(f['noise_filtered'] * 3 <= fo['noise_filtered'],
            'noise_filtered %.1f Pa <= original %.1f Pa / 3' % (f['noise_filtered'], fo['noise_filtered']))
    R.check(f['noise_raw'] <= fo['noise_raw'],
            'noise_raw %.1f Pa <= original %.1f Pa' % (f['noise_raw'], fo['noise_raw']))
    R.check(f['lag1'] >= 0, 'lag-1 autocorrelation %.2f >= 0' % f['lag1'])
    R.check(s['penetrations'] == 0, 'no penetrations (%d)' % s['penetrations'])
    R.check(s['particles']['fluid_final'] == n_fluid, 'fluid count constant')
    # Free-surface drift below 0.5 l0: the surface level across the tank (surface_level, away
    # from the side walls) in the last frame against the initial lattice. Not the `surface`
    # probe at mid-tank: that one highest particle follows the slow sloshing, which swings it by
    # up to 1.3 l0 within a second in either preset (cases/hydrostatic_sl/README.md).
    frames = sorted(glob.glob(os.path.join(out, 'particles_*.h5')))
    p0, k0 = frame(frames[0])
    p1, k1 = frame(frames[-1])
    lv0 = surface_level(p0, k0, l0, 0.05, 0.35)
    lv1 = surface_level(p1, k1, l0, 0.05, 0.35)
    R.check(abs(lv1 - lv0) < 0.5 * l0, 'free-surface level %.4f m at t = %g s vs %.4f m at t = 0 '
            '(%+.2f l0; within 0.5 l0)' % (lv1, end, lv0, (lv1 - lv0) / l0))
    # Near-bed PND drift below 1 %: the bed rows' PND (computed here from the frames' positions)
    # at the end against the initial lattice, away from the side walls.
    n_start = near_bed_pnd(p0, k0, l0, 0.05, 0.35)
    n_end = near_bed_pnd(p1, k1, l0, 0.05, 0.35)
    drift = (n_end - n_start) / n_start
    R.check(abs(drift) < 0.01, 'near-bed PND drift %+.2f %% (< 1 %%)' % (100 * drift))


def segment_depth(area, radius):
    """Depth d of the circular segment of the given area below a chord of a circle (bisection)."""
    lo, hi = 0.0, radius
    for _ in range(200):
        d = 0.5 * (lo + hi)
        c = radius - d  # centre to chord
        a = radius * radius * math.acos(c / radius) - c * math.sqrt(radius * radius - c * c)
        lo, hi = (d, hi) if a < area else (lo, d)
    return 0.5 * (lo + hi)


def sl_basin(args):
    """Water at rest in a semicircular basin with a single-layer curved wall, 1 s."""
    end, t0, l0 = 1.0, 0.5, 0.005
    out = os.path.join(args.work, 'sl_basin')
    R.run(args, args.exe, out=out, extra=['run', R.case('basin')],
          sets=['spacing=%g' % l0, 'time.end=%g' % end, 'output.interval=%g' % end])
    s = R.summary(out)
    n_fluid = s['particles']['fluid_initial']
    # Water level from the fluid volume: the segment of the wall surface (radius 0.2 m, lowest
    # point y = 0) holding n_fluid l0^2.
    h = segment_depth(n_fluid * l0 * l0, 0.2)
    pr = metrics.read_probes(out)
    probes = {'bottom': (0.2, 0.02)}
    for name, angle in (('wall30', 240.0), ('wall55', 215.0)):
        a = math.radians(angle)
        probes[name] = (0.2 + 0.18 * math.cos(a), 0.2 + 0.18 * math.sin(a))
    for name, (x, y) in probes.items():
        ref = RHO * G * (h - y)
        f = metrics.noise(pr['time'], pr[name], t0, end)
        rel = (f['mean'] - ref) / ref
        # Tolerance: the 1 % of the tank plus the probe's own resolution: it averages the
        # particles within r_e of the point, whose mean height can sit up to l0/2 from it
        # (rho g l0/2 relative to the reference).
        tol = 0.01 + 0.5 * l0 / (h - y)
        R.check(abs(rel) < tol, '%s at (%.3f, %.3f): %.1f Pa vs rho g (h - y) = %.1f Pa (%+.2f %%, tol %.1f %%)'
                % (name, x, y, f['mean'], ref, 100 * rel, 100 * tol))
    R.check(s['penetrations'] == 0, 'no penetrations through the curved wall (%d)' % s['penetrations'])
    R.check(s['particles']['fluid_final'] == n_fluid, 'fluid count constant')
    R.check(s['particles']['leaked'] == 0, 'nothing leaked')


def sl_dambreak(args):
    """The dam break with single-layer walls at the paper's l0 = 0.008 m (648 fluid particles),
    through the impact and the overturning wave to 4 s, Courant 0.2 (the case's)."""
    end, window = 4.0, (2.5, 4.0)
    out = os.path.join(args.work, 'sl_dambreak')
    R.run(args, args.exe, out=out, extra=['run', R.case('dambreak')],
          sets=['scheme=single-layer', 'time.end=%g' % end, 'output.interval=0'])
    s = R.summary(out)
    l0 = spacing_of(s)
    n_fluid = s['particles']['fluid_initial']
    # Settled depth from the fluid volume across the tank (0.584 m between the wall surfaces);
    # the bed probe sits 1.6 cm above the bed (cases/dambreak/README.md).
    h = n_fluid * l0 * l0 / 0.584
    ref = RHO * G * (h - 0.016)
    pr = metrics.read_probes(out)
    f = metrics.noise(pr['time'], pr['bed'], window[0], window[1])
    rel = (f['mean'] - ref) / ref
    R.check(s['status'] == 'completed', 'ran to %g s (%s at %.3f s)' % (end, s['status'], s['sim_time']))
    # Issue 4: the bed probe averaged over 2.5-4 s within 5 % of rho g h_settled (the residual
    # sloshing has a period of about 1.4 s).
    R.check(abs(rel) < 0.05, 'bed probe over %g-%g s: %.1f Pa vs rho g (h_settled - 0.016) = %.1f Pa '
            '(%+.2f %%, within 5 %%)' % (window[0], window[1], f['mean'], ref, 100 * rel))
    R.check(s['penetrations'] == 0, 'no penetrations (%d)' % s['penetrations'])
    R.check(s['particles']['fluid_final'] == n_fluid, 'fluid count constant')
    R.check(s['particles']['leaked'] == 0, 'nothing leaked')


def sl_ranks(args):
    """50 steps of the single-layer tank on 2 ranks equal the 1-rank run (positions, pressures)."""
    ranks_agree(args, 'sl_ranks', [])


def sl_ranks_gradient_correction(args):
    """The same with scheme.gradient_correction: all (time/gradient_correction.hpp): the moment
    matrices of particles next to the rank boundary use ghost positions, kinds and, for the
    virtual dummy columns, ghost wall normals and curvatures."""
    ranks_agree(args, 'sl_ranks_gc', ['scheme.gradient_correction=all'])


def sl_surface_value(args):
    """The single-layer tank for 2 s with scheme.gradient_correction: all, with and without
    scheme.surface_depth: 0.5 (time/surface_pressure.hpp). The corrected gradient no longer makes
    up for the surface particles' P = 0 sitting about l0/2 below the true surface, so without the
    value probe A reads about 2 % low; with it the pressure is hydrostatic again. Over [1, 2] s:
    over [0.5, 1] s both still settle (-1.1 % and +0.9 %, 2026-12-25)."""
    end, t0 = 2.0, 1.0
    rel = {}
    for depth in (0.0, 0.5):
        out = os.path.join(args.work, 'sl_surface_value_%g' % depth)
        R.run(args, args.exe, out=out, extra=['run', R.case('hydrostatic_sl')],
              sets=['time.end=%g' % end, 'output.interval=%g' % end,
                    'scheme.gradient_correction=all', 'scheme.surface_depth=%g' % depth])
        s = R.summary(out)
        ref, h = metrics.hydrostatic_reference(RHO, G, s['particles']['fluid_initial'],
                                               spacing_of(s), 0.4, 0.02)
        pr = metrics.read_probes(out)
        f = metrics.noise(pr['time'], pr['A'], t0, end)
        rel[depth] = (f['mean'] - ref) / ref
        print('surface_depth %g: A mean %.1f Pa (ref %.1f, %+.2f %%), noise_filtered %.1f Pa'
              % (depth, f['mean'], ref, 100 * rel[depth], f['noise_filtered']))
        R.check(s['penetrations'] == 0, 'surface_depth %g: no penetrations (%d)'
                % (depth, s['penetrations']))
    # The issue-4 target for the tank (as sl_hydrostatic), and the value must be what brings it.
    R.check(abs(rel[0.5]) < 0.01, 'with the surface value A is within 1 %% of rho g (h - 0.02): '
            '%+.2f %%' % (100 * rel[0.5]))
    R.check(abs(rel[0.5]) < 0.5 * abs(rel[0.0]), 'the surface value at least halves the error '
            'of the corrected gradient alone (%+.2f %% against %+.2f %%)'
            % (100 * rel[0.5], 100 * rel[0.0]))


def sl_ranks_surface_value(args):
    """sl_ranks with the gradient correction and the surface value: a surface particle's value
    comes from its whole neighbourhood and reaches the rows of other ranks through the halo."""
    ranks_agree(args, 'sl_ranks_sv', ['scheme.gradient_correction=all', 'scheme.surface_depth=0.5'])


def ranks_agree(args, name, extra):
    import h5py
    dt, steps = 1e-3, 50
    sets = ['time={end: %g, dt: %g}' % (dt * steps, dt), 'output.interval=%g' % (dt * steps),
            'solver.rtol=1e-12'] + extra
    data = {}
    for np in (1, 2):
        out = os.path.join(args.work, '%s_np%d' % (name, np))
        R.run(args, args.exe, np=np, out=out, extra=['run', R.case('hydrostatic_sl')], sets=sets)
        last = sorted(glob.glob(os.path.join(out, 'particles_*.h5')))[-1]
        with h5py.File(last, 'r') as f:
            order = f['id'][:].argsort()
            data[np] = {k: f[k][:][order] for k in ('id', 'position', 'pressure', 'flags')}
    a, b = data[1], data[2]
    R.check((a['id'] == b['id']).all(), 'same particle ids')
    dx = abs(a['position'] - b['position']).max() / 0.01
    dp = abs(a['pressure'] - b['pressure']).max() / (RHO * G * 0.3)
    print('max |dx| = %.3e l0, max |dP| = %.3e rho g H' % (dx, dp))
    # As regress.py dambreak_ranks: round-off and the solver residual (rtol 1e-12) stay many
    # orders below 1e-6; a particle treated differently (flag flip, missing ghost) shows as
    # 1e-3 or more.
    R.check(dx < 1e-6, 'positions agree to 1e-6 l0')
    R.check(dp < 1e-6, 'pressures agree to 1e-6 rho g H')
    R.check((a['flags'] == b['flags']).all(), 'the same flags (surface, active, near-fluid walls)')


if __name__ == '__main__':
    R.main(globals())
