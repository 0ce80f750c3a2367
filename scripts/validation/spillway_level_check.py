#!/usr/bin/env python3
"""The spillway's reservoir level two ways, one row per run (issue 5: the head behind C):

    python3 scripts/validation/spillway_level_check.py RUN_DIR... [--probe reservoir]
        [--probe-y 0.0508] [--window T0 T1] [--json OUT]

- level_surface: summary.json `spillway.level`, the head probes' water surface (highest
  particle + l0/2) above the crest height, averaged over the summary's window;
- level_pressure: the level a hydrostatic reservoir would need to give the mean pressure of
  the pressure probe (`--probe`, at height `--probe-y` above the bed, y = 0): probe_y + p/(rho g)
  - crest height, over the same window (or `--window`).

The difference, in m and in spacings l0, says whether the pressure field and the surface agree
on the reservoir's level. With it: He/Hd and C from each level (C = q / He^1.5, He = level +
V^2/2g with the summary's V and q). rho, g and l0 come from the run's summary.json
(provenance.case); Hd is the spillway's design head in the case.
"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)
import mpsflow_metrics as metrics  # noqa: E402
import spillway_run  # noqa: E402


def check(run, probe, probe_y, window):
    c = spillway_run.load(run)
    sp, rho, g, l0, hd = c['spillway'], c['rho'], c['g'], c['l0'], c['Hd']
    t0, t1 = window if window else sp['window']
    pr = metrics.read_probes(run)
    if probe not in pr:
        sys.exit('%s: probes.csv has no column %r' % (run, probe))
    p = [v for t, v in zip(pr['time'], pr[probe]) if t0 <= t <= t1]
    if not p:
        sys.exit('%s: no samples of %r in [%g, %g] s' % (run, probe, t0, t1))
    p_mean = sum(p) / len(p)
    level_p = probe_y + p_mean / (rho * g) - sp['height']
    level_s = sp['level']
    vh = sp['V'] ** 2 / (2 * g)
    row = {'run': run, 'l0': l0, 'Hd_over_l0': hd / l0, 'window': [t0, t1], 'samples': len(p),
           'level_surface': level_s, 'level_pressure': level_p,
           'difference': level_p - level_s, 'difference_l0': (level_p - level_s) / l0,
           'He_over_Hd_surface': (level_s + vh) / hd, 'He_over_Hd_pressure': (level_p + vh) / hd,
           'C_surface': sp['discharge'] / (level_s + vh) ** 1.5,
           'C_pressure': sp['discharge'] / (level_p + vh) ** 1.5}
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--probe', default='reservoir')
    ap.add_argument('--probe-y', type=float, default=0.0508)
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--json')
    args = ap.parse_args()
    rows = [check(r, args.probe, args.probe_y, args.window) for r in args.runs]
    print('| run | Hd/l0 | level, surface [m] | level, pressure [m] | difference [m] | [l0] | '
          'He/Hd surface | He/Hd pressure | C surface | C pressure |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        print('| %s | %.0f | %.5f | %.5f | %+.5f | %+.2f | %.4f | %.4f | %.3f | %.3f |' % (
            os.path.basename(r['run'].rstrip('/')), r['Hd_over_l0'], r['level_surface'],
            r['level_pressure'], r['difference'], r['difference_l0'], r['He_over_Hd_surface'],
            r['He_over_Hd_pressure'], r['C_surface'], r['C_pressure']))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(rows, f, indent=1)


if __name__ == '__main__':
    main()
