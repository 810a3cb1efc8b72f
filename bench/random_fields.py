#!/usr/bin/env python3
"""A batch of seeded random fields (tools/random_field.py): for each seed, the whole
system crosses a walled lot strewn with cones it has no map of (`./aura scenario`, lockstep,
ground-truth localization), and the run is set beside the global plan and the exact optimum
(the navigator's exact interval search over the lot with the cones mapped, `aura_plan --funnel`).

  bench/random_fields.py [--seeds 1-20] [--cones 8] [--out DIR] [--timeout 1500] [--jobs 1] [--free-running RTF]

Prints one line per run and the figures: success rate, collisions, mean time to goal
(simulated), path length against the plan's and the optimum's, replans and local
reorientations per mission, and the wall time a mission takes. Writes DIR/summary.json.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, 'tools'))
import random_field  # noqa: E402

FT = 0.3048


def seeds(text):
    out = []
    for part in text.split(','):
        a, _, b = part.partition('-')
        out += list(range(int(a), int(b) + 1)) if b else [int(a)]
    return out


def optimum(truth):
    """Length (m) of the exact shortest path for the grown robot over the lot with its cones."""
    js = truth + '.plan.json'
    p = subprocess.run([os.path.join(ROOT, 'devel', 'lib', 'aura_navigator', 'aura_plan'), truth,
                        '--start', str(random_field.START[0]), str(random_field.START[1]),
                        '--goal', str(random_field.GOAL[0]), str(random_field.GOAL[1]), '--funnel', '--json', js],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None
    with open(js) as f:
        return json.load(f).get('length_m')


def one(seed, a):
    d = os.path.join(a.out, 'seed_%d' % seed)
    world, truth = random_field.write(seed, d, a.cones, a.gap)
    t0 = time.time()
    # The runner needs the workspace's environment (its Python modules, its packages).
    p = subprocess.run(['bash', '-c', 'source "$0/devel/setup.bash" && exec /usr/bin/python3 "$0/tools/scenario.py" "$@"', ROOT,
                        world, '--out', d, '--quiet', '--timeout', str(a.timeout), '--seed', str(seed),
                        '--localization', 'ground_truth'] +
                       (['--free-running', str(a.free_running)] if a.free_running is not None else []),
                       capture_output=True, text=True)
    wall = time.time() - t0
    try:
        with open(os.path.join(d, 'result.json')) as f:
            r = json.load(f)
    except (OSError, ValueError):
        r = {'success': False, 'reason': 'no result.json (exit %d): %s' % (p.returncode, p.stderr[-300:]), 'collisions': -1}
    r['seed'] = seed
    r['mission_wall_s'] = wall
    r['optimum_m'] = optimum(truth)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--seeds', default='1-20')
    ap.add_argument('--cones', type=int, default=8)
    ap.add_argument('--gap', type=float, default=7.0)
    ap.add_argument('--timeout', type=float, default=1500.0)
    ap.add_argument('--out', default='/tmp/aura_random_fields')
    ap.add_argument('--jobs', type=int, default=1, help='missions at once (each has its own master)')
    ap.add_argument('--free-running', type=float, default=None, metavar='RTF',
                    help='without the lockstep, the simulator at RTF times real time (as on the robot)')
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    runs = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        for r in ex.map(lambda s: one(s, a), seeds(a.seeds)):
            runs.append(r)
            print('seed %3d  %-7s %6.0f s sim %5.0f s wall  %5.1f m (plan %5.1f, optimum %s)  collisions %d  replans %d  local %d  %s'
                  % (r['seed'], 'ok' if r.get('success') else 'FAILED', r.get('sim_time_s', 0), r['mission_wall_s'],
                     r.get('path_length_m', 0), r.get('planned_length_m', 0),
                     '%5.1f' % r['optimum_m'] if r.get('optimum_m') else '  ?  ', r.get('collisions', -1), r.get('replans', 0),
                     r.get('local_reorientations', 0), '' if r.get('success') else r.get('reason', '')[:120]), flush=True)
    ok = [r for r in runs if r.get('success')]
    summary = {
        'runs': len(runs), 'successes': len(ok), 'success_rate': len(ok) / max(1, len(runs)),
        'collisions': sum(max(0, r.get('collisions', 0)) for r in runs),
        'runs_with_collisions': sum(1 for r in runs if r.get('collisions', 0) != 0),
        'mean_sim_time_to_goal_s': statistics.mean(r['sim_time_s'] for r in ok) if ok else None,
        'mean_path_over_plan': statistics.mean(r['path_length_m'] / r['planned_length_m'] for r in ok if r.get('planned_length_m')) if ok else None,
        'mean_path_over_optimum': statistics.mean(r['path_length_m'] / r['optimum_m'] for r in ok if r.get('optimum_m')) if ok else None,
        'mean_replans': statistics.mean(r.get('replans', 0) for r in runs) if runs else None,
        'mean_local_reorientations': statistics.mean(r.get('local_reorientations', 0) for r in runs) if runs else None,
        'mean_mission_wall_s': statistics.mean(r['mission_wall_s'] for r in runs) if runs else None,
        'cones': a.cones, 'gap_ft': a.gap, 'free_running_rtf': a.free_running, 'runs_detail': runs,
    }
    with open(os.path.join(a.out, 'summary.json'), 'w') as f:
        json.dump(summary, f, indent=1)
    print('%d/%d succeeded (%.0f%%), %d collisions in %d runs; to goal %.0f s simulated on average; path %.3fx the plan, '
          '%.3fx the optimum; %.2f replans and %.2f local reorientations per mission; %.0f s wall per mission'
          % (len(ok), len(runs), 100.0 * summary['success_rate'], summary['collisions'], summary['runs_with_collisions'],
             summary['mean_sim_time_to_goal_s'] or 0, summary['mean_path_over_plan'] or 0, summary['mean_path_over_optimum'] or 0,
             summary['mean_replans'] or 0, summary['mean_local_reorientations'] or 0, summary['mean_mission_wall_s'] or 0))
    return 0 if summary['success_rate'] >= 0.95 and summary['collisions'] == 0 else 1


if __name__ == '__main__':
    sys.exit(main())
