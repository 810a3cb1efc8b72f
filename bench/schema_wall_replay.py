#!/usr/bin/env python3
"""The schema manager's wall-clock equality check (bench/schema_wall_equal.sh): schema_equal.sh's
script runs on simulated time, where the node's loop is a ros::Rate on its main thread; on the
wall clock (a robot) the loop runs on roscpp's poll thread, and stamps and cycle times are the
wall's, so two runs cannot agree stamp for stamp. What must agree is everything a cycle computes
from the cycle count: this script gives the node a static pose and the same ring at 7 Hz first,
then SIs whose outputs depend only on those and on the number of cycles since they came (noise,
seeded; the stall monitor), and writes, without stamps, the first TICKS motor commands (M) and
vectors (V) after the SIs came, and the status changes (S). Two builds must write the same lines.
  schema_wall_replay.py OUT TICKS"""
import math
import sys
import threading
import time

import rospy
import tf2_ros
from aura_msgs.msg import MotorCommand, SchemaCommand, SchemaInstantiation, SchemaParameter, SchemaStatus, SchemaVectors, SonarScan
from geometry_msgs.msg import TransformStamped

IDS = ['ahead', 'goal', 'avoid', 'avoid_max', 'walk', 'side', 'wander', 'wander2', 'leader']


def si(id_, schema, goal=None, path=None, heading=0.0, **params):
    m = SchemaInstantiation(id=id_, schema=schema, heading=heading)
    if goal:
        m.goal.x, m.goal.y = goal
    if path:
        (m.path_start.x, m.path_start.y), (m.path_end.x, m.path_end.y) = path
    m.parameters = [SchemaParameter(name=k, value=v) for k, v in params.items()]
    return m


def main():
    out, ticks = sys.argv[1], int(sys.argv[2])
    rospy.init_node('wall_replay')
    m_lines, v_lines, s_lines = [], [], []
    came = [False]

    def on_m(m):
        if came[0]:
            m_lines.append('M %r %r %r' % (m.velocity.x, m.velocity.y, m.max_turn_rate))

    def on_v(m):
        if came[0] and len(m.vectors) == len(IDS):
            v_lines.append('V %s %r %r %s' % (m.header.frame_id, m.sum.x, m.sum.y, ';'.join(
                '%s,%s,%r,%r,%r,%d' % (v.id, v.schema, v.vector.x, v.vector.y, v.certainty, v.active) for v in m.vectors)))

    def on_s(m):
        line = 'S %d %s' % (m.status, m.reason)
        if came[0] and (s_lines[-1] != line if s_lines else m.status != SchemaStatus.IDLE):
            s_lines.append(line)
    rospy.Subscriber('motor_command', MotorCommand, on_m, queue_size=1000)
    rospy.Subscriber('aura/schema_vectors', SchemaVectors, on_v, queue_size=1000)
    rospy.Subscriber('aura/schema_status', SchemaStatus, on_s, queue_size=1000)
    br = tf2_ros.StaticTransformBroadcaster()
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = 'map', 'base_footprint'
    t.transform.translation.x, t.transform.translation.y = 1.0, 0.6
    t.transform.rotation.z, t.transform.rotation.w = math.sin(0.15), math.cos(0.15)
    br.sendTransform(t)
    scan_pub = rospy.Publisher('sonar/scan', SonarScan, queue_size=1)
    cmd = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)

    def scans():
        r = rospy.Rate(7)
        while not rospy.is_shutdown():
            s = SonarScan()
            s.header.stamp = rospy.Time.now()
            s.header.frame_id = 'base_link'
            s.angles = [i * math.pi / 12 for i in range(24)]
            s.ranges = [float('inf') if i % 7 == 3 else 0.6 + 0.25 * (i % 5) for i in range(24)]
            s.min_range, s.max_range = 0.2743, 7.7724
            try:
                scan_pub.publish(s)
                r.sleep()
            except rospy.ROSException:
                return
    threading.Thread(target=scans, daemon=True).start()
    while not rospy.is_shutdown() and (cmd.get_num_connections() == 0 or scan_pub.get_num_connections() == 0):
        time.sleep(0.05)
    time.sleep(2.0)  # the ring and the pose are in
    came[0] = True
    cmd.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[
        si('ahead', 'move_ahead', heading=0.2, gain=0.8),
        si('goal', 'move_to_goal', goal=(6.0, 2.0), gain=1.0, arrive=0.3),
        si('avoid', 'avoid_static_obstacle', gain=1.0, sphere_of_influence=1.2),
        si('avoid_max', 'avoid_static_obstacle', gain=0.7, strongest=1, radius=0.4),
        si('walk', 'stay_on_path', path=((0.0, 0.0), (8.0, 3.0)), width=1.5, gain=0.6, **{'yield': 0}),
        si('side', 'stay_on_path', path=((0.0, 1.0), (8.0, 1.0)), width=2.0, gain=0.5, off_path_gain=1.5,
           **{'yield': 1, 'yield_factor': 0.2}),
        si('wander', 'noise', gain=0.3, persistence=4, jitter=0.5, seed=7),
        si('wander2', 'noise', gain=1.5, persistence=3, seed=11),
        si('leader', 'follow_the_leader', gain=1.0, spread=3, well=1.0, abandon=2.5, lost_time=0.7)]))
    end = time.time() + 60
    while time.time() < end and (len(m_lines) < ticks or len(v_lines) < ticks):
        time.sleep(0.05)
    with open(out, 'w') as f:
        for l in m_lines[:ticks] + v_lines[:ticks] + s_lines:
            f.write(l + '\n')


if __name__ == '__main__':
    main()
