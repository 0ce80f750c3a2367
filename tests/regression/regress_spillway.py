#!/usr/bin/env python3
"""summary.json `spillway` against scripts/validation/spillway_measures.py on the same run. Same
harness as regress.py:
    regress_spillway.py --exe build/mpsflow --mpirun mpirun --work DIR CHECK

Checks:
  spillway_summary  cases/spillway at Hd/l0 = 5 for END s on 2 ranks with the window [T0, END]:
                    the solver's figures (driver/spillway_summary.hpp, from the series rank 0
                    records) equal the script's (from probes.csv, which rank 0 writes); then a
                    few steps on 1 rank with the default window (the last second of the run:
                    here the whole record). The water reaches the case's q_outlet section only
                    after about 0.6 s (measured at Hd/l0 = 5), so for the first run the probe
                    named q_outlet is moved to the crest section (x = 0), where it reads
                    0.005 m^2/s at 0.1 s: the script's C is computed from the column q_outlet,
                    whatever its section, and a discharge of 0 would leave C untested.

  spillway_hydrostatic  cases/spillway at its default Hd/l0 = 10 to t = 0.01 s: the reservoir
                    probe (1 Hd above the bed at x = -6 Hd) within 2 % of rho g (level - y)
                    (issue 5's check at t = 0.01 s; the level is the case's initial 4.8 Hd).
  spillway_steady   (label full, about 5 min) the case as it is (Hd/l0 = 10) to 4 s, figures
                    over [3, 4] s against the physical references of issue 5: outlet
                    discharge within 3 % of the inflow, no penetrations, C within 5 % of the WES
                    design-head value 2.225 m^0.5/s and |p| < 0.1 rho g Hd at the crest points
                    x/Hd >= 0. The last two FAIL today (2026-12-25, the case since session 14:
                    C = 2.089, -6.1 %; crest down to -0.21 rho g Hd at x = 1.5 Hd;
                    docs/validation.md "Ogee spillway"): issue 5 asks for them at
                    Hd/l0 >= 20, which is spillway_steady_fine.
  spillway_steady_fine  (label full, about 35-45 min) the same at Hd/l0 = 20, the resolution
                    issue 5's targets are stated at. FAILS today by a hair (2026-12-25: C =
                    2.112, -5.1 %; crest -0.101 rho g Hd at x = 1.5 Hd).

Tolerance. The two implementations do the same arithmetic, but the script reads probes.csv,
which holds 9 significant digits (each value within 5e-10 relative of the solver's). The means
carry at most that relative error, He too (h and V^2 / 2g both do), and C = q / He^1.5 at most
5e-10 + 1.5 x 5e-10 = 1.25e-9: the figures must agree to 2e-9 relative. A sample kept by one and
dropped by the other (a window or probe mix-up) moves them by ~1 / samples, far above that. The
window's bounds are not near a sample time (T0 is off the steps; END is the last step, which
both keep), so rounding the times in probes.csv cannot change which samples are in it.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import regress as R  # noqa: E402  (run, check, summary, case, FAILURES)

MEASURES = os.path.join(R.ROOT, 'scripts', 'validation', 'spillway_measures.py')
HD = 0.0508
COARSE = ['spacing=%.17g' % (HD / 5), 'geometry.walls[0].params.row_offset=%.17g' % (HD / 10)]
END, T0 = 0.2, 0.0834567  # the window [T0, END]
TOL = 2e-9
# summary.json `spillway` key -> spillway_measures.py key
PAIRS = [('discharge', 'q_outlet'), ('level', 'level_above_crest'), ('V', 'approach_velocity'),
         ('He', 'He'), ('head', 'He'), ('C', 'C'), ('q_in', 'q_in'),
         ('discharge_over_q_in', 'q_outlet_over_q_in')]


def measures(out, window=None):
    cmd = [sys.executable, MEASURES, out]
    if window:
        cmd += ['--window', repr(window[0]), repr(window[1])]
    print('+ ' + ' '.join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout[-4000:])
        print(p.stderr[-4000:])
        raise SystemExit('spillway_measures.py failed')
    return json.loads(p.stdout)


def rows_in(out, t0, t1):
    import csv
    with open(os.path.join(out, 'probes.csv')) as f:
        return sum(1 for r in csv.DictReader(f) if t0 <= float(r['time']) <= t1)


def compare(label, sw, py):
    for ours, theirs in PAIRS:
        a, b = sw[ours], py[theirs]
        rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
        R.check(rel <= TOL, '%s: %s = %.12g, script %s = %.12g (rel %.1e <= %.0e)'
                % (label, ours, a, theirs, b, rel, TOL))


def spillway_summary(args):
    out = os.path.join(args.work, 'spillway_summary')
    R.run(args, args.exe, np=2, out=out, extra=['run', R.case('spillway')],
          sets=COARSE + ['time.end=%g' % END, 'output.interval=%g' % END,
                         'spillway.window=[%r, %r]' % (T0, END),
                         'probes[3].a=[0.0, 0.19304]', 'probes[3].b=[0.0, 0.3]'])
    s = R.summary(out)
    sw = s['spillway']
    R.check(s['ranks'] == 2, 'ran on 2 ranks')
    R.check(sw['window'] == [T0, END], 'window %r = [T0, END]' % (sw['window'],))
    n = rows_in(out, T0, END)
    R.check(sw['samples'] == n and n > 10, 'samples %d = rows of probes.csv in the window %d'
            % (sw['samples'], n))
    # The cross-check is only worth something if the outlet discharge is not 0 in the window.
    R.check(sw['discharge'] > 0, 'outlet discharge %.4g m^2/s > 0' % sw['discharge'])
    R.check(sw['height'] == 0.19304, 'P = the wes_ogee wall height (%r)' % sw['height'])
    py = measures(out, (T0, END))
    compare('window [T0, END]', sw, py)

    # The default window: the last second of the run; shorter runs: the whole record.
    out = os.path.join(args.work, 'spillway_summary_default')
    R.run(args, args.exe, out=out, extra=['run', R.case('spillway')],
          sets=COARSE + ['time.end=0.003', 'output.interval=0.003'])
    s = R.summary(out)
    sw = s['spillway']
    n = rows_in(out, -1.0, 1e300)
    R.check(sw['window'][0] == 0.0 and abs(sw['window'][1] - s['sim_time']) <= 1e-12,
            'default window %r = [0, sim_time %r]' % (sw['window'], s['sim_time']))
    R.check(sw['samples'] == n, 'samples %d = every row of probes.csv %d' % (sw['samples'], n))
    compare('default window', sw, measures(out))


C_WES = 2.225          # m^0.5/s: cases/spillway/README.md, "The reference discharge coefficient"


def spillway_hydrostatic(args):
    out = os.path.join(args.work, 'spillway_hydrostatic')
    R.run(args, args.exe, out=out, extra=['run', R.case('spillway')],
          sets=['time.end=0.01', 'output.interval=0.01'])
    m = measures(out)
    err = m['hydrostatic_error']
    R.check(abs(err) <= 0.02, 'reservoir pressure at t = %g s: %+.2f %% of rho g (level - y) '
            '(|error| <= 2 %%)' % (m['hydrostatic_t'], 100 * err))


def steady_targets(args, name, sets):
    """The case with `sets` to 4 s, issue 5's steady targets over [3, 4] s."""
    out = os.path.join(args.work, name)
    R.run(args, args.exe, out=out, extra=['run', R.case('spillway')],
          sets=['time.end=4.0', 'output.interval=1.0'] + sets)
    m = measures(out, (3.0, 4.0))
    R.check(abs(m['q_outlet_over_q_in'] - 1) <= 0.03,
            'outlet / inflow discharge over [3, 4] s: %.4f (within 3 %%)' % m['q_outlet_over_q_in'])
    R.check(m['penetrations'] == 0, 'penetrations: %d' % m['penetrations'])
    R.check(abs(m['C'] / C_WES - 1) <= 0.05,
            'C = %.3f m^0.5/s at He/Hd = %.3f, WES design head %.3f (within 5 %%)'
            % (m['C'], m['He_over_Hd'], C_WES))
    crest = m['crest_pressure_over_rho_g_Hd']
    downstream = crest[2:]  # crest.2 .. crest.7: x/Hd = 0, 0.25, 0.5, 1, 1.5, 2 (the case file)
    R.check(max(abs(v) for v in downstream) < 0.1,
            'crest pressure at x/Hd >= 0: max |p| / (rho g Hd) = %.3f (< 0.1)'
            % max(abs(v) for v in downstream))


def spillway_steady(args):
    steady_targets(args, 'spillway_steady', [])


def spillway_steady_fine(args):
    steady_targets(args, 'spillway_steady_fine',
                   ['spacing=%.17g' % (HD / 20), 'geometry.walls[0].params.row_offset=%.17g' % (HD / 40)])


if __name__ == '__main__':
    R.main(globals())
