"""The figures of one benchmark run (bench_schemes.py), from its summary.json, probes.csv, final
checkpoint and the runner's record. The metrics are those of scripts/mpsflow_metrics.py and the
tank's reference of scripts/validation/validation_measures.py (imported, not reimplemented).

    measure(work, run, case_settings) -> dict (one CSV row), or None without a summary.json
    pnd_volume_drift(run_dir, n0)     -> <n0 / n_i> - 1 over the non-surface fluid at the end
"""
import glob
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.dirname(HERE)
sys.path.insert(0, SCRIPTS)
sys.path.insert(0, os.path.join(SCRIPTS, 'validation'))
import mpsflow_metrics as metrics  # noqa: E402
import validation_measures as vm  # noqa: E402

G_DAM, L_DAM = 9.81, 0.146
FLUID, SURFACE_FLAG = 0, 1   # Kind::fluid and flag::surface (include/mpsflow/core/types.hpp)


def dambreak_end(T):
    """Simulated time of T = t sqrt(2 g / L) for the dam break's column."""
    return T / math.sqrt(2.0 * G_DAM / L_DAM)


def record_path(work, name):
    return os.path.join(work, name + '.record.json')


def pnd_volume_drift(run_dir, n0):
    """Volume change of the fluid as the PND sees it: the mean of n0 / n_i over the fluid
    particles that are not on the free surface, minus 1, in the run's last checkpoint (a lattice
    at rest gives 0; > 0 means the fluid has expanded). None without a checkpoint."""
    import h5py
    paths = sorted(glob.glob(os.path.join(run_dir, 'checkpoint_*.h5')))
    if not paths:
        return None
    with h5py.File(paths[-1], 'r') as h:
        kind, flags, pnd = h['kind'][()], h['flags'][()], h['pnd'][()]
    vals = [n0 / p for k, f, p in zip(kind, flags, pnd) if k == FLUID and not f & SURFACE_FLAG and p > 0]
    return sum(vals) / len(vals) - 1.0 if vals else None


def cost(d, record):
    s = d.summary
    fluid, steps = s['particles']['fluid_initial'], max(s['steps'], 1)
    st = s.get('stages', {})
    ppe = st.get('ppe_setup', 0.0) + st.get('ppe_solve', 0.0)
    total = sum(st.values())
    out = {'fluid': fluid, 'wall': s['particles']['wall'], 'dummy': s['particles']['dummy'],
           'steps': s['steps'], 'wall_s': s['wall_time_s'],
           'cpu_s': record['cpu_s'] if record else '',
           'us_per_particle_step_wall': 1e6 * s['wall_time_s'] / (fluid * steps),
           'us_per_particle_step_cpu': 1e6 * record['cpu_s'] / (fluid * steps) if record else '',
           'ppe_share': ppe / total if total > 0 else 0.0,
           'ppe_iterations_mean': s['ppe'].get('iterations_mean', 0.0)}
    return out


TANK_COLUMNS = ['pressure_error', 'pressure_rms_error', 'noise_raw', 'noise_filtered', 'lag1', 'surface_drift_l0']
DAMBREAK_COLUMNS = ['front_error_unshifted', 'front_error_shifted', 'front_shift',
                    'residual_height_error']


def tank_errors(d, cfg, completed):
    """Bed probe mean error, RMS error and noise (fractions of rho g (h - y_p)), lag-1, surface
    drift (l0)."""
    st = vm.probe_stats(d, cfg['bed_probe'], cfg['window'])
    out = {k: '' for k in TANK_COLUMNS}
    if not completed or st.get('window') is None:
        return out
    # RMS of (p - reference) / reference over the window: bias and noise together
    # (noise_raw is the population standard deviation, so rms^2 = mean^2 + std^2).
    rms = math.hypot(st['mean_error'], st['noise_raw'] / st['reference'])
    out.update({'pressure_error': st['mean_error'], 'pressure_rms_error': rms,
                'noise_raw': st['noise_raw'] / st['reference'],
                'noise_filtered': st['noise_filtered'] / st['reference'], 'lag1': st['lag1']})
    t, y = d.signal(cfg['surface_probe'])
    surf = metrics.noise(t, y, cfg['window'][0], cfg['window'][1])['mean']
    out['surface_drift_l0'] = (surf - st['h']) / d.l0()
    return out


def dambreak_errors(d, cfg, completed):
    out = {k: '' for k in DAMBREAK_COLUMNS}
    if not completed:
        return out
    front, height = metrics.mm_tables()
    t, x = d.signal('front')
    fe = metrics.front_error(t, x, L_DAM, G_DAM, front['T'], front['Z'], cfg['T_end'])
    th, h = d.signal('height')
    out.update({'front_error_unshifted': fe['unshifted'], 'front_error_shifted': fe['shifted'],
                'front_shift': fe['shift'],
                'residual_height_error': metrics.residual_height_error(th, h, L_DAM, G_DAM,
                                                                       height['tau'], height['H'])})
    return out


def measure(work, run, cfg):
    run_dir = os.path.join(work, run['name'])
    if not os.path.isfile(os.path.join(run_dir, 'summary.json')):
        return None
    rp = record_path(work, run['name'])
    d = vm.RunData(run_dir, run, rp)
    s = d.summary
    completed = s['status'] == 'completed'
    row = {'name': run['name'], 'case': run['case'], 'l0': run['l0'], 'scheme': run['scheme'],
           'kernel': run['kernel'], 'status': s['status'], 'sim_time': s['sim_time'],
           'end': cfg['end'], 'exit_code': d.record['exit_code'] if d.record else '',
           'commit': s['provenance']['commit'],
           'loadavg': d.record['loadavg_start'][0] if d.record else ''}
    row.update(cost(d, d.record))
    # Every row has both cases' columns (blank for the other case), so one CSV holds both.
    tank = tank_errors(d, cfg, completed) if run['case'] == 'hydrostatic' else None
    dam = dambreak_errors(d, cfg, completed) if run['case'] == 'dambreak' else None
    row.update(tank or {k: '' for k in TANK_COLUMNS})
    row.update(dam or {k: '' for k in DAMBREAK_COLUMNS})
    drift = pnd_volume_drift(run_dir, s['constants']['n0']) if completed else None
    row.update({'volume_drift': drift if drift is not None else '',
                'penetrations': s['penetrations'], 'leaked': s['particles']['leaked'],
                'reason': stop_reason(work, run['name']) if not completed else ''})
    return row


def stop_reason(work, name):
    """The guard's message: the log's last line that names an error or a guard."""
    path = os.path.join(work, name + '.log')
    if not os.path.isfile(path):
        return ''
    lines = [ln.strip() for ln in open(path, errors='replace') if ln.strip()]
    for ln in reversed(lines):
        low = ln.lower()
        if 'error' in low or 'guard' in low or 'stopped' in low:
            return ln[:160]
    return lines[-1][:160] if lines else ''
