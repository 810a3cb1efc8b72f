#!/usr/bin/env python3
"""A seeded field of unmodeled obstacles for the whole system (the random-field test and
bench/random_fields.py): a walled concrete lot 60 x 30 ft that long-term memory knows empty, a
start on its west side and a goal on its east side, and N traffic cones (0.6 ft radius, 3 ft
tall, so that the sonar ring at 2.5 ft sees them) that only the simulator holds, scattered
between them. Cones stand at least --gap ft apart centre to centre and clear of the start and the
goal, so the field can always be crossed by the 3 ft robot; where they stand is the seed's alone.

Writes, in OUT: field_<seed>.yaml (the map AuRA gets: the empty lot), w_field_<seed>.yaml (the
world: map + cones + start + goal) and truth_<seed>.yaml (the lot with the cones as mapped
obstacles: what the exact optimum is planned on).

  random_field.py SEED OUT [--cones N] [--gap FT] [--groups K]

With --groups K the field holds K groups of three discs of 0.3-0.8 m radius standing within 2 m
of each other beside the route (clutter a robot passes close by) instead of the cones.
"""
import argparse
import math
import os
import random

W, H = 60.0, 30.0          # ft
START, GOAL = (4.0, 15.0), (56.0, 15.0)
CONE_R, CONE_H = 0.6, 3.0  # ft


def cones(seed, n=8, gap=7.0, clear=6.0, tries=20000):
    """n cone centres (ft) in x 12..48, y 3..27, pairwise >= gap apart, >= clear from start/goal."""
    rng = random.Random(seed)
    out = []
    for _ in range(tries):
        if len(out) == n:
            break
        p = (rng.uniform(12.0, 48.0), rng.uniform(3.0, 27.0))
        if any(math.hypot(p[0] - q[0], p[1] - q[1]) < gap for q in out):
            continue
        if min(math.hypot(p[0] - s[0], p[1] - s[1]) for s in (START, GOAL)) < clear:
            continue
        out.append(p)
    if len(out) < n:
        raise SystemExit('random_field: only %d of %d cones fit with gap %.1f ft (seed %d)' % (len(out), n, gap, seed))
    return out


def clusters(seed, groups=3, per=3, tries=20000):
    """Discs in small groups beside the route (the start-goal line, y = 15 ft): `groups` group
    centres 5-9 ft to one side or the other of it, one in each of `groups` equal stretches of
    x 14-46 ft, about its middle; in each, `per`
    discs of 1-2.6 ft radius (0.3-0.8 m) whose centres are within 3.3 ft (1 m) of the group's, so
    that they stand within 2 m of each other, not overlapping. (x, y, r) in ft."""
    rng = random.Random(seed)
    centres, discs = [], []
    for _ in range(tries):
        if len(centres) == groups:
            break
        stretch = 32.0 / groups
        c = (14.0 + (len(centres) + 0.5) * stretch + rng.uniform(-0.15, 0.15) * stretch,
             15.0 + rng.choice((-1, 1)) * rng.uniform(5.0, 9.0))
        group = []
        for _ in range(200):
            if len(group) == per:
                break
            a, d, r = rng.uniform(0, 2 * math.pi), rng.uniform(0.0, 3.3), rng.uniform(1.0, 2.6)
            p = (c[0] + d * math.cos(a), c[1] + d * math.sin(a), r)
            if not (r + 0.5 <= p[1] <= H - r - 0.5):
                continue
            if any(math.hypot(p[0] - q[0], p[1] - q[1]) < p[2] + q[2] + 0.3 for q in group):
                continue
            group.append(p)
        if len(group) == per:
            centres.append(c)
            discs += group
    if len(centres) < groups:
        raise SystemExit('random_field: only %d of %d groups fit (seed %d)' % (len(centres), groups, seed))
    return discs


def polygon(c, r, sides=12):
    """A regular polygon circumscribing the circle (c, r): the cone as a mapped obstacle."""
    R = r / math.cos(math.pi / sides)
    return [[round(c[0] + R * math.cos(2 * math.pi * k / sides), 4), round(c[1] + R * math.sin(2 * math.pi * k / sides), 4)]
            for k in range(sides)]


def write(seed, out, n=8, gap=7.0, groups=0):
    """The field of `n` cones, or with `groups` > 0, of discs in groups beside the route."""
    os.makedirs(out, exist_ok=True)
    ds = clusters(seed, groups) if groups > 0 else [(x, y, CONE_R) for x, y in cones(seed, n, gap)]
    n = len(ds)
    lot = ('units: feet\nframe_id: map\nborder: [[0, 0], [%g, 0], [%g, %g], [0, %g]]\n' % (W, W, H, H))
    tail = 'terrain:\n  default: parking\nrobot: {radius: 1.5, margin: 0.5}\n'
    field = os.path.join(out, 'field_%d.yaml' % seed)
    with open(field, 'w') as f:
        f.write('# A walled parking lot that long-term memory knows empty (tools/random_field.py, seed %d).\n' % seed)
        f.write('name: field_%d\n' % seed + lot + 'obstacles: []\n' + tail)
    truth = os.path.join(out, 'truth_%d.yaml' % seed)
    with open(truth, 'w') as f:
        f.write('# The same lot with its %d cones mapped: what the exact optimum is planned on.\n' % n)
        f.write('name: truth_%d\n' % seed + lot + 'obstacles:\n')
        for i, (x, y, r) in enumerate(ds):
            f.write('  - {name: cone_%d, polygon: %s, height: %g}\n' % (i, polygon((x, y), r), CONE_H))
        f.write(tail)
    world = os.path.join(out, 'w_field_%d.yaml' % seed)
    with open(world, 'w') as f:
        f.write('# %d %s nobody mapped, seed %d (tools/random_field.py).\n' % (
            n, 'discs in %d groups beside the route' % groups if groups > 0 else 'cones', seed))
        f.write('map: field_%d.yaml\nunits: feet\nborder: wall\n' % seed)
        f.write('robot_start: {x: %g, y: %g, yaw_deg: 0.0}\ngoal: {x: %g, y: %g}\nunmodeled_obstacles:\n' % (START + GOAL))
        for i, (x, y, r) in enumerate(ds):
            f.write('  - {name: cone_%d, shape: circle, center: [%.3f, %.3f], radius: %g, height: %g}\n' % (i, x, y, round(r, 3), CONE_H))
    return world, truth


def main():
    ap = argparse.ArgumentParser(description='a seeded field of unmodeled cones')
    ap.add_argument('seed', type=int)
    ap.add_argument('out')
    ap.add_argument('--cones', type=int, default=8)
    ap.add_argument('--gap', type=float, default=7.0, help='ft between cone centres, at least')
    ap.add_argument('--groups', type=int, default=0,
                    help='instead of cones: this many groups of three discs (0.3-0.8 m) beside the route')
    a = ap.parse_args()
    world, truth = write(a.seed, a.out, a.cones, a.gap, a.groups)
    print(world)
    print(truth)


if __name__ == '__main__':
    main()
