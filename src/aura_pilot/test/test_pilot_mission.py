#!/usr/bin/env python3
"""The whole system on one mission (rostest, simulated time in lockstep, ground truth): the
navigate action's goal is planned over the meadow map, the pilot turns each leg into schemas by
its rule base, the schema manager drives the simulated DRV round a building and past a cone no
map holds, leg by leg, to the goal, with no contact."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from aura_drv_sim.lockstep import LockstepClient
from aura_msgs.msg import Collision, LegStatus, NavigateAction, NavigateGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import String

FT = 0.3048


class PilotMission(unittest.TestCase):
    def test_mission(self):
        rospy.init_node('mission_checker')
        truth, collisions, decisions, legs = [], [], [], []
        rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: truth.append((m.pose.pose.position.x, m.pose.pose.position.y)))
        rospy.Subscriber('drv_sim/collisions', Collision, collisions.append)
        rospy.Subscriber('aura/pilot/decisions', String, lambda m: decisions.append(m.data))
        rospy.Subscriber('aura/leg_status', LegStatus, legs.append)
        lock = LockstepClient('mission_checker')
        client = actionlib.SimpleActionClient('aura/navigate', NavigateAction)
        with lock.released():  # the servers come up; nothing moves meanwhile
            self.assertTrue(client.wait_for_server(rospy.Duration(120)), 'no aura/navigate server')
            while not truth:
                time.sleep(0.01)
        goal = NavigateGoal()
        goal.target.header.frame_id = 'map'
        goal.target.pose.position.x, goal.target.pose.position.y = 72 * FT, 25 * FT
        goal.target.pose.orientation.w = 1.0
        client.send_goal(goal)
        t0 = rospy.Time.now()
        while not rospy.is_shutdown() and (rospy.Time.now() - t0).to_sec() < 2500:
            if client.get_state() not in (actionlib.GoalStatus.PENDING, actionlib.GoalStatus.ACTIVE):
                break
            lock.sleep(0.5)
        lock.leave()
        result = client.get_result()
        for d in decisions:
            rospy.loginfo('decision: %s', d)
        self.assertIsNotNone(result, 'no result in 2500 s simulated')
        self.assertTrue(result.success, 'mission failed: %s' % result.reason)
        # Leg by leg: every leg of the last route complete, and at least two legs driven in all
        # (a leg that misses its deadline is failed and the navigator replans from where it is).
        complete = {(s.route_id, s.leg_index) for s in legs if s.status == LegStatus.COMPLETE}
        self.assertTrue(all((result.route.id, k) in complete for k in range(len(result.route.legs))))
        self.assertGreaterEqual(len(complete), 2)
        failed = [s for s in legs if s.status == LegStatus.FAILED]
        self.assertEqual(len(failed), result.replans, 'every failed leg was replanned')
        self.assertTrue(any('stay_on_path' in d or 'path' in d.split('schemas:')[-1] for d in decisions if d.startswith('leg ')),
                        'no stay-on-path chosen for a concrete leg')
        self.assertEqual([c.other for c in collisions], [], 'touched something')
        x, y = truth[-1]
        travelled = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(truth, truth[1:]))
        err = math.hypot(x - 72 * FT, y - 25 * FT)
        rospy.loginfo('arrived %.2f m from the goal (true) after %.1f m; %d replans', err, travelled, result.replans)
        self.assertLess(err, 0.3 + 0.1 * travelled, 'further from the goal than dead reckoning explains')


if __name__ == '__main__':
    rostest.rosrun('aura_pilot', 'pilot_mission', PilotMission)
