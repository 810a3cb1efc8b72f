#!/usr/bin/env python3
"""rostest: a DRV whose host falls silent stops by itself (drv_sim's setpoint timeout).

The checker stands in for the vehicle interface: it sends a setpoint every 20 ms of simulated
time, then none, and judges the ground truth. It is the only lockstep client, so every instant
it looks at is the same in every run.
"""
import math
import sys
import time
import unittest

import rospy
import rostest
from aura_drv_sim.lockstep import LockstepClient, wait_for_tick
from aura_msgs.msg import DrvSetpoint
from nav_msgs.msg import Odometry


class WatchdogTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('watchdog_checker')
        cls.truth = None
        rospy.Subscriber('drv_sim/ground_truth', Odometry, cls._on_truth)
        cls.cmd = rospy.Publisher('drv/cmd', DrvSetpoint, queue_size=10, tcp_nodelay=True)
        cls.lock = LockstepClient()
        end = time.monotonic() + 30.0
        while (cls.truth is None or cls.cmd.get_num_connections() == 0) and time.monotonic() < end:
            time.sleep(0.01)
        cls.timeout = rospy.get_param('drv_sim/setpoint_timeout')
        cls.accel = rospy.get_param('drv_sim/max_accel')

    @classmethod
    def _on_truth(cls, m):
        cls.truth = m

    def settle(self):
        """The truth of the last 20 ms tick before now."""
        wait_for_tick([lambda: self.truth.header.stamp.to_sec()], what='ground truth')
        return self.truth

    def speed(self):
        t = self.settle().twist.twist.linear
        return math.hypot(t.x, t.y)

    def x(self):
        return self.settle().pose.pose.position.x

    def send(self, v, seconds):
        end = rospy.get_time() + seconds
        while rospy.get_time() < end - 1e-6 and not rospy.is_shutdown():
            self.cmd.publish(DrvSetpoint(header=rospy.Header(stamp=rospy.Time.now()), drive_velocity=v))
            self.lock.sleep(0.02)

    def test_a_silent_host_gets_a_controlled_stop_and_setpoints_drive_again(self):
        self.send(0.3, 2.0)
        self.assertGreater(self.speed(), 0.28, 'setpoints drive the robot')
        x0 = self.x()
        # Silent for less than the timeout: the drive keeps its setpoint.
        self.lock.sleep(0.8 * self.timeout)
        self.assertGreater(self.speed(), 0.28, 'within the timeout the drive holds its last setpoint')
        # Past it: a stop at the drive's deceleration, and the robot stays stopped.
        self.lock.sleep(0.2 * self.timeout + 0.3 / self.accel + 0.2)
        self.assertLess(self.speed(), 0.005, 'the watchdog stopped the drive')
        x1 = self.x()
        limit = 0.3 * self.timeout + 0.3 ** 2 / (2 * self.accel) + 0.02
        self.assertLess(x1 - x0, limit, 'it ran on %.3f m after the last setpoint' % (x1 - x0))
        self.lock.sleep(5.0)
        self.assertLess(abs(self.x() - x1), 0.002, 'stopped, it stays stopped')
        # The host back: its setpoints move the robot again.
        self.send(0.2, 1.5)
        self.assertGreater(self.speed(), 0.18)
        self.send(0.0, 1.0)

    def test_b_a_non_finite_setpoint_stops_the_drive(self):
        self.send(0.2, 1.5)
        self.assertGreater(self.speed(), 0.18)
        self.send(float('nan'), 1.0)
        self.assertLess(self.speed(), 0.005, 'a NaN setpoint is refused as a stop')


if __name__ == '__main__':
    rostest.rosrun('aura_drv_sim', 'watchdog', WatchdogTest, sys.argv)
