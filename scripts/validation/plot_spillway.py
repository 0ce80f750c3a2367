#!/usr/bin/env python3
"""Figures of the ogee spillway for docs/validation.md (issue 5): fields, water-surface profile
and the resolution study, from finished runs of cases/spillway.

    python3 scripts/validation/plot_spillway.py --runs S10 S15 S20 [--windows 3 4 2.5 3.5 3 4]
        [--fields S20] [--frame -1] [--out docs/figures] [--json docs/data/spillway_resolution.json]

--runs: run directories (summary.json, probes.csv, particle frames), coarse to fine; --windows:
one [t0, t1] pair per run (default: the last second of each). Writes into --out:
- spillway_fields.png: frame --frame (default: the last) of --fields (default: the finest run), pressure in units
  of rho g Hd and speed in units of sqrt(g Hd), one dot per particle, the wall particles black;
- spillway_profile.png: the time-mean water surface of every run (the `surface.*` probes) over
  the wall profile, with the level Hd above the crest that the WES design head means;
- spillway_resolution.png: C and He/Hd against Hd/l0 (the WES design-head C = 2.225 m^0.5/s with
  its +-5 % band, cases/spillway/README.md) and the time-mean crest pressure p / (rho g Hd)
  along the crest per resolution, with the +-0.1 target band.
The figures in the JSON are those of spillway_measures.py over the same windows.
"""
import argparse
import glob
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spillway_measures as SM  # noqa: E402  (measure, wes_params, load_case, series, mean_over)

FLUID, WALL, INLET = 0, 1, 3  # particle kinds in the frames (include/mpsflow/core/types.hpp)
C_WES = 2.225  # m^0.5/s, design head, vertical face, high overflow (cases/spillway/README.md)


def frame(run, index=-1):
    """Particle frame number `index` of a run (default: the last) and its time."""
    import h5py
    import numpy as np
    path = sorted(glob.glob(os.path.join(run, 'particles_*.h5')))[index]
    with h5py.File(path, 'r') as f:
        return {k: np.array(f[k]) for k in ('position', 'velocity', 'pressure', 'kind')}, \
            float(f.attrs['time'])


def stations(case, name, key):
    """x of every station of the grouped probe `name` (its points or its x list)."""
    group = next(p for p in case['probes']['list'] if p['name'] == name)
    values = [pt[0] for pt in group['points']] if key == 'points' else group['x']
    return {'%s.%d' % (name, k): float(x) for k, x in enumerate(values)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--runs', nargs='+', required=True)
    ap.add_argument('--windows', nargs='*', type=float, default=[])
    ap.add_argument('--fields')
    ap.add_argument('--frame', type=int, default=-1,
                    help='which frame of --fields to draw (Python index; default -1, the last)')
    ap.add_argument('--out', default='docs/figures')
    ap.add_argument('--json')
    a = ap.parse_args()
    if a.windows and len(a.windows) != 2 * len(a.runs):
        raise SystemExit('--windows needs one t0 t1 pair per run')
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    import numpy as np

    rows = []
    for k, run in enumerate(a.runs):
        window = a.windows[2 * k:2 * k + 2] if a.windows else None
        m = SM.measure(run, window)
        _, case = SM.load_case(run)
        s = SM.series(run)
        hd = float(SM.wes_params(case)['design_head'])
        t0, t1 = m['window']
        surface = []
        for name in sorted((n for n in s if n.startswith('surface.')), key=lambda n: int(n[8:])):
            surface.append((name, SM.mean_over(s['time'], s[name], t0, t1)))
        rows.append({'run': run, 'window': [t0, t1], 'Hd_over_l0': m['Hd_over_l0'], 'C': m['C'],
                     'He_over_Hd': m['He_over_Hd'], 'q_outlet_over_q_in': m['q_outlet_over_q_in'],
                     'crest_pressure_over_rho_g_Hd': m['crest_pressure_over_rho_g_Hd'],
                     'penetrations': m['penetrations'], 'surface_mean': surface,
                     'Hd': hd, 'case': case})
    os.makedirs(a.out, exist_ok=True)

    # Station x positions and crest-probe x positions, from the finest run's case.
    case = rows[-1]['case']
    hd = rows[-1]['Hd']
    params = SM.wes_params(case)
    P = float(params['height'])
    crest_x = stations(case, 'crest', 'points')
    surf_x = stations(case, 'surface', 'x')

    # --- fields
    fields_run = a.fields or a.runs[-1]
    fr, t_frame = frame(fields_run, a.frame)
    _, fcase = SM.load_case(fields_run)
    fhd = float(SM.wes_params(fcase)['design_head'])
    rho, g = fcase['physics']['density'], abs(fcase['physics']['gravity'][1])
    pos, vel, p, kind = fr['position'], fr['velocity'], fr['pressure'], fr['kind']
    fluid = kind == FLUID
    wall = kind == WALL
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.4), sharex=True)
    for ax, values, label, cmap in (
            (axes[0], p / (rho * g * fhd), 'p / (ρ g Hd)', 'viridis'),
            (axes[1], np.hypot(vel[:, 0], vel[:, 1]) / math.sqrt(g * fhd), '|u| / sqrt(g Hd)',
             'magma')):
        sc = ax.scatter(pos[fluid, 0], pos[fluid, 1], c=values[fluid], s=0.6, cmap=cmap,
                        rasterized=True)
        ax.scatter(pos[wall, 0], pos[wall, 1], c='k', s=0.4)
        ax.scatter(pos[kind == INLET, 0], pos[kind == INLET, 1], c='0.6', s=0.4)
        fig.colorbar(sc, ax=ax, label=label, shrink=0.9)
        ax.set_aspect('equal')
        ax.set_ylabel('y [m]')
    axes[0].set_title('%s, t = %.2f s, Hd/l0 = %.0f (inlet rows grey, wall black)' % (
        os.path.basename(os.path.normpath(fields_run)), t_frame, fhd / float(fcase['spacing'])),
        fontsize=9)
    axes[1].set_xlabel('x [m]')
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'spillway_fields.png'), dpi=130)
    plt.close(fig)

    # --- water-surface profile
    fig, ax = plt.subplots(figsize=(9, 3.6))
    ax.scatter(pos[wall, 0] / hd, (pos[wall, 1] - P) / hd, c='k', s=0.5, label='wall (%s)' %
               os.path.basename(os.path.normpath(fields_run)))
    for r in rows:
        x = [surf_x[n] / hd for n, _ in r['surface_mean'] if n in surf_x]
        y = [(v - P) / hd for n, v in r['surface_mean'] if n in surf_x]
        ax.plot(x, y, 'o-', ms=3, lw=1, label='surface, Hd/l0 = %.0f, mean over %g–%g s' % (
            r['Hd_over_l0'], r['window'][0], r['window'][1]))
    ax.axhline(1.0, color='r', ls='--', lw=0.8, label='Hd above the crest (design head)')
    ax.set_xlabel('x / Hd (crest axis at 0)')
    ax.set_ylabel('(y − P) / Hd')
    ax.set_xlim(-4.5, 8)
    ax.set_ylim(-5, 1.6)
    ax.legend(fontsize=7, loc='lower left')
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'spillway_profile.png'), dpi=130)
    plt.close(fig)

    # --- resolution study
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    res = [r['Hd_over_l0'] for r in rows]
    ax = axes[0]
    ax.plot(res, [r['C'] for r in rows], 'o-', label='C = q / He^1.5')
    ax.axhline(C_WES, color='r', lw=0.8, label='WES design head, 2.225')
    ax.axhspan(0.95 * C_WES, 1.05 * C_WES, color='r', alpha=0.1, label='±5 % target')
    ax.set_xlabel('Hd / l0')
    ax.set_ylabel('C [m^0.5/s]')
    ax2 = ax.twinx()
    ax2.plot(res, [r['He_over_Hd'] for r in rows], 's--', color='tab:green', label='He / Hd')
    ax2.set_ylabel('He / Hd', color='tab:green')
    ax.legend(fontsize=7, loc='center right')
    ax = axes[1]
    names = sorted(crest_x, key=lambda n: int(n.split('.')[1]))
    for r in rows:
        ax.plot([crest_x[n] / hd for n in names], r['crest_pressure_over_rho_g_Hd'], 'o-', ms=3,
                label='Hd/l0 = %.0f' % r['Hd_over_l0'])
    ax.axhspan(-0.1, 0.1, color='r', alpha=0.1, label='|p| < 0.1 ρ g Hd target')
    ax.set_xlabel('x / Hd along the crest')
    ax.set_ylabel('time-mean p / (ρ g Hd)')
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'spillway_resolution.png'), dpi=130)
    plt.close(fig)

    print('| Hd/l0 | window [s] | He/Hd | C | C / 2.225 | q_outlet / q_in | crest p / ρgHd at x = 0 | penetrations |')
    print('|---|---|---|---|---|---|---|---|')
    for r in rows:
        at0 = r['crest_pressure_over_rho_g_Hd'][names.index(min(names, key=lambda n: abs(crest_x[n])))]
        print('| %.0f | %g–%g | %.3f | %.3f | %.3f | %.3f | %.3f | %d |' % (
            r['Hd_over_l0'], r['window'][0], r['window'][1], r['He_over_Hd'], r['C'],
            r['C'] / C_WES, r['q_outlet_over_q_in'], at0, r['penetrations']))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump([{k: v for k, v in r.items() if k != 'case'} for r in rows], f, indent=1)


if __name__ == '__main__':
    main()
