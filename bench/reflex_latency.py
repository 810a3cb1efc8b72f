#!/usr/bin/env python3
"""Reflex latency through the panic monitor: the simulator in real time, the
panic_monitor node, and a motor command stream driving the DRV at the wall of a yard; for each
trial, from the sonar scan whose leading reading first falls under 2 ft (L2902) to the vehicle
interface's emergency setpoint on drv/cmd, in wall time (scan received -> setpoint received,
both here) and in simulated time (scan stamp -> setpoint stamp, which includes the ring's
firing schedule). Between trials the robot backs off 1.2 m (panic-stop releases when the
commanded direction is clear).

  bench/reflex_latency.py [N=10]      (builds nothing: run ./aura build first)
"""
import math
import os
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PORT = 11399


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT
    procs = [subprocess.Popen(['roslaunch', '-p', str(PORT), os.path.join(ROOT, 'launch', 'sim.launch'),
                               'world:=' + os.path.join(ROOT, 'src/aura_perception/test/data/wall_run.yaml'),
                               'real_time_factor:=1'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    time.sleep(5)
    procs.append(subprocess.Popen([os.path.join(ROOT, 'devel/lib/aura_perception/panic_monitor'), '__name:=panic_monitor'],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    try:
        run(n)
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait()


def run(n):
    import rospy
    from aura_msgs.msg import DrvSetpoint, MotorCommand, SonarScan
    from nav_msgs.msg import Odometry
    rospy.init_node('reflex_latency_bench', disable_signals=True)
    st = {'truth': None, 'armed': False, 'scan': None, 'estop': None}
    lock = threading.Lock()

    def on_scan(m):
        with lock:
            if st['armed'] and st['scan'] is None:
                lead = [r for r, a in zip(m.ranges, m.angles) if abs(math.atan2(math.sin(a), math.cos(a))) <= 0.2618 + 1e-9]
                if lead and min(lead) < 0.6096:
                    st['scan'] = (time.monotonic(), m.header.stamp.to_sec())

    def on_cmd(m):
        with lock:
            if st['armed'] and st['scan'] is not None and st['estop'] is None and m.emergency_stop:
                st['estop'] = (time.monotonic(), m.header.stamp.to_sec())

    rospy.Subscriber('sonar/scan', SonarScan, on_scan, tcp_nodelay=True)
    rospy.Subscriber('drv/cmd', DrvSetpoint, on_cmd, tcp_nodelay=True)
    rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: st.__setitem__('truth', m), tcp_nodelay=True)
    motor = rospy.Publisher('motor_command', MotorCommand, queue_size=10, tcp_nodelay=True)
    while st['truth'] is None:
        time.sleep(0.1)

    def push(vx, seconds, until=None):
        end = time.monotonic() + seconds
        while time.monotonic() < end and not (until and until()):
            m = MotorCommand()
            m.header.stamp = rospy.Time.now()
            m.velocity.x = vx
            motor.publish(m)
            time.sleep(0.05)

    wall_ms, sim_ms = [], []
    for _ in range(n):
        with lock:
            st['armed'], st['scan'], st['estop'] = True, None, None
        push(0.3, 20.0, until=lambda: st['estop'] is not None)
        with lock:
            st['armed'] = False
            if st['scan'] and st['estop']:
                wall_ms.append(1000 * (st['estop'][0] - st['scan'][0]))
                sim_ms.append(1000 * (st['estop'][1] - st['scan'][1]))
        # Back off (the freeze releases for a clear direction), ready for the next run.
        x0 = st['truth'].pose.pose.position.x
        push(-0.3, 8.0, until=lambda: x0 - st['truth'].pose.pose.position.x > 1.2)
    wall_ms.sort()
    sim_ms.sort()
    if not wall_ms:
        print('no trial completed')
        return
    print('%d trials at 0.3 m/s, simulator in real time' % len(wall_ms))
    print('scan with a leading reading < 2 ft -> emergency setpoint, wall: median %.1f ms, max %.1f ms' %
          (wall_ms[len(wall_ms) // 2], wall_ms[-1]))
    print('scan stamp -> setpoint stamp, simulated: median %.1f ms, max %.1f ms (the ring fires in three banks over 0.14 s)' %
          (sim_ms[len(sim_ms) // 2], sim_ms[-1]))


if __name__ == '__main__':
    main()
