#!/usr/bin/env python3
"""The scenario runner (interfaces.md section 3): the whole system on one world, headless, in
simulated time as fast as the machine allows (the simulator in lockstep with the schema manager
and with this script, so the run does not depend on the machine's load), until the goal is
reached, the mission fails, or the timeout (simulated seconds) passes. Writes OUT/result.json,
OUT/trajectory.png and OUT/localization.csv (the belief against the truth at every whole second)
and exits 0 only on success.

  tools/scenario.py WORLD [--goal X Y] [--timeout S] [--out DIR] [--rviz] [--seed N]
                    [--impassable TYPE ...] [--search a1|a3] [--record BAG] [--quiet]
                    [--localization aura|odometry|ground_truth] [--kill NODE@S ...]
                    [--laps N] [--memory-trace]

Localization: the robot's belief of where it is. `aura` (the default) is Ch. VII: the robot's
camera, encoders and map, through the landmark finder and the uncertainty manager. `odometry` is
HARV without landmarks: the start pose and the encoders, with Table 3's drift (0.30 deg/ft on
concrete) accumulating, metres off after a few tens of metres. `ground_truth`, a testing aid,
corrects map -> odom from the simulator's true pose, like ROS's fake_localization. result.json
says how far the belief was from the truth (sampled at 1 Hz simulated) and, with `aura`, how
often the uncertainty map held the true pose.

Faults: `--kill NODE@S` kills a node as a crash would, S simulated seconds into the mission,
and holds the simulation until roslaunch has it back (tools/faults.py); result.json lists each
kill under `kills`.

Coordinates are in the world file's units. Run through `./aura scenario`, which builds first."""
import argparse
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exposure  # noqa: E402
import faults  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
FT = 0.3048


def free_port():
    s = socket.socket()
    s.bind(('localhost', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def dump_world(world):
    tool = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_map_tool')
    out = subprocess.run([tool, 'dump', world], capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write(out.stdout + out.stderr)
        raise SystemExit('scenario: %s is refused (see above)' % world)
    w = json.loads(out.stdout)
    if w.get('kind') != 'world':
        raise SystemExit('scenario: %s is a %s file, not a world file: a world file names its map (map:) and '
                         'the robot\'s start (robot_start:); see interfaces.md section 2' % (world, w.get('kind', 'map')))
    return w


def fatal_in(log):
    """The last FATAL line of a run's ros.log (why a node refused to start), or ''."""
    try:
        with open(log, errors='replace') as f:
            lines = [l for l in f if '[FATAL]' in l]
    except OSError:
        return ''
    if not lines:
        return ''
    text = lines[-1].split(']: ', 1)[-1]
    return ': ' + text.replace('\x1b[0m', '').strip()


def finite(text):
    """An argparse type: a float that is a number (not nan, not inf)."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("must be a number, not '%s'" % text)
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError("must be a finite number, not '%s'" % text)
    return v


def kill_arg(text):
    """An argparse type: NODE@S, a node name and a finite instant of simulated time."""
    try:
        return faults.parse_kill(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e))


def json_safe(value):
    """`value` with every float that is not finite replaced by None: JSON has no NaN."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


# ---- geometry for the clearance figure (static world: map obstacles, walls, unmodeled obstacles)

def seg_dist(p, a, b):
    vx, vy = b[0] - a[0], b[1] - a[1]
    l2 = vx * vx + vy * vy
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / l2))
    return math.hypot(p[0] - a[0] - t * vx, p[1] - a[1] - t * vy)


def inside(p, poly):
    c = False
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if (a[1] > p[1]) != (b[1] > p[1]) and p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]):
            c = not c
    return c


def poly_dist(p, poly):
    d = min(seg_dist(p, poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly)))
    return -d if inside(p, poly) else d


def static_shapes(w):
    """(kind, shape) pairs: ('poly', ring), ('circle', (cx, cy, r)), ('wall', ring)."""
    shapes = [('poly', o['polygon']) for o in w['map'].get('obstacles', [])]
    for o in w.get('unmodeled_obstacles', []):
        if o.get('shape') == 'circle':
            shapes.append(('circle', (o['center'][0], o['center'][1], o['radius'])))
        else:
            shapes.append(('poly', o['polygon']))
    if w.get('border') == 'wall':
        shapes.append(('wall', w['map']['border']))
    return shapes


def clearance(p, shapes, radius):
    best = float('inf')
    for kind, s in shapes:
        if kind == 'circle':
            d = math.hypot(p[0] - s[0], p[1] - s[1]) - s[2]
        elif kind == 'wall':
            d = min(seg_dist(p, s[i], s[(i + 1) % len(s)]) for i in range(len(s)))
        else:
            d = poly_dist(p, s)
        best = min(best, d - radius)
    return best


# ---- the picture

def draw(path, w, meadows, truth, routes, failures, collisions, goal, result):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    sys.path.insert(0, os.path.join(ROOT, 'tools'))
    from plot_meadows import COLOURS
    fig, ax = plt.subplots(figsize=(12, 8))
    for m in meadows.get('meadows', []):
        poly = m['polygon']
        colour = '#ffbf1a' if m.get('transition_zone') else COLOURS.get(m['terrain'], '#9966b3')
        ax.fill([p[0] for p in poly], [p[1] for p in poly], color=colour, alpha=0.35, lw=0)
        ax.plot([p[0] for p in poly + poly[:1]], [p[1] for p in poly + poly[:1]], color='#888888', lw=0.2)
    b = w['map']['border']
    ax.plot([p[0] for p in b + b[:1]], [p[1] for p in b + b[:1]], color='black', lw=1.5 if w.get('border') == 'wall' else 0.6,
            ls='-' if w.get('border') == 'wall' else ':')
    for o in w['map'].get('obstacles', []):
        ax.fill([p[0] for p in o['polygon']], [p[1] for p in o['polygon']], color='#444444')
    for i, o in enumerate(w.get('unmodeled_obstacles', [])):
        lab = 'unmodeled obstacles' if i == 0 else None
        if o.get('shape') == 'circle':
            ax.add_patch(plt.Circle(o['center'], o['radius'], color='#d62728', label=lab))
        else:
            ax.fill([p[0] for p in o['polygon']], [p[1] for p in o['polygon']], color='#d62728', label=lab)
    for o in w.get('moving_obstacles', []):
        wp = o.get('waypoints', [])
        if wp:
            ax.plot([p[0] for p in wp], [p[1] for p in wp], color='#9467bd', ls=':', lw=1)
    colours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#8c564b', '#e377c2', '#17becf']
    for i, r in enumerate(routes):
        pts = [(r.legs[0].start.x, r.legs[0].start.y)] + [(l.end.x, l.end.y) for l in r.legs] if r.legs else []
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colours[i % len(colours)], ls='--', lw=1.2,
                    marker='o', ms=3, label='route %d%s' % (i, ' (replan)' if i else ''))
    if truth:
        ax.plot([p[0] for p in truth], [p[1] for p in truth], color='black', lw=1.6, label='true path')
        ax.plot(truth[0][0], truth[0][1], 'ks', ms=7)
    for i, (p, why) in enumerate(failures):
        ax.plot(p[0], p[1], 'rx', ms=12, mew=2.5, label='leg failed: replan' if i == 0 else None)
    for i, c in enumerate(collisions):
        ax.plot(c.position.x, c.position.y, 'm*', ms=14, label='collision' if i == 0 else None)
    ax.plot(goal[0], goal[1], marker='*', color='gold', mec='black', ms=16, ls='', label='goal')
    ax.set_aspect('equal')
    ax.set_xlabel('x (m)')
    ax.set_ylabel('y (m)')
    ax.set_title('%s: %s - %s; %.0f s simulated, %.1f m, %d replans, %d collisions' % (
        os.path.basename(w['source_file']), 'success' if result['success'] else 'FAILED', result['reason'],
        result['sim_time_s'], result['path_length_m'], result['replans'], result['collisions']), fontsize=9)
    ax.legend(loc='best', fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(prog='aura scenario', description=__doc__.split('\n\n')[0])
    ap.add_argument('world')
    ap.add_argument('--goal', nargs=2, type=finite, metavar=('X', 'Y'), help="in the world file's units (default: its goal)")
    ap.add_argument('--timeout', type=finite, default=3000.0, help='simulated seconds (default 3000)')
    ap.add_argument('--out', default='scenario_out')
    ap.add_argument('--rviz', action='store_true', help='watch it in rviz (real time)')
    ap.add_argument('--seed', type=int, default=0, help="the simulator's noise seed")
    ap.add_argument('--impassable', nargs='+', default=[], metavar='TYPE', help='terrain types made impassable')
    ap.add_argument('--search', default='', choices=['', 'a1', 'a3'])
    ap.add_argument('--record', default='', metavar='BAG', help='record the run with rosbag')
    ap.add_argument('--free-running', type=finite, default=None, metavar='RTF',
                    help='no lockstep: the simulator runs at RTF times real time and every node takes '
                         'its inputs as they come, as on the robot (the run then depends on the load)')
    ap.add_argument('--quiet', action='store_true', help='no progress lines')
    ap.add_argument('--localization', default='aura', choices=['aura', 'odometry', 'ground_truth'])
    ap.add_argument('--wall-limit', type=finite, default=3600.0, help='wall-clock guard, s (default 3600)')
    ap.add_argument('--goal-tolerance', type=finite, default=1.0, metavar='M',
                    help='a success reported farther than this from the goal (true pose) is a failure (default 1 m)')
    ap.add_argument('--kill', action='append', default=[], type=kill_arg, metavar='NODE@S',
                    help='kill NODE (SIGKILL) S simulated seconds after the goal is sent, holding the '
                         'simulation until roslaunch has it back; may be given more than once')
    ap.add_argument('--laps', type=int, default=1, metavar='N',
                    help='N missions in a row: to the goal, back to the start, to the goal again, ... (default 1)')
    ap.add_argument('--memory-trace', action='store_true',
                    help="write OUT/memory.csv: every node's resident memory each 60 s simulated")
    ap.add_argument('--kill-pilot-at', type=finite, default=None, metavar='S', help='the same as --kill pilot@S')
    a = ap.parse_args()
    if a.laps < 1:
        ap.error('--laps must be 1 or more, not %d' % a.laps)
    if a.kill_pilot_at is not None:
        a.kill.append(('/pilot', a.kill_pilot_at))
    a.kill.sort(key=lambda k: k[1])

    world = os.path.abspath(a.world)
    w = dump_world(world)
    k = FT if w.get('file_units') == 'feet' else 1.0
    if a.goal:
        goal = (a.goal[0] * k, a.goal[1] * k)
    elif w.get('goal'):
        goal = tuple(w['goal'])
    else:
        raise SystemExit('scenario: %s has no goal: give --goal X Y' % world)
    map_path = os.path.abspath(w['map_path'])
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    say = (lambda *_: None) if a.quiet else (lambda s: print('[scenario] ' + s, flush=True))

    port = free_port()
    env = exposure.network_env(os.environ)
    env['ROS_MASTER_URI'] = 'http://localhost:%d' % port
    env.setdefault('ROS_HOME', os.path.join(out, 'ros_home'))
    env['ROS_LOG_DIR'] = os.path.join(out, 'ros_log')
    os.environ.update({k2: env[k2] for k2 in ('ROS_MASTER_URI', 'ROS_HOME', 'ROS_LOG_DIR', 'ROS_IP', 'ROS_HOSTNAME') if k2 in env})
    log = open(os.path.join(out, 'ros.log'), 'w')
    procs = []

    def stop_all():
        for p in reversed(procs):
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    wall0 = time.monotonic()

    def on_term(signum, _frame):  # killed: take the master and the launch down too
        raise SystemExit('scenario: stopped by signal %d' % signum)
    signal.signal(signal.SIGTERM, on_term)
    signal.signal(signal.SIGHUP, on_term)
    try:
        procs.append(subprocess.Popen(['roscore', '-p', str(port)], stdout=log, stderr=subprocess.STDOUT, env=env,
                                      start_new_session=True))
        args = ['roslaunch', '--wait', os.path.join(ROOT, 'launch', 'demo.launch'), 'world:=' + world, 'map:=' + map_path,
                'rviz:=%s' % ('true' if a.rviz else 'false'), 'seed:=%d' % a.seed, 'localization:=' + a.localization]
        if a.free_running is not None:
            args += ['real_time_factor:=%g' % a.free_running, 'lockstep:=false']
        else:
            args += ['real_time_factor:=%s' % ('1' if a.rviz else '0'), 'lockstep:=true', 'lockstep_clients:=scenario_runner']
        if a.search:
            args.append('search:=' + a.search)
        if a.record:
            args.append('record:=' + os.path.abspath(a.record))
        procs.append(subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True))
        result = run(a, w, goal, map_path, out, say, wall0, procs)
    finally:
        stop_all()
        log.close()
    result['wall_time_s'] = round(time.monotonic() - wall0, 1)
    with open(os.path.join(out, 'result.json'), 'w') as f:
        json.dump(json_safe(result), f, indent=1, allow_nan=False)
        f.write('\n')
    say('%s: %s (%.0f s simulated, %.1f s wall); wrote %s/result.json and trajectory.png' % (
        'SUCCESS' if result['success'] else 'FAILURE', result['reason'], result['sim_time_s'], result['wall_time_s'], out))
    return 0 if result['success'] else 1


def stats3(values):
    """{median, p95, max} of a list (None when empty)."""
    if not values:
        return None
    v = sorted(values)

    def q(f):
        return v[min(len(v) - 1, int(math.ceil(f * len(v))) - 1)]
    return {'median': round(q(0.5), 4), 'p95': round(q(0.95), 4), 'max': round(v[-1], 4)}


def in_polygon(p, poly):
    """Inside or on the boundary of a convex counter-clockwise polygon (1 mm of slack)."""
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < -1e-3 * math.hypot(b[0] - a[0], b[1] - a[1]):
            return False
    return n >= 3


LOCALIZATION_CSV = 't_s,true_x_m,true_y_m,true_yaw_rad,belief_x_m,belief_y_m,belief_yaw_rad,error_m,heading_error_deg,held,area_m2'


def localization_figures(beliefs, truth, sums, last, t0, t_end, rows=None):
    """Belief against truth at the whole seconds of the mission (interfaces.md section 3): the
    position and heading errors, and with the uncertainty manager the share of samples whose
    true pose the polygon and wedge held, the polygon's area and the landmark counters (`last`:
    fixes, rejections and lost events as of the end). Each sample goes to `rows` as a line of
    LOCALIZATION_CSV when it is given."""
    pos, head, held, area, held_pos, held_head = [], [], [], [], [], []
    for sec in sorted(beliefs):
        if not (t0 < sec <= t_end) or beliefs[sec] is None or sec not in truth:
            continue
        (bx, by, byaw), (tx, ty, tyaw) = beliefs[sec], truth[sec]
        pos.append(math.hypot(bx - tx, by - ty))
        head.append(abs(math.degrees(math.remainder(byaw - tyaw, 2 * math.pi))))
        m = sums.get(sec)
        if m is not None:
            poly = [(p.x, p.y) for p in m.polygon]
            off = math.remainder(tyaw - m.heading, 2 * math.pi)
            held_pos.append(in_polygon((tx, ty), poly))
            held_head.append(-m.cw_limit - 1e-6 <= off <= m.ccw_limit + 1e-6)
            held.append(held_pos[-1] and held_head[-1])
            area.append(m.area)
        if rows is not None:
            rows.append('%.1f,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%.4f,%.3f,%s,%s' % (
                sec - t0, tx, ty, tyaw, bx, by, byaw, pos[-1], head[-1],
                '' if m is None else int(held[-1]), '' if m is None else '%.4f' % m.area))
    out = {'localization_error_m': stats3(pos), 'heading_error_deg': stats3(head), 'localization_samples': len(pos)}
    if held:
        a = stats3(area)
        out.update({'sum_containment': round(sum(held) / float(len(held)), 4),
                    'sum_position_containment': round(sum(held_pos) / float(len(held)), 4),
                    'sum_heading_containment': round(sum(held_head) / float(len(held)), 4),
                    'sum_area_m2': {'median': a['median'], 'max': a['max']},
                    'landmark_fixes': int(last[0]) if last else 0,
                    'landmark_rejections': int(last[1]) if last else 0,
                    'lost_events': int(last[2]) if last else 0})
    return out


class FreeRunning:
    """Stands in for the lockstep client with --free-running: simulated time runs on its own."""

    @staticmethod
    def sleep(seconds):
        import rospy
        rospy.sleep(seconds)

    def leave(self):
        pass


class MemoryTrace:
    """Every node's resident memory (VmRSS) each `period` simulated seconds, as CSV rows of
    t_s, node, pid, rss_kb: the processes below the runner's (roslaunch's nodes, the master)."""

    def __init__(self, path, procs, period=60.0):
        self.f = open(path, 'w')
        self.f.write('t_s,node,pid,rss_kb\n')
        self.procs, self.period, self.next = procs, period, 0.0

    @staticmethod
    def _name(pid):
        try:
            with open('/proc/%d/cmdline' % pid, 'rb') as f:
                args = f.read().decode(errors='replace').split('\0')
        except OSError:
            return None
        for x in args:
            if x.startswith('__name:='):
                return x[len('__name:='):]
        # roscore, roslaunch and rosmaster are Python scripts: named by the script.
        args = [x for x in args if x]
        if len(args) > 1 and os.path.basename(args[0]).startswith('python'):
            return os.path.basename(args[1])
        return os.path.basename(args[0]) if args else None

    def sample(self, t):
        if t + 1e-6 < self.next:
            return
        while self.next <= t + 1e-6:
            self.next += self.period
        for pid in exposure.descendants([p.pid for p in self.procs]):
            try:
                with open('/proc/%d/status' % pid) as f:
                    rss = next((int(line.split()[1]) for line in f if line.startswith('VmRSS:')), None)
            except OSError:
                continue
            name = self._name(pid)
            if rss is not None and name:
                self.f.write('%.1f,%s,%d,%d\n' % (t, name, pid, rss))
        self.f.flush()


def run(a, w, goal, map_path, out, say, wall0, procs):
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from aura_drv_sim.lockstep import HoldWatch, LockstepClient
    import tf2_ros
    from aura_msgs.msg import Collision, LegStatus, NavigateAction, NavigateGoal, Route, SpatialUncertaintyMap
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Header, String

    def alive():
        return all(p.poll() is None for p in procs)

    # The master first (wall time: nothing simulated runs yet).
    import rosgraph
    end = time.monotonic() + 60
    while not rosgraph.is_master_online():
        if time.monotonic() > end or not alive():
            raise SystemExit('scenario: the ROS master did not start (see %s/ros.log)' % out)
        time.sleep(0.2)
    # Simulated time: /use_sim_time must be set (by the launch) before this node starts.
    master = rosgraph.Master('/scenario_runner')
    while True:
        try:
            if master.getParam('/use_sim_time'):
                break
        except rosgraph.MasterError:
            pass
        if time.monotonic() > end or not alive():
            raise SystemExit('scenario: the launch did not set /use_sim_time (see %s/ros.log)' % out)
        time.sleep(0.2)
    rospy.init_node('scenario_runner', disable_signals=True)
    truth, collisions, routes, failures, legs, decisions = [], [], [], [], [], []

    truth_t, truth_yaw = [], {}

    def on_truth(m):
        truth.append((m.pose.pose.position.x, m.pose.pose.position.y))
        t = m.header.stamp.to_sec()
        truth_t.append(t)
        if abs(t - round(t)) < 1e-6:  # the whole seconds, where the belief is sampled
            q = m.pose.pose.orientation
            truth_yaw[int(round(t))] = (m.pose.pose.position.x, m.pose.pose.position.y, 2 * math.atan2(q.z, q.w))

    def on_leg(m):
        legs.append(m)
        if m.status == LegStatus.FAILED:
            failures.append((truth[-1] if truth else (0, 0), m.reason))
            say('leg %d failed: %s' % (m.leg_index, m.reason))
        elif m.status == LegStatus.COMPLETE:
            say('leg %d complete' % m.leg_index)

    def on_route(r):
        if not routes or routes[-1].id != r.id:
            routes.append(r)
            if r.legs:
                say('route %d: %d legs, %.1f m' % (len(routes) - 1, len(r.legs), r.length))

    def on_decision(m):
        decisions.append(m.data)
        if '; rules: ' in m.data:
            say('pilot: ' + m.data.split('; rules:')[0] + '; schemas:' + m.data.split('; schemas:')[-1])
        elif 'reorientation' in m.data:
            say('pilot: ' + m.data)

    truth_sub = rospy.Subscriber('drv_sim/ground_truth', Odometry, on_truth, queue_size=2000)
    odom_at = {}  # whole second -> the encoders' pose (odometry frame, which starts at the start pose)

    def on_odom(m):
        t = m.header.stamp.to_sec()
        if abs(t - round(t)) < 1e-6:
            q = m.pose.pose.orientation
            odom_at[int(round(t))] = (m.pose.pose.position.x, m.pose.pose.position.y, 2 * math.atan2(q.z, q.w))
    rospy.Subscriber('odom', Odometry, on_odom, queue_size=2000)
    sums, sum_counters = {}, []  # sum_counters: (stamp, fixes, rejections, lost events) per message

    def on_sum(m):
        t = m.header.stamp.to_sec()
        if abs(t - round(t)) < 1e-6:
            sums[int(round(t))] = m
        sum_counters.append((t, m.fixes, m.rejections, m.lost_events))
    rospy.Subscriber('aura/sum', SpatialUncertaintyMap, on_sum, queue_size=2000)
    beliefs = {}  # whole second -> (x, y, yaw) the robot believed (map -> base_footprint)
    # The uncertainty manager's belief is its map's most likely pose (what it sends as map ->
    # odom); the others' is read from tf (a Python tf listener costs this process dearly, so it
    # listens only when it must).
    tf = None
    if a.localization != 'aura':
        tf = tf2_ros.Buffer(rospy.Duration(120.0))
        tf2_ros.TransformListener(tf)

    def sample_beliefs(upto):
        """The belief at every whole second not sampled yet, up to `upto` (s)."""
        s0 = max(beliefs) + 1 if beliefs else 1
        for sec in range(s0, int(math.floor(upto)) + 1):
            if tf is None:
                m = sums.get(sec)
                if m is None and sec > upto - 5.0:
                    break  # not in yet: the next look
                beliefs[sec] = (m.center.x, m.center.y, m.heading) if m is not None else None
                continue
            try:
                tr = tf.lookup_transform('map', 'base_footprint', rospy.Time(sec))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                beliefs[sec] = None
                continue
            q = tr.transform.rotation
            beliefs[sec] = (tr.transform.translation.x, tr.transform.translation.y, 2 * math.atan2(q.z, q.w))
    rospy.Subscriber('drv_sim/collisions', Collision, collisions.append)
    rospy.Subscriber('aura/leg_status', LegStatus, on_leg)
    stm_acks = []
    rospy.Subscriber('aura/stm/leg_status_ack', Header, stm_acks.append)
    rospy.Subscriber('aura/route', Route, on_route)
    rospy.Subscriber('aura/pilot/decisions', String, on_decision)
    end = time.monotonic() + 120
    while a.free_running is None:
        try:
            lock = LockstepClient('scenario_runner', connect_timeout=2.0)
            break
        except RuntimeError:
            if time.monotonic() > end or not alive():
                raise SystemExit('scenario: the simulator did not come up%s (see %s/ros.log)' % (
                    fatal_in(os.path.join(out, 'ros.log')), out))
    if a.free_running is not None:
        lock = FreeRunning()
    client = actionlib.SimpleActionClient('aura/navigate', NavigateAction)
    # Simulated time stays at 0 while the nodes come up (the pilot, STM and the sonar processor
    # hold it too until they are connected): the mission starts at t = 0 in every run. The
    # action server's status goes out on a simulated-time timer, so actionlib's wait_for_server
    # would wait for ever: the connections are looked at instead (wall time).
    say('waiting for the AuRA nodes')
    ac = client.action_client
    end = time.monotonic() + 120
    while not (ac.pub_goal.get_num_connections() and ac.pub_cancel.get_num_connections() and ac.result_sub.get_num_connections()
               and ac.feedback_sub.get_num_connections() and ac.status_sub.get_num_connections() and truth):
        if time.monotonic() > end or not alive():
            raise SystemExit('scenario: no aura/navigate server (see %s/ros.log)' % out)
        time.sleep(0.01)
    def send(target):
        g = NavigateGoal()
        g.target.header.frame_id = 'map'
        g.target.pose.position.x, g.target.pose.position.y = target
        g.target.pose.orientation.w = 1.0
        g.impassable_terrain = list(a.impassable)
        g.search = a.search
        say('goal (%.2f, %.2f) m sent%s' % (target[0], target[1], ', impassable: ' + ' '.join(a.impassable) if a.impassable else ''))
        client.send_goal(g)

    # Laps: to the goal, back to the start, and so on; each sent at the runner's step after the
    # one before was reached, at the same simulated instant in every run.
    targets = [goal if i % 2 == 0 else (w['robot_start']['x'], w['robot_start']['y']) for i in range(a.laps)]
    def await_start(seen):
        """The simulation stays where it is until the pilot has taken the new route up (a leg
        started after the first `seen` leg events): the mission then starts at the same
        simulated instant in every run."""
        end = time.monotonic() + 120
        while (not any(m.status == LegStatus.STARTED for m in legs[seen:]) and
               client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE) and time.monotonic() < end and alive()):
            time.sleep(0.002)
        # ... and STM has it (the pilot waits for STM's receipt; so does this runner, which holds
        # the simulation too): STM re-anchors its grid before the first scan after the start.
        started = [m for m in legs[seen:] if m.status == LegStatus.STARTED][:1]
        end = time.monotonic() + 10
        while started and a.free_running is None and not any(h.stamp == started[0].header.stamp for h in stm_acks) and time.monotonic() < end and alive():
            time.sleep(0.002)

    laps_done, lap_ends = 0, []
    send(targets[0])
    t0 = rospy.Time.now()
    memory = MemoryTrace(os.path.join(out, 'memory.csv'), procs) if a.memory_trace else None
    await_start(0)
    shapes = static_shapes(w)
    radius = w['map']['robot']['radius']
    reason = None
    kills, pending_kills = [], list(a.kill)
    while True:
        state = client.get_state()
        if state == GoalStatus.SUCCEEDED and laps_done + 1 < len(targets) and client.get_result() is not None:
            laps_done += 1
            lap_ends.append(round((rospy.Time.now() - t0).to_sec(), 2))
            say('lap %d of %d done at %.1f s simulated' % (laps_done, len(targets), lap_ends[-1]))
            seen = len(legs)
            # The lap done is done: its goal's late status updates (the server drops it from its
            # status list) are nobody's business now.
            if client.gh is not None:
                client.gh.comm_state_machine.transition_cb = None
                client.gh.comm_state_machine.feedback_cb = None
            send(targets[laps_done])
            await_start(seen)
            continue
        if state not in (GoalStatus.PENDING, GoalStatus.ACTIVE):
            break
        if (rospy.Time.now() - t0).to_sec() > a.timeout:
            reason = 'timeout: %.0f s simulated passed' % a.timeout
            client.cancel_goal()
            break
        if time.monotonic() - wall0 > a.wall_limit:
            reason = 'wall-clock guard: %.0f s passed' % a.wall_limit
            client.cancel_goal()
            break
        if not alive():
            reason = 'the launch ended early (see %s/ros.log)' % out
            break
        while pending_kills and (rospy.Time.now() - t0).to_sec() >= pending_kills[0][1] - 1e-6:
            # A node crashes mid-mission; this runner holds the simulation until roslaunch has
            # it back, so that the run goes on from the same instant in every run.
            node, _ = pending_kills.pop(0)
            at = round((rospy.Time.now() - t0).to_sec(), 2)
            # Only once the system is at rest at that instant and every lockstep client has
            # taken in what had been sent to it: whatever it was doing for it is done, in every
            # run, before the node dies.
            watch = HoldWatch() if a.free_running is None else None
            rest = lock.at_rest() if watch else False
            clients = watch.clients() if watch else []
            settle0 = time.monotonic()
            late = watch.settled(clients) if watch else []
            settled_wall = round(time.monotonic() - settle0, 2)
            # A node in the lockstep is back once its new process holds it again (it does only
            # with its inputs connected).
            k = faults.kill_and_wait_back(master, node, rejoined=(lambda since, n=node: watch.heard_since(n, since) > 0)
                                          if node in clients else None)
            if watch:
                watch.close()
            k['at_s'] = at
            k['at_rest'] = rest and not late
            k['settled_after_wall_s'] = settled_wall
            k['lockstep_clients'] = clients
            if late:
                k['not_settled'] = late
            kills.append(k)
            say('%s killed at %.1f s simulated: %s' % (node, at, k.get('not_back') or 'back after %.2f s (wall), pid %d'
                                                       % (k['back_after_wall_s'], k['pid_after'])))
        lock.sleep(0.5)
        sample_beliefs(rospy.Time.now().to_sec() - 1.0)
        if memory:
            memory.sample((rospy.Time.now() - t0).to_sec())
    sim_time = (rospy.Time.now() - t0).to_sec()
    goal = targets[laps_done]  # the last lap's, which the result is about
    # What listens on the network at the mission's end (every node has been up) is what the
    # system exposes.
    listening = exposure.listening_sockets(exposure.descendants([p.pid for p in procs] + [os.getpid()]))
    # The truth up to now in (this runner holds the simulation; drv_sim sends it every 0.1 s).
    end = time.monotonic() + 5.0
    while (not truth_t or truth_t[-1] < rospy.Time.now().to_sec() - 0.2) and time.monotonic() < end:
        time.sleep(0.005)
    # Freeze what the callbacks collect (they keep running while the picture is drawn; the
    # truth's stops first, and its two lists are cut to the same length).
    truth_sub.unregister()
    n = min(len(truth), len(truth_t))
    truth, truth_t = list(truth[:n]), list(truth_t[:n])
    collisions, routes, failures, legs, decisions = (list(collisions), list(routes), list(failures), list(legs),
                                                     list(decisions))
    if reason is None:
        # The terminal state can arrive before the result message: give it a moment.
        end = time.monotonic() + 10.0
        while client.get_result() is None and time.monotonic() < end:
            lock.sleep(0.1)
    end_s = rospy.Time.now().to_sec() - 0.2
    wait_until = time.monotonic() + 5.0
    while tf is None and (not sums or max(sums) < math.floor(end_s)) and time.monotonic() < wait_until:
        time.sleep(0.01)
    sample_beliefs(end_s)
    lock.leave()
    res = client.get_result() if reason is None else None
    success = bool(res and res.success)
    if reason is None:
        reason = res.reason if res else 'no result from the mission planner'
    if success and collisions:
        success, reason = False, 'goal reached but touched %s' % ', '.join(sorted({c.other for c in collisions}))
    done = {(s.route_id, s.leg_index) for s in legs if s.status == LegStatus.COMPLETE}
    if success and done:
        # The pilot's word that the last leg is complete, not when this runner happened to see
        # the mission end (up to its 0.5 s step later): the same in every run.
        sim_time = max(s.header.stamp.to_sec() for s in legs if s.status == LegStatus.COMPLETE) - t0.to_sec()
    # The path until the mission ended (the truth that came in after it, while this runner
    # noticed, is not the mission's).
    t_end = t0.to_sec() + sim_time + 1e-6
    upto = [p for t, p in zip(truth_t, truth) if t <= t_end] or truth
    length = sum(math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in zip(upto, upto[1:]))
    min_clear = min((clearance(p, shapes, radius) for p in upto), default=float('inf'))
    final = math.hypot(upto[-1][0] - goal[0], upto[-1][1] - goal[1]) if upto else float('nan')
    if success and not final <= a.goal_tolerance:
        # The mission planner takes the pilot's word; the runner checks where the robot is.
        success, reason = False, 'reported as reached, but the robot stands %.2f m from the goal' % final
    result = {'success': success, 'reason': reason, 'sim_time_s': round(sim_time, 2), 'wall_time_s': 0.0,
              'path_length_m': round(length, 3), 'collisions': len(collisions),
              'min_clearance_m': round(min_clear, 3) if math.isfinite(min_clear) else None,
              'replans': int(res.replans) if res else max(0, len([r for r in routes if r.legs]) - 1),
              'legs_completed': len(done), 'final_error_m': round(final, 3),
              'planned_length_m': round(routes[0].length, 3) if routes and routes[0].legs else None,
              'world': w['source_file'], 'map': map_path, 'goal_m': [round(goal[0], 4), round(goal[1], 4)],
              'seed': a.seed, 'localization': a.localization, 'lockstep': a.free_running is None, 'leg_failures': [why for _, why in failures],
              'local_reorientations': sum(1 for s in legs if s.status == LegStatus.REPLANNING_LOCALLY),
              'listening': listening}
    if a.laps > 1:
        result['laps'] = a.laps
        result['laps_completed'] = laps_done + (1 if success else 0)
        result['lap_ends_s'] = lap_ends  # when the runner saw each lap but the last done
    # The counters as of the mission's end: the simulation may run on a little while this is
    # written, by how much depends on the machine.
    last = next((c[1:] for c in reversed(sum_counters) if c[0] <= t_end), None)
    samples = []
    result.update(localization_figures(beliefs, truth_yaw, sums, last, t0.to_sec(), t_end, samples))
    with open(os.path.join(out, 'localization.csv'), 'w') as f:
        f.write(LOCALIZATION_CSV + '\n' + ''.join(r + '\n' for r in samples))
    # Where the encoders alone would have put the robot at the end (dead reckoning from the start
    # along the very path driven): what localization by odometry would have made of this run.
    # The callbacks still add to these while the simulation runs on: a copy (one step under the
    # GIL) is iterated.
    odom_now, truth_now = dict(odom_at), dict(truth_yaw)
    sec = max((k for k in odom_now if k <= t_end and k in truth_now), default=None)
    if sec is not None:
        st = w['robot_start']
        ox, oy, _ = odom_now[sec]
        c, s_ = math.cos(st['yaw']), math.sin(st['yaw'])
        dx, dy = st['x'] + c * ox - s_ * oy, st['y'] + s_ * ox + c * oy
        result['odometry_final_error_m'] = round(math.hypot(dx - truth_now[sec][0], dy - truth_now[sec][1]), 3)
    if kills:
        result['kills'] = kills
        for k in kills:
            if k['node'] == '/pilot':
                result['pilot_killed_at_s'] = k['at_s']
    # The run's fingerprint: the true pose at the last whole 10 s of simulated time before the
    # mission ended (in lockstep, two runs with the same seed have the same one).
    at = [(t, p) for t, p in zip(truth_t, truth) if abs(t - round(t / 10.0) * 10.0) < 1e-6 and 0 < t <= t_end]
    if at:
        result['fingerprint'] = {'t_s': round(at[-1][0], 3), 'x_m': '%.9f' % at[-1][1][0], 'y_m': '%.9f' % at[-1][1][1]}
    with open(os.path.join(out, 'decisions.txt'), 'w') as f:
        f.write('\n'.join(decisions) + '\n')
    meadows = {}
    try:
        mj = os.path.join(out, 'meadows.json')
        subprocess.run([os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_meadows'), map_path, '--json', mj],
                       capture_output=True, check=True)
        meadows = json.load(open(mj))
    except (subprocess.CalledProcessError, OSError, ValueError):
        pass
    with open(os.path.join(out, 'result.json'), 'w') as f:  # again at the end, with the wall time
        json.dump(json_safe(result), f, indent=1, allow_nan=False)
    try:
        draw(os.path.join(out, 'trajectory.png'), w, meadows, truth, [r for r in routes if r.legs], failures, collisions,
             goal, result)
    except Exception as e:  # the picture must not cost the result
        result['plot_error'] = '%s: %s' % (type(e).__name__, e)
        say('trajectory.png not drawn: %s' % result['plot_error'])
    rospy.signal_shutdown('done')
    return result


if __name__ == '__main__':
    sys.exit(main())
