#!/usr/bin/env python3
"""Noise of pressure probes over a window, one row per run and probe (issue 5: the spillway's
reservoir pressure):

    python3 scripts/validation/pressure_noise.py RUN_DIR... [--window T0 T1]
        [--probes reservoir near_inlet] [--bands F0 F1 ...] [--json OUT]

From each RUN_DIR/probes.csv, over T0 <= t <= T1 (default: the whole record): the mean, noise_raw (std of the raw samples),
noise_filtered (std of the centred 0.02 s running mean) and lag1 (lag-1 autocorrelation), with
the definitions of scripts/mpsflow_metrics.py `noise` (imported, not reimplemented), and
step_rms, the rms of the difference between consecutive samples (probes every step: the
step-to-step jump). lag1 near -1 with step_rms near 2 x noise_raw is a period-2 oscillation of
the pressure, alternate steps high and low; lag1 near +1 a slow variation.
--bands F0 F1 F2 ... adds the rms of the raw signal in each frequency band [F_k, F_k+1) Hz
(the samples, every step, interpolated onto a uniform grid of as many points over the window;
the window's mean removed, no taper), the bands' squares summing to noise_raw^2 up to the
bands left out and the interpolation.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import mpsflow_metrics as metrics  # noqa: E402


def band_rms(t, x, edges):
    import numpy as np
    t, x = np.asarray(t), np.asarray(x)
    tu = np.linspace(t[0], t[-1], len(t))
    xu = np.interp(tu, t, x)
    xu = xu - xu.mean()
    amp = np.fft.rfft(xu) / len(xu)
    f = np.fft.rfftfreq(len(xu), tu[1] - tu[0])
    power = 2 * np.abs(amp) ** 2   # one-sided: the rms^2 of each bin's sinusoid
    power[0] = 0
    return [float(np.sqrt(power[(f >= lo) & (f < hi)].sum())) for lo, hi in zip(edges, edges[1:])]


def probe_noise(run_dir, probe, t0, t1, bands=None):
    cols = metrics.read_probes(run_dir)
    if probe not in cols:
        raise SystemExit('%s/probes.csv has no column %r' % (run_dir, probe))
    t, p = cols['time'], cols[probe]
    out = metrics.noise(t, p, t0, t1)
    w = [x for tx, x in zip(t, p) if t0 <= tx <= t1]
    d = [b - a for a, b in zip(w, w[1:])]
    out['step_rms'] = math.sqrt(sum(x * x for x in d) / len(d)) if d else 0.0
    if bands and len(w) > 2:
        tw = [tx for tx in t if t0 <= tx <= t1]
        out['bands_hz'] = bands
        out['band_rms'] = band_rms(tw, w, bands)
    out['end_time'] = t[-1]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--window', nargs=2, type=float, default=[0.0, float('inf')],
                    metavar=('T0', 'T1'))
    ap.add_argument('--probes', nargs='+', default=['reservoir', 'near_inlet'])
    ap.add_argument('--bands', nargs='+', type=float, metavar='F')
    ap.add_argument('--json')
    a = ap.parse_args()
    t0, t1 = a.window
    table = {}
    print('| run | probe | mean [Pa] | noise_raw [Pa] | noise_filtered [Pa] | lag1 | step_rms [Pa] |')
    print('|---|---|---|---|---|---|---|')
    for run in a.runs:
        name = os.path.basename(os.path.normpath(run))
        table[name] = {}
        for probe in a.probes:
            r = probe_noise(run, probe, t0, t1, a.bands)
            if r['samples'] < 3:
                print('| %s | %s | no samples in the window (the run ends at %.3f s) |||||'
                      % (name, probe, r['end_time']))
                continue
            if math.isfinite(t1) and r['end_time'] < t1:
                print('warning: %s ends at %.3f s, before the window ends' % (run, r['end_time']),
                      file=sys.stderr)
            table[name][probe] = r
            print('| %s | %s | %.0f | %.0f | %.0f | %.2f | %.0f |' % (
                name, probe, r['mean'], r['noise_raw'], r['noise_filtered'], r['lag1'],
                r['step_rms']))
            if a.bands:
                print('    band rms [Pa]: ' + ', '.join('%g-%g Hz %.0f' % (lo, hi, v) for lo, hi, v in
                                                   zip(a.bands, a.bands[1:], r['band_rms'])))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump({'window': [t0, t1 if math.isfinite(t1) else None], 'runs': table}, f,
                      indent=1)


if __name__ == '__main__':
    main()
