#!/usr/bin/env python3
"""The spillway's physical figures from a finished run of cases/spillway (issue 5, "Targets"):

    python3 scripts/validation/spillway_measures.py RUN_DIR [--window T0 T1] [--json OUT]

RUN_DIR holds summary.json (its provenance.case is the resolved case: Hd, P, l0, the inlet) and
probes.csv with the case's probes `head.*`, `q_reservoir`, `q_crest`, `q_outlet`, `crest.*`,
`reservoir`. Over the window (default: the last second of the run):
- q_in: the inlet discharge U * (inlet segment length), the prescribed one;
- the time-averaged discharges through the sections and their ratio to q_in (mass balance);
- the level above the crest h (mean of the head stations), the approach velocity
  V = q / (h + P), the total head He = h + V^2 / (2 g), He / Hd and C = q_out / He^1.5;
- the crest pressures in units of rho g Hd (target |p| < 0.1 near design head);
- the reservoir probe at t = 0.01 s against rho g (level - y_probe) (hydrostatic within 2 %).
The WES reference for C is not computed here: it is a function of He / Hd read from the
design chart (cases/spillway/README.md, "The reference discharge coefficient").
"""
import argparse
import csv
import json
import math
import os


def load_case(run_dir):
    with open(os.path.join(run_dir, 'summary.json')) as f:
        summary = json.load(f)
    text = summary['provenance']['case']
    try:
        import yaml
    except ImportError as e:  # the resolved case is YAML (scripts/setup.sh installs pyyaml)
        raise SystemExit('spillway_measures.py needs pyyaml (pip install pyyaml): %s' % e)
    return summary, yaml.safe_load(text)


def series(run_dir):
    with open(os.path.join(run_dir, 'probes.csv')) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def mean_over(t, v, t0, t1):
    sel = [x for ti, x in zip(t, v) if t0 <= ti <= t1 and math.isfinite(x)]
    return sum(sel) / len(sel) if sel else float('nan')


def wes_params(case):
    """The parameters of the case's wes_ogee wall (design_head, height, ...)."""
    return next(w for w in case['geometry']['walls'] if w.get('generator') == 'wes_ogee')['params']


def measure(run_dir, window=None):
    """The figures of one run over window = (t0, t1) (default: the last second), as a dict."""
    summary, case = load_case(run_dir)
    s = series(run_dir)
    t = s['time']
    t1 = window[1] if window else t[-1]
    t0 = window[0] if window else t1 - 1.0
    rho = case['physics']['density']
    g = abs(case['physics']['gravity'][1])
    wes = wes_params(case)
    hd, p = wes['design_head'], wes['height']
    inlet = case['geometry']['inlets'][0]
    seg = math.dist(inlet['a'], inlet['b'])
    q_in = inlet['velocity'] * seg if 'velocity' in inlet else inlet['discharge']
    out = {'run': run_dir, 'window': [t0, t1], 'spacing': case['spacing'],
           'Hd_over_l0': hd / case['spacing'], 'ranks': summary['ranks'],
           'steps': summary['steps'], 'wall_time_s': summary['wall_time_s'],
           'penetrations': summary['penetrations'], 'particles': summary['particles'],
           'q_in': q_in}
    for k in ('q_reservoir', 'q_crest', 'q_outlet'):
        if k in s:
            q = mean_over(t, s[k], t0, t1)
            out[k] = q
            out[k + '_over_q_in'] = q / q_in
    heads = [k for k in s if k.startswith('head.')]
    # head probes report the level above their datum, which the case sets to the crest level
    h = sum(mean_over(t, s[k], t0, t1) for k in heads) / len(heads)
    q = out.get('q_outlet', q_in)
    v = q / (h + p)
    he = h + v * v / (2 * g)
    out.update({'level_above_crest': h, 'approach_velocity': v, 'He': he, 'He_over_Hd': he / hd,
                'C': q / he ** 1.5, 'C_from_q_in': q_in / he ** 1.5})
    crest = sorted((k for k in s if k.startswith('crest.')), key=lambda k: int(k.split('.')[1]))
    out['crest_pressure_over_rho_g_Hd'] = [mean_over(t, s[k], t0, t1) / (rho * g * hd)
                                           for k in crest]
    if 'reservoir' in s:
        probe = next(pr for pr in case['probes']['list'] if pr['name'] == 'reservoir')
        level0 = max(f['max'][1] for f in case['geometry']['fluid'] if f['type'] == 'box')
        i = min(range(len(t)), key=lambda k: abs(t[k] - 0.01))
        y = probe['points'][0][1] if 'points' in probe else probe['point'][1]
        ref = rho * g * (level0 - y)
        out['hydrostatic_t'] = t[i]
        out['hydrostatic_error'] = s['reservoir'][i] / ref - 1
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('run_dir')
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--json')
    a = ap.parse_args()
    text = json.dumps(measure(a.run_dir, a.window), indent=1)
    print(text)
    if a.json:
        with open(a.json, 'w') as f:
            f.write(text + '\n')


if __name__ == '__main__':
    main()
