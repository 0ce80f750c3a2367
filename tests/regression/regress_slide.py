#!/usr/bin/env python3
"""cases/slide against its analytic reference: a uniform inviscid stream over a flat bed keeps
its inflow speed U at every height (cases/slide/README.md). Same harness as regress.py:
    regress_slide.py --exe build/mpsflow --mpirun mpirun --work DIR CHECK

Checks:
  slide_case         the case as it is (the spillway's scheme since 2026-12-25: gamma_walls,
                     gamma_surface false, pressures kept) to 0.6 s, frames over
                     [0.4, 0.6] s: at x = 0.25 m (the water there came from the inlet 0.25 m
                     upstream) the bed layer within 3 % of U and every layer of the 10 within
                     5 %, the discharge at x = 0.45 m within 3 % of the inflow. The case of the
                     morning of 2026-12-25 (no gamma_walls, clamp) failed it: bed layer 0.544 U,
                     discharge 0.823 of the inflow (cases/slide/README.md).
The references are the exact solution (u = U, the discharge U h), not figures of a run; the
tolerances allow the 1-3 % the stream runs fast or thins while it settles.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import regress as R  # noqa: E402  (run, check, summary, case, FAILURES)

sys.path.insert(0, os.path.join(R.ROOT, 'scripts', 'validation'))
import slide_profile  # noqa: E402

STATION = 0.25
WINDOW = (0.4, 0.6)


def stream_kept(args, name, sets):
    out = os.path.join(args.work, name)
    R.run(args, args.exe, sets=['time.end=0.6', 'output.interval=0.02'] + sets, out=out,
          extra=['run', R.case('slide')])
    prof = slide_profile.profile(out, WINDOW, [STATION], 10)
    layers = [r['u_over_U'] for r in prof['stations'][repr(STATION)]]
    print('u/U by layer at x = %g m: %s' % (STATION, ' '.join('%.3f' % u for u in layers)))
    R.check(len(layers) == 10, 'all 10 layers have particles at x = %g m' % STATION)
    R.check(abs(layers[0] - 1) < 0.03, 'bed layer %.3f U within 3 %% of U' % layers[0])
    worst = max(abs(u - 1) for u in layers)
    R.check(worst < 0.05, 'every layer within 5 %% of U (worst %.3f)' % worst)
    import csv
    with open(os.path.join(out, 'probes.csv')) as f:
        rows = [r for r in csv.DictReader(f) if WINDOW[0] <= float(r['time']) <= WINDOW[1]]
    ratio = np.mean([float(r['q_out']) for r in rows]) / np.mean([float(r['q_in']) for r in rows])
    R.check(abs(ratio - 1) < 0.03, 'discharge at x = 0.45 m %.3f of the inflow (within 3 %%)' % ratio)


def slide_case(args):
    stream_kept(args, 'slide_case', [])


if __name__ == '__main__':
    R.main(globals())
