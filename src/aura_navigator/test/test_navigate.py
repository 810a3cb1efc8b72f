#!/usr/bin/env python3
"""The navigator and mission planner on the GRC map (rostest, no simulator): the robot's pose is
a static tf; a stand-in pilot completes (or fails) the legs of every route it is given."""
import math
import threading
import unittest

import actionlib
import rosnode
import rospy
import rostest
import tf2_ros
from aura_msgs.msg import LegStatus, MeadowMap, NavigateAction, NavigateGoal, NavigatorStatus, PerceivedObstacle, Route
from aura_msgs.srv import PlanPath, PlanPathRequest
from geometry_msgs.msg import PoseStamped, TransformStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from std_srvs.srv import Trigger

FT = 0.3048
START = (20 * FT, 10 * FT)  # on the south sidewalk


class FakePilot:
    """Answers every new route: STARTED / COMPLETE per leg, or FAILED on a chosen leg once."""

    def __init__(self):
        self.pub = rospy.Publisher('aura/leg_status', LegStatus, queue_size=20)
        self.fail_leg = None     # (route number counted from the next one, leg index)
        self.hold = False        # do not answer (to test preemption)
        self.routes = []
        self.lock = threading.Lock()
        rospy.Subscriber('aura/route', Route, self.on_route)

    def on_route(self, route):
        with self.lock:
            self.routes.append(route)
        if not route.legs or self.hold:
            return
        threading.Thread(target=self.drive, args=(route,), daemon=True).start()

    def drive(self, route):
        rospy.sleep(0.2)
        for leg in route.legs:
            self.send(route.id, leg.index, LegStatus.STARTED)
            rospy.sleep(0.05)
            if self.fail_leg is not None and self.fail_leg == leg.index:
                self.fail_leg = None
                mid = PerceivedObstacle()
                mid.header.frame_id = 'map'
                mid.position.x = 0.5 * (leg.start.x + leg.end.x)
                mid.position.y = 0.5 * (leg.start.y + leg.end.y)
                mid.radius = 0.5
                self.send(route.id, leg.index, LegStatus.FAILED, 'a cone in the way', [mid])
                return
            self.send(route.id, leg.index, LegStatus.COMPLETE)

    def send(self, route_id, leg, status, reason='', blocking=()):
        m = LegStatus()
        m.header.stamp = rospy.Time.now()
        m.route_id = route_id
        m.leg_index = leg
        m.status = status
        m.reason = reason
        m.blocking_obstacles = list(blocking)
        self.pub.publish(m)


class NavigateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('navigate_checker')
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        cls.put_robot(START)
        cls.meadow_map = rospy.wait_for_message('aura/meadow_map', MeadowMap, timeout=60)
        cls.pilot = FakePilot()
        cls.nav = actionlib.SimpleActionClient('aura/navigate', NavigateAction)
        assert cls.nav.wait_for_server(rospy.Duration(60)), 'aura/navigate is not up'
        cls.move_base = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.move_base.wait_for_server(rospy.Duration(30)), 'move_base is not up'
        rospy.wait_for_service('aura/plan_path', 30)
        cls.plan = rospy.ServiceProxy('aura/plan_path', PlanPath)

    @classmethod
    def put_robot(cls, xy):
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = 'map'
        t.child_frame_id = 'base_footprint'
        t.transform.translation.x, t.transform.translation.y = xy
        t.transform.rotation.w = 1.0
        cls.tf.sendTransform(t)
        rospy.sleep(0.3)

    def place(self, name):
        return next(p.position for p in self.meadow_map.places if p.name == name)

    def run_goal(self, goal, timeout=30):
        self.nav.send_goal(goal)
        self.assertTrue(self.nav.wait_for_result(rospy.Duration(timeout)), 'no result')
        return self.nav.get_state(), self.nav.get_result()

    def test_1_grass_impassable_route_to_the_ee_door(self):
        self.pilot.hold = True
        g = NavigateGoal(place='ee_door', impassable_terrain=['grass'], plan_only=True)
        state, res = self.run_goal(g)
        self.assertEqual(state, actionlib.GoalStatus.SUCCEEDED, res.reason)
        self.assertTrue(res.success)
        legs = res.route.legs
        self.assertGreater(len(legs), 0)
        door = self.place('ee_door')
        self.assertAlmostEqual(legs[-1].end.x, door.x, places=6)
        self.assertAlmostEqual(legs[-1].end.y, door.y, places=6)
        self.assertAlmostEqual(legs[0].start.x, START[0], places=6)
        for leg in legs:
            for m in leg.meadows:
                self.assertNotIn('grass', self.meadow_map.meadows[m].terrain, 'leg %d crosses grass' % leg.index)
        # From the gravel path to the west sidewalk: across grass_west when it is open, round it
        # when rain has closed it (L1066-1070).
        self.put_robot((117 * FT, 60 * FT))
        try:
            g = NavigateGoal(plan_only=True)
            g.target.header.frame_id = 'map'
            g.target.pose.position.x, g.target.pose.position.y = 8 * FT, 60 * FT
            state, open_res = self.run_goal(g)
            self.assertEqual(state, actionlib.GoalStatus.SUCCEEDED, open_res.reason)
            terrains = [self.meadow_map.meadows[m].terrain for leg in open_res.route.legs for m in leg.meadows]
            self.assertIn('grass', terrains)
            g.impassable_terrain = ['grass']
            state, closed = self.run_goal(g)
            self.assertEqual(state, actionlib.GoalStatus.SUCCEEDED, closed.reason)
            terrains = [self.meadow_map.meadows[m].terrain for leg in closed.route.legs for m in leg.meadows]
            self.assertFalse([t for t in terrains if 'grass' in t], terrains)
            self.assertGreater(closed.route.cost, open_res.route.cost)
        finally:
            self.put_robot(START)
        self.pilot.hold = False

    def test_2_goal_inside_a_building_is_refused(self):
        g = NavigateGoal(plan_only=True)
        g.target.header.frame_id = 'map'
        g.target.pose.position.x, g.target.pose.position.y = 40 * FT, 140 * FT
        state, res = self.run_goal(g)
        self.assertEqual(state, actionlib.GoalStatus.ABORTED)
        self.assertFalse(res.success)
        self.assertIn('inside obstacle grc_tower', res.reason)
        # The service says the same.
        req = PlanPathRequest()
        req.start.header.frame_id = req.goal.header.frame_id = 'map'
        req.start.pose.position.x, req.start.pose.position.y = START
        req.goal = g.target
        r = self.plan(req)
        self.assertEqual(r.status, r.INVALID_GOAL)
        self.assertIn('grc_tower', r.reason)

    def test_3_unknown_place(self):
        state, res = self.run_goal(NavigateGoal(place='the_moon', plan_only=True))
        self.assertEqual(state, actionlib.GoalStatus.ABORTED)
        self.assertIn('no place named', res.reason)
        self.assertIn('ee_door', res.reason)

    def test_4_mission_with_a_failed_leg_replans_and_arrives(self):
        self.pilot.fail_leg = 1
        feedback = []
        self.nav.send_goal(NavigateGoal(place='parking_lot'), feedback_cb=feedback.append)
        self.assertTrue(self.nav.wait_for_result(rospy.Duration(60)))
        res = self.nav.get_result()
        self.assertEqual(self.nav.get_state(), actionlib.GoalStatus.SUCCEEDED, res.reason)
        self.assertEqual(res.replans, 1)
        self.assertEqual(res.reason, 'goal reached')
        lot = self.place('parking_lot')
        self.assertAlmostEqual(res.route.legs[-1].end.x, lot.x, places=6)

    def test_5_move_base_action(self):
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = 'map'
        p = self.place('grc_lowrise_door')
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = p.x, p.y
        g.target_pose.pose.orientation.w = 1.0
        self.move_base.send_goal(g)
        self.assertTrue(self.move_base.wait_for_result(rospy.Duration(60)))
        self.assertEqual(self.move_base.get_state(), actionlib.GoalStatus.SUCCEEDED)

    def test_6_rviz_goal_and_cancel(self):
        self.pilot.hold = True
        status = []
        sub = rospy.Subscriber('aura/navigator_status', NavigatorStatus, status.append)
        pub = rospy.Publisher('move_base_simple/goal', PoseStamped, queue_size=1, latch=True)
        n0 = len(self.pilot.routes)
        g = PoseStamped()
        g.header.frame_id = 'map'
        p = self.place('gravel_path_south')
        g.pose.position.x, g.pose.position.y = p.x, p.y
        g.pose.orientation.w = 1.0
        pub.publish(g)
        deadline = rospy.Time.now() + rospy.Duration(30)
        while len(self.pilot.routes) == n0 and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(len(self.pilot.routes), n0, 'no route from move_base_simple/goal')
        route = self.pilot.routes[-1]
        self.assertAlmostEqual(route.legs[-1].end.x, p.x, places=6)
        # Cancel: the mission planner withdraws the route.
        self.nav.cancel_all_goals()
        deadline = rospy.Time.now() + rospy.Duration(20)
        while not (self.pilot.routes[-1].id > route.id and not self.pilot.routes[-1].legs) and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertEqual(len(self.pilot.routes[-1].legs), 0, 'the route was not withdrawn')
        sub.unregister()
        self.assertTrue(any(s.state == NavigatorStatus.CANCELLED for s in status))
        self.pilot.hold = False

    def test_7_mission_survives_a_navigator_restart(self):
        # Respawned, the navigator takes up the route in force again (the same route, latched
        # anew under the same id): the pilot goes on with it and the mission ends as it would have.
        self.pilot.hold = True
        n0 = len(self.pilot.routes)
        self.nav.send_goal(NavigateGoal(place='ee_door'))
        deadline = rospy.Time.now() + rospy.Duration(30)
        while len(self.pilot.routes) == n0 and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(len(self.pilot.routes), n0, 'no route')
        first, n1 = self.pilot.routes[-1], len(self.pilot.routes)
        rosnode.kill_nodes(['navigator'])  # roslaunch respawns it
        deadline = rospy.Time.now() + rospy.Duration(60)
        while len(self.pilot.routes) == n1 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        self.assertGreater(len(self.pilot.routes), n1, 'the respawned navigator latched no route (mission state %d)'
                           % self.nav.get_state())
        second = self.pilot.routes[-1]
        self.assertEqual(second.id, first.id)
        self.assertEqual(second.legs, first.legs)
        self.assertEqual(self.nav.get_state(), actionlib.GoalStatus.ACTIVE, 'the mission goes on')
        self.pilot.hold = False
        threading.Thread(target=self.pilot.drive, args=(second,), daemon=True).start()
        self.assertTrue(self.nav.wait_for_result(rospy.Duration(60)))
        res = self.nav.get_result()
        self.assertEqual(self.nav.get_state(), actionlib.GoalStatus.SUCCEEDED, res.reason)
        self.assertEqual(res.replans, 0, 'nothing was planned again')

if __name__ == '__main__':
    rostest.rosrun('aura_navigator', 'navigate', NavigateTest)
