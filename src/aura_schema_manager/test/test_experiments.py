#!/usr/bin/env python3
"""The HARV experiments of Ch. VIII §2 in the simulator (rostest; digest ch5 AS-7 to AS-13),
with the text's parameters where it gives them, asserting on ground truth and on
drv_sim/collisions. The launch file picks the world and the experiment (~experiment):

  hall          AS-9 in a plain 8 ft hall: 0 degrees from 1 ft off centre (it centres), then a
                -45 degree heading error (into the south wall): it still goes down the hall
  hall_door     AS-9 with a +45 degree heading error past an open doorway on the other side,
                which the sonar door finder (L2844-2848) reports
  door_entry    AS-11 / Fig. 87: move-ahead 45 degrees into a wall, gain 1.3; avoid sphere
                2.5 ft, gain 0.7 (L3611): it slides along the wall and goes through the door
  leader        AS-13 / Fig. 89: follow-the-leader through a 60 degree turn; it settles in the
                potential well behind the leader when she stops
  impatient     AS-12 / Fig. 88: move-ahead into a closed door roves at the corridor's end and
                goes through when the door opens
  herding       AS-7 / Fig. 81: avoid only; it rests until a person walks up behind it, is
                pushed ahead, and rests again
  explore       AS-8 / Fig. 82: noise + avoid wander a room with posts without touching them
  stall         Fig. 50 / AS-3: move-to-goal + avoid stall head-on in front of a box (STALLED is
                reported); noise added breaks the symmetry and the goal is reached
  sidewalk      Fig. 49 / AS-4: a hall's stay-on-path (no yield) stops at a crate across it and
                reports BLOCKED; a sidewalk's (yield) lowers its field, goes round, comes back
  perceived     Fig. 51: avoid bound to find-obstacle (sonar_processor tracks, 70% threshold)
                takes the robot past the cone yard's obstacles to the goal
"""
import bisect
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
from aura_drv_sim.lockstep import AckedPublisher, LockstepClient
from aura_msgs.msg import Collision, Doors, SchemaCommand, SchemaInstantiation, SchemaParameter, SchemaStatus, SchemaVectors
from nav_msgs.msg import Odometry
from visualization_msgs.msg import MarkerArray

FT = 0.3048
ROBOT_R = 1.5 * FT


def yaw_of(odom):
    q = odom.pose.pose.orientation
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def si(id_, schema, perceptual='', threshold=0.0, **params):
    m = SchemaInstantiation(id=id_, schema=schema, perceptual_schema=perceptual, certainty_threshold=threshold)
    for k, v in params.items():
        if k == 'goal':
            m.goal.x, m.goal.y = v
        elif k == 'heading_deg':
            m.heading = math.radians(v)
        else:
            m.parameters.append(SchemaParameter(name=k, value=v))
    return m


class Experiment(unittest.TestCase):
    def setUp(self):
        rospy.init_node('experiment_checker', anonymous=True)
        self.truth, self.collisions, self.status, self.vectors, self.movers, self.doors = [], [], [], [], [], []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: self.truth.append(
            (m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y)), tcp_nodelay=True)
        self.truth_yaw, self.odom = [], []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: self.truth_yaw.append((m.header.stamp.to_sec(), yaw_of(m))), tcp_nodelay=True)
        rospy.Subscriber('odom', Odometry, lambda m: self.odom.append(
            (m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m))), tcp_nodelay=True)
        rospy.Subscriber('drv_sim/collisions', Collision, self.collisions.append, tcp_nodelay=True)
        rospy.Subscriber('aura/schema_status', SchemaStatus, self.status.append, tcp_nodelay=True)
        rospy.Subscriber('aura/schema_vectors', SchemaVectors, self.vectors.append, tcp_nodelay=True)
        rospy.Subscriber('drv_sim/moving_obstacles', MarkerArray, lambda m: self.movers.append(
            (rospy.Time.now().to_sec(), [(k.pose.position.x, k.pose.position.y) for k in m.markers])), tcp_nodelay=True)
        rospy.Subscriber('aura/doors', Doors, lambda m: self.doors.append(m), tcp_nodelay=True)
        # Commands are acknowledged by the schema manager: each is sent with the simulation held
        # and takes effect at the first cycle after the instant it was sent at, in every run.
        self.pub = AckedPublisher('aura/schema_command', SchemaCommand, 'aura/schema_command_ack', latch=True, queue_size=1)
        # What the schema manager believes (odometry through tf), sampled as the run goes.
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.believed = []
        # The simulator runs in lockstep and waits at t = 0 for this checker (lockstep_clients):
        # everything below happens at the same simulated instants however loaded the machine is.
        self.lock = LockstepClient('experiment_checker')
        while (not self.truth or self.pub.get_num_connections() == 0 or self.pub.sub.get_num_connections() == 0) \
                and not rospy.is_shutdown():
            time.sleep(0.01)
        # Half a second standing before the first command: by then the schema manager has the
        # sonar ring's first scans and knows when the next one is owed (its lockstep waits).
        self.lock.sleep(0.5)

    def command(self, *sis):
        self.assertTrue(self.pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=list(sis))),
                        'the schema manager did not acknowledge the command')

    # What the checker decides on is what was published at least one cycle (0.1 s) before the
    # instant it decides at: that much has reached it in every run (it went out before the
    # simulator went on), while what was published at the instant itself may or may not have.
    SEEN_LAG = 0.1

    def cutoff(self):
        cut = rospy.Time.now().to_sec() - self.SEEN_LAG + 1e-6
        # Each topic comes on a connection of its own: at many times real time the ground truth
        # and the status may still be on their way when the clock is past them (a deep queue
        # keeps them all); wait (wall time) until both have come up to the cutoff.
        # (Both at 10 Hz in lockstep, on the 0.1 s grid: the last at or before the cutoff.)
        last = math.floor(cut * 10.0 + 1e-6) / 10.0 - 1e-6
        end = time.monotonic() + 10.0
        while not rospy.is_shutdown() and time.monotonic() < end and cut > 0.0 and not (
                self.truth and self.truth[-1][0] >= last and self.status and self.status[-1].header.stamp.to_sec() >= last):
            time.sleep(0.001)
        return cut

    def run_until(self, seconds, done=None):
        """Simulated seconds, or until done() holds; True when done() held."""
        t_end = rospy.Time.now().to_sec() + seconds
        while not rospy.is_shutdown() and rospy.Time.now().to_sec() < t_end:
            try:
                at = rospy.Time(max(0.0, round((self.cutoff() - 1e-6) * 10.0) / 10.0))
                tr = self.tf.lookup_transform('map', 'base_footprint', at)
                self.believed.append((tr.header.stamp.to_sec(), tr.transform.translation.x / FT, tr.transform.translation.y / FT))
            except (tf2_ros.LookupException, tf2_ros.ExtrapolationException, tf2_ros.ConnectivityException):
                pass
            if done is not None and done():
                return True
            self.lock.sleep(0.5)
        return done is not None and done()

    def reported(self, status, after=None):
        """The schema manager reported `status` (after `after`, s) by the cutoff."""
        cut = self.cutoff()
        return any(s.status == status and s.header.stamp.to_sec() <= cut and (after is None or s.header.stamp.to_sec() > after)
                   for s in self.status)

    def settle_after(self, status):
        """Wait until 1 s of simulated time after the first `status` report, on a 0.5 s boundary:
        the script then acts at an instant fixed by the (lockstep) schema manager's report, not by
        when this checker happened to receive it (under load one lockstep sleep later)."""
        t = min(s.header.stamp.to_sec() for s in self.status if s.status == status)
        target = math.ceil((t + 1.0) / 0.5 - 1e-6) * 0.5
        now = rospy.Time.now().to_sec()
        if target > now:
            self.lock.sleep(target - now)

    def pose(self):
        """The true pose (ft) at the cutoff."""
        cut = self.cutoff()
        for t, x, y in reversed(self.truth):
            if t <= cut:
                return x / FT, y / FT
        return self.truth[0][1] / FT, self.truth[0][2] / FT

    def since(self, t0):
        return [(t, x / FT, y / FT) for t, x, y in self.truth if t >= t0]

    def odom_to_truth(self, t, x, y):
        """A point the robot placed by odometry at time t, where it truly is (m): the dead-reckoning
        drift of the pose it was seen from taken out."""
        def at(seq):
            stamps = [p[0] for p in seq]
            return seq[min(bisect.bisect_left(stamps, t), len(seq) - 1)]
        o, tr, ty = at(self.odom), at(self.truth), at(self.truth_yaw)
        dx, dy = x - o[1], y - o[2]
        c, s = math.cos(ty[1] - o[3]), math.sin(ty[1] - o[3])
        return tr[1] + c * dx - s * dy, tr[2] + s * dx + c * dy

    def assert_no_contact(self):
        self.assertEqual([(c.other, round(c.position.x / FT, 1), round(c.position.y / FT, 1)) for c in self.collisions], [],
                         'touched something')

    def path_length(self, pts):
        return sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(pts, pts[1:]))

    # --- the experiments ------------------------------------------------------------------
    def run_hall(self):
        # 0 degrees from 1 ft off centre: avoid S = 2.5 ft (both walls in range only when centred
        # within 1 ft: it centres), G = 1 (AS-9).
        self.command(si('ahead', 'move_ahead', heading_deg=0.0, gain=1.0),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=2.5 * FT, gain=1.0))
        t0 = rospy.Time.now().to_sec()
        self.assertTrue(self.run_until(400, lambda: self.pose()[0] >= 35.0), 'did not get 35 ft down the hall: at %.1f, %.1f ft' % self.pose())
        second_half = [p for p in self.since(t0) if p[1] >= 20.0]
        offset = sum(abs(p[2] - 4.0) for p in second_half) / len(second_half)
        rospy.loginfo('hall, 0 deg: mean offset from the centreline over x 20-35 ft: %.2f ft', offset)
        self.assertLess(offset, 0.5, 'not centred')
        # -45 degrees: into the south wall; the hall still guides it (the text's +-45 degree band).
        self.command(si('ahead', 'move_ahead', heading_deg=-45.0, gain=1.0),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=2.5 * FT, gain=1.0))
        t1 = rospy.Time.now().to_sec()
        self.assertTrue(self.run_until(500, lambda: self.pose()[0] >= 60.0), 'stuck at -45 deg: at %.1f, %.1f ft' % self.pose())
        ys = [p[2] for p in self.since(t1)]
        rospy.loginfo('hall, -45 deg: y between %.2f and %.2f ft', min(ys), max(ys))
        self.assertGreater(min(ys), 1.5, 'the robot disk left the hall')
        self.assert_no_contact()

    def run_hall_door(self):
        self.command(si('ahead', 'move_ahead', heading_deg=45.0, gain=1.0),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=2.5 * FT, gain=1.0))
        t0 = rospy.Time.now().to_sec()
        self.assertTrue(self.run_until(600, lambda: self.pose()[0] >= 55.0), 'stuck at +45 deg: at %.1f, %.1f ft' % self.pose())
        ys = [p[2] for p in self.since(t0) if p[1] >= 10.0]
        rospy.loginfo('hall, +45 deg: leans on the north wall at y %.2f-%.2f ft', min(ys), max(ys))
        self.assertGreater(min(ys), 1.5, 'went into the doorway on the other side')
        self.assertLess(max(ys), 8.0 - 1.5)
        self.assert_no_contact()
        # The door finder saw the doorway on the right: 6 ft wide at x 30-36 ft, y = 0.
        self.assertTrue(self.doors, 'no door found')
        # Doors are placed in the odometric frame; seen from the true pose they must be the doorway.
        found = []
        for d in self.doors[-1].doors:
            x, y = self.odom_to_truth(d.header.stamp.to_sec(), d.center.x, d.center.y)
            found.append((x / FT, y / FT, d.width / FT, d.side))
        rospy.loginfo('doors found (x, y true, width ft, side): %s', found)
        ok = [d for d in found if 30.0 <= d[0] <= 36.0 and abs(d[1]) < 1.0 and 3.5 <= d[2] <= 8.5 and d[3] == 1]
        self.assertTrue(ok, 'no door at x 30-36 ft on the right: %s' % found)

    def run_door_entry(self):
        self.command(si('ahead', 'move_ahead', heading_deg=-45.0, gain=1.3),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=2.5 * FT, gain=0.7))
        t0 = rospy.Time.now().to_sec()
        self.assertTrue(self.run_until(600, lambda: self.pose()[1] < 11.0), 'did not go through the door: at %.1f, %.1f ft' % self.pose())
        pts = self.since(t0)
        crossing = next(p for p in pts if p[2] < 14.75)
        along = [p[2] for p in pts if 8.0 <= p[1] <= 18.0]
        rospy.loginfo('door entry: through the wall line at x = %.2f ft; stand-off along the wall %.2f-%.2f ft', crossing[1],
                      min(along) if along else float('nan'), max(along) if along else float('nan'))
        self.assertTrue(20.0 <= crossing[1] <= 26.0, 'crossed the wall line outside the door')
        self.assert_no_contact()

    def run_leader(self):
        # The digest's formula (§8.16) with G = 1 only keeps up with her 0.3 ft/s at the abandonment
        # distance itself (|V| = 1 is 0.3 ft/s): G = 2 holds the gap at 5.5 ft while she walks.
        self.command(si('follow', 'follow_the_leader', gain=2.0, well=3.0 * FT, abandon=8.0 * FT, spread=2))
        t0 = rospy.Time.now().to_sec()
        self.run_until(290)
        gaps = []
        stamps = [p[0] for p in self.truth]
        for t, ms in self.movers:
            if t < t0 or not ms:
                continue
            near = self.truth[min(bisect.bisect_left(stamps, t), len(stamps) - 1)]
            gaps.append((t, math.hypot(ms[0][0] - near[1], ms[0][1] - near[2]) / FT - 1.5 - 0.75))
        lost = [m.header.stamp.to_sec() for m in self.vectors if m.header.stamp.to_sec() > t0 + 1 for v in m.vectors
                if v.id == 'follow' and not v.active]
        if lost:
            rospy.loginfo('leader: lost from %.1f to %.1f s (instantiated at %.1f s)', min(lost), max(lost), t0)
        end = self.since(rospy.Time.now().to_sec() - 20)
        rospy.loginfo('leader: gap %.2f-%.2f ft, final %.2f ft; %d cycles lost; last 20 s moved %.2f ft', min(g for _, g in gaps),
                      max(g for _, g in gaps), gaps[-1][1], len(lost), self.path_length(end))
        self.assertEqual(len(lost), 0, 'lost the leader')
        self.assertGreater(min(g for _, g in gaps), 2.0, 'came too close to the leader')
        self.assertLess(abs(gaps[-1][1] - 3.0), 0.75, 'did not settle in the well behind her')
        self.assertLess(self.path_length(end), 0.5, 'did not stop when she stopped')
        x, y = self.pose()
        self.assertGreater(y, 35.0, 'did not follow her through the turn')
        self.assert_no_contact()

    def run_impatient(self):
        self.command(si('ahead', 'move_ahead', heading_deg=0.0, gain=1.0, impatience=0.02, max_gain=2.0),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0),
                     si('noise', 'noise', gain=0.3, persistence=25, seed=5))
        t0 = rospy.Time.now().to_sec()
        self.run_until(145)
        before = self.since(t0)
        waiting = self.since(t0 + 100)
        rospy.loginfo('impatient: before the door opens x <= %.1f ft; roved %.2f ft in the last 45 s', max(p[1] for p in before),
                      self.path_length(waiting))
        self.assertLess(max(p[1] for p in before), 40.0 - 1.0, 'got past the closed door')
        self.assertGreater(self.path_length(waiting), 0.3, 'stopped for good at the door')
        self.assertTrue(self.run_until(200, lambda: self.pose()[0] >= 48.0), 'did not go through the open door: at %.1f, %.1f ft' % self.pose())
        self.assert_no_contact()

    def run_herding(self):
        self.command(si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0))
        t0 = rospy.Time.now().to_sec()
        x0, _ = self.pose()
        self.run_until(8)
        rest = self.path_length(self.since(t0))
        self.run_until(130)
        x1, _ = self.pose()
        end = self.since(rospy.Time.now().to_sec() - 20)
        rospy.loginfo('herding: still %.3f ft before the person came; pushed %.1f ft ahead; last 20 s moved %.2f ft', rest, x1 - x0,
                      self.path_length(end))
        self.assertLess(rest, 0.1, 'moved with nothing in its sphere')
        self.assertGreater(x1 - x0, 5.0, 'was not herded')
        self.assertLess(self.path_length(end), 0.3, 'did not settle once the scene was static')
        self.assert_no_contact()

    def run_explore(self):
        self.command(si('noise', 'noise', gain=1.0, persistence=125, seed=2),
                     si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0))
        t0 = rospy.Time.now().to_sec()
        self.run_until(400)
        cells = {(int(p[1] // 2), int(p[2] // 2)) for p in self.since(t0)}
        rospy.loginfo('explore: %d of 150 2 x 2 ft cells visited, %.1f ft travelled', len(cells), self.path_length(self.since(t0)))
        self.assertGreaterEqual(len(cells), 12, 'did not wander')
        self.assert_no_contact()

    def run_stall(self):
        goal = (60 * FT, 40 * FT)
        base = [si('to_goal', 'move_to_goal', goal=goal, gain=1.0, arrive=0.5 * FT),
                si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0)]
        self.command(*base)
        stalled = self.run_until(300, lambda: self.reported(SchemaStatus.STALLED))
        x, y = self.pose()
        rospy.loginfo('stall: STALLED reported at %.1f, %.1f ft', x, y)
        self.assertTrue(stalled, 'no stall reported: at %.1f, %.1f ft' % (x, y))
        self.assertLess(x, 30.0 - 1.5)
        bx, by = self.believed[-1][1:]
        rospy.loginfo('stall: odometry says %.1f, %.1f ft', bx, by)
        self.assertLess(abs(by - 40.0), 1.0, 'it slid off before stalling: not head-on')
        # Fig. 50: noise breaks the stall.
        self.settle_after(SchemaStatus.STALLED)
        self.assertTrue(self.pub.publish(SchemaCommand(action=SchemaCommand.ADD, instantiations=[si('noise', 'noise', gain=0.5, persistence=25, seed=3)])),
                        'the schema manager did not acknowledge the command')
        t1 = rospy.Time.now().to_sec()
        reached = self.run_until(900, lambda: self.reported(SchemaStatus.GOAL_REACHED, after=t1))
        rospy.loginfo('stall: with noise, goal reached after %.0f s', rospy.Time.now().to_sec() - t1)
        self.assertTrue(reached, 'noise did not break the stall: at %.1f, %.1f ft' % self.pose())
        self.assert_no_contact()

    def run_sidewalk(self):
        def sis(yields):
            m = si('path', 'stay_on_path', width=6.0 * FT, gain=1.0, off_path_gain=2.0, **({'yield': 1.0} if yields else {}))
            m.path_start.x, m.path_start.y = 10 * FT, 40 * FT
            m.path_end.x, m.path_end.y = 90 * FT, 40 * FT
            return [si('ahead', 'move_ahead', heading_deg=0.0, gain=1.0), m,
                    si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0)]
        # A hall: the stay-on-path may not yield; it stops and says so.
        self.command(*sis(False))
        blocked = self.run_until(300, lambda: self.reported(SchemaStatus.BLOCKED))
        x, y = self.pose()
        rospy.loginfo('sidewalk: hall stay-on-path BLOCKED at %.1f, %.1f ft', x, y)
        self.assertTrue(blocked, 'no blockage reported: at %.1f, %.1f ft' % (x, y))
        self.assertLess(x, 30.0 - 1.5)
        # A sidewalk: it yields, goes round the crate, and comes back onto the path.
        self.settle_after(SchemaStatus.BLOCKED)
        # After the yield, move-ahead and the crate's flat face (seen by sonar, one push per
        # return) make a head-on minimum, AS-4's offset point obstacle does not: noise, as for
        # Fig. 50's stall and as the pilot adds on one. (Before runs repeated exactly, the
        # timing's own jitter did this work, and the experiment passed most of the time.)
        self.command(*(sis(True) + [si('noise', 'noise', gain=0.3, persistence=25, seed=3)]))
        t1 = rospy.Time.now().to_sec()
        got_round = self.run_until(900, lambda: self.believed and self.believed[-1][1] >= 60.0)
        if not got_round:
            for t, x, y in self.since(t1)[::200]:
                rospy.loginfo('sidewalk: at %.1f s: %.2f, %.2f ft', t, x, y)
            rospy.loginfo('sidewalk: last status %s', [(round(s.header.stamp.to_sec(), 1), s.status, s.reason, round(s.speed, 4)) for s in self.status[-5:]])
        self.assertTrue(got_round, 'did not get round: at %.1f, %.1f ft' % self.pose())
        # The path is followed as odometry sees it (the true track drifts by Table 3's errors).
        pts = [p for p in self.believed if p[0] >= t1]
        off = max(abs(p[2] - 40.0) for p in pts)
        back = [abs(p[2] - 40.0) for p in pts if p[1] >= 55.0] or [float('inf')]
        rospy.loginfo('sidewalk: widest detour %.1f ft off the centreline; %.2f ft off it from x = 55 ft (odometry)', off, max(back))
        self.assertGreater(off, 3.0, 'never left the path (it should have gone round the crate)')
        self.assertLess(max(back), 3.0, 'not back on the sidewalk after the crate')
        self.assert_no_contact()

    def run_perceived(self):
        goal = (50 * FT, 15 * FT)
        self.command(si('to_goal', 'move_to_goal', goal=goal, gain=1.0, arrive=0.5 * FT),
                     si('avoid', 'avoid_static_obstacle', perceptual='find_obstacle', threshold=0.7,
                        sphere_of_influence=3.0 * FT, gain=1.0),
                     si('noise', 'noise', gain=0.3, persistence=25, seed=4))
        done = self.run_until(900, lambda: self.reported(SchemaStatus.GOAL_REACHED))
        self.assertTrue(done, 'goal not reached: at %.1f, %.1f ft' % self.pose())
        children = {v.id for m in self.vectors for v in m.vectors if v.id.startswith('avoid/')}
        waited = {v.id for m in self.vectors for v in m.vectors if v.id.startswith('avoid/') and not v.active}
        acted = {v.id for m in self.vectors for v in m.vectors if v.id.startswith('avoid/') and v.active and
                 math.hypot(v.vector.x, v.vector.y) > 0}
        rospy.loginfo('perceived: %d obstacle SIs instantiated, %d hibernated first, %d acted', len(children), len(waited), len(acted))
        self.assertTrue(acted, 'no perceived obstacle ever pushed')
        self.assertTrue(waited, 'no obstacle SI ever hibernated')
        # The gate itself, on every vector seen: active exactly when the certainty is past 70%.
        wrong = [(v.id, v.certainty, v.active) for m in self.vectors for v in m.vectors
                 if v.id.startswith('avoid/') and v.active != (v.certainty > 0.7)]
        self.assertEqual(wrong, [], 'an obstacle SI acted below its threshold or hibernated above it')
        cone = (20 * FT, 15.6 * FT)
        closest = min(math.hypot(x - cone[0], y - cone[1]) for _, x, y in self.truth)
        reached = min(s.header.stamp.to_sec() for s in self.status if s.status == SchemaStatus.GOAL_REACHED)
        rospy.loginfo('perceived: goal reached at %.3f s; closest to the cone %.6f m (at least %.6f)', reached, closest, 2.1 * FT)
        self.assertGreater(closest, (1.5 + 0.6) * FT)
        self.assert_no_contact()

    def test_experiment(self):
        name = rospy.get_param('~experiment')
        try:
            getattr(self, 'run_' + name)()
        finally:
            if self.truth:
                # The run's fingerprint: in lockstep two runs of an experiment are at the same pose
                # at the same simulated instant (the last whole 10 s the truth was seen at).
                t10 = math.floor(self.truth[-1][0] / 10.0 + 1e-6) * 10.0
                at = [p for p in self.truth if abs(p[0] - t10) < 1e-6]
                if at:
                    rospy.loginfo('%s: true pose at %.1f s: %.9f, %.9f m', name, *at[0])
            self.lock.leave()


if __name__ == '__main__':
    rostest.rosrun('aura_schema_manager', 'experiment', Experiment)
