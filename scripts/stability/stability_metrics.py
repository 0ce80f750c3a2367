"""Figures of the stability suite read from a run directory's frames (docs/stability.md,
"Measures"). Probe noise and the hydrostatic reference come from scripts/mpsflow_metrics.py.

    frame_paths(run_dir)                      particles_NNNNNN.h5, in order
    frame_figures(path, n0, l0)               time, fluid count, min pair distance / l0,
                                              close pairs, interior PND / n0, highest fluid y
    run_figures(run_dir, n0, l0)              frame_figures over every frame, plus extremes
"""
import glob
import os

import h5py
import numpy as np

FLUID = 0
SURFACE = 1   # flag bit (include/mpsflow/core/types.hpp)


def frame_paths(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, 'particles_*.h5')))


def min_pair_distance(xy, close, cell=None):
    """Smallest distance between two of the points and the number of pairs closer than
    `close`, by cells of size `cell` (default `close`): exact up to `cell`; a smallest
    distance above `cell` is an upper bound of the true one."""
    n = len(xy)
    if n < 2:
        return float('inf'), 0
    h = max(cell or close, close)
    keys = np.floor(xy / h).astype(np.int64)
    order = np.lexsort((keys[:, 1], keys[:, 0]))
    cells = {}
    for k, i in zip(map(tuple, keys[order]), order):
        cells.setdefault(k, []).append(i)
    best = float('inf')
    pairs = 0
    for (cx, cy), members in cells.items():
        a = xy[members]
        near = []
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                near.extend(cells.get((cx + dx, cy + dy), []))
        b = xy[near]
        d = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2))
        same = np.array(members)[:, None] == np.array(near)[None, :]
        d[same] = np.inf
        best = min(best, float(d.min()))
        pairs += int((d < close).sum())
    return best, pairs // 2


def frame_figures(path, n0, l0):
    with h5py.File(path, 'r') as f:
        t = float(f.attrs['time'])
        kind = f['kind'][:]
        fluid = kind == FLUID
        xy = f['position'][:][fluid]
        pnd = f['pnd'][:][fluid]
        flags = f['flags'][:][fluid]
    interior = (flags & SURFACE) == 0
    dmin, close = min_pair_distance(xy, 0.5 * l0, cell=l0)
    return {
        'time': t,
        'fluid': int(fluid.sum()),
        'min_distance_l0': dmin / l0,
        'close_pairs': close,              # fluid pairs closer than 0.5 l0
        'interior_pnd_n0': float(pnd[interior].mean() / n0) if interior.any() else float('nan'),
        'y_max': float(xy[:, 1].max()) if len(xy) else float('nan'),
    }


def wall_column_excess(path, l0, width):
    """The tank's free surface at its side walls: the highest fluid particle of the two lattice
    columns next to either wall (x in [0, 2 l0) or (width - 2 l0, width]) minus the median of
    the column tops over the middle half of the tank [m]. Returns (time, excess)."""
    with h5py.File(path, 'r') as f:
        t = float(f.attrs['time'])
        xy = f['position'][:][f['kind'][:] == FLUID]
    n = int(round(width / l0))
    col = np.clip(np.floor(xy[:, 0] / l0).astype(int), 0, n - 1)
    tops = np.full(n, np.nan)
    for i in range(n):
        if (col == i).any():
            tops[i] = xy[col == i, 1].max()
    sides = tops[[0, 1, n - 2, n - 1]]
    return t, float(np.nanmax(sides) - np.nanmedian(tops[n // 4: 3 * n // 4]))


def run_figures(run_dir, n0, l0, every=1):
    paths = frame_paths(run_dir)
    if not paths:
        return {'frames': []}
    chosen = paths[::every]
    if chosen[-1] != paths[-1]:
        chosen.append(paths[-1])
    frames = [frame_figures(p, n0, l0) for p in chosen]
    return {
        'frames': frames,
        'min_distance_l0': min(fr['min_distance_l0'] for fr in frames),
        'close_pairs_max': max(fr['close_pairs'] for fr in frames),
        'y_max': max(fr['y_max'] for fr in frames),
        'pnd_first': frames[0]['interior_pnd_n0'],
        'pnd_last': frames[-1]['interior_pnd_n0'],
        't_last': frames[-1]['time'],
    }
