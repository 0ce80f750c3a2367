"""Calling the mpsflow executable from the project's scripts, one implementation each:

    env()                         the environment for mpsflow / mpirun (Open MPI allowed as root)
    version(exe)                  `mpsflow --version`, the binary's identity for run records
    check_json(exe, case, sets)   `mpsflow check CASE --json --set ...` as a dict; CASE relative
                                  to the repository root (or absolute); exits on a non-zero code
"""
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def env():
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')


def version(exe):
    return subprocess.run([exe, '--version'], capture_output=True, text=True,
                          env=env()).stdout.strip()


def check_json(exe, case, sets):
    cmd = [exe, 'check', os.path.join(ROOT, case), '--json']
    for s in sets:
        cmd += ['--set', s]
    p = subprocess.run(cmd, capture_output=True, text=True, env=env())
    if p.returncode != 0:
        raise SystemExit('%s\nexit %d: %s' % (' '.join(cmd), p.returncode, p.stderr.strip()))
    return json.loads(p.stdout)
