#!/usr/bin/env python3
"""rostest: dragging a marker in rviz moves the feature through the validated editor, and the
cartographer serves the rebuilt meadow map; a refused drag changes nothing."""
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from aura_msgs.msg import MeadowMap
from geometry_msgs.msg import Point, Pose
from std_msgs.msg import String
from visualization_msgs.msg import InteractiveMarkerFeedback

HERE = os.path.dirname(os.path.abspath(__file__))
MAP = os.path.join(HERE, '..', '..', '..', 'maps', 'table6_indoor.yaml')


class MapEditorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('map_editor_checker')
        cls.dir = tempfile.mkdtemp()
        cls.map = os.path.join(cls.dir, 'table6.yaml')
        shutil.copy(MAP, cls.map)
        env = dict(os.environ, PATH='/usr/bin:' + os.environ.get('PATH', ''))
        cls.procs = [
            subprocess.Popen(['rosrun', 'aura_cartographer', 'cartographer', '_map:=' + cls.map, '__ns:=edit'], env=env),
            subprocess.Popen(['rosrun', 'aura_cartographer', 'map_editor.py', '_map:=' + cls.map,
                              '_reload_service:=/edit/aura/reload_map', '__ns:=edit'], env=env),
        ]
        cls.maps = []
        cls.status = []
        rospy.Subscriber('/edit/aura/meadow_map', MeadowMap, cls.maps.append)
        status_sub = rospy.Subscriber('/edit/map_editor/status', String, lambda m: cls.status.append(m.data))
        cls.feedback = rospy.Publisher('/edit/aura_map_editor/feedback', InteractiveMarkerFeedback, queue_size=10)
        # The editor ready (its latched "editing ..." status: its markers are in) and connected
        # before the first drag: a drag it received before its markers were in moved nothing and
        # was never answered.
        deadline = time.time() + 60
        while (not cls.maps or cls.feedback.get_num_connections() == 0 or status_sub.get_num_connections() == 0 or
               not any(s.startswith('editing ') for s in cls.status)) and time.time() < deadline:
            time.sleep(0.1)

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            p.terminate()
            p.wait()
        shutil.rmtree(cls.dir)

    def drag(self, name, x, y):
        n = len(self.status)
        fb = InteractiveMarkerFeedback(marker_name=name, event_type=InteractiveMarkerFeedback.MOUSE_UP)
        fb.header.frame_id = 'map'
        fb.pose = Pose(position=Point(x, y, 0))
        fb.pose.orientation.w = 1.0
        self.feedback.publish(fb)
        deadline = time.time() + 30
        while len(self.status) == n and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreater(len(self.status), n, 'the editor answered')
        return self.status[-1]

    def test_1_a_drag_moves_the_obstacle_and_rebuilds_the_meadows(self):
        self.assertTrue(self.maps, 'the cartographer serves the copy')
        before = open(self.map).read()
        first = self.maps[-1]
        # pillar_1 is the 12 ft square at (90..102, 90..102) ft: its centre is 96 ft = 29.26 m.
        c = 96 * 0.3048
        said = self.drag('obstacle/pillar_1', c + 1.0, c)
        self.assertTrue(said.startswith('moved obstacle pillar_1'), said)
        after = open(self.map).read()
        self.assertNotEqual(before, after)
        self.assertIn('units: feet', after)
        deadline = time.time() + 10
        while len(self.maps) < 2 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreaterEqual(len(self.maps), 2, 'the rebuilt meadow map was published')
        moved = self.maps[-1].obstacles[0].points
        self.assertAlmostEqual(min(p.x for p in moved) - min(p.x for p in first.obstacles[0].points), 1.0, places=3)

    def test_2_a_refused_drag_changes_nothing(self):
        before = open(self.map).read()
        said = self.drag('obstacle/pillar_1', -100.0, -100.0)  # outside the border
        self.assertTrue(said.startswith('refused'), said)
        self.assertIn('border', said)
        self.assertEqual(open(self.map).read(), before)


if __name__ == '__main__':
    rostest.rosrun('aura_cartographer', 'map_editor', MapEditorTest, sys.argv)
