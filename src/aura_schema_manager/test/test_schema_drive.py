#!/usr/bin/env python3
"""The motor schema manager drives the simulated DRV (rostest): move-to-goal + avoid-static-
obstacle (sonar, one vector per return) + noise take the robot across a yard past a cone and a
crate only the sonar sees, to the goal, with no contact (ground truth and drv_sim/collisions);
then the SIs are removed and the robot stops. In drv_sim's lockstep: every step of the run is at
the same simulated instant whatever the machine's load."""
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
from aura_msgs.msg import Collision, SchemaCommand, SchemaInstantiation, SchemaParameter, SchemaStatus, SchemaVectors
from nav_msgs.msg import OccupancyGrid, Odometry
from aura_msgs.msg import PerceivedObstacles
from aura_drv_sim.lockstep import AckedPublisher, LockstepClient

FT = 0.3048


def si(id_, schema, **params):
    m = SchemaInstantiation(id=id_, schema=schema)
    for k, v in params.items():
        if k == 'goal':
            m.goal.x, m.goal.y = v
        elif k == 'heading':
            m.heading = v
        else:
            m.parameters.append(SchemaParameter(name=k, value=v))
    return m


class SchemaDriveTest(unittest.TestCase):
    def test_reaches_the_goal_past_unmodeled_obstacles(self):
        rospy.init_node('schema_drive_checker')
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        truth, collisions, status, vectors = [], [], [], []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, truth.append)
        rospy.Subscriber('drv_sim/collisions', Collision, collisions.append)
        rospy.Subscriber('aura/schema_status', SchemaStatus, status.append)
        rospy.Subscriber('aura/schema_vectors', SchemaVectors, vectors.append)
        grids, obstacles = [], []
        rospy.Subscriber('aura/stm/occupancy', OccupancyGrid, grids.append)
        rospy.Subscriber('aura/stm/obstacles', PerceivedObstacles, obstacles.append)
        # Commands acknowledged by the schema manager, sent with the simulation held: each takes
        # effect at the first cycle after the instant it was sent at.
        pub = AckedPublisher('aura/schema_command', SchemaCommand, 'aura/schema_command_ack', latch=True, queue_size=1)
        # The simulator holds t = 0 until this checker joins (lockstep_clients).
        lock = LockstepClient('schema_drive_checker')
        while (not truth or pub.get_num_connections() == 0 or pub.sub.get_num_connections() == 0) and not rospy.is_shutdown():
            time.sleep(0.01)
        lock.sleep(0.5)  # the schema manager has the ring's first scans
        goal = (50 * FT, 15 * FT)
        cmd = SchemaCommand(action=SchemaCommand.REPLACE_ALL)
        cmd.instantiations = [
            si('to_goal', 'move_to_goal', goal=goal, gain=1.0, arrive=0.5 * FT),
            si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0),  # AS-7: S 3 ft, G 1
            si('noise', 'noise', gain=0.3, persistence=25, seed=4),  # 2.5 s at 10 Hz (digest §8.12)
        ]
        self.assertTrue(pub.publish(cmd), 'the schema manager did not acknowledge the command')
        t0 = rospy.Time.now()
        reached = None
        while not rospy.is_shutdown() and (rospy.Time.now() - t0).to_sec() < 900:
            if any(s.status == SchemaStatus.GOAL_REACHED for s in status):
                reached = min(s.header.stamp for s in status if s.status == SchemaStatus.GOAL_REACHED)
                break
            lock.sleep(0.5)
        # Every topic comes on its own connection, some of them (ground truth, at 10 Hz) seconds of
        # simulated time behind the clock when the run goes many times faster than real time:
        # wait until each has gone past the report, so what is checked is the same in every run.
        def wait_past(msgs, stamp, what):
            end = time.monotonic() + 30.0
            while not (msgs and msgs[-1].header.stamp > stamp) and not rospy.is_shutdown():
                self.assertLess(time.monotonic(), end, 'no %s after %.1f s in 30 s of wall time' % (what, stamp.to_sec()))
                lock.sleep(0.1)
        if reached is not None:
            for msgs, what in ((truth, 'ground truth'), (grids, 'STM grid'), (obstacles, 'STM obstacles')):
                wait_past(msgs, reached, what)
        self.assertIsNotNone(reached, 'goal not reached in 900 s simulated; last status %s' %
                             (status[-1].reason if status else 'none'))
        # The schema manager knows only odometry (shaft encoders, Table 3 errors): it stopped where
        # odometry says the goal is; the true pose is off by the dead-reckoning drift.
        run = [t for t in truth if t.header.stamp <= reached]
        p = run[-1].pose.pose.position
        travelled = sum(math.hypot(b.pose.pose.position.x - a.pose.pose.position.x, b.pose.pose.position.y - a.pose.pose.position.y)
                        for a, b in zip(run, run[1:]))
        true_error = math.hypot(p.x - goal[0], p.y - goal[1])
        rospy.loginfo('stopped %.2f m from the goal (true) after %.1f m; true pose at the report (%.9f, %.9f) at %.3f of %d (reported at %.3f; first pose %.3f; %d stamps)', true_error, travelled, p.x, p.y, run[-1].header.stamp.to_sec(), len(run), reached.to_sec(), run[0].header.stamp.to_sec(), len(set(t.header.stamp for t in run)))
        # Odometry at the instant the schema manager reported the goal.
        tf = self.tf.lookup_transform('map', 'base_footprint', reached, rospy.Duration(5.0))
        odo_error = math.hypot(tf.transform.translation.x - goal[0], tf.transform.translation.y - goal[1])
        rospy.loginfo('odometry says %.2f m from the goal', odo_error)
        self.assertLess(odo_error, 0.5 * FT + 0.05, 'stopped away from the goal as odometry sees it')
        self.assertLess(true_error, 0.5 * FT + 0.25 * travelled, 'further from the goal than odometric drift explains')
        self.assertEqual([c.other for c in collisions], [], 'touched something')
        # The robot's disk (1.5 ft) never overlapped the cone (0.6 ft) or the crate.
        cone = (20 * FT, 15.6 * FT)
        closest = min(math.hypot(t.pose.pose.position.x - cone[0], t.pose.pose.position.y - cone[1]) for t in run)
        self.assertGreater(closest, (1.5 + 0.6) * FT)
        # It went round them: some of the path left the straight line.
        self.assertGreater(max(abs(t.pose.pose.position.y - 15 * FT) for t in run), 0.3)
        self.assertTrue(any(len(v.vectors) == 3 for v in vectors))
        # Short-term memory's sonar grid saw the cone on the way: an obstacle there, the cells
        # the robot drove through believed empty.
        # (In lockstep STM publishes after every scan: its last before the report.)
        grid = [g for g in grids if g.header.stamp <= reached]
        obs = [o for o in obstacles if o.header.stamp <= reached]
        self.assertTrue(grid and obs, 'no STM grid (%d) or obstacles (%d) by the goal' % (len(grids), len(obstacles)))
        grid, obs = grid[-1], obs[-1]
        # STM reports obstacles in parts of a few cells, from sonar returns off the cone's near
        # face: one of them must overlap the cone's disc (0.6 ft), not necessarily hold its centre.
        covering = [o for o in obs.obstacles if math.hypot(o.position.x - cone[0], o.position.y - cone[1]) <= o.radius + 0.6 * FT]
        self.assertTrue(covering, 'no STM obstacle overlaps the cone: %s' %
                        [(round(o.position.x, 2), round(o.position.y, 2), round(o.radius, 2)) for o in obs.obstacles])

        def cell(x, y):
            q = grid.info.origin.orientation
            gyaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
            dx, dy = x - grid.info.origin.position.x, y - grid.info.origin.position.y
            u = math.cos(gyaw) * dx + math.sin(gyaw) * dy
            v = -math.sin(gyaw) * dx + math.cos(gyaw) * dy
            i, j = int(u // grid.info.resolution), int(v // grid.info.resolution)
            if 0 <= i < grid.info.width and 0 <= j < grid.info.height:
                return grid.data[j * grid.info.width + i]
            return None
        # (The grid is in odometric coordinates: allow the drift of the 5 m driven when it was seen.)
        around = [cell(cone[0] + dx * grid.info.resolution, cone[1] + dy * grid.info.resolution)
                  for dx in range(-3, 4) for dy in range(-3, 4)]
        self.assertTrue(any(c is not None and c > 60 for c in around), 'the cone is not occupied in the grid: %s' % around)
        start_cell = cell(9 * FT, 15 * FT)
        self.assertIsNotNone(start_cell)
        self.assertTrue(0 <= start_cell < 50, 'where the robot was is not believed empty: %s (around it %s; grid origin %.2f %.2f)' % (
            start_cell, [[cell(9 * FT + dx * grid.info.resolution, 15 * FT + dy * grid.info.resolution) for dx in range(-3, 4)]
                         for dy in range(3, -4, -1)], grid.info.origin.position.x, grid.info.origin.position.y))
        # Removing every SI stops it.
        self.assertTrue(pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL)), 'the removal was not acknowledged')
        t_removed = rospy.Time.now()
        lock.sleep(6.0)
        wait_past(truth, t_removed + rospy.Duration(6.0), 'ground truth')
        wait_past(status, t_removed + rospy.Duration(5.0), 'schema status')
        moved = [math.hypot(t.twist.twist.linear.x, t.twist.twist.linear.y) for t in truth
                 if (t.header.stamp - t_removed).to_sec() >= 3.0]
        self.assertTrue(moved and max(moved) < 0.01, 'still moving with no SI')
        self.assertEqual(status[-1].status, SchemaStatus.IDLE)
        rospy.loginfo('goal reached after %.1f s simulated; closest to the cone %.2f m', (reached - t0).to_sec(), closest)


if __name__ == '__main__':
    rostest.rosrun('aura_schema_manager', 'schema_drive', SchemaDriveTest)
