#!/usr/bin/env python3
"""The exact optimum of the GRC demo mission, for the figures of docs/pilot.md: the shortest path for
the grown robot (r + m) from the world's start to its goal that keeps off grass (impassable after
rain, L1066), off the buildings, lampposts and hydrant of the map, and off the cones and the bench
only the world holds. Built as a single-terrain map (the grass regions become obstacles, the
world's unmodeled obstacles mapped, 12-gons round the cones) so that the navigator's exact
interval search (`aura_plan --funnel`) gives the Euclidean optimum.

  bench/grc_optimum.py [WORLD] [--out DIR]     (prints the optimum's length in m)
"""
import argparse
import json
import math
import os
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('world', nargs='?', default=os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds', 'grc_mission.yaml'))
    ap.add_argument('--out', default='/tmp/aura_grc_optimum')
    a = ap.parse_args()
    with open(a.world) as f:
        w = yaml.safe_load(f)
    map_path = os.path.normpath(os.path.join(os.path.dirname(a.world), w['map']))
    with open(map_path) as f:
        m = yaml.safe_load(f)
    if m.get('units') != 'feet' or w.get('units') != 'feet':
        raise SystemExit('grc_optimum: the map and the world must both be in feet')
    obstacles = list(m.get('obstacles') or [])
    for r in (m.get('terrain') or {}).get('regions') or []:
        if r['type'] == 'grass':
            obstacles.append({'name': r['name'], 'polygon': r['polygon'], 'height': 0.1})
    for u in w.get('unmodeled_obstacles') or []:
        if u.get('shape') == 'circle':
            R = u['radius'] / math.cos(math.pi / 12)
            poly = [[u['center'][0] + R * math.cos(2 * math.pi * k / 12), u['center'][1] + R * math.sin(2 * math.pi * k / 12)]
                    for k in range(12)]
        else:
            poly = u['polygon']
        obstacles.append({'name': u['name'], 'polygon': poly, 'height': u.get('height', 1.0)})
    truth = {'name': m['name'] + '_truth', 'units': 'feet', 'frame_id': m.get('frame_id', 'map'), 'border': m['border'],
             'obstacles': obstacles, 'terrain': {'default': (m.get('terrain') or {}).get('default', 'concrete')},
             'robot': m.get('robot', {'radius': 1.5, 'margin': 0.5})}
    os.makedirs(a.out, exist_ok=True)
    tpath = os.path.join(a.out, 'truth.yaml')
    with open(tpath, 'w') as f:
        yaml.safe_dump(truth, f, sort_keys=False)
    js = os.path.join(a.out, 'optimum.json')
    s, g = w['robot_start'], w['goal']
    p = subprocess.run([os.path.join(ROOT, 'devel', 'lib', 'aura_navigator', 'aura_plan'), tpath, '--start', str(s['x']), str(s['y']),
                        '--goal', str(g['x']), str(g['y']), '--funnel', '--json', js], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit('grc_optimum: aura_plan failed:\n' + p.stdout + p.stderr)
    with open(js) as f:
        r = json.load(f)
    print('%.3f' % r['length_m'])
    return 0


if __name__ == '__main__':
    sys.exit(main())
