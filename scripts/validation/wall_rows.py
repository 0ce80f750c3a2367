#!/usr/bin/env python3
"""The fluid rows along the spillway's wall, wall particle by wall particle (issue 5: where the
head is lost), from frames:

    python3 scripts/validation/wall_rows.py RUN_DIR [--window T0 T1] [--x X0 X1] [--y-min Y]
        [--json OUT]

Every fluid particle in the frames of the window (default the summary's spillway window) is
given to its nearest wall particle and to a row by its distance d from it, row = floor(d/l0 +
0.25) (row 1 at about l0, the first fluid row; rows 1-3 are kept). For each wall particle whose
position lies within X0 <= x/Hd <= X1 and y - P >= Y Hd (defaults -0.3 .. 0.6 and -0.5: the
upstream quadrant and the downstream crest), ordered along the wall (the vertical face from the
bottom, then by x), the time means over the particles of each row of
- p / (rho g Hd),
- |u| [m/s], the mean of the particles' speeds,
- H / Hd, the mean of the particles' total heads p/(rho g) + (y - P) + |u|^2/(2 g),
and the wall particle's own mean pressure. Without losses every streamline from the reservoir
keeps H = He (about 1.0 Hd).
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spillway_run  # noqa: E402

FLUID, WALL = 0, 1


def wall_rows(run, window, x_range, y_min):
    c = spillway_run.load(run)
    rho, g, l0, hd, crest = c['rho'], c['g'], c['l0'], c['Hd'], c['crest']
    t0, t1 = window if window else c['window']
    x0, x1 = x_range
    rows = {}        # (wall id, row) -> list of (p, speed, H)
    wall_p = {}      # wall id -> list of p
    wall_at = {}     # wall id -> position
    frames = 0
    fields = ('kind', 'position', 'velocity', 'pressure', 'id')
    for _, f in spillway_run.frames(run, t0, t1, fields):
        frames += 1
        kind, pos, vel, p, ids = f['kind'], f['position'], f['velocity'], f['pressure'], f['id']
        margin = 0.3 * hd
        box = ((pos[:, 0] > x0 * hd - margin) & (pos[:, 0] < x1 * hd + margin)
               & (pos[:, 1] > crest + y_min * hd - margin))
        w = box & (kind == WALL)
        fl = box & (kind == FLUID)
        wpos, wid = pos[w], ids[w]
        if len(wpos) == 0 or not fl.any():
            continue
        for k, i in enumerate(wid):
            wall_at[int(i)] = wpos[k]
            wall_p.setdefault(int(i), []).append(p[w][k])
        x = pos[fl]
        d2 = ((x[:, None, :] - wpos[None, :, :]) ** 2).sum(-1)
        nearest = d2.argmin(1)
        d = np.sqrt(d2[np.arange(len(x)), nearest])
        row = np.floor(d / l0 + 0.25).astype(int)
        speed = np.hypot(vel[fl][:, 0], vel[fl][:, 1])
        head = p[fl] / (rho * g) + x[:, 1] - crest + speed ** 2 / (2 * g)
        for j, r, pk, s, h in zip(nearest, row, p[fl], speed, head):
            if 1 <= r <= 3:
                rows.setdefault((int(wid[j]), int(r)), []).append((pk, s, h))
    if frames == 0:
        sys.exit('%s: no frames in [%g, %g] s' % (run, t0, t1))

    def along(i):   # the vertical face first (x about constant, bottom up), then by x
        x, y = wall_at[i]
        on_face = y < crest - 0.12 * hd
        return (0, y) if on_face else (1, x)

    out = []
    for i in sorted(wall_at, key=along):
        x, y = wall_at[i]
        xh, yh = x / hd, (y - crest) / hd
        if not (x0 <= xh <= x1 and yh >= y_min):
            continue
        entry = {'x_over_Hd': xh, 'y_minus_P_over_Hd': yh,
                 'wall_p_over_rho_g_Hd': float(np.mean(wall_p[i])) / (rho * g * hd), 'rows': []}
        for r in (1, 2, 3):
            a = np.array(rows.get((i, r), []))
            if len(a) < 4:
                entry['rows'].append(None)
                continue
            entry['rows'].append({'samples': len(a), 'p_over_rho_g_Hd': float(a[:, 0].mean()) / (rho * g * hd),
                                  'speed': float(a[:, 1].mean()), 'H_over_Hd': float(a[:, 2].mean()) / hd})
        out.append(entry)
    return {'run': run, 'window': [t0, t1], 'frames': frames, 'l0': l0, 'Hd': hd, 'walls': out}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('run')
    ap.add_argument('--window', nargs=2, type=float)
    ap.add_argument('--x', nargs=2, type=float, default=[-0.3, 0.6], metavar=('X0', 'X1'))
    ap.add_argument('--y-min', type=float, default=-0.5)
    ap.add_argument('--json')
    a = ap.parse_args()
    r = wall_rows(a.run, a.window, a.x, a.y_min)
    print('%s: %d frames in [%.3f, %.3f] s' % (r['run'], r['frames'], r['window'][0], r['window'][1]))
    print(' x/Hd  (y-P)/Hd  p_wall |   row 1: p   |u|    H   |   row 2: p   |u|    H   |'
          '   row 3: p   |u|    H')
    for e in r['walls']:
        s = '%6.3f %7.3f %7.3f |' % (e['x_over_Hd'], e['y_minus_P_over_Hd'], e['wall_p_over_rho_g_Hd'])
        for row in e['rows']:
            s += ('   %7.3f %5.3f %5.2f |' % (row['p_over_rho_g_Hd'], row['speed'], row['H_over_Hd'])
                  if row else '          -           |')
        print(s)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(r, f, indent=1)


if __name__ == '__main__':
    main()
