#!/usr/bin/env python3
"""Drive the simulated DRV around a square with the Appendix B primitives (move, turn) and plot
its true path (drv_sim/ground_truth) against what its shaft encoders believed (odom).

Parameters: ~side (m, default 10 ft), ~laps (1), ~clockwise (true), ~speed (m/s), ~out (PNG path).
"""
import math
import os

import rospy
from aura_msgs.msg import DrvCommand
from aura_msgs.srv import DrvPrimitive, DrvPrimitiveRequest
from nav_msgs.msg import Odometry


def main():
    rospy.init_node('drive_square')
    side = rospy.get_param('~side', 10 * 0.3048)
    laps = int(rospy.get_param('~laps', 1))
    sign = -1.0 if rospy.get_param('~clockwise', True) else 1.0
    speed = rospy.get_param('~speed', 0.35 * 0.3048 * 3)
    out = rospy.get_param('~out', 'square.png')
    truth, odom = [], []
    rospy.Subscriber('drv_sim/ground_truth', Odometry, lambda m: truth.append((m.pose.pose.position.x, m.pose.pose.position.y)))
    rospy.Subscriber('odom', Odometry, lambda m: odom.append((m.pose.pose.position.x, m.pose.pose.position.y)))
    rospy.wait_for_service('drv/primitive')
    call = rospy.ServiceProxy('drv/primitive', DrvPrimitive)
    while not truth and not rospy.is_shutdown():
        rospy.sleep(0.05)
    for lap in range(laps):
        for leg in range(4):
            for cmd in (DrvCommand(command=DrvCommand.MOVE, distance=side, velocity=speed),
                        DrvCommand(command=DrvCommand.TURN, angle=sign * math.pi / 2, angular_velocity=0.5)):
                r = call(DrvPrimitiveRequest(command=cmd, wait=True))
                if not r.accepted:
                    rospy.logerr('drive_square: %s refused: %s', 'move' if cmd.command == DrvCommand.MOVE else 'turn', r.reason)
                    return 1
            rospy.loginfo('drive_square: lap %d leg %d done', lap + 1, leg + 1)
    rospy.sleep(0.5)
    # Odometry is in the odom frame, which starts at the robot's start pose (map -> odom).
    x0, y0 = truth[0]
    th0 = rospy.get_param('~start_yaw', 0.0)
    odom_map = [(x0 + math.cos(th0) * x - math.sin(th0) * y, y0 + math.sin(th0) * x + math.cos(th0) * y) for x, y in odom]
    end_err = math.hypot(truth[-1][0] - odom_map[-1][0], truth[-1][1] - odom_map[-1][1])
    rospy.loginfo('drive_square: %d laps of %.2f m: encoders end %.3f m (%.2f ft) from the true position', laps, side, end_err, end_err / 0.3048)
    print('square of %.2f m (%.1f ft) x %d: odometry ends %.3f m (%.2f ft) from the truth' % (side, side / 0.3048, laps, end_err, end_err / 0.3048))
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot([p[0] for p in truth], [p[1] for p in truth], 'k-', label='true path (ground truth)')
    ax.plot([p[0] for p in odom_map], [p[1] for p in odom_map], 'r--', label='shaft-encoder odometry')
    ax.plot([x0], [y0], 'go', label='start')
    ax.set_aspect('equal')
    ax.set_xlabel('x (m, map)')
    ax.set_ylabel('y (m, map)')
    ax.set_title('DRV square with move/turn primitives\nodometry error at the end: %.2f ft' % (end_err / 0.3048))
    ax.grid(True, alpha=0.3)
    ax.legend(loc='best', fontsize=8)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=100, bbox_inches='tight')
    print('wrote %s' % out)
    rospy.signal_shutdown('square done')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
