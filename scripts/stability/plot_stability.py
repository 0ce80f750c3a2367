#!/usr/bin/env python3
"""Figures of docs/stability.md from the run directories of run_stability.py.

    python3 scripts/stability/plot_stability.py [--work /tmp/stab/runs]
        [--out docs/figures/stability]

tank20.png: probe A over rho g (h - 0.02 m) and the free surface minus h against time (0.2 s
running means, to show drift rather than noise), one line per run of the tank20 part that
reached 2 s; the runs that stopped earlier are listed in docs/stability.md.
"""
import argparse
import glob
import json
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
import mpsflow_metrics as metrics  # noqa: E402


def running_mean(t, v, width=0.02):
    out, lo, s = [], 0, 0.0
    for i in range(len(t)):
        s += v[i]
        while t[i] - t[lo] > width:
            s -= v[lo]
            lo += 1
        out.append(s / (i - lo + 1))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--work', default='/tmp/stab/runs')
    ap.add_argument('--out', default=os.path.join(ROOT, 'docs', 'figures', 'stability'))
    a = ap.parse_args()
    runs = sorted(d for d in glob.glob(os.path.join(a.work, 'tank20_*'))
                  if os.path.isfile(os.path.join(d, 'summary.json')))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for d in runs:
        with open(os.path.join(d, 'summary.json')) as f:
            s = json.load(f)
        pr = metrics.read_probes(d)
        ref, h = metrics.hydrostatic_reference(1000.0, 9.81, s['particles']['fluid_initial'],
                                               0.01, 0.4, 0.02)
        t = pr['time']
        if not t or t[-1] < 2.0:
            continue
        label = os.path.basename(d)[len('tank20_'):]
        ax1.plot(t, [v / ref for v in running_mean(t, pr['A'], 0.2)], lw=0.9, label=label)
        ax2.plot(t, [1000 * (v - h) for v in running_mean(t, pr['surface'], 0.2)], lw=0.9,
                 label=label)
    ax1.set_ylabel('probe A / ρg(h − 0.02 m), 0.2 s mean')
    ax1.set_ylim(0.9, 1.1)
    ax2.set_ylabel('free surface at x = 0.201 m − h [mm], 0.2 s mean')
    ax2.set_ylim(-15, 15)
    ax2.set_xlabel('t [s]')
    ax1.legend(fontsize=7, ncol=2)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, 'tank20.png')
    fig.savefig(path, dpi=110)
    print(path)


if __name__ == '__main__':
    main()
