#!/usr/bin/env python3
"""rostest: the simulated DRV through its vehicle interface, judged on ground truth.

The checker is a lockstep client: simulated time moves only when it sleeps (or releases the
simulation while it waits on a service), so what it checks does not depend on the load.
"""
import collections
import math
import sys
import time
import unittest

import rospy
import rostest
from aura_msgs.msg import Collision, DrvCommand, MotorCommand, Panic
from aura_msgs.srv import DrvPrimitive, DrvPrimitiveRequest, GetDrvStatus
from aura_drv_sim.lockstep import LockstepClient, wait_for_tick
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Header
from visualization_msgs.msg import MarkerArray


class VehicleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('vehicle_checker')
        cls.truth = None
        cls.truths = collections.deque(maxlen=2000)
        cls.collisions = []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, cls._on_truth)
        rospy.Subscriber('drv_sim/collisions', Collision, cls.collisions.append)
        cls.odom = None
        rospy.Subscriber('odom', Odometry, cls._on_odom)
        cls.motor = rospy.Publisher('motor_command', MotorCommand, queue_size=10)
        cls.panic = rospy.Publisher('aura/panic', Panic, queue_size=10, latch=False)
        cls.panic_acks = []
        rospy.Subscriber('aura/panic_ack', Header, cls.panic_acks.append)
        rospy.wait_for_service('drv/primitive', timeout=60)
        cls.primitive = rospy.ServiceProxy('drv/primitive', DrvPrimitive)
        rospy.wait_for_service('drv/get_status', timeout=60)
        cls.get_status = rospy.ServiceProxy('drv/get_status', GetDrvStatus)
        cls.lock = LockstepClient()
        while (cls.truth is None or cls.odom is None) and not rospy.is_shutdown():
            cls.lock.sleep(0.05)
        # Commands published before the vehicle interface has connected are lost, and simulated
        # time runs far faster than a connection is made on a loaded machine: wait (wall time,
        # the simulation held) until both inputs are connected.
        deadline = time.monotonic() + 30.0
        while (cls.motor.get_num_connections() == 0 or cls.panic.get_num_connections() == 0) and time.monotonic() < deadline:
            time.sleep(0.01)

    @classmethod
    def _on_truth(cls, m):
        cls.truth = m
        cls.truths.append(m)

    @classmethod
    def _on_odom(cls, m):
        cls.odom = m

    def settle(self):
        """Wait for the samples published up to now."""
        wait_for_tick([lambda: self.truth.header.stamp.to_sec(), lambda: self.odom.header.stamp.to_sec()],
                      what='ground truth and odometry')

    def speed(self):
        self.settle()
        t = self.truth.twist.twist.linear
        return math.hypot(t.x, t.y)

    def pose(self):
        self.settle()
        p = self.truth.pose.pose
        return p.position.x, p.position.y, 2 * math.atan2(p.orientation.z, p.orientation.w)

    def drive(self, vx, seconds, vy=0.0):
        """Send motor commands at 20 Hz (simulated) for `seconds`."""
        end = rospy.get_time() + seconds
        m = MotorCommand()
        m.velocity.x, m.velocity.y = vx, vy
        sent = 0
        while rospy.get_time() < end and not rospy.is_shutdown():
            m.header.stamp = rospy.Time.now()
            self.motor.publish(m)
            sent += 1
            self.lock.sleep(0.05)
        return sent

    def test_0_rviz_sees_the_world_and_the_paths(self):
        world = rospy.wait_for_message('drv_sim/world', MarkerArray, timeout=10)  # latched
        kinds = {m.ns for m in world.markers}
        self.assertTrue({'floor', 'border', 'obstacles', 'unmodeled', 'goal'} <= kinds, kinds)
        box = [m for m in world.markers if m.ns == 'obstacles'][0]
        self.assertAlmostEqual(max(p.z for p in box.points), 2.0)  # the box's height
        self.assertEqual(len(box.points) % 3, 0)
        path = rospy.wait_for_message('drv_sim/true_path', Path, timeout=10)
        self.assertEqual(path.header.frame_id, 'map')
        self.assertGreaterEqual(len(path.poses), 1)

    def test_1_deadman_stops_a_robot_whose_commands_cease(self):
        self.drive(0.3, 2.0)
        self.assertGreater(self.speed(), 0.2, 'the motor command drives the robot')
        self.lock.sleep(2.0)  # deadman 0.5 s, then braking from 0.3 m/s at 0.5 m/s^2
        self.assertLess(self.speed(), 0.01, 'deadman stopped it')

    def test_1b_commands_beyond_the_drv_are_refused_counted_and_never_refresh_the_deadman(self):
        self.lock.sleep(2.0)
        before = self.get_status().status.refused_commands
        self.drive(0.1, 1.0)
        self.assertGreater(self.speed(), 0.08)
        # Only bad commands from here: the robot is stopped by the deadman as if they had ceased.
        bad_sent = self.drive(float('nan'), 1.5)
        self.assertLess(self.speed(), 0.01, 'NaN commands did not keep the robot going')
        x0, y0, _ = self.pose()
        for bad in (1e9, float('inf'), -float('inf')):
            bad_sent += self.drive(bad, 1.0)
            x, y, _ = self.pose()
            self.assertLess(math.hypot(x - x0, y - y0), 0.005, 'a %g m/s command moved the robot' % bad)
        m = MotorCommand()
        m.velocity.x, m.max_turn_rate = 0.1, -1.0
        m.header.stamp = rospy.Time.now()
        self.motor.publish(m)
        self.lock.sleep(0.2)
        s = self.get_status().status
        self.assertEqual(s.refused_commands - before, bad_sent + 1, s)
        self.assertIn('max_turn_rate', s.last_refusal)
        self.assertTrue(s.deadman_stopped)
        # A good command after them drives again.
        self.drive(0.1, 1.0)
        self.assertGreater(self.speed(), 0.08)
        self.lock.sleep(2.0)

    def test_2_panic_stop_overrides_motor_commands_until_released(self):
        self.drive(0.3, 1.5)
        self.assertGreater(self.speed(), 0.2)
        p = Panic(action=Panic.STOP, source='test', reason='test reflex', sonar=0, range=0.5)
        p.header.stamp = rospy.Time.now()
        t0 = rospy.get_time()
        self.panic.publish(p)
        # Simulated time stands still (this checker holds it) until the vehicle interface has
        # the panic: then the next 10 ms must show the robot stopped.
        deadline = time.monotonic() + 10.0
        while not self.get_status().status.panic_active:
            self.assertLess(time.monotonic(), deadline, 'the vehicle interface never saw the panic')
            time.sleep(0.001)
        self.assertEqual(rospy.get_time(), t0, 'simulated time was held')
        # Its receipt, addressed to this node (a lockstep panic monitor waits for it).
        deadline = time.monotonic() + 10.0
        while not any(a.stamp == p.header.stamp and a.frame_id == rospy.get_name() for a in self.panic_acks):
            self.assertLess(time.monotonic(), deadline, 'no receipt of the panic on aura/panic_ack: %s' % self.panic_acks)
            time.sleep(0.001)
        m = MotorCommand()
        m.velocity.x = 0.3
        while rospy.get_time() < t0 + 2.0:
            self.motor.publish(m)  # commands keep coming
            self.lock.sleep(0.01)
        self.settle()
        try:
            after = [(tm.header.stamp.to_sec() - t0, math.hypot(tm.twist.twist.linear.x, tm.twist.twist.linear.y))
                     for tm in self.truths if tm.header.stamp.to_sec() > t0]
            self.assertGreater(len(after), 0.5 * 2.0 * rospy.get_param('drv_sim/odom_rate', 50.0))  # half of 2 s of truth
            # A killdrive applied in the next physics step (2 ms): every true state sampled
            # after the panic (50 Hz) shows the robot standing, motor commands notwithstanding.
            moving = [(round(dt, 3), round(v, 3)) for dt, v in after if v >= 0.01]
            self.assertEqual(moving, [], 'still moving after the panic (s after it, m/s)')
            self.assertLess(self.speed(), 0.01, 'held while motor commands keep coming')
            refused = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.MOVE, distance=1.0,
                                                                            velocity=0.2)))
            self.assertFalse(refused.accepted)
            self.assertIn('panic', refused.reason)
        finally:
            self.panic.publish(Panic(action=Panic.RELEASE, source='test'))
            self.lock.sleep(0.2)
        self.drive(0.3, 1.0)
        self.assertGreater(self.speed(), 0.2, 'released: motor commands drive it again')
        self.lock.sleep(2.0)

    def test_3_primitives_move_and_turn(self):
        x0, y0, th0 = self.pose()
        with self.lock.released():
            r = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.TURN, angle=math.pi / 2,
                                                                      angular_velocity=0.8), wait=True))
        self.assertTrue(r.accepted, r.reason)
        self.lock.sleep(0.2)  # a fresh ground-truth sample after the turn ended
        _, _, th1 = self.pose()
        turned = math.remainder(th1 - th0, 2 * math.pi)
        # The body falls short of the wheels by Table 3's rotational loss (concrete: 1.7%).
        self.assertAlmostEqual(turned, math.pi / 2 * (1 - 0.017), delta=0.03)
        with self.lock.released():
            r = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.TURN, angle=-math.pi / 2,
                                                                      angular_velocity=0.8), wait=True))
        self.lock.sleep(0.2)
        x1, y1, _ = self.pose()
        with self.lock.released():
            r = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.MOVE, distance=-1.0,
                                                                      velocity=0.3), wait=True))
        self.assertTrue(r.accepted, r.reason)
        self.lock.sleep(0.2)
        x2, y2, _ = self.pose()
        moved = math.hypot(x2 - x1, y2 - y1)
        self.assertAlmostEqual(moved, 1.0 * (1 - 0.044), delta=0.02)  # concrete loss 4.4% (L3130)
        self.assertFalse(r.status.drive_moving)

    def test_4_driving_into_a_wall_yields_a_collision_and_the_robot_stops(self):
        self.assertEqual(self.collisions, [], 'no contact before')
        self.drive(0.4, 20.0)  # the box is about 4 m ahead
        x, y, _ = self.pose()
        self.assertEqual(len(self.collisions), 1, [c.other for c in self.collisions])
        c = self.collisions[0]
        self.assertEqual(c.other, 'box')
        self.assertEqual(c.other_kind, 'obstacle')
        self.assertGreater(c.speed, 0.2)
        # Pressed against the face it may slide along it, but it no longer moves into it.
        _, _, yaw = self.pose()
        t = self.truth.twist.twist.linear
        into_wall = math.cos(yaw) * t.x - math.sin(yaw) * t.y
        self.assertLess(abs(into_wall), 0.02, 'the wall stops it while commands keep coming')
        self.assertLess(x, 12.0 - 0.4572 + 0.03, 'it did not pass through')

    def test_5_setxy_and_initxy_reset_the_encoder_pose(self):
        self.lock.sleep(2.0)  # the deadman has stopped the robot of the last test
        self.assertLess(self.speed(), 0.01)
        r = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.SETXY, x=1.0, y=-2.0,
                                                                  heading=0.5)))
        self.assertTrue(r.accepted, r.reason)
        self.lock.sleep(0.2)
        self.settle()
        p = self.odom.pose.pose
        yaw = 2 * math.atan2(p.orientation.z, p.orientation.w)
        # The DRV reports in 0.1 ft and 0.1 deg quanta (L2894).
        self.assertAlmostEqual(p.position.x, 1.0, delta=0.031)
        self.assertAlmostEqual(p.position.y, -2.0, delta=0.031)
        self.assertAlmostEqual(yaw, 0.5, delta=math.radians(0.11))
        r = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.INITXY)))
        self.assertTrue(r.accepted, r.reason)
        self.lock.sleep(0.2)
        self.settle()
        p = self.odom.pose.pose
        self.assertLess(math.hypot(p.position.x, p.position.y), 0.031)
        bad = self.primitive(DrvPrimitiveRequest(command=DrvCommand(command=DrvCommand.SETXY, x=float('nan'))))
        self.assertFalse(bad.accepted)
        self.assertIn('finite', bad.reason)


if __name__ == '__main__':
    rostest.rosrun('aura_drv_sim', 'vehicle', VehicleTest, sys.argv)
