#!/usr/bin/env python3
"""A lockstepped motor source for tests: follows waypoints (odometry frame) with MotorCommands.

It answers the encoder tick of every `~period` seconds of simulated time with a command stamped
with that tick, computed from that report alone, so with drv_sim and the vehicle interface in
lockstep (`lockstep_motor_period` = `~period`) the whole run is a function of the seed.
"""
import math

import rospy
from aura_msgs.msg import MotorCommand, ShaftEncoders


class Mission:
    def __init__(self):
        self.period = rospy.get_param('~period', 0.1)
        self.speed = rospy.get_param('~speed', 0.5)
        self.reach = rospy.get_param('~reach', 0.3)
        pts = rospy.get_param('~waypoints')
        if not pts or any(len(p) != 2 for p in pts):
            raise ValueError('~waypoints: a list of [x, y] in the odometry frame (m)')
        self.waypoints = [tuple(float(c) for c in p) for p in pts]
        self.pub = rospy.Publisher('motor_command', MotorCommand, queue_size=10, tcp_nodelay=True)
        rospy.Subscriber('drv/encoders', ShaftEncoders, self.on_encoders, queue_size=100, tcp_nodelay=True)

    def on_encoders(self, e):
        t = e.header.stamp.to_sec()
        ticks = t / self.period
        if abs(ticks - round(ticks)) > 1e-6:
            return  # not one of our ticks
        m = MotorCommand()
        m.header.stamp = e.header.stamp
        m.header.frame_id = 'base_link'
        while self.waypoints and math.hypot(self.waypoints[0][0] - e.x, self.waypoints[0][1] - e.y) < self.reach:
            self.waypoints.pop(0)
        if self.waypoints:
            dx, dy = self.waypoints[0][0] - e.x, self.waypoints[0][1] - e.y
            d = math.hypot(dx, dy)
            s = min(self.speed, d)
            c, sn = math.cos(e.heading), math.sin(e.heading)
            m.velocity.x = s * (c * dx + sn * dy) / d
            m.velocity.y = s * (-sn * dx + c * dy) / d
        self.pub.publish(m)


if __name__ == '__main__':
    rospy.init_node('lockstep_mission')
    Mission()
    rospy.spin()
