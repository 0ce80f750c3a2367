#!/usr/bin/env python3
"""Is there a pressure pulse at injection? (issue 5, "Targets").

    python3 scripts/validation/injection_spectrum.py RUN_DIR [RUN_DIR ...] [--probe near_inlet]
        [--window T0 T1] [--json OUT] [--plot OUT.png]

A new inlet row becomes fluid every l0 / U seconds, so a pulse at injection would show in the
pressure next to the inlet at the injection frequency f_inj = U / l0 (and its harmonics). For
each run this takes the raw probe signal (no filter, no taper: a filter or window would hide
or smear a pulse) over the window (default: the last second), removes its mean, and computes
its amplitude spectrum directly on the solver's own, adaptive sample times:

    A(f) = (2 / T) |sum_i x(t_i) exp(-2 pi i f t_i) w_i|,   w_i the trapezoid weight of t_i,

on the frequency grid k / T (T the window length), so a sinusoid of amplitude a at a grid
frequency reads a. No resampling. The frequency f_inj itself is evaluated too (it is not a grid
point in general): "at f_inj" is the largest of A(f_inj) and the two grid points around it.
"Neighbouring frequencies" are the grid points in [0.5, 1.5] f_inj farther than 2 / T from
f_inj. The target holds when the amplitude at f_inj is no larger than the largest neighbour;
the median neighbour is reported too.

The phase average is the more sensitive detector of a pulse locked to the row changes: the
signal binned by the injection phase (t U / l0) mod 1 into 20 bins and averaged over the
window's U T / l0 periods (phase 0 = a row change when the run starts with the rows at rest
in their initial place, as cases/spillway does); its peak-to-peak range is reported. Noise
that is not locked to the injection averages out as 1 / sqrt(periods). As a null test the same
average is taken at six frequencies that are not the injection's (0.61, 0.77, 0.89, 1.13, 1.29
and 1.41 f_inj); their largest peak-to-peak range is what noise alone gives in this window.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spillway_measures as SM  # noqa: E402  (load_case, series)


def amplitude(t, x, w, f, T):
    re = sum(xi * wi * math.cos(2 * math.pi * f * ti) for ti, xi, wi in zip(t, x, w))
    im = sum(xi * wi * math.sin(2 * math.pi * f * ti) for ti, xi, wi in zip(t, x, w))
    return 2.0 / T * math.hypot(re, im)


NULL_FACTORS = [0.61, 0.77, 0.89, 1.13, 1.29, 1.41]


def phase_average(t, x, w, f, bins=20):
    """Weighted mean of x in each of `bins` bins of the phase (t f) mod 1."""
    sums, weights = [0.0] * bins, [0.0] * bins
    for ti, xi, wi in zip(t, x, w):
        b = min(int(((ti * f) % 1.0) * bins), bins - 1)
        sums[b] += xi * wi
        weights[b] += wi
    return [sm / wt if wt > 0 else float('nan') for sm, wt in zip(sums, weights)]


def trapezoid_weights(t):
    n = len(t)
    w = [0.0] * n
    for i in range(n - 1):
        h = t[i + 1] - t[i]
        w[i] += h / 2
        w[i + 1] += h / 2
    return w


def spectrum(run_dir, probe, window):
    summary, case = SM.load_case(run_dir)
    s = SM.series(run_dir)
    if probe not in s:
        raise SystemExit('%s: probes.csv has no column %r' % (run_dir, probe))
    t_all = s['time']
    t1 = window[1] if window else t_all[-1]
    t0 = window[0] if window else t1 - 1.0
    pick = [i for i, ti in enumerate(t_all) if t0 <= ti <= t1 and math.isfinite(s[probe][i])]
    t = [t_all[i] for i in pick]
    x = [s[probe][i] for i in pick]
    T = t[-1] - t[0]
    mean = sum(x) / len(x)
    x = [xi - mean for xi in x]
    w = trapezoid_weights(t)
    inlets = case['geometry'].get('inlets') or []
    if not inlets or 'velocity' not in inlets[0]:
        raise SystemExit('%s: the resolved case has no inlet with a velocity' % run_dir)
    U = float(inlets[0]['velocity'])
    l0 = float(case['spacing'])
    f_inj = U / l0
    df = 1.0 / T
    k_lo, k_hi = int(math.floor(0.5 * f_inj / df)), int(math.ceil(1.5 * f_inj / df))
    grid = [(k * df, amplitude(t, x, w, k * df, T)) for k in range(max(k_lo, 1), k_hi + 1)]
    k_inj = f_inj / df
    near = [a for f, a in grid if abs(f / df - k_inj) <= 1.0]
    at_inj = max([amplitude(t, x, w, f_inj, T)] + near)
    neighbours = sorted(a for f, a in grid if abs(f - f_inj) > 2 * df)
    harmonic = amplitude(t, x, w, 2 * f_inj, T)
    phase = phase_average(t, x, w, f_inj)
    null = [phase_average(t, x, w, k * f_inj) for k in NULL_FACTORS]
    return {
        'run': run_dir, 'probe': probe, 'window': [t0, t1], 'samples': len(t),
        'mean_dt': T / (len(t) - 1), 'spacing': l0, 'velocity': U, 'f_inj': f_inj,
        'frequency_resolution': df, 'mean_pressure': mean,
        'rms_fluctuation': math.sqrt(sum(xi * xi * wi for xi, wi in zip(x, w)) / T),
        'amplitude_at_f_inj': at_inj,
        'amplitude_at_2f_inj': harmonic,
        'neighbour_max': neighbours[-1], 'neighbour_median': neighbours[len(neighbours) // 2],
        'neighbour_count': len(neighbours),
        'ratio_to_max': at_inj / neighbours[-1],
        'ratio_to_median': at_inj / neighbours[len(neighbours) // 2],
        'target_met': at_inj <= neighbours[-1],
        'periods': T * f_inj, 'phase_average': phase,
        'phase_peak_to_peak': max(phase) - min(phase),
        'null_factors': NULL_FACTORS,
        'null_peak_to_peak': [max(v) - min(v) for v in null],
        'grid': grid,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run_dirs', nargs='+')
    ap.add_argument('--probe', default='near_inlet')
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--json')
    ap.add_argument('--plot')
    a = ap.parse_args()
    results = [spectrum(r, a.probe, a.window) for r in a.run_dirs]
    print('| run | l0 [m] | f_inj [Hz] | window [s] | A(f_inj) [Pa] | neighbours max / median [Pa] '
          '| ratio to max | A(2 f_inj) [Pa] | rms [Pa] | met | phase average p2p [Pa] | null p2p max [Pa] |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|')
    for r in results:
        print('| %s | %.5g | %.2f | %g–%g | %.3f | %.3f / %.3f | %.2f | %.3f | %.2f | %s | %.2f | %.2f |' % (
            os.path.basename(os.path.normpath(r['run'])), r['spacing'], r['f_inj'],
            r['window'][0], r['window'][1], r['amplitude_at_f_inj'], r['neighbour_max'],
            r['neighbour_median'], r['ratio_to_max'], r['amplitude_at_2f_inj'],
            r['rms_fluctuation'], 'yes' if r['target_met'] else 'no', r['phase_peak_to_peak'],
            max(r['null_peak_to_peak'])))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(results, f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(results), 2, figsize=(10, 2.2 * len(results)), squeeze=False,
                                 gridspec_kw={'width_ratios': [3, 2]})
        for ax, ph, r in zip(axes[:, 0], axes[:, 1], results):
            n = len(r['phase_average'])
            ph.step([(k + 0.5) / n for k in range(n)], r['phase_average'], where='mid')
            ph.set_ylabel('phase average [Pa]')
            ph.set_title('%.0f periods' % r['periods'], fontsize=9)
            f = [g[0] / r['f_inj'] for g in r['grid']]
            ax.plot(f, [g[1] for g in r['grid']], '.-', lw=0.8, ms=3)
            ax.axvline(1.0, color='r', lw=0.8, ls='--')
            ax.set_ylabel('amplitude [Pa]')
            ax.set_title('%s, %s, f_inj = %.1f Hz' % (os.path.basename(os.path.normpath(r['run'])),
                                                      r['probe'], r['f_inj']), fontsize=9)
        axes[-1, 0].set_xlabel('f / f_inj (raw probe signal, mean removed)')
        axes[-1, 1].set_xlabel('injection phase (t U / l0) mod 1')
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == '__main__':
    main()
