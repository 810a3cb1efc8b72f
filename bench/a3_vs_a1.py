#!/usr/bin/env python3
"""How often A*-3's improved path is cheaper than A*-1's on one map (the text's finding, L4340 and
L4355: in every case but one A*-3 was equal or cheaper, cheaper in three, by 8%, 7% and 2%), over
random start/goal pairs that both plan.

  bench/a3_vs_a1.py [MAP] [--queries 40] [--seed 1] [--corner extend]
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('map', nargs='?', default=os.path.join(ROOT, 'maps', 'table6_indoor.yaml'))
    ap.add_argument('--queries', type=int, default=40)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--corner', default='extend', choices=['arc', 'extend', 'chop'])
    a = ap.parse_args()
    with open(a.map) as f:
        m = yaml.safe_load(f)
    xs, ys = [p[0] for p in m['border']], [p[1] for p in m['border']]
    rng = random.Random(a.seed)
    js = os.path.join(tempfile.mkdtemp(prefix='aura_a3_'), 'plan.json')
    res, tries = [], 0
    while len(res) < a.queries and tries < 100 * a.queries:
        tries += 1
        s = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
        g = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
        cost = {}
        for search in ('a1', 'a3'):
            p = subprocess.run([os.path.join(ROOT, 'devel', 'lib', 'aura_navigator', 'aura_plan'), a.map, '--start', str(s[0]),
                                str(s[1]), '--goal', str(g[0]), str(g[1]), '--search', search, '--corner', a.corner, '--json', js],
                               capture_output=True, text=True)
            if p.returncode != 0:
                break
            with open(js) as f:
                cost[search] = json.load(f)['cost']
        if len(cost) == 2:
            res.append(cost)
    cheaper = [r for r in res if r['a3'] < r['a1'] * (1 - 1e-6)]
    dearer = [r for r in res if r['a3'] > r['a1'] * (1 + 1e-6)]
    print('%s, %s corners, %d queries: A*-3 improved cheaper than A*-1 improved in %d (by %s %%), dearer in %d, equal in %d'
          % (os.path.basename(a.map), a.corner, len(res), len(cheaper),
             ', '.join('%.1f' % (100 * (1 - r['a3'] / r['a1'])) for r in cheaper) or '-', len(dearer),
             len(res) - len(cheaper) - len(dearer)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
