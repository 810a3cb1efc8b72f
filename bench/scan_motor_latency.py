#!/usr/bin/env python3
"""Latency from a sonar scan to the motor command it causes: the motor schema
manager alone with one avoid-static-obstacle SI (sonar, S 3 ft), fed synthetic ring scans, the
robot pose a static tf. Each trial publishes an empty ring (nothing within 25.5 ft, so the
command is zero), then a ring with one reading 1.5 ft dead ahead; the latency is from publishing
that scan to receiving the first motor command that backs away from it. Wall time always; with
--sim the bench also drives /clock itself (1 kHz, simulated = wall rate) so the manager runs on
simulated time and the latency is read off the stamps as well.

  bench/scan_motor_latency.py [--trials N] [--rate HZ] [--sim]     (run ./aura build first)
"""
import argparse
import os
import statistics
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PORT = 11401
FT = 0.3048


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--trials', type=int, default=40)
    ap.add_argument('--rate', type=float, default=10.0, help='control_rate of the schema manager (Hz)')
    ap.add_argument('--sim', action='store_true', help='simulated time (this script publishes /clock)')
    a = ap.parse_args()
    os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT
    stop = threading.Event()
    procs = [subprocess.Popen(['roscore', '-p', str(PORT)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        time.sleep(3)
        subprocess.check_call(['rosparam', 'set', '/use_sim_time', 'true' if a.sim else 'false'])
        import rospy
        from rosgraph_msgs.msg import Clock
        rospy.init_node('scan_motor_latency', disable_signals=True)
        if a.sim:
            clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
            t0 = time.time()

            def tick():
                while not rospy.is_shutdown() and not stop.is_set():
                    try:
                        clock_pub.publish(Clock(clock=rospy.Time.from_sec(1.0 + time.time() - t0)))
                    except rospy.ROSException:
                        return
                    time.sleep(0.001)
            threading.Thread(target=tick, daemon=True).start()
            time.sleep(0.5)
        import tf2_ros
        from geometry_msgs.msg import TransformStamped
        static = tf2_ros.StaticTransformBroadcaster()  # the robot at the origin of map
        tr = TransformStamped()
        tr.header.stamp = rospy.Time.now()
        tr.header.frame_id, tr.child_frame_id = 'map', 'base_footprint'
        tr.transform.rotation.w = 1.0
        static.sendTransform(tr)
        procs.append(subprocess.Popen([os.path.join(ROOT, 'devel/lib/aura_schema_manager/motor_schema_manager'),
                                       '__name:=motor_schema_manager', '_control_rate:=%g' % a.rate],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        wall, sim = run(a.trials, a.sim)
    finally:
        stop.set()
        for p in reversed(procs):
            p.terminate()
            p.wait()
    period = 1000.0 / a.rate
    print('scan -> motor command, control_rate %g Hz (period %.1f ms), %d trials, %s time' %
          (a.rate, period, len(wall), 'simulated' if a.sim else 'wall'))
    for name, xs in (('wall', wall), ('simulated', sim)):
        if xs:
            xs = sorted(xs)
            print('  %-9s median %.1f ms, p90 %.1f ms, max %.1f ms (%.2f of a period at the median)' %
                  (name, statistics.median(xs), xs[int(0.9 * (len(xs) - 1))], xs[-1], statistics.median(xs) / period))


def run(trials, use_sim):
    import rospy
    from aura_msgs.msg import MotorCommand, SchemaCommand, SchemaInstantiation, SchemaParameter, SonarScan
    state = {'armed': None, 'got': None}
    lock = threading.Lock()

    def on_cmd(m):
        with lock:
            if state['armed'] is not None and state['got'] is None and m.velocity.x < -1e-6:
                state['got'] = (time.perf_counter(), m.header.stamp.to_sec())
    rospy.Subscriber('motor_command', MotorCommand, on_cmd, tcp_nodelay=True)
    scan_pub = rospy.Publisher('sonar/scan', SonarScan, queue_size=5, tcp_nodelay=True)
    cmd_pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)
    while scan_pub.get_num_connections() == 0 or cmd_pub.get_num_connections() == 0:
        time.sleep(0.05)
    avoid = SchemaInstantiation(id='avoid', schema='avoid_static_obstacle',
                                parameters=[SchemaParameter(name='sphere_of_influence', value=3.0 * FT),
                                            SchemaParameter(name='gain', value=1.0)])
    cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[avoid]))

    def ring(close):
        s = SonarScan()
        s.header.stamp = rospy.Time.now()
        s.header.frame_id = 'base_link'
        s.angles = [i * 3.14159265 / 12 - (6.2831853 if i > 12 else 0) for i in range(24)]
        s.ranges = [25.5 * FT] * 24
        if close:
            s.ranges[0] = 1.5 * FT
        s.min_range, s.max_range, s.resolution, s.field_of_view = 0.9 * FT, 25.5 * FT, 0.1 * FT, 0.5236
        s.time_offsets = [0.0] * 24
        return s
    wall, sim = [], []
    import random
    rng = random.Random(1)
    for k in range(trials + 3):
        for _ in range(5):  # an empty ring for a while: the command goes to zero
            scan_pub.publish(ring(False))
            time.sleep(0.05)
        time.sleep(rng.uniform(0.0, 0.2))  # a random phase of the control cycle
        s = ring(True)
        with lock:
            state['got'] = None
            state['armed'] = (time.perf_counter(), s.header.stamp.to_sec())
        scan_pub.publish(s)
        t_end = time.time() + 2.0
        while time.time() < t_end:
            with lock:
                got = state['got']
            if got:
                break
            time.sleep(0.001)
        with lock:
            armed, state['armed'] = state['armed'], None
        if got and k >= 3:  # the first trials warm the connections up
            wall.append(1000.0 * (got[0] - armed[0]))
            if use_sim:
                sim.append(1000.0 * (got[1] - armed[1]))
    return wall, sim


if __name__ == '__main__':
    os.environ['PATH'] = '/usr/bin:/bin:' + os.environ.get('PATH', '')
    sys.exit(main())
