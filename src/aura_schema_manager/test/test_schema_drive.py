#!/usr/bin/env python3
"""The motor schema manager drives the simulated DRV (rostest): move-to-goal + avoid-static-
obstacle (sonar, one vector per return) + noise take the robot across a yard past a cone and a
crate only the sonar sees, to the goal, with no contact (ground truth and drv_sim/collisions);
then the SIs are removed and the robot stops."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from aura_msgs.msg import Collision, SchemaCommand, SchemaInstantiation, SchemaParameter, SchemaStatus, SchemaVectors
from nav_msgs.msg import OccupancyGrid, Odometry
from aura_msgs.msg import PerceivedObstacles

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
        rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: truth.append(m))
        rospy.Subscriber('drv_sim/collisions', Collision, collisions.append)
        rospy.Subscriber('aura/schema_status', SchemaStatus, status.append)
        rospy.Subscriber('aura/schema_vectors', SchemaVectors, vectors.append)
        pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)
        while not truth and not rospy.is_shutdown():
            rospy.sleep(0.1)
        goal = (50 * FT, 15 * FT)
        cmd = SchemaCommand(action=SchemaCommand.REPLACE_ALL)
        cmd.instantiations = [
            si('to_goal', 'move_to_goal', goal=goal, gain=1.0, arrive=0.5 * FT),
            si('avoid', 'avoid_static_obstacle', sphere_of_influence=3.0 * FT, gain=1.0),  # AS-7: S 3 ft, G 1
            si('noise', 'noise', gain=0.3, persistence=25, seed=4),  # 2.5 s at 10 Hz (digest §8.12)
        ]
        pub.publish(cmd)
        t0 = rospy.Time.now()
        reached = None
        while not rospy.is_shutdown() and (rospy.Time.now() - t0).to_sec() < 900:
            if any(s.status == SchemaStatus.GOAL_REACHED for s in status):
                reached = rospy.Time.now()
                break
            rospy.sleep(0.5)
        self.assertIsNotNone(reached, 'goal not reached in 900 s simulated; last status %s' %
                             (status[-1].reason if status else 'none'))
        # The schema manager knows only odometry (shaft encoders, Table 3 errors): it stopped where
        # odometry says the goal is; the true pose is off by the dead-reckoning drift.
        p = truth[-1].pose.pose.position
        travelled = sum(math.hypot(b.pose.pose.position.x - a.pose.pose.position.x, b.pose.pose.position.y - a.pose.pose.position.y)
                        for a, b in zip(truth, truth[1:]))
        true_error = math.hypot(p.x - goal[0], p.y - goal[1])
        rospy.loginfo('stopped %.2f m from the goal (true) after %.1f m', true_error, travelled)
        # Odometry at the instant the schema manager reported the goal (this checker is not in a
        # lockstep: under load its tf may trail the simulation by seconds, and the latest pose it
        # holds was once 0.53 m short of the goal).
        at = min(s.header.stamp for s in status if s.status == SchemaStatus.GOAL_REACHED)
        tf = self.tf.lookup_transform('map', 'base_footprint', at, rospy.Duration(5.0))
        odo_error = math.hypot(tf.transform.translation.x - goal[0], tf.transform.translation.y - goal[1])
        rospy.loginfo('odometry says %.2f m from the goal', odo_error)
        self.assertLess(odo_error, 0.5 * FT + 0.05, 'stopped away from the goal as odometry sees it')
        self.assertLess(true_error, 0.5 * FT + 0.25 * travelled, 'further from the goal than odometric drift explains')
        self.assertEqual([c.other for c in collisions], [], 'touched something')
        # The robot's disk (1.5 ft) never overlapped the cone (0.6 ft) or the crate.
        cone = (20 * FT, 15.6 * FT)
        closest = min(math.hypot(t.pose.pose.position.x - cone[0], t.pose.pose.position.y - cone[1]) for t in truth)
        self.assertGreater(closest, (1.5 + 0.6) * FT)
        # It went round them: some of the path left the straight line.
        self.assertGreater(max(abs(t.pose.pose.position.y - 15 * FT) for t in truth), 0.3)
        self.assertTrue(any(len(v.vectors) == 3 for v in vectors))
        # Short-term memory's sonar grid saw the cone on the way: an obstacle there, the cells
        # the robot drove through believed empty.
        grid = rospy.wait_for_message('aura/stm/occupancy', OccupancyGrid, timeout=30)
        obs = rospy.wait_for_message('aura/stm/obstacles', PerceivedObstacles, timeout=30)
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
        self.assertTrue(0 <= start_cell < 50, 'where the robot was is not believed empty: %s' % start_cell)
        # Removing every SI stops it.
        pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
        rospy.sleep(3.0)
        n0 = len(truth)
        rospy.sleep(3.0)
        moved = [math.hypot(t.twist.twist.linear.x, t.twist.twist.linear.y) for t in truth[n0:]]
        self.assertTrue(moved and max(moved) < 0.01, 'still moving with no SI')
        self.assertEqual(status[-1].status, SchemaStatus.IDLE)
        rospy.loginfo('goal reached after %.1f s simulated; closest to the cone %.2f m', (reached - t0).to_sec(), closest)


if __name__ == '__main__':
    rostest.rosrun('aura_schema_manager', 'schema_drive', SchemaDriveTest)
