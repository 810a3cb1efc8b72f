#!/usr/bin/env python3
"""Soak: many seeded missions through the scenario runner, each with its own ROS master, a few
at a time, and what became of them: the success rate with its 95% (Wilson) interval, contacts,
and every failure's reason, classified.

  bench/soak.py [--missions N] [--parallel P] [--localization aura|odometry|ground_truth]
                [--timeout S] [--out DIR]

Mission i runs world i mod W of the list below with --seed i (the simulator's noise, the
encoders' error, the moving obstacles) and, on a random field, field i of tools/random_field.py:
the shipped worlds (outdoor GRC with grass and gravel, the indoor hallway with a walker, the
Table 6 building), the pilot's test worlds (a lawn crossing, a yard with an unmapped cone, a
blocked sidewalk, a blocked hall), seeded fields of unmodeled cones and seeded fields of
unmodeled discs (0.3-0.8 m) standing in groups of three beside the route. Writes DIR/soak.json
and DIR/<i>/ (each run's result.json, trajectory.png, ros.log).
"""
import argparse
import collections
import concurrent.futures
import json
import math
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
sys.path.insert(0, os.path.join(ROOT, 'tools'))
import random_field  # noqa: E402

WORLDS = [os.path.join(ROOT, p) for p in (
    'src/aura_drv_sim/worlds/grc_mission.yaml',
    'src/aura_drv_sim/worlds/lgrc_hallway.yaml',
    'src/aura_drv_sim/worlds/table6.yaml',
    'src/aura_pilot/test/data/w_grass_moat.yaml',
    'src/aura_pilot/test/data/w_pilot_yard.yaml',
    'src/aura_pilot/test/data/w_blocked_sidewalk.yaml',
    'src/aura_pilot/test/data/w_blocked_hall.yaml',
)] + ['field', 'cluster']


def wilson(k, n, z=1.96):
    """The 95% Wilson score interval of k successes in n."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def reason_class(reason):
    """A failure's reason without its numbers and paths: what kind of failure it was."""
    r = re.sub(r'/\S+', 'PATH', reason)
    r = re.sub(r'[-+]?\d+(\.\d+)?', 'N', r)
    return r.split(';')[0].strip()


def one(i, a):
    out = os.path.join(a.out, '%03d' % i)
    world = WORLDS[i % len(WORLDS)]
    if world == 'field':
        world, _ = random_field.write(i, os.path.join(a.out, 'fields'))
    elif world == 'cluster':
        world, _ = random_field.write(i, os.path.join(a.out, 'clusters'), groups=3)
    cmd = ['/usr/bin/python3', os.path.join(ROOT, 'tools', 'scenario.py'), world, '--out', out, '--quiet',
           '--seed', str(i), '--localization', a.localization, '--timeout', str(a.timeout)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    try:
        with open(os.path.join(out, 'result.json')) as f:
            r = json.load(f)
    except (OSError, ValueError):
        r = {'success': False, 'reason': 'no result.json (exit %d): %s' % (p.returncode, p.stderr.strip()[-200:]),
             'collisions': 0}
    return {'mission': i, 'world': os.path.basename(world), 'seed': i, 'success': bool(r.get('success')),
            'reason': r.get('reason', ''), 'collisions': r.get('collisions', 0), 'sim_time_s': r.get('sim_time_s'),
            'wall_time_s': r.get('wall_time_s'), 'min_clearance_m': r.get('min_clearance_m'), 'out': out}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--missions', type=int, default=200)
    ap.add_argument('--parallel', type=int, default=2)
    ap.add_argument('--localization', default='aura', choices=('aura', 'odometry', 'ground_truth'))
    ap.add_argument('--timeout', type=float, default=3000.0)
    ap.add_argument('--out', default=tempfile.mkdtemp(prefix='aura_soak_'))
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, 'fields'), exist_ok=True)
    runs = []
    with concurrent.futures.ThreadPoolExecutor(a.parallel) as pool:
        for r in pool.map(lambda i: one(i, a), range(a.missions)):
            runs.append(r)
            print('%3d %-26s %s %s' % (r['mission'], r['world'], 'ok  ' if r['success'] else 'FAIL',
                                       '' if r['success'] else r['reason'][:100]), flush=True)
    k = sum(r['success'] for r in runs)
    lo, hi = wilson(k, len(runs))
    classes = collections.Counter(reason_class(r['reason']) for r in runs if not r['success'])
    summary = {'missions': len(runs), 'succeeded': k, 'success_rate': k / len(runs) if runs else None,
               'wilson95': [round(lo, 4), round(hi, 4)], 'collisions': sum(r['collisions'] for r in runs),
               'missions_with_contact': [r['mission'] for r in runs if r['collisions']],
               'failure_classes': dict(classes), 'localization': a.localization, 'runs': runs}
    with open(os.path.join(a.out, 'soak.json'), 'w') as f:
        json.dump(summary, f, indent=1)
    print('%d/%d succeeded (95%% interval %.3f-%.3f), %d contacts; failures: %s; wrote %s/soak.json'
          % (k, len(runs), lo, hi, summary['collisions'], dict(classes) or 'none', a.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
