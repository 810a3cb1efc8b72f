#!/usr/bin/env python3
"""Panic-stop keeps the robot off a wall when the schema manager is dead (rostest): move-ahead
drives the DRV at the yard's east wall; the schema manager is killed; a runaway motor command
stream keeps pushing it on. The panic monitor, straight from the sonar ring, must stop it
before contact and hold it while the stream goes on (release is the gtest's). Then the control:
with the panic monitor killed too, the same stream runs it into the wall."""
import math
import unittest

import rosnode
import rospy
import rostest
from aura_msgs.msg import Collision, MotorCommand, Panic, SchemaCommand, SchemaInstantiation, SchemaParameter
from nav_msgs.msg import Odometry

FT = 0.3048
WALL_X = 60 * FT - 0.0  # the border's east side
ROBOT_R = 1.5 * FT


class PanicStopTest(unittest.TestCase):
    def test_panic_stop_without_the_schema_manager(self):
        rospy.init_node('panic_checker')
        truth, collisions, panics = [], [], []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, truth.append)
        rospy.Subscriber('drv_sim/collisions', Collision, collisions.append)
        rospy.Subscriber('aura/panic', Panic, panics.append)
        schemas = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)
        motor = rospy.Publisher('motor_command', MotorCommand, queue_size=10)
        while not truth and not rospy.is_shutdown():
            rospy.sleep(0.1)
        ahead = SchemaInstantiation(id='ahead', schema='move_ahead', heading=0.0)
        ahead.parameters = [SchemaParameter(name='gain', value=2.0)]
        schemas.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[ahead]))
        # Let it get going, then kill the schema manager mid-run.
        t0 = rospy.Time.now()
        while truth[-1].pose.pose.position.x < 48 * FT + 0.3 and (rospy.Time.now() - t0).to_sec() < 60 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        self.assertGreater(truth[-1].pose.pose.position.x, 48 * FT + 0.3, 'move-ahead did not move it')
        rosnode.kill_nodes(['motor_schema_manager'])

        def push(vx, vy, seconds):
            """A runaway stream of motor commands for (vx, vy) in the map frame."""
            end = rospy.Time.now() + rospy.Duration(seconds)
            rate = rospy.Rate(10)
            while rospy.Time.now() < end and not rospy.is_shutdown():
                q = truth[-1].pose.pose.orientation
                yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
                m = MotorCommand()
                m.header.stamp = rospy.Time.now()
                m.header.frame_id = 'base_footprint'
                m.velocity.x = math.cos(-yaw) * vx - math.sin(-yaw) * vy
                m.velocity.y = math.sin(-yaw) * vx + math.cos(-yaw) * vy
                motor.publish(m)
                rate.sleep()

        push(0.3, 0.0, 30.0)  # a runaway stream, straight at the wall, long enough to get there
        x = truth[-1].pose.pose.position.x
        clearance = WALL_X - (x + ROBOT_R)
        rospy.loginfo('stopped with %.2f m to the wall at (%.2f, %.2f); panics %s', clearance, x, truth[-1].pose.pose.position.y, [(p.action, p.source, round(p.range, 2)) for p in panics][:12])
        self.assertEqual([c.other for c in collisions], [], 'touched the wall')
        self.assertGreater(clearance, 0.05)
        self.assertLess(clearance, 1.0, 'stopped far from the wall: was it stopped by something else?')
        stops = [p for p in panics if p.action == Panic.STOP]
        self.assertGreater(len(stops), 5, 'a continuous stream of stops')
        self.assertTrue(all(p.range < 0.6096 + 0.06 for p in stops))
        speed = math.hypot(truth[-1].twist.twist.linear.x, truth[-1].twist.twist.linear.y)
        self.assertLess(speed, 0.01, 'held while the stream goes on')
        # The control: without the reflex the same stream runs it into the wall.
        rosnode.kill_nodes(['panic_monitor'])
        rospy.sleep(0.5)
        release = rospy.Publisher('aura/panic', Panic, queue_size=1)
        while release.get_num_connections() < 2 and not rospy.is_shutdown():  # the vehicle interface and us
            rospy.sleep(0.1)
        for _ in range(3):  # the latch the dead monitor left
            release.publish(Panic(action=Panic.RELEASE, source='panic_checker', sonar=-1))
            rospy.sleep(0.1)
        push(0.3, 0.0, 20.0)
        rospy.loginfo('control: x %.2f, collisions %d, last panic %s', truth[-1].pose.pose.position.x, len(collisions), panics[-1].action)
        self.assertTrue(collisions, 'without panic-stop it should have hit the wall')


if __name__ == '__main__':
    rostest.rosrun('aura_perception', 'panic', PanicStopTest)
