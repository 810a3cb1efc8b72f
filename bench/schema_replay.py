#!/usr/bin/env python3
"""The motor schema manager's equality harness (bench/schema_equal.sh): drives one node through a
fixed script on simulated time, one 0.1 s tick at a time (the inputs for t, then the clock t,
then its answer for t), and writes everything it sends, with stamps, to OUT: motor_command (M),
aura/schema_vectors (V), aura/schema_status (S), aura/schema_markers (K). Two builds of the node
given the same script must write the same lines.
  schema_replay.py OUT TICKS LOCKSTEP(true|false)
The script: tf map -> odom (static) and odom -> base_footprint (moving, turning; every 4th tick not
sent), a 24-reading ring every 0.3 s (some readings infinite; none between 10 and 12.5 s: stale),
find-obstacle's tracks in odom (a static one whose certainty rises, a mover, short-lived ones:
phantoms and one that acts; every 17th tick none sent), SIs of every schema added, replaced and
removed (move-ahead and move-to-goal impatient, avoid on the ring by sum and by max, bound to
tracks, avoid-moving, two stay-on-paths, noise, follow-the-leader, a temporal delay that expires,
a goal reached, idle), and a dynamic_reconfigure change at 12.1 s."""
import math
import sys
import time

import rospy
import tf2_ros
from aura_msgs.msg import (MotorCommand, PerceivedObstacle, PerceivedObstacles, SchemaCommand, SchemaInstantiation,
                           SchemaParameter, SchemaStatus, SchemaVectors, SonarScan)
from geometry_msgs.msg import TransformStamped
from rosgraph_msgs.msg import Clock

out = open(sys.argv[1], 'w')
ticks = int(sys.argv[2])
lockstep = sys.argv[3] == 'true'
lines = []


def si(id_, schema, perceptual='', threshold=0.0, goal=None, path=None, heading=0.0, **params):
    m = SchemaInstantiation(id=id_, schema=schema, perceptual_schema=perceptual, certainty_threshold=threshold, heading=heading)
    if goal:
        m.goal.x, m.goal.y = goal
    if path:
        (m.path_start.x, m.path_start.y), (m.path_end.x, m.path_end.y) = path
    m.parameters = [SchemaParameter(name=k, value=v) for k, v in params.items()]
    return m


def tfmsg(t, parent, child, x, y, yaw):
    m = TransformStamped()
    m.header.stamp = t
    m.header.frame_id, m.child_frame_id = parent, child
    m.transform.translation.x, m.transform.translation.y = x, y
    m.transform.rotation.z, m.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return m


def main():
    rospy.init_node('eq_replay')
    clock = rospy.Publisher('/clock', Clock, queue_size=10)
    cmd = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=10)
    scan = rospy.Publisher('sonar/scan', SonarScan, queue_size=10)
    perc = rospy.Publisher('aura/perceived_obstacles', PerceivedObstacles, queue_size=10)
    br = tf2_ros.TransformBroadcaster()
    sbr = tf2_ros.StaticTransformBroadcaster()
    rospy.Subscriber('motor_command', MotorCommand, lambda m: lines.append(
        'M %d %r %r %r' % (m.header.stamp.to_nsec(), m.velocity.x, m.velocity.y, m.max_turn_rate)), queue_size=1000)
    rospy.Subscriber('aura/schema_vectors', SchemaVectors, lambda m: lines.append('V %d %s %r %r %s' % (
        m.header.stamp.to_nsec(), m.header.frame_id, m.sum.x, m.sum.y,
        ';'.join('%s,%s,%r,%r,%r,%d' % (v.id, v.schema, v.vector.x, v.vector.y, v.certainty, v.active) for v in m.vectors))),
        queue_size=1000)
    rospy.Subscriber('aura/schema_status', SchemaStatus, lambda m: lines.append('S %d %d %s %r a=%s w=%s' % (
        m.header.stamp.to_nsec(), m.status, m.reason, m.speed, ','.join(m.active_ids), ','.join(m.waiting_ids))), queue_size=1000)
    from visualization_msgs.msg import MarkerArray
    rospy.Subscriber('aura/schema_markers', MarkerArray, lambda a: lines.append('K %d %s' % (
        a.markers[-1].header.stamp.to_nsec(), ';'.join('%s,%s,%d,%d,%d,%s,%r,%r,%r,%r,%r,%r,%r' % (
            m.header.frame_id, m.ns, m.id, m.action, m.type, ' '.join('%r,%r,%r' % (p.x, p.y, p.z) for p in m.points),
            m.scale.x, m.scale.y, m.scale.z, m.color.r, m.color.g, m.color.b, m.color.a) for m in a.markers))), queue_size=1000)
    # Wait for the node (its subscriptions and ours).
    while not rospy.is_shutdown() and (cmd.get_num_connections() == 0 or scan.get_num_connections() == 0
                                       or perc.get_num_connections() == 0 or clock.get_num_connections() == 0):
        time.sleep(0.05)
    time.sleep(2.0)
    sbr.sendTransform(tfmsg(rospy.Time(0), 'map', 'odom', 0.5, -0.25, 0.3))
    time.sleep(0.5)
    first = [
        si('ahead', 'move_ahead', heading=0.2, gain=0.8, impatience=0.5, held_speed=0.6, max_gain=1.5),
        si('goal', 'move_to_goal', goal=(6.0, 2.0), gain=1.0, arrive=0.3, impatience=0.2),
        si('avoid', 'avoid_static_obstacle', gain=1.0, sphere_of_influence=1.2),
        si('avoid_max', 'avoid_static_obstacle', gain=0.7, strongest=1, radius=0.4),
        si('tracks', 'avoid_static_obstacle', 'find_obstacle', 0.6, gain=1.2, sphere_of_influence=1.0),
        si('movers', 'avoid_moving_obstacle', gain=0.9, horizon=4.0),
        si('walk', 'stay_on_path', path=((0.0, 0.0), (8.0, 3.0)), width=1.5, gain=0.6, **{'yield': 0}),
        si('side', 'stay_on_path', path=((0.0, 1.0), (8.0, 1.0)), width=2.0, gain=0.5, off_path_gain=1.5, **{'yield': 1, 'yield_factor': 0.2}),
        si('wander', 'noise', gain=0.3, persistence=4, jitter=0.5, seed=7),
        si('leader', 'follow_the_leader', gain=1.0, spread=3, well=1.0, abandon=2.5, lost_time=0.7),
        si('pause', 'temporal_delay', duration=1.5),
    ]
    later = [si('ahead2', 'move_ahead', heading=-0.5), si('wander2', 'noise', gain=0.5, seed=11)]
    from dynamic_reconfigure.client import Client
    for k in range(ticks):
        t = rospy.Time((k + 1) // 10, ((k + 1) % 10) * 100000000)
        ts = t.to_sec()
        if k == 3:
            cmd.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=first))
        elif k == 60:
            cmd.publish(SchemaCommand(action=SchemaCommand.ADD, instantiations=later))
        elif k == 90:
            cmd.publish(SchemaCommand(action=SchemaCommand.REMOVE, remove_ids=['leader', 'walk', 'ahead2']))
        elif k == 150:
            cmd.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[
                si('goal', 'move_to_goal', goal=(2.6, 0.9), arrive=0.5), si('avoid', 'avoid_static_obstacle')]))
        elif k == 200:
            cmd.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[
                si('hall', 'stay_on_path', path=((0.0, 0.0), (5.0, 0.0)), width=1.0), si('avoid', 'avoid_static_obstacle', gain=2.0)]))
        elif k == 240:
            cmd.publish(SchemaCommand(action=SchemaCommand.REMOVE, remove_ids=['hall', 'avoid']))
        elif k == 250:
            cmd.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=first[:6]))
        if k == 120:
            # On a thread: outside lockstep the node takes the request in at its next spin, which
            # waits for the clock this script holds.
            import threading
            client = Client('motor_schema_manager', timeout=10)
            threading.Thread(target=lambda: client.update_configuration({'avoid_gain_scale': 0.6, 'sphere_scale': 1.3,
                                                                         'noise_gain_scale': 2.0, 'v_max': 0.2}), daemon=True).start()
            time.sleep(0.3)
        # The robot's pose in odom: it moves and turns; every 4th tick tf is not sent (cache reuse).
        if k % 4 != 1:
            br.sendTransform(tfmsg(t, 'odom', 'base_footprint', 0.02 * k, 0.004 * k + 0.2 * math.sin(0.05 * k), 0.01 * k))
        if k % 3 == 0 and not (100 <= k < 125):  # a ring every 0.3 s; stale between 10 and 12.5 s
            s = SonarScan()
            s.header.stamp, s.header.frame_id = t, 'base_link'
            s.angles = [i * math.pi / 12 for i in range(24)]
            s.ranges = [float('inf') if (i + k) % 11 == 0 else 0.3 + 2.5 * (1 + math.sin(0.3 * i + 0.07 * k)) for i in range(24)]
            s.min_range, s.max_range = 0.2743, 7.7724
            scan.publish(s)
        p = PerceivedObstacles()
        p.header.stamp, p.header.frame_id = t, 'odom'
        def ob(i, x, y, r, c, vx=0.0, vy=0.0):
            o = PerceivedObstacle(id=i, radius=r, certainty=c)
            o.position.x, o.position.y = x, y
            o.velocity.x, o.velocity.y = vx, vy
            return o
        p.obstacles.append(ob(1, 2.0, 0.6, 0.3, min(0.95, 0.3 + 0.01 * k)))
        p.obstacles.append(ob(2, 3.0 - 0.03 * k, 1.0, 0.25, 0.8, -0.3, 0.0))
        if 20 <= k < 30 or 70 <= k < 110:
            p.obstacles.append(ob(3 + (k >= 70), 1.0 + 0.01 * k, 0.2, 0.2, 0.4 + 0.01 * (k - 70 if k >= 70 else 0)))
        if k % 17 != 5:
            perc.publish(p)
        time.sleep(0.04)
        clock.publish(Clock(clock=t))
        # The node's answer for t (in lockstep every cycle answers; idle outside it does not).
        want = ' %d ' % t.to_nsec()
        t0 = time.time()
        while time.time() - t0 < (3.0 if lockstep else 0.4) and not any(want in l for l in lines[-5:]):
            time.sleep(0.002)
        time.sleep(0.01)
    time.sleep(0.5)
    for l in lines:
        if not l.startswith('M 0 '):
            out.write(l + '\n')
    out.close()


if __name__ == '__main__':
    main()
