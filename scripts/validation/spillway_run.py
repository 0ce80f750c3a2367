"""What the spillway scripts read from a run directory (scripts/validation/spillway_*.py):
the constants of its case and spillway summary, and its frames in a time window."""
import glob
import json
import os
import sys

import yaml


def design_head(case):
    for wall in case.get('geometry', {}).get('walls', []):
        params = wall.get('params', {})
        if 'design_head' in params:
            return float(params['design_head'])
    sys.exit('no wall with params.design_head in the run\'s case')


def load(run):
    """summary.json's `spillway` section and the case's rho, g, l0 and Hd (provenance.case)."""
    with open(os.path.join(run, 'summary.json')) as f:
        s = json.load(f)
    sp = s.get('spillway')
    if not sp:
        sys.exit('%s: summary.json has no spillway section' % run)
    case = yaml.safe_load(s['provenance']['case'])
    return {'spillway': sp, 'rho': float(case['physics']['density']),
            'g': -float(case['physics']['gravity'][1]), 'l0': float(case['spacing']),
            'Hd': design_head(case), 'crest': sp['height'], 'window': sp['window']}


def frames(run, t0, t1, fields=('kind', 'position', 'velocity', 'pressure')):
    """Yield (time, {field: array}) for every frame of the run with t0 <= time <= t1."""
    import h5py
    for path in sorted(glob.glob(os.path.join(run, 'particles_*.h5'))):
        with h5py.File(path, 'r') as h:
            t = float(h.attrs['time'])
            if t0 <= t <= t1:
                yield t, {name: h[name][()] for name in fields}
