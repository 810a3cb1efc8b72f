#!/usr/bin/env python3
"""Draws a meadow map written by `aura meadows --json`: meadows coloured by terrain (transition
zones orange, forbidden zones red), passable edges green, impassable black, ids at centroids;
with --path, the paths written by `aura plan --json` over it (raw A* dashed, final bold).
  tools/plot_meadows.py MEADOWS.json OUT.png [--path PLAN.json ...]"""
import json
import sys

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {'concrete': '#8ca6cc', 'grass': '#5cb34a', 'gravel': '#a68c66', 'parking': '#5a5a73',
           'tile': '#c0c09a', 'sidewalk': '#8ca6cc'}


def main():
    args = sys.argv[1:]
    plans = []
    while '--path' in args:
        i = args.index('--path')
        plans.append(json.load(open(args[i + 1])))
        del args[i:i + 2]
    data = json.load(open(args[0]))
    fig, ax = plt.subplots(figsize=(12, 8))
    for m in data['meadows']:
        poly = m['polygon']
        colour = '#ffbf1a' if m.get('transition_zone') else COLOURS.get(m['terrain'], '#9966b3')
        ax.fill([p[0] for p in poly], [p[1] for p in poly], color=colour, alpha=0.6, lw=0)
        for i, e in enumerate(m['edges']):
            a, b = poly[i], poly[(i + 1) % len(poly)]
            ax.plot([a[0], b[0]], [a[1], b[1]], color='#22aa33' if e['passable'] else 'black',
                    lw=0.4 if e['passable'] else 1.0)
        if len(data['meadows']) <= 200:
            cx = sum(p[0] for p in poly) / len(poly)
            cy = sum(p[1] for p in poly) / len(poly)
            ax.text(cx, cy, str(m['id']), fontsize=5, ha='center', va='center')
    for t in data.get('transition_zones', []):
        for f in t.get('forbidden_zones', []):
            ax.fill([p[0] for p in f], [p[1] for p in f], color='red', alpha=0.8, lw=0)
    for k, plan in enumerate(plans):
        colour = ['#d62728', '#1f3fbf', '#9467bd', '#111111'][k % 4]
        raw = plan.get('raw_waypoints', [])
        if raw:
            ax.plot([p[0] for p in raw], [p[1] for p in raw], '--', color=colour, lw=0.8, alpha=0.7)
        w = plan.get('waypoints', [])
        if w:
            label = '%s%s: %.1f m, cost %.1f, %d legs' % (
                plan.get('search', ''), ' funnel' if plan.get('funnel') else (' improved' if plan.get('improved') else ' raw'),
                plan['length_m'], plan['cost'], plan['legs'])
            ax.plot([p[0] for p in w], [p[1] for p in w], '-o', color=colour, lw=2.0, ms=3, label=label)
    if plans:
        ax.legend(loc='upper left', fontsize=8)
    s = data['stats']
    ax.set_title('%s: %d meadows, %d transition zones (%s corners, %s/%s), built in %.2f ms' % (
        data['map'], s['meadows'], len(data.get('transition_zones', [])), data['modes']['corner'],
        data['modes']['split'], data['modes']['victim'], data['build_ms']))
    ax.set_aspect('equal')
    ax.set_xlabel('x (m)')
    ax.set_ylabel('y (m)')
    fig.tight_layout()
    fig.savefig(args[1], dpi=110)


if __name__ == '__main__':
    main()
