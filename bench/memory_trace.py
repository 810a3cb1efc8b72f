#!/usr/bin/env python3
"""Memory over a long mission: the GRC demo mission driven back and forth (the scenario runner's
--laps) for about two hours of simulated time, every node's resident memory sampled each 60 s
simulated (--memory-trace), and per node: its memory after the first lap, at the end, the most
it held, and its growth over the run after the first lap (a least-squares slope, MB per hour).

  bench/memory_trace.py [--world WORLD] [--laps N] [--localization aura|odometry|ground_truth]
                        [--out DIR] [--summarize]

Writes DIR/memory.csv (the samples), DIR/memory_summary.json and the run's own files.
"""
import argparse
import collections
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))


def slope(points):
    """Least-squares slope of (t, y) points; 0 for fewer than two distinct t."""
    n = len(points)
    if n < 2:
        return 0.0
    mt = sum(t for t, _ in points) / n
    my = sum(y for _, y in points) / n
    var = sum((t - mt) ** 2 for t, _ in points)
    return sum((t - mt) * (y - my) for t, y in points) / var if var > 0 else 0.0


def summarize(path, warm_s, half_s):
    by_node = collections.defaultdict(list)
    with open(path) as f:
        for row in csv.DictReader(f):
            by_node[row['node']].append((float(row['t_s']), int(row['rss_kb']) / 1024.0))
    out = {}
    for node, pts in sorted(by_node.items()):
        warm = [p for p in pts if p[0] >= warm_s] or pts
        late = [p for p in pts if p[0] >= half_s] or pts
        # Bounded buffers (the simulator's drawn paths: 10,000 poses) fill over the first hour:
        # the second half of the run says whether anything grows without bound.
        out[node] = {'samples': len(pts), 'after_first_lap_mb': round(warm[0][1], 1), 'end_mb': round(pts[-1][1], 1),
                     'max_mb': round(max(y for _, y in pts), 1),
                     'growth_after_first_lap_mb_per_h': round(slope(warm) * 3600.0, 2),
                     'growth_second_half_mb_per_h': round(slope(late) * 3600.0, 2)}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--world', default=os.path.join(ROOT, 'src/aura_drv_sim/worlds/grc_mission.yaml'))
    ap.add_argument('--laps', type=int, default=11, help='laps of the mission (11 of the GRC demo: ~2 h simulated)')
    ap.add_argument('--localization', default='aura', choices=['aura', 'odometry', 'ground_truth'])
    ap.add_argument('--out', default='memory_trace_out')
    ap.add_argument('--summarize', action='store_true', help='only summarize the run already in --out')
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    env = dict(os.environ, PATH='/usr/bin:' + os.environ.get('PATH', ''))
    cmd = ['/usr/bin/python3', os.path.join(ROOT, 'tools', 'scenario.py'), a.world, '--laps', str(a.laps), '--memory-trace',
           '--localization', a.localization, '--timeout', str(1500 * a.laps), '--wall-limit', str(600 * a.laps),
           '--out', out, '--quiet']
    # In the workspace's environment (devel/setup.bash), wherever this is run from.
    rc = 0 if a.summarize else subprocess.call(['bash', '-c', 'source "$0"/devel/setup.bash && exec "$@"', ROOT] + cmd, env=env)
    with open(os.path.join(out, 'result.json')) as f:
        r = json.load(f)
    # The first lap's end: the nodes have met everything the mission shows them once.
    ends = r.get('lap_ends_s') or []
    warm = ends[0] if ends else 0.1 * r['sim_time_s']
    nodes = summarize(os.path.join(out, 'memory.csv'), warm, 0.5 * r['sim_time_s'])
    summary = {'success': r['success'], 'reason': r['reason'], 'sim_time_s': r['sim_time_s'],
               'wall_time_s': r['wall_time_s'], 'laps': r.get('laps'), 'laps_completed': r.get('laps_completed'),
               'collisions': r['collisions'], 'warm_from_s': warm, 'nodes': nodes}
    with open(os.path.join(out, 'memory_summary.json'), 'w') as f:
        json.dump(summary, f, indent=1)
    print('%s: %s, %.0f s simulated, %d of %s laps, %d contacts' % (
        'success' if r['success'] else 'FAILURE', r['reason'], r['sim_time_s'], r.get('laps_completed') or 0,
        r.get('laps'), r['collisions']))
    print('%-24s %8s %8s %8s %14s %14s' % ('node', 'lap 1 MB', 'end MB', 'max MB', 'MB/h after 1', 'MB/h 2nd half'))
    for node, v in nodes.items():
        print('%-24s %8.1f %8.1f %8.1f %14.2f %14.2f' % (node, v['after_first_lap_mb'], v['end_mb'], v['max_mb'],
                                                         v['growth_after_first_lap_mb_per_h'], v['growth_second_half_mb_per_h']))
    return rc


if __name__ == '__main__':
    sys.exit(main())
