#!/usr/bin/env python3
"""Loads the motor schema manager with N SIs and measures it (bench/schema_cycle.sh): the motor
commands it sends per second of wall time and its share of a core (the scheduler's run time of
all its threads, and /proc/PID/stat's tick-sampled utime + stime beside it).
  schema_load.py N SECONDS PID [--wall] [--title=TEXT] [--threads] [--rate=HZ]
    --wall: no simulator; a static pose and a 7 Hz ring from here
    --title: the heading printed (default: the node, the SIs, the rate)
    --threads: before the summary, a line per thread of the process: its share of a core, how
      often it was put on a CPU (schedstat's count: its wake-ups) and its voluntary and
      involuntary context switches, per second and per control cycle (--rate, 100 Hz by default);
      the summary (the last line) adds the process's wake-ups per cycle"""
import math
import os
import sys
import threading
import time

import rospy
from aura_msgs.msg import MotorCommand, SchemaCommand, SchemaInstantiation, SchemaParameter, SonarScan


def main():
    n, secs, pid = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
    wall = '--wall' in sys.argv
    rospy.init_node('schema_bench', anonymous=True)
    if wall:
        import tf2_ros
        from geometry_msgs.msg import TransformStamped
        br = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = 'map', 'base_footprint'
        t.transform.translation.x, t.transform.translation.y = 2.0, 4.6
        t.transform.rotation.w = 1.0
        br.sendTransform(t)
        scan_pub = rospy.Publisher('sonar/scan', SonarScan, queue_size=1)

        def scans():
            r = rospy.Rate(7)
            while not rospy.is_shutdown():
                s = SonarScan()
                s.header.stamp = rospy.Time.now()
                s.header.frame_id = 'base_link'
                s.ranges = [1.0 + 0.1 * (i % 5) for i in range(24)]
                s.angles = [i * math.pi / 12 for i in range(24)]
                s.min_range, s.max_range = 0.2743, 7.7724
                try:
                    scan_pub.publish(s)
                    r.sleep()
                except rospy.ROSException:  # shutting down
                    return
        threading.Thread(target=scans, daemon=True).start()
    pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=1, latch=True)
    kinds = ['avoid_static_obstacle', 'move_to_goal', 'stay_on_path', 'noise', 'move_ahead']
    cmd = SchemaCommand(action=SchemaCommand.REPLACE_ALL)
    for k in range(n):
        m = SchemaInstantiation(id='si_%d' % k, schema=kinds[k % 5])
        m.goal.x, m.goal.y = 15.0, 4.6
        m.path_start.x, m.path_start.y, m.path_end.x, m.path_end.y = 0.0, 4.6, 18.0, 4.6
        m.parameters = [SchemaParameter(name='gain', value=0.02), SchemaParameter(name='seed', value=k + 1)]
        cmd.instantiations.append(m)
    pub.publish(cmd)
    count = [0]
    rospy.Subscriber('motor_command', MotorCommand, lambda m: count.__setitem__(0, count[0] + 1))
    time.sleep(3)

    def cpu():
        f = open('/proc/%d/stat' % pid).read().split(')')[1].split()
        return (int(f[11]) + int(f[12])) / os.sysconf('SC_CLK_TCK')
    def run_ns():
        # The scheduler's own count of every thread's time on a CPU (ns): exact, where /proc/PID/stat's
        # utime + stime are sampled at the tick (4 ms at 250 Hz), a poor measure of a thread that
        # runs for tens of microseconds a hundred times a second in step with it.
        total = 0
        for t in os.listdir('/proc/%d/task' % pid):
            try:
                total += int(open('/proc/%d/task/%s/schedstat' % (pid, t)).read().split()[0])
            except (OSError, IndexError, ValueError):
                pass
        return total * 1e-9
    def threads():
        # tid -> [name, run ns, times put on a CPU, voluntary, involuntary switches]
        out = {}
        for t in os.listdir('/proc/%d/task' % pid):
            try:
                st = open('/proc/%d/task/%s/schedstat' % (pid, t)).read().split()
                name = open('/proc/%d/task/%s/comm' % (pid, t)).read().strip()
                sw = {}
                for line in open('/proc/%d/task/%s/status' % (pid, t)):
                    if line.startswith(('voluntary_ctxt_switches', 'nonvoluntary_ctxt_switches')):
                        k, v = line.split(':')
                        sw[k] = int(v)
                out[t] = [name, int(st[0]), int(st[2]), sw['voluntary_ctxt_switches'], sw['nonvoluntary_ctxt_switches']]
            except (OSError, IndexError, ValueError, KeyError):
                pass
        return out
    rate = float(([a[len('--rate='):] for a in sys.argv if a.startswith('--rate=')] or ['100'])[0])
    t0 = threads()
    c0, r0, w0, m0 = cpu(), run_ns(), time.time(), count[0]
    time.sleep(secs)
    c1, r1, w1, m1 = cpu(), run_ns(), time.time(), count[0]
    t1 = threads()
    title = [a[len('--title='):] for a in sys.argv if a.startswith('--title=')]
    print('== ' + (title[0] if title else 'the node%s: %d SIs, control_rate 100 Hz' % (
        ' without a simulator (wall clock)' if wall else ', simulator in real time', n)))
    wall_s = w1 - w0
    wakes = 0
    for t in sorted(t1, key=int):
        if t not in t0:
            continue
        a, b = t0[t], t1[t]
        d = [b[i] - a[i] for i in range(1, 5)]
        wakes += d[1]
        if '--threads' in sys.argv:
            print('  thread %-7s %-16s %5.2f%% of a core; on a CPU %7.1f/s (%5.2f a cycle), switches voluntary %7.1f/s, involuntary %6.1f/s, %5.1f us a wake-up'
                  % (t, a[0], 100e-9 * d[0] / wall_s, d[1] / wall_s, d[1] / wall_s / rate, d[2] / wall_s, d[3] / wall_s,
                     1e-3 * d[0] / max(1, d[1])))
    print('motor commands: %.1f per s of wall time; CPU %.2f%% of one core (scheduler run time), %.2f%% (/proc/PID/stat ticks); %.2f wake-ups a cycle'
          % ((m1 - m0) / wall_s, 100 * (r1 - r0) / wall_s, 100 * (c1 - c0) / wall_s, wakes / wall_s / rate))


if __name__ == '__main__':
    main()
