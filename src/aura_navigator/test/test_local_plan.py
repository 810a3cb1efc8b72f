#!/usr/bin/env python3
"""Local path reorientation through the navigator node (rostest): a crate on the sidewalk of
sidewalk_lawn.yaml (6 ft of concrete across a lawn, transition zones either side), seen by STM as
two discs, as the pilot reports them when the yielding sidewalk leg stalls before it. The
node adds them to its copy of the map and decomposes again (L2057-2063); the map it rebuilds
must be the cartographer's, terrain and all: the detour steps off the concrete beside the
crate, crossing the transition zones (the cost counts grass and zones), and heads on, not back.
Until the meadow map message carried the terrain regions, the node rebuilt the lot as one
concrete plane, whose decomposition sent the robot 3.5 m back to a meadow corner on the lawn
(18.9 m against 13.8 m)."""
import math
import unittest

import rospy
import rostest
from aura_msgs.msg import PerceivedObstacle
from aura_msgs.srv import PlanPath, PlanPathRequest

START = (8.78, 4.64)          # m: where the robot stalled before the crate (the blocked-sidewalk world)
GOAL = (64 * 0.3048, 15 * 0.3048)
CRATE = ((10.06, 4.42, 0.56), (10.06, 5.18, 0.43))  # STM's two discs on the crate (x, y, radius m)


def request(blockers):
    req = PlanPathRequest()
    req.start.header.frame_id = req.goal.header.frame_id = 'map'
    req.start.pose.position.x, req.start.pose.position.y = START
    req.goal.pose.position.x, req.goal.pose.position.y = GOAL
    req.start.pose.orientation.w = req.goal.pose.orientation.w = 1.0
    for x, y, r in blockers:
        o = PerceivedObstacle()
        o.header.frame_id = 'map'
        o.position.x, o.position.y, o.radius, o.certainty = x, y, r, 1.0
        req.blocking_obstacles.append(o)
    return req


class LocalPlan(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('local_plan_checker')
        rospy.wait_for_service('aura/plan_path', 60)
        cls.plan = rospy.ServiceProxy('aura/plan_path', PlanPath)
        # The navigator answers once it has the latched meadow map.
        end = rospy.get_time() + 60
        while True:
            res = cls.plan(request(()))
            if res.status != res.INVALID_MAP or rospy.get_time() > end:
                break
            rospy.sleep(0.2)

    def test_clear_sidewalk_is_straight(self):
        res = self.plan(request(()))
        self.assertEqual(res.status, res.OK, res.reason)
        self.assertAlmostEqual(res.route.length, math.hypot(GOAL[0] - START[0], GOAL[1] - START[1]), delta=0.01)
        self.assertAlmostEqual(res.route.cost, res.route.length, delta=0.01)  # all concrete

    def test_detour_round_the_crate_over_the_rebuilt_terrain(self):
        res = self.plan(request(CRATE))
        self.assertEqual(res.status, res.OK, res.reason)
        legs = [(round(l.end.x, 2), round(l.end.y, 2), l.terrain) for l in res.route.legs]
        rospy.loginfo('detour: %.2f m, cost %.2f, legs %s', res.route.length, res.route.cost, legs)
        # The library over the map file with the same discs: 13.79 m (the robot's width round the
        # crate on the lawn side, out and back across the zones); allow 10% for other choices.
        self.assertLess(res.route.length, 1.1 * 13.79, 'a detour much longer than the way round: %s' % legs)
        # It leaves the concrete: grass and transition zones cost more than their length.
        self.assertGreater(res.route.cost, res.route.length + 1.0, 'planned as if all were concrete: %s' % legs)
        self.assertTrue(all(l.end.x > START[0] - 0.5 for l in res.route.legs), 'heads back: %s' % legs)
        # Every leg keeps r + m (0.61 m) from the crate's discs.
        for l in res.route.legs:
            for x, y, r in CRATE:
                ax, ay, bx, by = l.start.x, l.start.y, l.end.x, l.end.y
                t = max(0.0, min(1.0, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / max(1e-12, (bx - ax) ** 2 + (by - ay) ** 2)))
                d = math.hypot(ax + t * (bx - ax) - x, ay + t * (by - ay) - y)
                self.assertGreater(d, r + 0.6096 - 0.02, 'leg %s passes %.2f m from a disc of %.2f m' % (legs, d, r))


if __name__ == '__main__':
    rostest.rosrun('aura_navigator', 'local_plan', LocalPlan)
