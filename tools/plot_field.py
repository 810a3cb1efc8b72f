#!/usr/bin/env python3
"""Draws a motor-schema field written by aura_field (`./aura field`): arrows of the summed,
bounded velocity (capped at 2.0 normal-velocity units for display, L2360; red where an
obstacle's "infinite" push decides), obstacles (radius filled, sphere of influence dashed),
paths (centreline and width), goals, and the point robot's trajectory.
  tools/plot_field.py FIELD.json OUT.png"""
import json
import sys

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402


def main():
    d = json.load(open(sys.argv[1]))
    fig, ax = plt.subplots(figsize=(8, 8))
    x0, x1, y0, y1 = d['area']
    for a in d['paths']:
        ax0, ay0, bx, by, w = a
        dx, dy = bx - ax0, by - ay0
        n = (dx * dx + dy * dy) ** 0.5 or 1.0
        nx, ny = -dy / n * w / 2, dx / n * w / 2
        ax.add_patch(Polygon([(ax0 + nx, ay0 + ny), (bx + nx, by + ny), (bx - nx, by - ny), (ax0 - nx, ay0 - ny)],
                             closed=True, color='#c8d7ee', alpha=0.6, lw=0))
        ax.plot([ax0, bx], [ay0, by], '--', color='#4a6fa5', lw=0.8)
    for cx, cy, r, s in d['obstacles']:
        ax.add_patch(Circle((cx, cy), r, color='#555555'))
        if s > 0:
            ax.add_patch(Circle((cx, cy), s, fill=False, ls='--', color='#888888', lw=0.8))
    xs = [a[0] for a in d['arrows']]
    ys = [a[1] for a in d['arrows']]
    us = [a[2] for a in d['arrows']]
    vs = [a[3] for a in d['arrows']]
    colours = ['#cc2222' if a[4] else '#222222' for a in d['arrows']]
    step = (x1 - x0) / max(1, len(set(xs)) - 1)
    ax.quiver(xs, ys, us, vs, color=colours, angles='xy', scale_units='xy', scale=2.0 / (0.9 * step), width=0.002)
    for gx, gy in d['goals']:
        ax.plot([gx], [gy], '*', color='#d4a017', ms=16, mec='black')
    t = d.get('trajectory', [])
    if t:
        ax.plot([p[0] for p in t], [p[1] for p in t], '-', color='#1f9e3a', lw=2, label='point robot, %d steps' % (len(t) - 1))
        ax.plot([t[0][0]], [t[0][1]], 'o', color='#1f9e3a')
        ax.legend(loc='lower right', fontsize=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect('equal')
    ax.set_title(d.get('title') or ' + '.join(d['schemas']), fontsize=10)
    ax.set_xlabel('x (%s)' % d['units'])
    ax.set_ylabel('y (%s)' % d['units'])
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == '__main__':
    main()
