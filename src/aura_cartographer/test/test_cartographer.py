#!/usr/bin/env python3
"""rostest: the cartographer serves the meadow map it built, draws it, and answers queries."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
from aura_msgs.msg import InstantiatedMeadow, InstantiatedMeadows, Leg, LegStatus, MeadowMap, Route
from aura_msgs.srv import GetMeadowAt, GetMeadowMap, GetMeadowsAlongRoute
from geometry_msgs.msg import Point, PointStamped
from visualization_msgs.msg import MarkerArray


def centroid(points):
    return sum(p.x for p in points) / len(points), sum(p.y for p in points) / len(points)


def convex(points):
    n = len(points)
    for i in range(n):
        a, b, c = points[i - 1], points[i], points[(i + 1) % n]
        cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x)
        if cross < -1e-9:
            return False
    return True


class CartographerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('cartographer_checker')
        cls.map = rospy.wait_for_message('aura/meadow_map', MeadowMap, timeout=60)
        cls.markers = rospy.wait_for_message('aura/meadows', MarkerArray, timeout=60)
        for s in ('aura/get_meadow_map', 'aura/get_meadow_at', 'aura/get_meadows_along_route'):
            rospy.wait_for_service(s, timeout=30)
        cls.at = rospy.ServiceProxy('aura/get_meadow_at', GetMeadowAt)

    def test_meadow_map_is_latched_whole_and_valid(self):
        m = self.map
        self.assertEqual(m.name, 'umass_grc_outdoor')
        self.assertGreater(len(m.meadows), 50)
        self.assertGreater(len(m.transition_zones), 5)
        for i, md in enumerate(m.meadows):
            self.assertEqual(md.id, i)
            self.assertTrue(convex(md.polygon), 'meadow %d is convex' % i)
            self.assertEqual(len(md.edges), len(md.polygon))
            for e in md.edges:
                if e.passable:
                    nb = m.meadows[e.neighbor]
                    self.assertTrue(any(f.neighbor == i for f in nb.edges), 'adjacency is symmetric')
        by_name = {md.terrain: md for md in m.meadows}
        self.assertAlmostEqual(by_name['grass'].traversability, 1.5)          # L1890
        self.assertAlmostEqual(by_name['concrete'].terrain_stats.mean_translational_error, 0.044)  # Table 3
        for z in m.transition_zones:
            tz = m.meadows[z.meadow_id]
            self.assertTrue(tz.transition_zone)
            self.assertAlmostEqual(z.width, 2 * (m.robot_radius + m.safety_margin), places=3)
        self.assertGreater(len(m.landmarks), 0)
        self.assertTrue(any(md.visible_landmarks for md in m.meadows), 'landmarks are attached to meadows')
        self.assertTrue(any(p.name == 'ee_door' for p in m.places))
        full = rospy.ServiceProxy('aura/get_meadow_map', GetMeadowMap)().map
        self.assertEqual(len(full.meadows), len(m.meadows))

    def test_markers_show_meadows_edges_zones_and_labels(self):
        kinds = {mk.ns for mk in self.markers.markers}
        for ns in ('meadows', 'passable_edges', 'impassable_edges', 'forbidden_zones', 'landmarks',
                   'landmark_labels', 'places', 'place_labels'):
            self.assertIn(ns, kinds)
        fill = [mk for mk in self.markers.markers if mk.ns == 'meadows'][0]
        self.assertEqual(len(fill.points) % 3, 0)
        self.assertEqual(len(fill.colors), len(fill.points))
        self.assertGreater(len({(c.r, c.g, c.b) for c in fill.colors}), 3, 'coloured by terrain')

    def test_meadow_at_a_free_point_and_refusals_with_reasons(self):
        md = self.map.meadows[10]
        x, y = centroid(md.polygon)
        r = self.at(PointStamped(header=rospy.Header(frame_id='map'), point=Point(x, y, 0)))
        self.assertTrue(r.found)
        self.assertEqual(r.meadow_id, 10)
        ox, oy = centroid(self.map.obstacles[0].points)
        r = self.at(PointStamped(header=rospy.Header(frame_id='map'), point=Point(ox, oy, 0)))
        self.assertFalse(r.found)
        self.assertIn('inside obstacle', r.reason)
        r = self.at(PointStamped(header=rospy.Header(frame_id='map'), point=Point(-50, -50, 0)))
        self.assertIn('outside', r.reason)
        r = self.at(PointStamped(header=rospy.Header(frame_id='odom'), point=Point(x, y, 0)))
        self.assertFalse(r.found)
        self.assertIn("frame 'map'", r.reason)

    def test_meadows_along_a_route_are_tagged(self):
        a = self.map.meadows[10]
        b = self.map.meadows[a.edges[[e.passable for e in a.edges].index(True)].neighbor]
        ax, ay = centroid(a.polygon)
        bx, by = centroid(b.polygon)
        route = Route(id=3, legs=[Leg(index=0, start=Point(ax, ay, 0), end=Point(bx, by, 0))])
        r = rospy.ServiceProxy('aura/get_meadows_along_route', GetMeadowsAlongRoute)(route=route, leg_index=-1)
        tags = {im.ltm_meadow: im.tag for im in r.meadows.meadows}
        self.assertEqual(tags[a.id], InstantiatedMeadow.TAG_START)
        self.assertEqual(tags[b.id], InstantiatedMeadow.TAG_END)
        self.assertIn(InstantiatedMeadow.TAG_ADJACENT, tags.values())
        self.assertEqual(r.meadows.route_id, 3)

    def test_the_meadow_instantiator_follows_route_and_leg_events(self):
        # Route deposited -> the first leg's meadows; leg complete -> the next leg's, the old ones
        # kept but inactive (L1996-1998, scenario 14).
        a = self.map.meadows[10]
        b = self.map.meadows[a.edges[[e.passable for e in a.edges].index(True)].neighbor]
        (ax, ay), (bx, by) = centroid(a.polygon), centroid(b.polygon)
        # The second leg lies far from the first (the instantiator does not need legs to join).
        c = max(self.map.meadows, key=lambda m: math.hypot(centroid(m.polygon)[0] - ax, centroid(m.polygon)[1] - ay))
        d = self.map.meadows[c.edges[[e.passable for e in c.edges].index(True)].neighbor]
        (cx, cy), (dx, dy) = centroid(c.polygon), centroid(d.polygon)
        got = []
        sub = rospy.Subscriber('aura/stm/meadows', InstantiatedMeadows, got.append)
        route_pub = rospy.Publisher('aura/route', Route, queue_size=1, latch=True)
        leg_pub = rospy.Publisher('aura/leg_status', LegStatus, queue_size=1, latch=True)
        route = Route(id=77, legs=[Leg(index=0, start=Point(ax, ay, 0), end=Point(bx, by, 0)),
                                   Leg(index=1, start=Point(cx, cy, 0), end=Point(dx, dy, 0))])
        route.header.frame_id = 'map'

        def wait(pred):
            end = rospy.get_time() + 30
            while not rospy.is_shutdown() and rospy.get_time() < end:
                if got and pred(got[-1]):
                    return got[-1]
                rospy.sleep(0.05)
            self.fail('no aura/stm/meadows as expected; last: %s' % (got[-1].route_id, got[-1].leg_index) if got else 'none')

        route_pub.publish(route)
        first = wait(lambda m: m.route_id == 77 and m.leg_index == 0)
        tags = {im.ltm_meadow: im for im in first.meadows}
        self.assertEqual(tags[a.id].tag, InstantiatedMeadow.TAG_START)
        self.assertEqual(tags[b.id].tag, InstantiatedMeadow.TAG_END)
        self.assertTrue(all(im.active for im in first.meadows))
        leg_pub.publish(LegStatus(route_id=77, leg_index=0, status=LegStatus.COMPLETE, reason='test'))
        second = wait(lambda m: m.route_id == 77 and m.leg_index == 1)
        tags = {im.ltm_meadow: im for im in second.meadows}
        self.assertEqual(tags[c.id].tag, InstantiatedMeadow.TAG_START)
        self.assertTrue(tags[c.id].active and tags[d.id].active)
        active = {im.ltm_meadow for im in second.meadows if im.active}
        gone = {im.ltm_meadow for im in first.meadows} - active
        self.assertTrue(gone, 'the first leg had meadows the second does not need')
        self.assertEqual({im.ltm_meadow for im in second.meadows if not im.active}, gone, 'they stay cached, inactive')
        sub.unregister()

    def test_a_bad_map_is_refused_whole_with_its_reason(self):
        with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
            f.write('name: bad\nunits: meters\nborder: [[0, 0], [10, 0], [10, nan], [0, 10]]\n')
        env = dict(os.environ, PATH='/usr/bin:' + os.environ.get('PATH', ''))
        p = subprocess.run(['rosrun', 'aura_cartographer', 'cartographer', '_map:=' + f.name, '__name:=bad_carto'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60, env=env)
        os.unlink(f.name)
        out = p.stdout.decode(errors='replace')
        self.assertEqual(p.returncode, 1, out)
        self.assertIn(os.path.basename(f.name), out)


if __name__ == '__main__':
    rostest.rosrun('aura_cartographer', 'cartographer', CartographerTest, sys.argv)
