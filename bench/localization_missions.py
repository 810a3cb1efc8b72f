#!/usr/bin/python3
"""Localization over seeded missions: each world and seed driven twice through the scenario
runner, once localizing with the landmark finder and the uncertainty manager (--localization
aura) and once on the encoders alone (--localization odometry), one mission at a time. Prints a
row per mission (success, the belief's position and heading error against the truth as the
median and 95th percentile of its 1 Hz samples, the share of samples the uncertainty map held
the true pose) and, per mode, the figures over every sample of every mission (each mission's
localization.csv, pooled) beside the worst mission's.
    bench/localization_missions.py [--worlds W ...] [--seeds 1-10] [--out DIR] [--modes aura odometry]
The default is the GRC demo mission (grass impassable) with seeds 1 to 10."""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
GRC = os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds', 'grc_mission.yaml')


def seeds(text):
    a, _, b = text.partition('-')
    return list(range(int(a), int(b or a) + 1))


def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(math.ceil(q * len(v))) - 1)] if v else float('nan')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--worlds', nargs='+', default=[GRC])
    ap.add_argument('--seeds', type=seeds, default=seeds('1-10'))
    ap.add_argument('--modes', nargs='+', default=['aura', 'odometry'])
    ap.add_argument('--out', default='/tmp/aura_localization_bench')
    ap.add_argument('--timeout', default='4000')
    a = ap.parse_args()
    rows = []
    print('%-16s %4s %-9s %7s %9s %8s %8s %8s %8s %7s %7s %6s' % (
        'world', 'seed', 'mode', 'success', 'final m', 'pos p50', 'pos p95', 'head p50', 'head p95', 'held', 'fixes', 'wall s'))
    for world in a.worlds:
        extra = ['--impassable', 'grass'] if os.path.basename(world) == 'grc_mission.yaml' else []
        for seed in a.seeds:
            for mode in a.modes:
                out = os.path.join(a.out, '%s_%d_%s' % (os.path.splitext(os.path.basename(world))[0], seed, mode))
                t0 = time.monotonic()
                subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'tools', 'scenario.py'), world, '--seed', str(seed),
                                '--localization', mode, '--timeout', a.timeout, '--out', out, '--quiet'] + extra,
                               capture_output=True, text=True)
                try:
                    with open(os.path.join(out, 'result.json')) as f:
                        r = json.load(f)
                except (OSError, ValueError):
                    r = {'success': False, 'reason': 'no result'}
                r['_world'], r['_mode'], r['_seed'], r['_out'] = os.path.basename(world), mode, seed, out
                rows.append(r)
                le, he = r.get('localization_error_m') or {}, r.get('heading_error_deg') or {}
                print('%-16s %4d %-9s %7s %9.3f %8.3f %8.3f %8.2f %8.2f %7s %7s %6.0f' % (
                    os.path.basename(world)[:16], seed, mode, r.get('success'), r.get('final_error_m', float('nan')),
                    le.get('median', float('nan')), le.get('p95', float('nan')), he.get('median', float('nan')),
                    he.get('p95', float('nan')), r.get('sum_containment', '-'), r.get('landmark_fixes', '-'),
                    time.monotonic() - t0), flush=True)
    print()
    for mode in a.modes:
        rs = [r for r in rows if r['_mode'] == mode]
        # Every 1 Hz sample of every mission counts once: a long mission weighs more than a
        # short one, as its time does.
        pos, head, held = [], [], []
        for r in rs:
            try:
                with open(os.path.join(r['_out'], 'localization.csv')) as f:
                    for row in csv.DictReader(f):
                        pos.append(float(row['error_m']))
                        head.append(float(row['heading_error_deg']))
                        if row['held']:
                            held.append(int(row['held']))
            except OSError:
                pass
        p95 = [r['localization_error_m']['p95'] for r in rs if r.get('localization_error_m')]
        h95 = [r['heading_error_deg']['p95'] for r in rs if r.get('heading_error_deg')]
        mh = [r['sum_containment'] for r in rs if 'sum_containment' in r]
        print('%s: %d/%d succeeded; %d samples; position error median %.3f m, p95 %.3f m (worst mission p95 %.3f m); '
              'heading error median %.2f deg, p95 %.2f deg (worst mission %.2f deg)%s' % (
                  mode, sum(bool(r.get('success')) for r in rs), len(rs), len(pos), pct(pos, 0.5), pct(pos, 0.95),
                  max(p95 or [float('nan')]), pct(head, 0.5), pct(head, 0.95), max(h95 or [float('nan')]),
                  '; containment %.4f (worst mission %.4f)' % (sum(held) / float(len(held)), min(mh)) if held else ''))
    with open(os.path.join(a.out, 'summary.json'), 'w') as f:
        json.dump(rows, f, indent=1)
    print('wrote %s/summary.json' % a.out)


if __name__ == '__main__':
    sys.exit(main())
