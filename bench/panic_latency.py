#!/usr/bin/env python3
"""Panic end-to-end latency: from a Panic STOP published on aura/panic to (a) the vehicle
interface's emergency setpoint on drv/cmd (wall time) and (b) the robot standing still in the
simulator (simulated time, ground truth). The simulator runs in real time (factor 1), not in
lockstep, the way a robot would: N trials, each driving at 0.3 m/s, panic, release.

  bench/panic_latency.py [N=20]      (builds nothing: run ./aura build first)
"""
import math
import os
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PORT = 11398


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT
    launch = subprocess.Popen(['roslaunch', '-p', str(PORT), os.path.join(ROOT, 'launch', 'sim.launch'),
                               'world:=' + os.path.join(ROOT, 'src/aura_drv_sim/test/data/room_world.yaml'),
                               'real_time_factor:=1'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        run(n)
    finally:
        launch.terminate()
        launch.wait()


def run(n):
    import rospy
    from aura_msgs.msg import DrvSetpoint, MotorCommand, Panic
    from nav_msgs.msg import Odometry
    rospy.init_node('panic_latency_bench', disable_signals=True)
    state = {'truth': None, 'estop_wall': None, 'armed': False}
    lock = threading.Lock()

    def on_cmd(m):
        with lock:
            if state['armed'] and m.emergency_stop and state['estop_wall'] is None:
                state['estop_wall'] = time.monotonic()

    def on_truth(m):
        state['truth'] = m

    rospy.Subscriber('drv/cmd', DrvSetpoint, on_cmd, tcp_nodelay=True)
    rospy.Subscriber('drv_sim/ground_truth', Odometry, on_truth, tcp_nodelay=True)
    motor = rospy.Publisher('motor_command', MotorCommand, queue_size=10, tcp_nodelay=True)
    panic = rospy.Publisher('aura/panic', Panic, queue_size=10, tcp_nodelay=True)
    while state['truth'] is None or panic.get_num_connections() == 0:
        time.sleep(0.1)
    speed = lambda: math.hypot(state['truth'].twist.twist.linear.x, state['truth'].twist.twist.linear.y)
    wall_ms, sim_ms = [], []
    for _ in range(n):
        m = MotorCommand()
        m.velocity.x = 0.3
        end = time.monotonic() + 2.0
        while time.monotonic() < end:
            m.header.stamp = rospy.Time.now()
            motor.publish(m)
            time.sleep(0.05)
        with lock:
            state['armed'], state['estop_wall'] = True, None
        t_sim = rospy.get_time()
        t_wall = time.monotonic()
        panic.publish(Panic(action=Panic.STOP, source='bench', reason='latency'))
        stopped_sim = None
        while time.monotonic() < t_wall + 2.0:
            tr = state['truth']
            if stopped_sim is None and tr.header.stamp.to_sec() > t_sim and speed() < 0.01:
                stopped_sim = tr.header.stamp.to_sec()
            motor.publish(m)
            time.sleep(0.002)
        with lock:
            state['armed'] = False
            if state['estop_wall'] is not None:
                wall_ms.append(1000 * (state['estop_wall'] - t_wall))
        if stopped_sim is not None:
            sim_ms.append(1000 * (stopped_sim - t_sim))
        panic.publish(Panic(action=Panic.RELEASE, source='bench'))
        time.sleep(0.3)
    report('panic -> emergency setpoint on drv/cmd (wall)', wall_ms, n)
    report('panic -> robot standing (simulated, 50 Hz truth)', sim_ms, n)


def report(what, xs, n):
    xs = sorted(xs)
    if not xs:
        print('%s: no sample' % what)
        return
    print('%s: median %.2f ms, max %.2f ms (%d of %d trials)' % (what, xs[len(xs) // 2], xs[-1], len(xs), n))


if __name__ == '__main__':
    main()
