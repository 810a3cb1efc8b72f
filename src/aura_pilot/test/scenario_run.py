"""The scenario runner (tools/scenario.py) as the whole-system tests call it: one run on a world,
its exit code, result.json and output folder."""
import json
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
RUNNER = os.path.join(ROOT, 'tools', 'scenario.py')


def run_scenario(world, args, prefix='aura_scenario_', env=None, timeout=2400):
    """(exit code, result.json, output folder) of the runner on `world` with `args`."""
    out = tempfile.mkdtemp(prefix=prefix)
    p = subprocess.run(['/usr/bin/python3', RUNNER, world, '--out', out, '--quiet'] + list(args),
                       capture_output=True, text=True, timeout=timeout, env=env)
    path = os.path.join(out, 'result.json')
    if not os.path.exists(path):
        raise AssertionError('no result.json (exit %d)\n%s\n%s' % (p.returncode, p.stdout, p.stderr))
    with open(path) as f:
        return p.returncode, json.load(f), out
