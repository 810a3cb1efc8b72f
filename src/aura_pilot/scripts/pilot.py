#!/usr/bin/env python3
"""pilot: AuRA's pilot (Ch. IV §6, L2043-2063): for each leg of the navigator's route it builds
the fact base (the leg's terrain and kind of way, width, length, transition zone, first or last
leg; obstacles short-term memory holds along it), applies the rule base (config/pilot_rules.yaml,
aura_pilot.rules) and hands the resulting schema instantiations to the motor schema manager; then
it watches: goal reached (the leg is complete: the next leg, or the route is done), a hall that
reports a blockage, the robot stopped short of the goal for too long (L2043: "cessation of
motion"), or the leg's hard deadline passed (L2051: from the leg's length and the blackboard's
velocity), or no progress toward the leg's end for a while (a potential-field trap the stall
monitor does not see because noise keeps the robot twitching). Then local path reorientation
first (L2057-2063): a path from where the robot is to the end of the failed leg around the
obstacles STM holds (the navigator's planner with them as blockers, not the text's re-decomposed
instantiated meadows), driven as detour legs; when there is none, or the detour fails too, the
leg is reported FAILED on aura/leg_status with the obstacles STM holds near it and the navigator
replans globally. A hall that reports a blockage (non-yielding stay-on-path) goes straight to the
global replan (L2200-2210).
  subscribes aura/route            aura_msgs/Route (the route-deposited flag, L1994)
             aura/schema_status    aura_msgs/SchemaStatus
             aura/stm/obstacles    aura_msgs/PerceivedObstacles (the cartographer's STM)
             aura/mission_params   aura_msgs/MissionParams (the blackboard: velocity)
             tf map -> base_footprint  (where the robot believes it is)
  calls      aura/plan_path        aura_msgs/PlanPath (local path reorientation, deposit false)
  publishes  aura/schema_command   aura_msgs/SchemaCommand (the SIs of each leg)
             aura/leg_status       aura_msgs/LegStatus (STARTED, COMPLETE, REPLANNING_LOCALLY, FAILED: F9, F11)
             aura/pilot/decisions  std_msgs/String (every decision in words: rostopic echo it)
             aura/pilot/markers    visualization_msgs/MarkerArray (the latest decision over the robot, rviz)
With ~lockstep (drv_sim's lockstep) the pilot is a lockstep client: it lets simulated time run
0.1 s at a time, and at each step decides on what was published at least ~seen_lag (0.1 s)
before it (schema status) or ~stm_lag (0.5 s: the cartographer holds the simulation 0.3 s past
its last scan, and a ring takes 0.14 s) before it (STM), with the pose of that instant, waiting
for each to have come (await_inputs); its schema commands and leg statuses are stamped and
acknowledged (by the schema manager and STM: aura_drv_sim.lockstep.AckedPublisher, acks on
aura/schema_command_ack and aura/stm/leg_status_ack); after it fails a leg it holds the
simulation until the navigator's new route (or its verdict) is in. So a mission repeats exactly
however loaded the machine is.
"""
import math
import threading
import time

import rospy
import tf2_ros
from aura_msgs.msg import (FindLandmark, FindLandmarks, LegStatus, MeadowMap, MissionParams, NavigatorStatus, PerceivedObstacle,
                           PerceivedObstacles, Route, SchemaCommand, SchemaInstantiation, SchemaParameter, SchemaStatus,
                           SpatialUncertaintyMap)
from aura_msgs.srv import PlanPath, PlanPathRequest
from geometry_msgs.msg import Point
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

from aura_pilot import rules
from aura_pilot.look_around import LookAround

try:
    from aura_drv_sim.lockstep import AckedPublisher, LockstepClient
except ImportError:  # the pilot on a robot without the simulator's package: no lockstep
    AckedPublisher = LockstepClient = None


def to_si(t, leg):
    m = SchemaInstantiation(id=t['id'], schema=t['schema'], perceptual_schema=t['perceptual_schema'],
                            certainty_threshold=t['certainty_threshold'])
    for k, v in t['params'].items():
        m.parameters.append(SchemaParameter(name=k, value=v))
    m.goal = leg.end
    m.path_start, m.path_end = leg.start, leg.end
    m.heading = math.atan2(leg.end.y - leg.start.y, leg.end.x - leg.start.x)
    return m


def near_segment(p, a, b, d):
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    vx, vy = bx - ax, by - ay
    L2 = vx * vx + vy * vy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p.x - ax) * vx + (p.y - ay) * vy) / L2))
    return math.hypot(p.x - (ax + t * vx), p.y - (ay + t * vy)) <= d


class Item:
    """One leg the pilot drives: a leg of the global route, or a detour leg of a local path
    reorientation standing in for the rest of one (route_leg: its index in the route)."""

    def __init__(self, leg, route_leg, local=False, through=None):
        # through: the last route leg this item's detour reaches the end of (a detour that
        # skips a blocked waypoint completes the legs it stood in for).
        self.leg, self.route_leg, self.local = leg, route_leg, local
        self.through = route_leg if through is None else through


class Pilot:
    def __init__(self):
        path = rospy.get_param('~rules')
        self.rules = rules.load(path)  # a bad rule base is refused whole: the node stops with the reason
        self.deadline_factor = rospy.get_param('~deadline_factor', 3.0)
        self.deadline_slack = rospy.get_param('~deadline_slack', 60.0)
        self.speed_fraction = rospy.get_param('~speed_fraction', 0.5)
        self.stop_patience = rospy.get_param('~stop_patience', 30.0)
        self.corridor = rospy.get_param('~obstacle_corridor', 1.5)
        # No progress: the distance to the leg's end has not shrunk by progress_distance for
        # progress_window seconds (beyond the text's cessation of motion, L2043).
        self.progress_distance = rospy.get_param('~progress_distance', 0.3)
        self.progress_window = rospy.get_param('~progress_window', 60.0)
        # A leg of a route that is the only way to the goal (Route.wait_on_blockage) waits this
        # long on a blockage before it fails: a temporary blockage is waited out (L3615, Fig. 88).
        self.blockage_patience = rospy.get_param('~blockage_patience', 60.0)
        self.block_until = None  # a leg blocked on the only way: when its patience runs out
        self.block_waiting = False  # ... and whether it is blocked now
        self.local_attempts = rospy.get_param('~local_attempts', 2)  # local reorientations per route leg
        # A local path reorientation heads for the next waypoint instead of this leg's end when
        # that end is the trouble: the robot is held off it within skip_radius, or an obstacle
        # STM holds lies within end_clearance (robot radius + margin, 2 ft) of it. Beyond the text.
        self.skip_radius = rospy.get_param('~skip_radius', 3.0)
        self.end_clearance = rospy.get_param('~end_clearance', 0.6096)
        self.reorient_certain = rospy.get_param('~reorient_certain', 0.9)
        # Landmarks within this many metres of a leg are within sight of it (30 ft).
        self.landmark_radius = rospy.get_param('~landmark_radius', 9.144)
        self.landmarks, self.places = [], []
        # An intermediate leg's end is a waypoint, not a goal: it is reached once the robot is
        # within pass_radius of it and has passed it (crossed the perpendicular through it) or
        # has come no closer for pass_patience s (avoid-static-obstacle holds the robot off a
        # waypoint next to a corner). Beyond the text; the last leg still needs move-to-goal's arrival.
        self.pass_radius = rospy.get_param('~pass_radius', 1.5)
        self.pass_patience = rospy.get_param('~pass_patience', 15.0)
        # What the rules add for a stall (Fig. 50's noise) stays until the robot has moved for
        # stall_hold s on end (it would stall again at once if it went at the first step).
        self.stall_hold = rospy.get_param('~stall_hold', 20.0)
        # A goal-reached is taken only within this many metres of the leg's end (see on_status).
        self.goal_check = rospy.get_param('~goal_check', 1.0)
        self.lockstep = bool(rospy.get_param('~lockstep', False)) and LockstepClient is not None
        self.seen_lag = rospy.get_param('~seen_lag', 0.1)
        self.stm_lag = rospy.get_param('~stm_lag', 0.5)
        self.input_timeout = rospy.get_param('~lockstep_input_timeout', 2.0)  # s (wall) a step waits for its inputs
        self.route_wait = rospy.get_param('~route_wait', 30.0)  # s (wall) a failed leg holds the simulation for the new route
        # Lost (L3257, digest ch3 G12): the uncertainty manager says the robot no longer knows
        # where it is; the leg stops and the robot turns on the spot in look_turn steps, look_step
        # s each, so that the camera sweeps the scene for landmarks, until it is found again or has
        # turned look_turns full turns in vain (look_around.py).
        try:
            self.looking = LookAround(math.radians(rospy.get_param('~look_turn_deg', 30.0)),
                                      rospy.get_param('~look_step', 4.0), rospy.get_param('~look_turns', 1.0))
        except (ValueError, TypeError) as e:
            rospy.logfatal('pilot: ~look_turn_deg, ~look_step, ~look_turns: %s', e)
            raise SystemExit(1)
        self.look_gain = rospy.get_param('~look_gain', 0.05)  # move-ahead's gain: it turns the robot, hardly moves it
        self.sum_lost, self.sum_in, self.last_sum_stamp = False, [], None
        self.map_frame = rospy.get_param('~map_frame', 'map')
        self.robot_frame = rospy.get_param('~robot_frame', 'base_footprint')
        self.velocity = 0.12192  # m/s until the blackboard says otherwise (L3589)
        self.lock = threading.RLock()
        self.route, self.items, self.cur, self.leg_start, self.deadline = None, [], -1, None, None
        self.stalled_since, self.obstacles, self.running_seen = None, [], False
        self.best, self.best_time, self.attempts = None, None, {}
        self.sis, self.leg_sis, self.stall_sis, self.moving_since = set(), [], set(), None
        self.tf = tf2_ros.Buffer(rospy.Duration(10.0))
        tf2_ros.TransformListener(self.tf)
        self.plan = rospy.ServiceProxy('aura/plan_path', PlanPath)
        if self.lockstep:
            self.cmd_pub = AckedPublisher('aura/schema_command', SchemaCommand, 'aura/schema_command_ack', latch=True, queue_size=5)
        else:
            self.cmd_pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=5, latch=True)
        # Lockstep: what came in, taken up at the step it is due (see run_lockstep).
        self.status_in, self.stm_in = [], []
        self.first_scan_out = None
        self.last_status_stamp = self.last_stm_stamp = None  # lockstep: the newest stamps that came
        self.wait_for = {'pose': True, 'status': True, 'stm': True}
        self.pose_at = None         # lockstep: the instant pose() looks the robot up at
        # Lockstep: the first simulated instant this node heard (0 from a run's start; later when
        # it was respawned mid-run, and nothing stamped before it ever reaches it).
        self.joined = None
        if self.lockstep:
            self.clock_sub = rospy.Subscriber('/clock', Clock, self.on_clock, queue_size=1)
        self.awaiting = None        # lockstep: (route id, time) of a failed leg's wait for a new route
        self.nav_state = None
        if self.lockstep:
            # STM re-anchors its grid on a leg's STARTED: held at the stamp until STM has it.
            self.leg_pub = AckedPublisher('aura/leg_status', LegStatus, 'aura/stm/leg_status_ack', queue_size=20)
        else:
            self.leg_pub = rospy.Publisher('aura/leg_status', LegStatus, queue_size=20)
        self.say_pub = rospy.Publisher('aura/pilot/decisions', String, queue_size=20, latch=True)
        self.marker_pub = rospy.Publisher('aura/pilot/markers', MarkerArray, queue_size=5, latch=True)
        rospy.Subscriber('aura/mission_params', MissionParams, self.on_params)
        if self.lockstep:
            rospy.Subscriber('aura/stm/obstacles', PerceivedObstacles, self.stm_in_append, tcp_nodelay=True)
            rospy.Subscriber('aura/schema_status', SchemaStatus, self.status_in_append, queue_size=200, tcp_nodelay=True)
            rospy.Subscriber('aura/navigator_status', NavigatorStatus, self.on_nav_status, tcp_nodelay=True)
        else:
            rospy.Subscriber('aura/stm/obstacles', PerceivedObstacles, self.on_obstacles)
            rospy.Subscriber('aura/schema_status', SchemaStatus, self.on_status)
        # The find-landmark SIs of each leg, for the landmark finder (acknowledged in lockstep).
        if self.lockstep:
            self.find_pub = AckedPublisher('aura/landmarks/find', FindLandmarks, 'aura/landmarks/find_ack', latch=True, queue_size=5)
        else:
            self.find_pub = rospy.Publisher('aura/landmarks/find', FindLandmarks, queue_size=5, latch=True)
        self.visible = {}  # meadow id -> names of the landmarks visible from it (L3280)
        self.map_seen = False
        self.recognizable = set()  # landmarks of Class I, II or III
        rospy.Subscriber('aura/meadow_map', MeadowMap, self.on_map)
        rospy.Subscriber('aura/sum', SpatialUncertaintyMap, self.sum_in_append if self.lockstep else self.on_sum,
                         queue_size=200, tcp_nodelay=True)
        rospy.Subscriber('aura/route', Route, self.on_route, tcp_nodelay=True)
        if not self.lockstep:
            rospy.Timer(rospy.Duration(0.5), self.on_timer)
        self.say('rule base %s: %d rules' % (path, len(self.rules.rules)))

    def say(self, text):
        rospy.loginfo('pilot: %s', text)
        self.say_pub.publish(String(data=text))
        # The same in rviz: the latest decision, short, over the robot.
        short = text.split('; rules: ')[0] + ('; ' + text.split('; schemas: ')[-1].split(';')[0] if '; schemas: ' in text else '')
        words, lines = short.split(' '), ['']
        for w in words:
            if len(lines[-1]) + len(w) > 48:
                lines.append('')
            lines[-1] += (' ' if lines[-1] else '') + w
        m = Marker(type=Marker.TEXT_VIEW_FACING, action=Marker.ADD, ns='pilot_decision', id=0, text='\n'.join(lines[:6]))
        m.header.frame_id = self.robot_frame
        m.header.stamp = rospy.Time(0)
        m.pose.position.z = 1.8
        m.pose.orientation.w = 1.0
        m.scale.z = 0.3
        m.color.r, m.color.g, m.color.b, m.color.a = 1.0, 1.0, 0.6, 1.0
        self.marker_pub.publish(MarkerArray(markers=[m]))

    def on_params(self, p):
        if p.max_velocity > 0:
            self.velocity = p.max_velocity

    def on_map(self, m):
        """Long-term memory's landmarks and places (the cartographer's latched meadow map)."""
        with self.lock:
            self.landmarks = [(l.name, l.position.x, l.position.y) for l in m.landmarks]
            self.places = [(p.name, p.position.x, p.position.y) for p in m.places]
            self.recognizable = {l.name for l in m.landmarks if l.uncertainty_class > 0}
            self.map_seen = True
            self.visible = {md.id: [m.landmarks[i].name for i in md.visible_landmarks if 0 <= i < len(m.landmarks)]
                            for md in m.meadows}

    def leg_landmarks(self, leg):
        """The recognizable landmarks of the leg's meadows' landmark lists (L3280: visible from the
        meadow, not only in it), or, for a detour leg that has no meadows, those within sight of it."""
        names = []
        for mid in leg.meadows:
            for n in self.visible.get(mid, []):
                if n not in names:
                    names.append(n)
        if not leg.meadows:
            names = self.landmarks_near(leg)
        return [n for n in names if n in self.recognizable]

    def find_landmarks(self, templates, leg):
        """One find-landmark SI per landmark of the leg, from each find_landmark template."""
        msg = FindLandmarks(route_id=self.route.id if self.route else -1, leg_index=self.cur)
        msg.header.stamp = rospy.Time.now()
        for t in templates:
            for n in self.leg_landmarks(leg):
                si = FindLandmark(id='%s:%s' % (t['id'], n), landmark=n, certainty_threshold=t['certainty_threshold'])
                si.min_range = t['params'].get('min_range', 0.0)
                si.max_range = t['params'].get('max_range', 0.0)
                msg.sis.append(si)
        if self.lockstep and self.find_pub.get_num_connections() == 0:
            self.find_pub.pub.publish(msg)  # no landmark finder (the robot does not localize by vision): nobody to wait for
        else:
            self.find_pub.publish(msg)
        return [si.landmark for si in msg.sis]

    def landmarks_near(self, leg):
        return [n for n, x, y in self.landmarks if near_segment(Point(x=x, y=y), leg.start, leg.end, self.landmark_radius)]

    def goal_kind(self):
        """door | place | point: what the route ends at (a place within 1 m of its last leg's end)."""
        if not self.route or not self.route.legs:
            return 'point'
        end = self.route.legs[-1].end
        at = [n for n, x, y in self.places if math.hypot(x - end.x, y - end.y) <= 1.0]
        return 'point' if not at else ('door' if any('door' in n.lower() for n in at) else 'place')

    def on_obstacles(self, m):
        with self.lock:
            self.obstacles = list(m.obstacles)

    def stm_in_append(self, m):
        with self.lock:
            self.stm_in.append(m)
            self.last_stm_stamp = m.header.stamp.to_sec()

    def sum_in_append(self, m):
        with self.lock:
            self.sum_in.append(m)
            self.last_sum_stamp = m.header.stamp.to_sec()
            self.wait_for.setdefault('sum', True)

    def on_sum(self, m):
        with self.lock:
            self.sum_lost = m.lost

    def status_in_append(self, m):
        with self.lock:
            self.status_in.append(m)
            self.last_status_stamp = m.header.stamp.to_sec()

    def await_inputs(self, t):
        """Wait (wall time, at most ~lockstep_input_timeout; a wait that times out is dropped for
        the rest of the run) until what the step at t decides on has come: the pose of pose_at,
        a schema status stamped at or after t - seen_lag (the schema manager publishes one every
        cycle in lockstep, over one connection, so every earlier one is in), an STM message stamped
        after t - stm_lag (STM publishes one every scan and holds the simulation 0.3 s past its
        last: one is always out by then). Under load this node's threads fall behind the simulation."""
        end = time.monotonic() + self.input_timeout
        if self.last_stm_stamp is None and (self.first_scan_out is None or self.first_scan_out < 0):
            self.first_scan_out = rospy.get_param('drv_sim/first_scan_out', -1.0)  # once a step, not every poll
        while not rospy.is_shutdown():
            with self.lock:
                missing = []
                if self.wait_for['pose'] and not self.tf.can_transform(self.map_frame, self.robot_frame, self.pose_at):
                    missing.append('pose')
                # None yet: the schema manager's first status comes at its first cycle (0.1 s),
                # STM's first with drv_sim's first scan (~first_scan_out; unknown: not waited for).
                status = self.last_status_stamp if self.last_status_stamp is not None else 0.1 - 2e-6
                if self.wait_for['status'] and status < t - self.seen_lag - 1e-6:
                    missing.append('status')
                stm = self.last_stm_stamp
                if stm is None:
                    stm = self.first_scan_out - 2e-6 if self.first_scan_out >= 0 else float('inf')
                if self.wait_for['stm'] and stm <= t - self.stm_lag + 1e-6:
                    missing.append('stm')
                # The uncertainty manager publishes its map every odometry tick, once it runs.
                if self.wait_for.get('sum') and self.last_sum_stamp < t - self.seen_lag - 1e-6:
                    missing.append('sum')
            if not missing:
                return
            if time.monotonic() > end:
                for k in missing:
                    self.wait_for[k] = False
                rospy.logwarn('pilot: at %.1f s the %s had not come after %.1f s; steps no longer wait for it', t,
                              ', '.join(missing), self.input_timeout)
                return
            time.sleep(0.001)

    def on_nav_status(self, m):
        with self.lock:
            self.nav_state = m

    def yaw(self):
        try:
            t = self.tf.lookup_transform(self.map_frame, self.robot_frame, rospy.Time(0) if self.pose_at is None else self.pose_at)
            q = t.transform.rotation
            return 2.0 * math.atan2(q.z, q.w)
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            return None

    def pose(self):
        try:
            t = self.tf.lookup_transform(self.map_frame, self.robot_frame, rospy.Time(0) if self.pose_at is None else self.pose_at)
            return t.transform.translation.x, t.transform.translation.y
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            if self.pose_at is not None:  # not there (yet): the latest, as outside lockstep
                try:
                    t = self.tf.lookup_transform(self.map_frame, self.robot_frame, rospy.Time(0))
                    return t.transform.translation.x, t.transform.translation.y
                except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                    pass
            return None

    def on_clock(self, m):
        if self.joined is None:
            self.joined = m.clock.to_sec()

    def run_lockstep(self):
        """The lockstep loop (instead of rospy.spin and the 0.5 s timer): see the module's docstring."""
        end = time.monotonic() + 120.0
        while not rospy.is_shutdown():
            try:
                clock = LockstepClient('pilot', connect_timeout=5.0)
                break
            except RuntimeError as e:
                if time.monotonic() > end:
                    raise
                rospy.logwarn('pilot: %s; trying again', e)
        self.say('in lockstep: steps of 0.1 s, deciding on what came in %.1f s (STM %.1f s) before each' % (self.seen_lag, self.stm_lag))
        while not rospy.is_shutdown():
            self.await_route()
            # To the next multiple of 0.1 s (a pilot that joined between two keeps the grid).
            t = rospy.Time.now().to_sec()
            clock.sleep(max(1e-6, (math.floor(t * 10.0 + 1e-6) + 1.0) / 10.0 - t))
            now = rospy.Time.now()
            t = now.to_sec()
            end = time.monotonic() + 5.0
            while self.joined is None and time.monotonic() < end and not rospy.is_shutdown():
                time.sleep(0.001)  # the /clock that moved the time comes on this node's subscription too
            # Respawned (a node there from the run's start hears the clock within its first
            # second): what this step would decide on went out before this node listened.
            if self.joined and self.joined > 1.0 and t - max(self.seen_lag, self.stm_lag) < self.joined - 1e-6:
                continue
            # The pose of the step before (tf's odometry comes every 0.1 s), on the 0.1 s grid.
            self.pose_at = rospy.Time(max(0.0, round((t - self.seen_lag) * 10.0) / 10.0))
            self.await_inputs(t)
            with self.lock:
                cut_stm = t - self.stm_lag + 1e-6
                due = [m for m in self.stm_in if m.header.stamp.to_sec() <= cut_stm]
                if due:
                    self.obstacles = list(due[-1].obstacles)
                    self.stm_in = [m for m in self.stm_in if m.header.stamp.to_sec() > cut_stm]
                cut = t - self.seen_lag + 1e-6
                due = sorted((m for m in self.status_in if m.header.stamp.to_sec() <= cut), key=lambda m: m.header.stamp.to_sec())
                self.status_in = [m for m in self.status_in if m.header.stamp.to_sec() > cut]
                for m in due:
                    self.on_status(m)
                due = [m for m in self.sum_in if m.header.stamp.to_sec() <= cut]
                if due:
                    self.sum_lost = due[-1].lost
                    self.sum_in = [m for m in self.sum_in if m.header.stamp.to_sec() > cut]
                if abs(t / 0.5 - round(t / 0.5)) < 1e-4:
                    self.on_timer(None)

    def await_route(self):
        """After a failed leg: hold the simulation (do not step) until the navigator's new route
        has come and been taken up, or the navigator has given its verdict, or route_wait s."""
        if self.awaiting is None:
            return
        route_id, since = self.awaiting
        end = time.monotonic() + self.route_wait
        while not rospy.is_shutdown() and time.monotonic() < end:
            with self.lock:
                if self.route is not None and self.route.id != route_id:
                    break
                n = self.nav_state
                if n is not None and n.header.stamp >= since and n.state in (NavigatorStatus.FAILED, NavigatorStatus.CANCELLED,
                                                                             NavigatorStatus.COMPLETE, NavigatorStatus.IDLE):
                    break
            time.sleep(0.002)
        else:
            if not rospy.is_shutdown():
                rospy.logwarn('pilot: no new route %.0f s after the failed leg; letting the simulation run on', self.route_wait)
        with self.lock:
            self.awaiting = None

    def on_route(self, r):
        # A leg's facts and landmarks come from long-term memory: the meadow map is latched and
        # out before any route, but this node's copy may still be on its way (wall time).
        end = time.monotonic() + 10.0
        while not self.map_seen and time.monotonic() < end and not rospy.is_shutdown():
            time.sleep(0.002)
        with self.lock:
            if self.route is not None and r.id == self.route.id:
                return
            first_seen = self.route is None
            self.route = r
            self.attempts = {}
            if not r.legs:
                self.cur = -1
                self.items = []
                self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
                self.say('route %d withdrawn: every SI removed' % r.id)
                return
            self.items = [Item(l, i) for i, l in enumerate(r.legs)]
            self.say('route %d deposited: %d legs, %.1f m' % (r.id, len(r.legs), r.length))
            k = self.resume_leg(r) if first_seen else 0
            if k:
                self.say('picking route %d up at leg %d, the leg nearest the robot (this pilot started mid-route)' % (r.id, k))
            self.start_item(k)

    def resume_leg(self, r):
        """A pilot (re)started while a route is out (the route is latched): the leg whose segment
        lies nearest the robot, so that a respawned pilot does not drive back to the start."""
        p = self.pose()
        if p is None:
            return 0

        def dist(leg):
            ax, ay, bx, by = leg.start.x, leg.start.y, leg.end.x, leg.end.y
            vx, vy = bx - ax, by - ay
            L2 = vx * vx + vy * vy
            t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * vx + (p[1] - ay) * vy) / L2))
            return math.hypot(p[0] - (ax + t * vx), p[1] - (ay + t * vy))
        return min(range(len(r.legs)), key=lambda i: (dist(r.legs[i]), -i))

    def near(self, leg):
        return [o for o in self.obstacles if near_segment(o.position, leg.start, leg.end, self.corridor + o.radius)]

    def leg_facts(self, k, stalled=False):
        it = self.items[k]
        leg = it.leg
        return self.rules.facts({'start': (leg.start.x, leg.start.y), 'end': (leg.end.x, leg.end.y), 'terrain': leg.terrain,
                                 'width': leg.width, 'length': leg.length,
                                 'crosses_transition_zone': leg.crosses_transition_zone}, k, len(self.items),
                                len(self.near(leg)), it.local, stalled, len(self.landmarks_near(leg)), self.goal_kind())

    def start_item(self, k):
        it = self.items[k]
        leg = it.leg
        facts = self.leg_facts(k)
        sis, fired = self.rules.choose(facts)
        finders = [t for t in sis if t['schema'] in rules.PERCEPTUAL]
        sis = [t for t in sis if t['schema'] not in rules.PERCEPTUAL]
        self.sis, self.leg_sis = {t['id'] for t in sis}, sis
        self.stall_sis, self.moving_since = set(), None
        self.cur, self.leg_start = k, rospy.Time.now()
        budget = leg.length / max(1e-3, self.speed_fraction * self.velocity)
        self.deadline = self.leg_start + rospy.Duration(self.deadline_factor * budget + self.deadline_slack)
        self.stalled_since, self.best, self.best_time = None, None, self.leg_start
        self.block_until, self.block_waiting = None, False
        self.running_seen = False  # a goal-reached from the leg before may still be on its way
        self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[to_si(t, leg) for t in sis]))
        sought = self.find_landmarks(finders, leg) if finders else []
        what = 'detour leg %d for leg %d' % (k, it.route_leg) if it.local else 'leg %d' % it.route_leg
        if not it.local:
            self.send(it.route_leg, LegStatus.STARTED, 'schemas: ' + ', '.join('%s (%s)' % (t['id'], t['schema']) for t in sis))
        lms = self.landmarks_near(leg)
        self.say('%s of route %d: %s, %s, %.1f m long, %.1f m wide%s%s%s; rules: %s; schemas: %s; deadline %.0f s%s' % (
            what, self.route.id, facts['terrain'] or '?', facts['kind'], facts['leg_length'], facts['leg_width'],
            ', crosses a transition zone' if facts['crosses_transition_zone'] else '',
            ', landmarks in sight: ' + ' '.join(lms) if lms else '',
            ', the route ends at a %s' % facts['goal_kind'] if facts['last_leg'] and facts['goal_kind'] != 'point' else '',
            '; '.join(fired), ', '.join(t['id'] for t in sis), (self.deadline - self.leg_start).to_sec(),
            '; find-landmark: %s' % ' '.join(sought) if sought else ''))

    def send(self, route_leg, status, reason, blocking=()):
        m = LegStatus(route_id=self.route.id, leg_index=route_leg, status=status, reason=reason)
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = 'map'
        m.blocking_obstacles = list(blocking)
        self.leg_pub.publish(m)

    def item_done(self):
        it = self.items[self.cur]
        last_of_leg = self.cur + 1 >= len(self.items) or self.items[self.cur + 1].route_leg != it.route_leg
        if last_of_leg:
            for j in range(it.route_leg, it.through + 1):
                self.send(j, LegStatus.COMPLETE, 'goal of the leg reached' + (' (after a local detour)' if it.local else ''))
        else:
            self.say('detour leg %d for leg %d done' % (self.cur, it.route_leg))
        if self.cur + 1 < len(self.items):
            self.start_item(self.cur + 1)
        else:
            self.say('route %d done: the goal is reached' % self.route.id)
            self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
            self.cur = -1

    def trouble(self, reason, local_first=True):
        """The leg cannot go on as it is: local path reorientation first, else fail it upward."""
        it = self.items[self.cur]
        n = self.attempts.get(it.route_leg, 0)
        if local_first and n < self.local_attempts:
            self.attempts[it.route_leg] = n + 1
            detour, why, through = self.reorient(it)
            if detour:
                self.send(it.route_leg, LegStatus.REPLANNING_LOCALLY, '%s: local path reorientation %d: %d detour legs, %.1f m'
                          % (reason, n + 1, len(detour), sum(l.length for l in detour)))
                self.say('leg %d: %s; local path reorientation %d round %d obstacles from STM: %d detour legs to the end of %s'
                         % (it.route_leg, reason, n + 1, len(self.near(it.leg)), len(detour),
                            'the leg' if through == it.route_leg else 'leg %d (%s)' % (through, self.skip_why)))
                # The detour stands in for the rest of the route legs it reaches the end of.
                k = self.cur
                while k + 1 < len(self.items) and self.items[k + 1].route_leg <= through:
                    k += 1
                self.items[self.cur:k + 1] = [Item(l, it.route_leg, True, through) for l in detour]
                self.start_item(self.cur)
                return
            self.say('leg %d: %s; no local path reorientation: %s' % (it.route_leg, reason, why))
            reason = '%s; no local route (%s)' % (reason, why)
        self.fail(reason)

    def target_leg(self, it, p):
        """The route leg whose end a local path reorientation heads for: this one, or the next
        when this leg's end is itself the trouble (held off it, or an STM obstacle on it)."""
        j = it.through
        self.skip_why = ''
        while j + 1 < len(self.route.legs):
            end = self.route.legs[j].end
            if math.hypot(end.x - p[0], end.y - p[1]) < self.skip_radius:
                self.skip_why = 'held off the waypoint of leg %d %.1f m away' % (j, math.hypot(end.x - p[0], end.y - p[1]))
            else:
                on = [o for o in self.obstacles if math.hypot(o.position.x - end.x, o.position.y - end.y) < o.radius + self.end_clearance]
                if not on:
                    break
                self.skip_why = 'an obstacle STM holds lies on the waypoint of leg %d' % j
            j += 1
        return j

    def reorient(self, it):
        """A local route from the robot to the end of the route leg (or a later one, target_leg)
        round the STM obstacles near it."""
        p = self.pose()
        if p is None:
            return None, 'no pose of the robot (tf %s -> %s)' % (self.map_frame, self.robot_frame), it.through
        through = self.target_leg(it, p)
        end = self.route.legs[through].end
        req = PlanPathRequest()
        req.start.header.frame_id = req.goal.header.frame_id = self.map_frame
        req.start.pose.position.x, req.start.pose.position.y = p
        req.start.pose.orientation.w = req.goal.pose.orientation.w = 1.0
        req.goal.pose.position = end
        req.search = self.route.search
        near = [o for o in self.obstacles
                if math.hypot(o.position.x - end.x, o.position.y - end.y) > o.radius + 0.5 and
                math.hypot(o.position.x - p[0], o.position.y - p[1]) < 10.0]
        req.deposit = False
        # Every obstacle STM holds near the robot first; when they leave no way (a reading's arc
        # is wider than a cone: the arcs of two cones 7 ft apart can close the gap between them),
        # only the cells STM is surest of (mean value >= reorient_certain).
        res = None
        for blockers in (near, [o for o in near if o.certainty >= self.reorient_certain]):
            if res is not None and len(blockers) == len(req.blocking_obstacles):
                break
            req.blocking_obstacles = blockers
            try:
                self.plan.wait_for_service(2.0)
                res = self.plan(req)
            except (rospy.ServiceException, rospy.ROSException) as e:
                return None, 'the navigator does not answer (%s)' % e, through
            if res.status == res.OK and res.route.legs:
                return list(res.route.legs), '', through
        return None, res.reason or 'no path', through

    def fail(self, reason):
        it = self.items[self.cur]
        leg = self.route.legs[it.route_leg]
        blocking = self.near(leg)
        if self.lockstep:
            self.awaiting = (self.route.id, rospy.Time.now())
        self.send(it.route_leg, LegStatus.FAILED, reason, blocking)
        self.say('leg %d failed: %s; %d obstacles from STM reported; the navigator replans' % (it.route_leg, reason, len(blocking)))
        self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
        self.cur = -1

    def on_status(self, s):
        with self.lock:
            if self.cur < 0 or self.leg_start is None or s.header.stamp <= self.leg_start or self.looking.since() is not None:
                return
            if s.status == SchemaStatus.RUNNING:
                self.running_seen = True
            if s.status == SchemaStatus.GOAL_REACHED and (self.running_seen or (s.header.stamp - self.leg_start).to_sec() > 1.0):
                # Only where this leg ends: a goal-reached of the leg before can still come in
                # after this leg started (the schema manager takes the new SIs up later in
                # simulated time, and this node is not in the lockstep).
                leg, p = self.items[self.cur].leg, self.pose()
                if p is not None and math.hypot(leg.end.x - p[0], leg.end.y - p[1]) > self.goal_check:
                    return
                self.item_done()
            elif s.status == SchemaStatus.BLOCKED:
                if self.route is not None and self.route.wait_on_blockage:
                    if self.block_until is None:
                        self.block_until = s.header.stamp + rospy.Duration(self.blockage_patience)
                        self.say('leg %d: blocked on the only way to the goal: it waits up to %.0f s for the way to '
                                 'clear (L3615)' % (self.items[self.cur].route_leg, self.blockage_patience))
                    if s.header.stamp <= self.block_until:
                        self.block_waiting = True
                        return
                self.trouble('blocked: ' + s.reason, local_first=False)
            elif s.status == SchemaStatus.STALLED:
                self.moving_since = None
                if self.stalled_since is None:
                    self.stalled_since = s.header.stamp
                    self.on_stall(True)
            elif s.status == SchemaStatus.RUNNING:
                self.stalled_since = None
                if self.block_waiting:
                    # Not blocked now: the leg's monitors start afresh from here (its patience
                    # does not: blocked again later, it waits only for what is left of it).
                    self.block_waiting = False
                    self.best, self.best_time = None, s.header.stamp
                if self.stall_sis:
                    if self.moving_since is None:
                        self.moving_since = s.header.stamp
                    elif (s.header.stamp - self.moving_since).to_sec() > self.stall_hold:
                        self.on_stall(False)

    def on_stall(self, stalled):
        """The rules again with the stall as a fact: what they add now is instantiated while the
        stall lasts (Fig. 50's noise) and removed once the robot moves again (L2272). The whole
        set is restated (REPLACE_ALL): the SIs it repeats keep running with their state, and the
        latched command stays the truth for a schema manager that restarts."""
        leg = self.items[self.cur].leg
        if stalled:
            sis, fired = self.rules.choose(self.leg_facts(self.cur, stalled=True))
            new = [t for t in sis if t['id'] not in self.sis and t['schema'] not in rules.PERCEPTUAL]
            if new:
                self.stall_sis = {t['id'] for t in new}
                self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL,
                                                   instantiations=[to_si(t, leg) for t in self.leg_sis + new]))
                self.say('stalled on leg %d: %s added (%s)' % (self.items[self.cur].route_leg, ', '.join(sorted(self.stall_sis)),
                                                              fired[-1] if fired else ''))
        elif self.stall_sis:
            self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[to_si(t, leg) for t in self.leg_sis]))
            self.say('moving again on leg %d: %s removed' % (self.items[self.cur].route_leg, ', '.join(sorted(self.stall_sis))))
            self.stall_sis = set()

    def look_around(self, now):
        """Lost: the leg waits while the robot turns on the spot, a step at a time (L3257); found
        again, or given up after its full turns, the leg starts afresh (its rules, deadline and
        monitors). True while the leg waits."""
        since = self.looking.since()
        starting = self.sum_lost and since is None and not self.looking.blind
        what, heading = self.looking.update(now.to_sec(), self.sum_lost, self.yaw() if starting else None)
        leg = self.items[self.cur].route_leg
        if what == LookAround.NOTHING:
            return False
        if what == LookAround.SEEING:
            self.say('found again on leg %d: no longer on dead reckoning alone' % leg)
            return False
        if what in (LookAround.FOUND, LookAround.GIVE_UP):
            self.say('found again after %.0f s of looking: leg %d starts afresh' % (now.to_sec() - since, leg)
                     if what == LookAround.FOUND else
                     'no landmark found in %g full turn(s) (%.0f s of looking): leg %d goes on by dead reckoning, '
                     'still lost' % (self.looking.turns, now.to_sec() - since, leg))
            self.start_item(self.cur)
            return True
        if since is None:
            self.say('lost on leg %d (the uncertainty manager): the leg waits, the robot turns on the spot to look for '
                     'landmarks (L3257)' % leg)
        if what == LookAround.TURN:
            keep = [to_si(t, self.items[self.cur].leg) for t in self.leg_sis if t['schema'] == 'avoid_static_obstacle']
            look = SchemaInstantiation(id='look', schema='move_ahead', heading=heading)
            look.parameters.append(SchemaParameter(name='gain', value=self.look_gain))
            self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=keep + [look]))
        return True

    def on_timer(self, _):
        with self.lock:
            if self.cur < 0:
                return
            now = rospy.Time.now()
            if self.look_around(now):
                return
            leg = self.items[self.cur].leg
            p = self.pose()
            if p is not None:
                d = math.hypot(leg.end.x - p[0], leg.end.y - p[1])
                if self.best is None or d < self.best - self.progress_distance:
                    self.best, self.best_time = d, now
                if self.cur + 1 < len(self.items) and d < self.pass_radius:
                    ux, uy = leg.end.x - leg.start.x, leg.end.y - leg.start.y
                    passed = (p[0] - leg.end.x) * ux + (p[1] - leg.end.y) * uy >= 0
                    if passed or (now - self.best_time).to_sec() > self.pass_patience:
                        self.say('leg end passed %.1f m off (%s): the next leg' % (d, 'crossed it' if passed else 'no closer for %.0f s' % self.pass_patience))
                        self.item_done()
                        return
            if self.block_waiting:
                return  # waiting on a blockage: its patience, not the stall monitors, ends the wait
            if self.stalled_since is not None and (now - self.stalled_since).to_sec() > self.stop_patience:
                self.trouble('the robot stopped short of the goal for %.0f s (a potential-field minimum)' % self.stop_patience)
            elif (now - self.best_time).to_sec() > self.progress_window:
                self.trouble('no progress toward the end of the leg for %.0f s (%.1f m from it)' % (self.progress_window, self.best or -1))
            elif self.deadline is not None and now > self.deadline:
                self.trouble('the hard deadline of the leg passed (%.0f s)' % (self.deadline - self.leg_start).to_sec())


def main():
    rospy.init_node('pilot')
    try:
        pilot = Pilot()
    except rules.RuleError as e:
        rospy.logfatal('pilot: %s', e)
        raise SystemExit(1)
    if pilot.lockstep:
        pilot.run_lockstep()
    else:
        rospy.spin()


if __name__ == '__main__':
    main()
