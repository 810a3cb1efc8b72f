#!/usr/bin/env python3
"""rostest: a topic's publication rate in simulated time, from the stamps of what it publishes.

The checker joins drv_sim's lockstep and lets simulated time run in short steps, so it never falls
behind the simulation. Then it judges the messages' own header stamps. Whatever the machine's
load, the figures are the simulator's. (rostest's hztest timed the arrivals with its own Python
clock. At 10x real time its callbacks fell behind on a loaded machine: once it saw 7.84 Hz for a
7.36 Hz ring.)

Parameters (private): topic, type (e.g. nav_msgs/Odometry; the message must start with a Header),
hz, hzerror (the rate must lie within hz +- hzerror), test_duration (simulated s) and step
(simulated s per lockstep sleep, default 0.1).
"""
import sys
import time
import unittest

import roslib.message
import rospy
import rostest
from aura_drv_sim.lockstep import LockstepClient


class RateTest(unittest.TestCase):
    def test_rate(self):
        rospy.init_node('rate_checker')  # (rostest names it)
        topic = rospy.get_param('~topic')
        type_name = rospy.get_param('~type')
        hz = float(rospy.get_param('~hz'))
        hzerror = float(rospy.get_param('~hzerror'))
        duration = float(rospy.get_param('~test_duration', 10.0))
        step = float(rospy.get_param('~step', 0.1))
        msg_class = roslib.message.get_message_class(type_name)
        self.assertIsNotNone(msg_class, 'no message type %s' % type_name)
        stamps = []
        rospy.Subscriber(topic, msg_class, lambda m: stamps.append(m.header.stamp.to_sec()), queue_size=10000)
        lockstep = LockstepClient()
        # The first message starts the window (the simulator may take a moment to come up).
        end = time.monotonic() + 60.0
        while not stamps and time.monotonic() < end and not rospy.is_shutdown():
            lockstep.sleep(step)
        self.assertTrue(stamps, 'nothing on %s within 60 s' % topic)
        start = rospy.Time.now().to_sec()
        while rospy.Time.now().to_sec() < start + duration and not rospy.is_shutdown():
            lockstep.sleep(step)
        # What was published up to now is in flight or here: wait for it (wall time, bounded).
        until = rospy.Time.now().to_sec() - step
        end = time.monotonic() + 5.0
        while (not stamps or stamps[-1] < until) and time.monotonic() < end:
            time.sleep(0.01)
        lockstep.leave()
        got = [t for t in stamps if t <= until]
        self.assertGreaterEqual(len(got), 2, '%d messages on %s' % (len(got), topic))
        span = got[-1] - got[0]
        self.assertGreater(span, 0.5 * duration, '%s: stamps span only %.3f s of %.1f' % (topic, span, duration))
        rate = (len(got) - 1) / span
        gaps = [b - a for a, b in zip(got, got[1:])]
        rospy.loginfo('%s: %d messages over %.3f s of stamps: %.3f Hz (gaps %.4f-%.4f s)', topic, len(got), span,
                      rate, min(gaps), max(gaps))
        self.assertLessEqual(abs(rate - hz), hzerror, '%s: %.3f Hz, expected %.3f +- %.3f' % (topic, rate, hz, hzerror))
        # No message lost or late: no gap beyond two and a half expected periods.
        self.assertLessEqual(max(gaps), 2.5 / hz, '%s: a gap of %.4f s (period %.4f s)' % (topic, max(gaps), 1 / hz))
        self.assertGreaterEqual(min(gaps), 0.0, '%s: stamps go back in time' % topic)


if __name__ == '__main__':
    rostest.rosrun('aura_drv_sim', 'rate', RateTest, sys.argv)
