#!/usr/bin/env python3
"""Live tuning (rostest): the schema manager's gains, spheres of influence and speed limit change
through dynamic_reconfigure while an SI is running. One avoid-static-obstacle SI (S 3 ft, G 1)
and a ring with one reading 1.5 ft dead ahead: the command backs away at (S - d)/(S - R) = 0.714
units; avoid_gain_scale 1.5 makes it 1.071; sphere_scale 0.4 (S = 1.2 ft, inside the reading)
silences it; v_max caps it; NaN and infinite values are refused, huge ones clamped."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from aura_msgs.msg import MotorCommand, SchemaCommand, SchemaInstantiation, SchemaParameter, SonarScan
from dynamic_reconfigure.client import Client
from geometry_msgs.msg import TransformStamped

FT = 0.3048
V_UNIT = 0.09144


class Reconfigure(unittest.TestCase):
    def test_live_tuning(self):
        rospy.init_node('reconfigure_checker')
        static = tf2_ros.StaticTransformBroadcaster()
        tr = TransformStamped()
        tr.header.stamp = rospy.Time.now()
        tr.header.frame_id, tr.child_frame_id = 'map', 'base_footprint'
        tr.transform.rotation.w = 1.0
        static.sendTransform(tr)
        last = {}
        rospy.Subscriber('motor_command', MotorCommand, lambda m: last.update(v=(m.velocity.x, m.velocity.y), t=time.time()))
        scans = rospy.Publisher('sonar/scan', SonarScan, queue_size=5)
        stop = threading.Event()

        def ring():
            while not stop.is_set() and not rospy.is_shutdown():
                s = SonarScan()
                s.header.stamp = rospy.Time.now()
                s.angles = [i * math.pi / 12 - (2 * math.pi if i > 12 else 0) for i in range(24)]
                s.ranges = [25.5 * FT] * 24
                s.ranges[0] = 1.5 * FT
                s.min_range, s.max_range, s.resolution, s.field_of_view = 0.9 * FT, 25.5 * FT, 0.1 * FT, 0.5236
                scans.publish(s)
                time.sleep(0.05)
        threading.Thread(target=ring, daemon=True).start()
        pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)
        while pub.get_num_connections() == 0:
            time.sleep(0.05)
        pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[SchemaInstantiation(
            id='avoid', schema='avoid_static_obstacle',
            parameters=[SchemaParameter(name='sphere_of_influence', value=3.0 * FT), SchemaParameter(name='gain', value=1.0)])]))
        client = Client('motor_schema_manager', timeout=30)

        def settles_at(units, what):
            end = time.time() + 20
            speed = None
            while time.time() < end:
                if 'v' in last:
                    speed = -last['v'][0] / V_UNIT
                    if abs(speed - units) < 0.02 and abs(last['v'][1]) < 1e-6:
                        return
                time.sleep(0.05)
            self.fail('%s: the command stayed at %s units, expected %.3f' % (what, speed, units))
        try:
            settles_at((3.0 - 1.5) / (3.0 - 0.9), 'as instantiated')
            client.update_configuration({'avoid_gain_scale': 1.5})
            settles_at(1.5 * (3.0 - 1.5) / (3.0 - 0.9), 'avoid_gain_scale 1.5')
            client.update_configuration({'sphere_scale': 0.4})
            settles_at(0.0, 'sphere_scale 0.4 (S = 1.2 ft)')
            client.update_configuration({'sphere_scale': 1.0, 'v_max': 0.05})
            settles_at(0.05 / V_UNIT, 'v_max 0.05 m/s')
            # Not a number: refused, the value in force stays and the server says so; infinite or
            # out of range: clamped into the .cfg's range by dynamic_reconfigure.
            said = client.update_configuration({'avoid_gain_scale': float('nan'), 'v_max': float('nan')})
            self.assertEqual(said['avoid_gain_scale'], 1.5, said)
            self.assertAlmostEqual(said['v_max'], 0.05, 9, said)
            settles_at(0.05 / V_UNIT, 'after a NaN gain and a NaN v_max')
            said = client.update_configuration({'v_max': float('inf')})
            self.assertEqual(said['v_max'], 1.5, said)
            said = client.update_configuration({'v_max': 0.05})
            said = client.update_configuration({'avoid_gain_scale': 1e9})
            self.assertEqual(said['avoid_gain_scale'], 5.0, said)
            settles_at(0.05 / V_UNIT, 'avoid_gain_scale 1e9 clamped to 5 (still capped by v_max)')
        finally:
            stop.set()


if __name__ == '__main__':
    rostest.rosrun('aura_schema_manager', 'reconfigure', Reconfigure)
