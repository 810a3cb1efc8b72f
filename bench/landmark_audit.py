#!/usr/bin/python3
"""The landmark finder's identifications against the truth, from a recorded run:
    ./aura scenario WORLD --record RUN.bag ...      then      bench/landmark_audit.py RUN.bag WORLD
For every identification on aura/landmarks/identified the true bearing (Class I, II), range
(Class II) or ground line (Class III) is computed from the simulator's true pose at the frame's
instant and the landmark's place in the world (landmark_offsets included), and set against what
was reported and its tolerance. Prints, per landmark and per class, how many came in, the
errors (median, 95th percentile, max) and the share inside the stated tolerance; and the spatial
uncertainty map's containment of the true pose over the run, with the frames just before it was
lost. An identification outside its tolerance is what can take the truth out of the map."""
import argparse
import collections
import json
import math
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))


def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(math.ceil(q * len(v))) - 1)] if v else float('nan')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('bag')
    ap.add_argument('world')
    ap.add_argument('--worst', type=int, default=8, help='list this many of the worst identifications')
    a = ap.parse_args()
    import rosbag
    tool = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_map_tool')
    w = json.loads(subprocess.run([tool, 'dump', a.world], capture_output=True, text=True, check=True).stdout)
    lms = {l['name']: l for l in w['map']['landmarks']}
    truth, ids, sums = {}, [], []
    for topic, m, _ in rosbag.Bag(a.bag).read_messages(topics=['/drv_sim/ground_truth', '/aura/landmarks/identified',
                                                                '/aura/sum']):
        t = round(m.header.stamp.to_sec(), 3)
        if topic == '/drv_sim/ground_truth':
            q = m.pose.pose.orientation
            truth[t] = (m.pose.pose.position.x, m.pose.pose.position.y, 2 * math.atan2(q.z, q.w))
        elif topic == '/aura/landmarks/identified':
            ids.append(m)
        else:
            sums.append(m)
    errs = collections.defaultdict(list)
    worst = []
    for frame in ids:
        t = round(frame.header.stamp.to_sec(), 3)
        if t not in truth:
            continue
        x, y, h = truth[t]
        for i in frame.identified:
            lm = lms.get(i.landmark)
            if lm is None:
                continue
            sx = x + math.cos(h) * i.sensor.x - math.sin(h) * i.sensor.y
            sy = y + math.sin(h) * i.sensor.x + math.cos(h) * i.sensor.y
            if i.uncertainty_class == 3:
                (ax, ay), (bx, by) = lm['segment']
                d = math.hypot(bx - ax, by - ay)
                nx, ny = -(by - ay) / d, (bx - ax) / d
                true_d = nx * (sx - ax) + ny * (sy - ay)
                true_a = math.remainder(math.atan2(by - ay, bx - ax) - h, math.pi)
                e_d = i.line_distance - true_d
                e_a = math.remainder(i.line_angle - true_a, math.pi)
                errs[(i.landmark, 'distance')].append((abs(e_d), abs(e_d) <= i.line_distance_tolerance))
                errs[(i.landmark, 'angle')].append((abs(math.degrees(e_a)), abs(e_a) <= i.line_angle_tolerance))
                worst.append((abs(e_d) / max(i.line_distance_tolerance, 1e-9), t, i.landmark, 'distance %.3f m, tol %.3f' % (e_d, i.line_distance_tolerance)))
                worst.append((abs(e_a) / max(i.line_angle_tolerance, 1e-9), t, i.landmark, 'angle %.2f deg, tol %.2f' % (math.degrees(e_a), math.degrees(i.line_angle_tolerance))))
            else:
                lx, ly = lm['position']
                true_b = math.atan2(ly - sy, lx - sx) - h
                e_b = math.remainder(i.bearing - true_b, 2 * math.pi)
                errs[(i.landmark, 'bearing')].append((abs(math.degrees(e_b)), abs(e_b) <= i.bearing_tolerance))
                worst.append((abs(e_b) / max(i.bearing_tolerance, 1e-9), t, i.landmark, 'bearing %.2f deg, tol %.2f' % (math.degrees(e_b), math.degrees(i.bearing_tolerance))))
                if i.range_max > 0:
                    r = math.hypot(lx - sx, ly - sy)
                    inside = i.range_min <= r <= i.range_max
                    e_r = 0.0 if inside else min(abs(r - i.range_min), abs(r - i.range_max))
                    errs[(i.landmark, 'range')].append((e_r, inside))
                    worst.append((0.0 if inside else 1.0 + e_r, t, i.landmark, 'range %.2f not in [%.2f, %.2f]' % (r, i.range_min, i.range_max)))
    print('%-22s %-9s %6s %9s %9s %9s %8s' % ('landmark', 'quantity', 'n', 'median', 'p95', 'max', 'in tol'))
    by_kind = collections.defaultdict(list)
    for (name, kind), v in sorted(errs.items()):
        e = [x[0] for x in v]
        by_kind[kind] += v
        print('%-22s %-9s %6d %9.3f %9.3f %9.3f %7.1f%%' % (name, kind, len(v), pct(e, 0.5), pct(e, 0.95), max(e),
                                                        100.0 * sum(x[1] for x in v) / len(v)))
    print('(bearing and angle in degrees, distance and range in metres)')
    for kind, v in sorted(by_kind.items()):
        print('all %-9s n=%d, %.1f%% inside the tolerance' % (kind, len(v), 100.0 * sum(x[1] for x in v) / len(v)))
    print('worst identifications (error / tolerance):')
    for r, t, name, what in sorted(worst, reverse=True)[:a.worst]:
        print('  %6.2f  t=%.1f  %s: %s' % (r, t, name, what))
    # Containment of the true pose by the map over the run.
    held = []
    for m in sums:
        t = round(m.header.stamp.to_sec(), 3)
        if t not in truth:
            continue
        x, y, h = truth[t]
        poly = [(p.x, p.y) for p in m.polygon]
        inside = all((poly[(k + 1) % len(poly)][0] - poly[k][0]) * (y - poly[k][1]) -
                     (poly[(k + 1) % len(poly)][1] - poly[k][1]) * (x - poly[k][0]) >= -1e-6 for k in range(len(poly)))
        off = math.remainder(h - m.heading, 2 * math.pi)
        held.append((t, inside, -m.cw_limit - 1e-6 <= off <= m.ccw_limit + 1e-6))
    if held:
        print('map held the true position %.1f%%, heading %.1f%%, both %.1f%% of %d ticks' % (
            100.0 * sum(h[1] for h in held) / len(held), 100.0 * sum(h[2] for h in held) / len(held),
            100.0 * sum(h[1] and h[2] for h in held) / len(held), len(held)))
        first = next((h for h in held if not (h[1] and h[2])), None)
        if first:
            print('first lost at t=%.1f (position %s, heading %s)' % (first[0], 'held' if first[1] else 'OUT', 'held' if first[2] else 'OUT'))


if __name__ == '__main__':
    sys.exit(main())
