#!/usr/bin/env python3
"""Plots and tables of the run-time-against-error benchmark (bench_schemes.py) for
docs/benchmarks.md: error against CPU time, one point per completed run, the Pareto front marked
(no other run is both cheaper and more accurate), and a markdown table per case.

    python3 scripts/bench/plot_bench.py [--csv docs/data/bench_schemes.csv]
        [--fig docs/figures/benchmarks] [--tables docs/data/bench_schemes_tables.md]
"""
import argparse
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

COLORS = {'original': 'tab:blue', 'single-layer': 'tab:red', 'single-layer-paper': 'tab:pink',
          'khayyer-gotoh': 'tab:green', 'quasi-compressible': 'tab:olive',
          'tanaka-masunaga': 'tab:purple', 'kondo-koshizuka': 'tab:brown', 'wc-mps': 'tab:gray',
          'khayyer-gotoh+qc': 'tab:cyan', 'tanaka-masunaga+qc': 'tab:orange'}
MARKERS = {0.008: 'o', 0.004: 's', 0.002: '^'}

# (case, error column, axis label) of each panel
PANELS = {
    'hydrostatic': [('pressure_rms_error', 'bed pressure RMS error (fraction of ρg(h−y))', False),
                    ('pressure_error', '|mean bed pressure error| (fraction)', True),
                    ('noise_filtered', 'bed pressure noise, 20 ms mean (fraction)', False)],
    'dambreak': [('front_error_shifted', 'front_error after the best shift', False),
                 ('front_error_unshifted', 'front_error, unshifted', False)],
}


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def load(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def error_of(row, column, absolute):
    v = num(row.get(column))
    if v is None:
        return None
    return abs(v) if absolute else v


def pareto(points):
    """The points (cost, error, row) that no other point beats on both: sorted by cost, each
    with an error below every cheaper point's."""
    front, best = [], float('inf')
    for c, e, r in sorted(points, key=lambda p: (p[0], p[1])):
        if e < best:
            front.append((c, e, r))
            best = e
    return front


def completed_points(rows, case, column, absolute):
    pts = []
    for r in rows:
        if r['case'] != case or r['status'] != 'completed':
            continue
        e, c = error_of(r, column, absolute), num(r['cpu_s'])
        if e is not None and c is not None and e > 0:
            pts.append((c, e, r))
    return pts


def plot_case(plt, rows, case, path):
    panels = PANELS[case]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels) + 1.8, 4.8))
    for ax, (column, label, absolute) in zip(axes, panels):
        pts = completed_points(rows, case, column, absolute)
        for c, e, r in pts:
            l0 = float(r['l0'])
            hollow = r['kernel'] == 'wendland'
            col = COLORS.get(r['scheme'], 'k')
            ax.scatter([c], [e], marker=MARKERS.get(l0, 'D'), s=36,
                       facecolors='none' if hollow else col, edgecolors=col, linewidths=1.2)
        front = pareto(pts)
        if front:
            ax.step([p[0] for p in front], [p[1] for p in front], where='post', color='k',
                    lw=0.8, ls='--', label='Pareto front')
            for c, e, r in front:
                ax.annotate('%s %s %g' % (r['scheme'], r['kernel'][0], float(r['l0'])), (c, e),
                            fontsize=6, xytext=(4, -8), textcoords='offset points')
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_xlabel('CPU time of the run [s]')
        ax.set_ylabel(label)
        ax.grid(True, which='both', lw=0.3)
    handles = [plt.Line2D([], [], ls='', marker='o', color=c, label=s) for s, c in COLORS.items()]
    handles += [plt.Line2D([], [], ls='', marker=m, color='k', label='l0 = %g m' % l0) for l0, m in MARKERS.items()]
    handles += [plt.Line2D([], [], ls='', marker='o', color='k', mfc='none',
                           label='hollow: Wendland kernel')]
    axes[-1].legend(handles=handles, fontsize=7, loc='upper left', bbox_to_anchor=(1.02, 1.0))
    fig.suptitle({'hydrostatic': 'Hydrostatic tank, 0.5 s', 'dambreak': 'Dam break to T = 3'}[case])
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fmt(v, spec='%.3g', pct=False):
    x = num(v)
    if x is None:
        return ''
    return (spec % (100 * x)) + ' %' if pct else spec % x


def table(rows, case):
    if case == 'hydrostatic':
        head = ['l0', 'scheme', 'kernel', 'status', 'fluid', 'steps', 'CPU s', 'µs/step (CPU)',
                'PPE share', 'PPE its', 'bed error', 'RMS error', 'noise raw', 'noise filt', 'lag-1',
                'surface drift (l0)', 'volume drift', 'pen.']
    else:
        head = ['l0', 'scheme', 'kernel', 'status', 'fluid', 'steps', 'CPU s', 'µs/step (CPU)',
                'PPE share', 'PPE its', 'front unshifted', 'front shifted', 'shift',
                'residual height', 'volume drift', 'pen.']
    out = ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        if r['case'] != case:
            continue
        status = r['status'] if r['status'] == 'completed' else '%s at %.3g s' % (
            r['status'], float(r['sim_time']))
        cells = [fmt(r['l0'], '%g'), r['scheme'], r['kernel'], status, r['fluid'], r['steps'],
                 fmt(r['cpu_s'], '%.1f'), fmt(r['us_per_particle_step_cpu'], '%.1f'),
                 fmt(r['ppe_share'], '%.2f'), fmt(r['ppe_iterations_mean'], '%.1f')]
        if case == 'hydrostatic':
            cells += [fmt(r['pressure_error'], '%+.2f', True),
                      fmt(r['pressure_rms_error'], '%.2f', True), fmt(r['noise_raw'], '%.2f', True),
                      fmt(r['noise_filtered'], '%.2f', True), fmt(r['lag1'], '%+.2f'),
                      fmt(r['surface_drift_l0'], '%+.2f')]
        else:
            cells += [fmt(r['front_error_unshifted'], '%.2f', True),
                      fmt(r['front_error_shifted'], '%.2f', True), fmt(r['front_shift'], '%.3f'),
                      fmt(r['residual_height_error'], '%.2f', True)]
        cells += [fmt(r['volume_drift'], '%+.2f', True), r['penetrations']]
        out.append('| ' + ' | '.join(cells) + ' |')
    return out


def failures(rows):
    out = ['| case | l0 | scheme | kernel | stopped at | reason |', '|---|---|---|---|---|---|']
    for r in rows:
        if r['status'] == 'completed':
            continue
        out.append('| %s | %g | %s | %s | %.3g s | %s |' % (
            r['case'], float(r['l0']), r['scheme'], r['kernel'], float(r['sim_time']),
            r['reason'].replace('|', '/')))
    return out


def best(rows, case, column, absolute):
    """The Pareto front and the run with the smallest error x CPU time."""
    pts = completed_points(rows, case, column, absolute)
    if not pts:
        return []
    front = pareto(pts)
    knee = min(pts, key=lambda p: p[0] * p[1])
    out = ['Pareto front of %s (%s): ' % (case, column) + '; '.join(
        '%s/%s l0 %g: %.3g at %.1f s' % (r['scheme'], r['kernel'], float(r['l0']), e, c)
        for c, e, r in front),
        'Smallest error × CPU time: %s/%s at l0 = %g m (%.3g at %.1f s CPU).' % (
            knee[2]['scheme'], knee[2]['kernel'], float(knee[2]['l0']), knee[1], knee[0])]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--csv', default=os.path.join(ROOT, 'docs', 'data', 'bench_schemes.csv'))
    ap.add_argument('--fig', default=os.path.join(ROOT, 'docs', 'figures', 'benchmarks'))
    ap.add_argument('--tables', default=os.path.join(ROOT, 'docs', 'data', 'bench_schemes_tables.md'))
    args = ap.parse_args()
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = load(args.csv)
    os.makedirs(args.fig, exist_ok=True)
    lines = []
    for case in PANELS:
        if not any(r['case'] == case for r in rows):
            continue
        plot_case(plt, rows, case, os.path.join(args.fig, '%s_error_cost.png' % case))
        lines += ['## %s' % case, ''] + table(rows, case) + ['']
        for column, _, absolute in PANELS[case]:
            lines += best(rows, case, column, absolute) + ['']
    lines += ['## Runs that stopped', ''] + failures(rows) + ['']
    with open(args.tables, 'w') as f:
        f.write('\n'.join(lines))
    print('figures in %s, tables in %s' % (args.fig, args.tables))


if __name__ == '__main__':
    main()
