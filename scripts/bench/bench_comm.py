#!/usr/bin/env python3
"""Communication per step of the dam break on several ranks (the anchor of the model in
docs/performance.md, "Beyond one machine"): MPI calls and bytes per rank per step, counted by a
PMPI interposer (scripts/bench/mpi_count.c, preloaded), ghosts per owned particle from
summary.json, and PPE iterations.

    python3 scripts/bench/bench_comm.py [--spacings 0.002 0.00063] [--ranks 2 4] [--steps 10]
        [--variants cg pipecg single] [--csv docs/data/bench_comm.csv] [--exe build/mpsflow]

Same case and step as scripts/bench/bench_scaling.py (dam break at rest, dt_max = 0.2 l0 /
sqrt(2 g H), rtol 1e-8). Each configuration runs twice, with 2 and 2 + --steps steps; the
difference divided by --steps is what one step costs, set-up excluded. Counts are deterministic
(no timing in them), so one run each is enough; they are the same on a loaded machine. The
interposer also times the blocking calls and the waits: `mpi_share_max` is the largest rank's
time inside MPI per step over the step's stage time (rank 0's summary.json stages) -- an
upper bound on what communication costs, since it includes waiting for the slower rank; that
one does depend on the load. With --trace the interposer also records every collective and
wait in call order; the k-th call of a kind on one rank is the k-th on the others, and the
smallest of their times is what it costs the rank that arrives last. `mpi_s_per_step_paired`
sums those minima per step: the communication itself, without the waiting. A kind whose call
counts differ between ranks cannot be paired (`unpaired_kinds` names them: at 1e6 on 2 ranks
hypre's and PETSc's MPI_Send / MPI_Recv / MPI_Wait, and MPI_Bcast in the set-up) and is counted whole at the largest rank's time, waiting
included (`mpi_s_per_step_unpaired`); `mpi_s_per_step_unwaited` is the sum of the two and
`mpi_share_unwaited` its share of the step, an upper bound on what communication costs that
excludes the waiting in every call that can be paired.
Variants: cg = the default (KSP cg, preconditioned norm); pipecg = -ppe_ksp_type pipecg;
single = -ppe_ksp_cg_single_reduction. All at the same rtol 1e-8; pipecg tests the
unpreconditioned residual norm (PETSc's default for it), cg and single the preconditioned one,
so their iteration counts may differ: compare calls per iteration.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rows_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.dirname(HERE)
ROOT = os.path.dirname(SCRIPTS)
CASE = os.path.join(ROOT, 'cases', 'dambreak', 'dambreak.yaml')
G, H = 9.81, 0.292
VARIANTS = {'cg': [], 'pipecg': ['-ppe_ksp_type', 'pipecg'],
            'single': ['-ppe_ksp_cg_single_reduction']}
EXTRA_SETS = []   # --set KEY=VALUE, for every run
COLLECTIVE = ['Allreduce', 'Iallreduce', 'Reduce', 'Bcast', 'Allgather', 'Allgatherv',
              'Alltoall', 'Alltoallv', 'Scan', 'Exscan', 'Barrier', 'Gather']


def build_shim():
    lib = '/tmp/mpsflow_mpi_count.so'
    subprocess.run(['mpicc', '-O2', '-shared', '-fPIC', '-o', lib,
                    os.path.join(HERE, 'mpi_count.c')], check=True)
    return lib


def unwaited_seconds(cnt, np):
    """(sum over paired calls of the smallest time over ranks, the largest rank's time in the
    unpaired kinds, unpaired kinds) of one run's traces ($MPI_COUNT_OUT.trace.<rank>)."""
    per_rank = []
    for r in range(np):
        kinds = {}
        with open('%s.trace.%d' % (cnt, r)) as f:
            for line in f:
                k, t = line.split()
                kinds.setdefault(k, []).append(float(t))
        per_rank.append(kinds)
    paired, whole, unpaired = 0.0, 0.0, []
    for k in sorted(set().union(*per_rank)):
        series = [kinds.get(k, []) for kinds in per_rank]
        if len(set(map(len, series))) == 1:
            paired += sum(min(ts) for ts in zip(*series))
        else:
            unpaired.append(k)
            whole += max(sum(ts) for ts in series)
    return paired, whole, unpaired


def run(exe, lib, np, l0, steps, variant, out, trace=False):
    dt = 0.2 * l0 / math.sqrt(2 * G * H)
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    cnt = os.path.join(out, 'mpi')
    cmd = [os.path.join(SCRIPTS, 'mpirun.sh'), '-n', str(np), '-x', 'LD_PRELOAD=' + lib,
           '-x', 'MPI_COUNT_OUT=' + cnt, exe, 'run', CASE, '--out', out, '--overwrite',
           '--set', 'spacing=%g' % l0, '--set', 'time.courant=0.2',
           '--set', 'time.dt_max=%.17g' % dt, '--set', 'time.end=%.17g' % (steps * dt),
           '--set', 'solver.rtol=1e-8', '--set', 'output.interval=0',
           '--set', 'output.fields=[position]'] + EXTRA_SETS + VARIANTS[variant]
    env = dict(os.environ, OMP_NUM_THREADS='1')
    if trace:
        cmd[1:1] = ['-x', 'MPI_COUNT_TRACE=1']
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    with open(os.path.join(out, 'summary.json')) as f:
        s = json.load(f)
    assert s['steps'] == steps, (out, s['steps'])
    ranks = []
    for r in range(np):
        with open('%s.%d' % (cnt, r)) as f:
            ranks.append({k: float(v) if k.startswith('seconds_') else int(v)
                          for k, v in (line.split() for line in f)})
    if trace:
        s['unwaited'] = unwaited_seconds(cnt, np)
    return s, ranks


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--exe', default=os.path.join(ROOT, 'build', 'mpsflow'))
    ap.add_argument('--spacings', type=float, nargs='+', default=[0.002, 0.00063])
    ap.add_argument('--ranks', type=int, nargs='+', default=[2, 4])
    ap.add_argument('--steps', type=int, default=10)
    ap.add_argument('--variants', nargs='+', default=['cg', 'pipecg', 'single'])
    ap.add_argument('--out', default='/tmp/mpsflow_bench_comm')
    ap.add_argument('--csv', default=None)
    ap.add_argument('--trace', action='store_true',
                    help='record the calls in order and report the unwaited MPI time')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='case override for every run (repeatable)')
    args = ap.parse_args()
    EXTRA_SETS[:] = [x for kv in args.set for x in ('--set', kv)]
    lib = build_shim()
    rows = []
    for l0 in args.spacings:
        for np in args.ranks:
            for v in args.variants:
                base = os.path.join(args.out, 'l%g_np%d_%s' % (l0, np, v))
                sa, ca = run(args.exe, lib, np, l0, 2, v, base + '_A', args.trace)
                sb, cb = run(args.exe, lib, np, l0, 2 + args.steps, v, base + '_B', args.trace)
                n = args.steps
                it = (sb['ppe']['iterations_mean'] * sb['ppe']['solves'] -
                      sa['ppe']['iterations_mean'] * sa['ppe']['solves']) / n
                per = [{k: (b[k] - a[k]) / n for k in b} for a, b in zip(ca, cb)]
                coll = [sum(p[k] for k in COLLECTIVE) for p in per]
                p2p = [p['Isend'] + p['Send'] for p in per]
                d = sb['decomposition']
                mpi_s = [sum(x for k, x in p.items() if k.startswith('seconds_')) for p in per]
                step_s = (sum(sb['stages'].values()) - sum(sa['stages'].values())) / n
                row = {
                    'l0': l0, 'ranks': np, 'variant': v, 'fluid': sb['particles']['fluid_initial'],
                    'steps': n, 'ppe_iterations_per_step': round(it, 2),
                    'allreduce_per_step_max': max(p['Allreduce'] + p['Iallreduce'] for p in per),
                    'collectives_per_step_max': max(coll),
                    'p2p_sends_per_step_max': max(p2p),
                    'p2p_sends_per_step_mean': round(sum(p2p) / np, 1),
                    'send_kb_per_step_max': round(max(p['send_bytes'] for p in per) / 1024, 1),
                    'send_kb_per_step_mean': round(sum(p['send_bytes'] for p in per) / np / 1024, 1),
                    'neighbor_ranks_mean': d['neighbors']['mean'],
                    'owned_mean': d['owned']['mean'], 'ghosts_mean': d['ghosts']['mean'],
                    'ghost_fraction': round(d['ghosts']['mean'] / d['owned']['mean'], 4),
                    'imbalance_now': round(d['imbalance']['now'], 4),
                    'step_s': round(step_s, 4),
                    'mpi_s_per_step_max': round(max(mpi_s), 4),
                    'mpi_share_max': round(max(mpi_s) / step_s, 4) if step_s > 0 else 0,
                    'commit': sb['provenance']['commit'],
                }
                if args.trace:
                    paired = (sb['unwaited'][0] - sa['unwaited'][0]) / n
                    whole = (sb['unwaited'][1] - sa['unwaited'][1]) / n
                    row['mpi_s_per_step_paired'] = round(paired, 5)
                    row['mpi_s_per_step_unpaired'] = round(whole, 5)
                    row['mpi_s_per_step_unwaited'] = round(paired + whole, 4)
                    row['mpi_share_unwaited'] = round((paired + whole) / step_s, 4) if step_s > 0 else 0
                    row['unpaired_kinds'] = ' '.join(sorted(set(sa['unwaited'][2]) |
                                                            set(sb['unwaited'][2])))
                row['send_bytes_per_ghost_per_step'] = round(
                    1024 * row['send_kb_per_step_mean'] / row['ghosts_mean'], 1) if row['ghosts_mean'] else 0
                rows.append(row)
                print(row, file=sys.stderr, flush=True)
    rows_csv.write_rows(None, rows)
    if args.csv:
        rows_csv.write_rows(args.csv, rows)


if __name__ == '__main__':
    main()
