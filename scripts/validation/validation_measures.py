"""Per-run measures of the comparison report, from a run's summary.json, probes.csv and resolved
case. Every metric is the one of scripts/mpsflow_metrics.py (imported, not reimplemented); this
module only picks the signals, windows and reference quantities.

    load_run(work, run)                 -> RunData (None if the run has no summary yet)
    measures(data, settings, tables)    -> dict of the run's figures (see the keys below)
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import validation_plan as plan  # noqa: E402

sys.path.insert(0, plan.SCRIPTS)
import mpsflow_metrics as metrics  # noqa: E402


class RunData:
    """A run of the plan with its outputs: summary, record, probes, resolved case."""

    def __init__(self, directory, run=None, record_path=None):
        """`directory`: the run directory; `run`: its plan entry (or None outside a plan);
        `record_path`: the runner's record of the run, if any."""
        import yaml
        self.run = run
        self.dir = directory
        with open(os.path.join(self.dir, 'summary.json')) as f:
            self.summary = json.load(f)
        self.record = None
        if record_path and os.path.isfile(record_path):
            with open(record_path) as f:
                self.record = json.load(f)
        self.case = yaml.safe_load(self.summary['provenance']['case'])
        path = os.path.join(self.dir, 'probes.csv')
        self.probes = metrics.read_probes(self.dir) if os.path.isfile(path) else None

    # --- quantities from the resolved case -----------------------------------------------
    def l0(self):
        return float(self.case['spacing'])

    def rho(self):
        return float(self.case['physics']['density'])

    def g(self):
        return -float(self.case['physics']['gravity'][1])

    def tank(self):
        """(x_min, x_max, y_bed) of the wall named 'tank': its polyline is given by the wall
        surfaces (offset 0.5 puts the particle row behind them), so x_max - x_min is the width W
        between the inner wall lines and y_bed the bed line."""
        for w in self.case['geometry']['walls']:
            if w.get('name') == 'tank' and w.get('type') == 'polyline':
                xs = [p[0] for p in w['points']]
                ys = [p[1] for p in w['points']]
                return min(xs), max(xs), min(ys)
        raise SystemExit('%s: no polyline wall named tank in the resolved case' % self.dir)

    def probe_point(self, name):
        for p in self.case['probes']['list']:
            if p['name'] == name:
                return p['points'][0]
        raise SystemExit('%s: no probe %s in the resolved case' % (self.dir, name))

    def column_width(self):
        """L: the width of the initial water column (the first fluid box)."""
        box = self.case['geometry']['fluid'][0]
        return float(box['max'][0]) - float(box['min'][0])

    def signal(self, name):
        if self.probes is None or name not in self.probes:
            raise SystemExit('%s: probes.csv has no column %s' % (self.dir, name))
        return self.probes['time'], self.probes[name]


def load_run(work, run):
    if not os.path.isfile(os.path.join(plan.run_dir(work, run), 'summary.json')):
        return None
    return RunData(plan.run_dir(work, run), run, plan.record_path(work, run))


def clipped(window, t_last):
    """The window cut at the run's last sample (a run stopped by a guard ends early)."""
    t0, t1 = window
    return [t0, min(t1, t_last)] if t_last > t0 else None


def hydrostatic_reference(d, probe):
    """(reference pressure, h, probe height above the bed) at `probe` (INTERFACES.md)."""
    x0, x1, bed = d.tank()
    y_p = d.probe_point(probe)[1] - bed
    ref, h = metrics.hydrostatic_reference(d.rho(), d.g(), d.summary['particles']['fluid_initial'],
                                           d.l0(), x1 - x0, y_p)
    return ref, h, y_p


def probe_stats(d, probe, window):
    """metrics.noise of `probe` over `window` against its hydrostatic reference."""
    t, p = d.signal(probe)
    w = clipped(window, t[-1])
    ref, h, y_p = hydrostatic_reference(d, probe)
    out = {'probe': probe, 'window': w, 'reference': ref, 'h': h, 'y_probe': y_p}
    if w is None:
        return out
    n = metrics.noise(t, p, w[0], w[1])
    out.update(n)
    out['mean_error'] = (n['mean'] - ref) / ref
    return out


def common(d):
    s = d.summary
    p = s['particles']
    out = {'status': s['status'], 'steps': s['steps'], 'sim_time': s['sim_time'],
           'wall_time_s': s['wall_time_s'], 'ranks': s['ranks'],
           'fluid': p['fluid_initial'], 'fluid_final': p['fluid_final'], 'wall': p['wall'],
           'dummy': p['dummy'], 'total': p['fluid_initial'] + p['wall'] + p['dummy'],
           'leaked': p['leaked'], 'removed': p['removed'],
           'fluid_drift': p['fluid_final'] - p['fluid_initial'],
           'penetrations': s['penetrations'], 'commit': s['provenance']['commit'],
           'ppe_iterations_mean': s['ppe']['iterations_mean']}
    if d.record:
        out['loadavg'] = d.record['loadavg_start'][0]
        out['exit_code'] = d.record['exit_code']
    return out


def measures(d, settings, front_table):
    """The run's figures. Keys: those of common(); hydrostatic: 'bed' (probe_stats) and
    'surface_drift_l0'; dambreak: 'bed' over the settled window, 'peaks' of the wall probes;
    front: 'front_error' (metrics.front_error) and 'T_end'."""
    group = d.run['group']
    out = common(d)
    if group == 'hydrostatic':
        cfg = settings['hydrostatic']
        out['bed'] = probe_stats(d, cfg['bed_probe'], cfg['window'])
        w = out['bed']['window']
        if w is not None:
            t, y = d.signal(cfg['surface_probe'])
            surf = metrics.noise(t, y, w[0], w[1])['mean']
            out['surface_drift_l0'] = (surf - out['bed']['h']) / d.l0()
    elif group == 'dambreak':
        cfg = settings['dambreak']
        out['bed'] = probe_stats(d, cfg['bed_probe'], cfg['settled_window'])
        out['peaks'] = {name: max(d.signal(name)[1]) for name in cfg['wall_probes']}
    elif group == 'front':
        L, g = d.column_width(), d.g()
        t, x = d.signal('front')
        T_end = min(settings['front']['T_end'], t[-1] * math.sqrt(2 * g / L))
        out['T_end'] = T_end
        try:
            out['front_error'] = metrics.front_error(t, x, L, g, front_table['T'],
                                                     front_table['Z'], T_end)
        except ValueError as e:   # the run stopped before the first table point
            out['front_error_missing'] = str(e)
    return out
