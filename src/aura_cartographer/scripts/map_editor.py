#!/usr/bin/env python3
"""map_editor: the feature editor in rviz (L1512-1537). Every obstacle, landmark and place of
the map file is an interactive marker; drag one and let go, and the move goes through the same
validated editor as `./aura edit` (aura_map_edit): the map is checked and its meadows rebuilt
before the file is written, then the cartographer reloads it. A refused move puts the marker
back and says why (rosout and ~status).

Parameters: ~map (the map file the cartographer serves), ~reload_service (aura/reload_map).
"""
import math
import os
import shutil
import subprocess

import rospy
from aura_cartographer import map_file
from geometry_msgs.msg import Point, Pose
from interactive_markers.interactive_marker_server import InteractiveMarkerServer
from std_msgs.msg import ColorRGBA, String
from std_srvs.srv import Trigger
from visualization_msgs.msg import InteractiveMarker, InteractiveMarkerControl, InteractiveMarkerFeedback, Marker

FEET = 0.3048


def find_editor():
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        candidate = os.path.join(prefix, 'lib', 'aura_cartographer', 'aura_map_edit')
        if prefix and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which('aura_map_edit')
    if not found:
        raise RuntimeError('aura_map_edit not found: build the workspace')
    return found


class MapEditor:
    def __init__(self):
        self.path = rospy.get_param('~map', '')
        if not self.path:
            raise RuntimeError('map_editor: ~map is empty: name the map file to edit (map:=FILE)')
        self.reload_name = rospy.get_param('~reload_service', 'aura/reload_map')
        self.editor = find_editor()
        self.server = InteractiveMarkerServer('aura_map_editor')
        self.status = rospy.Publisher('~status', String, queue_size=10, latch=True)
        self.where = {}  # marker name -> (kind, feature name, x, y) in metres
        self.load()
        # Ready (latched): a drag sent before the markers were in would find no marker to move.
        self.status.publish(String(data='editing %s: %d features' % (self.path, len(self.where))))

    def load(self):
        m = map_file.load(self.path)
        self.unit = FEET if m.get('file_units') == 'feet' else 1.0
        self.server.clear()
        self.where.clear()
        for o in m['obstacles']:
            xs = [p[0] for p in o['polygon']]
            ys = [p[1] for p in o['polygon']]
            cx, cy = sum(xs) / len(xs), sum(ys) / len(ys)
            outline = [Point(p[0] - cx, p[1] - cy, 0.05) for p in o['polygon'] + o['polygon'][:1]]
            self.add('obstacle', o['name'], cx, cy, Marker.LINE_STRIP, outline, ColorRGBA(1.0, 0.4, 0.1, 1.0))
        for l in m.get('landmarks', []):
            self.add('landmark', l['name'], l['position'][0], l['position'][1], Marker.SPHERE, [],
                     ColorRGBA(0.95, 0.85, 0.2, 1.0))
        for p in m.get('places', []):
            self.add('place', p['name'], p['position'][0], p['position'][1], Marker.SPHERE, [],
                     ColorRGBA(0.2, 0.4, 1.0, 1.0))
        self.server.applyChanges()

    def add(self, kind, name, x, y, shape, points, colour):
        im = InteractiveMarker()
        im.header.frame_id = 'map'
        im.name = '%s/%s' % (kind, name)
        im.description = name
        im.pose.position = Point(x, y, 0.0)
        im.pose.orientation.w = 1.0
        im.scale = 1.0
        body = Marker(type=shape, color=colour)
        body.pose.orientation.w = 1.0
        if shape == Marker.LINE_STRIP:
            body.scale.x = 0.08
            body.points = points
        else:
            body.scale.x = body.scale.y = body.scale.z = 0.5
        drag = InteractiveMarkerControl()
        drag.name = 'drag'
        drag.interaction_mode = InteractiveMarkerControl.MOVE_PLANE
        drag.orientation.w = drag.orientation.y = math.sqrt(0.5)  # the ground plane
        drag.always_visible = True
        drag.markers.append(body)
        im.controls.append(drag)
        self.where[im.name] = (kind, name, x, y)
        self.server.insert(im, self.on_feedback)

    def on_feedback(self, fb):
        if fb.event_type != InteractiveMarkerFeedback.MOUSE_UP or fb.marker_name not in self.where:
            return
        kind, name, x, y = self.where[fb.marker_name]
        dx, dy = fb.pose.position.x - x, fb.pose.position.y - y
        if math.hypot(dx, dy) < 1e-6:
            return
        p = subprocess.run([self.editor, self.path, 'move-' + kind, name, '%.6f' % (dx / self.unit), '%.6f' % (dy / self.unit)],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        if p.returncode != 0:
            rospy.logwarn('map_editor: moving %s %s refused: %s', kind, name, p.stdout.strip())
            self.status.publish(String(data='refused: ' + p.stdout.strip()))
            back = Pose()
            back.position = Point(x, y, 0.0)
            back.orientation.w = 1.0
            self.server.setPose(fb.marker_name, back)
            self.server.applyChanges()
            return
        self.where[fb.marker_name] = (kind, name, x + dx, y + dy)
        try:
            rospy.wait_for_service(self.reload_name, timeout=5.0)
            r = rospy.ServiceProxy(self.reload_name, Trigger)()
            msg = r.message
        except (rospy.ServiceException, rospy.ROSException) as e:
            msg = 'the cartographer did not reload: %s' % e
        rospy.loginfo('map_editor: %s; %s', p.stdout.strip(), msg)
        self.status.publish(String(data='moved %s %s; %s' % (kind, name, msg)))


if __name__ == '__main__':
    rospy.init_node('map_editor')
    MapEditor()
    rospy.spin()
