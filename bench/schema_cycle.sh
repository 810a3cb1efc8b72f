#!/usr/bin/env bash
# Motor schema manager cost (issue 6's figures): (1) one control cycle of the schema library
# against the number of SIs (1 to 200), one core; (2) the motor_schema_manager node itself at a
# 100 Hz control loop with 50 SIs, driving the simulated DRV in real time: its share of a core,
# read from /proc over 20 s of wall time.
#   bench/schema_cycle.sh [SIS=50] [SECONDS=20]
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
"$ROOT/aura" build > /dev/null
source "$ROOT/devel/setup.bash"
echo "== the schema library, one cycle"
taskset -c 0 "$ROOT/devel/lib/aura_schema_manager/aura_schema_bench"
N="${1:-50}"; SECS="${2:-20}"; PORT=11467
export ROS_MASTER_URI="http://localhost:$PORT"
roscore -p "$PORT" > /dev/null 2>&1 & core=$!
trap 'kill $sim $mgr 2>/dev/null; kill $core 2>/dev/null; wait 2>/dev/null || true' EXIT
sleep 3
roslaunch "$ROOT/launch/sim.launch" world:="$ROOT/src/aura_schema_manager/test/data/cone_yard.yaml" > /dev/null 2>&1 & sim=$!
"$ROOT/devel/lib/aura_schema_manager/motor_schema_manager" _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & mgr=$!
sleep 5
/usr/bin/python3 - "$N" "$SECS" "$mgr" <<'PY'
import os, sys, time
import rospy
from aura_msgs.msg import SchemaCommand, SchemaInstantiation, SchemaParameter, MotorCommand
n, secs, pid = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
rospy.init_node('schema_bench', anonymous=True)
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
c0, w0, m0 = cpu(), time.time(), count[0]
time.sleep(secs)
c1, w1, m1 = cpu(), time.time(), count[0]
print('== the node: %d SIs, control_rate 100 Hz, simulator in real time' % n)
print('motor commands: %.1f per s of wall time; CPU %.2f%% of one core' % ((m1 - m0) / (w1 - w0), 100 * (c1 - c0) / (w1 - w0)))
PY

# (3) The same node without a simulator (wall-clock time, as on a robot): a static pose and a
# sonar ring at 7 Hz from this script, so that only the node's own cost is counted, not the
# simulated clock's hundreds of wake-ups a second.
kill $sim $mgr 2>/dev/null || true; kill $core 2>/dev/null || true; wait 2>/dev/null || true
PORT=11468; export ROS_MASTER_URI="http://localhost:$PORT"
roscore -p "$PORT" > /dev/null 2>&1 & core=$!
sleep 3
rosparam set /use_sim_time false
"$ROOT/devel/lib/aura_schema_manager/motor_schema_manager" _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & mgr=$!
sim=""
sleep 2
/usr/bin/python3 - "$N" "$SECS" "$mgr" <<'PY'
import math, os, sys, threading, time
import rospy, tf2_ros
from aura_msgs.msg import SchemaCommand, SchemaInstantiation, SchemaParameter, MotorCommand, SonarScan
from geometry_msgs.msg import TransformStamped
n, secs, pid = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
rospy.init_node('schema_bench_wall', anonymous=True)
br = tf2_ros.StaticTransformBroadcaster()
t = TransformStamped(); t.header.stamp = rospy.Time.now(); t.header.frame_id = 'map'; t.child_frame_id = 'base_footprint'
t.transform.translation.x, t.transform.translation.y = 2.0, 4.6; t.transform.rotation.w = 1.0
br.sendTransform(t)
scan_pub = rospy.Publisher('sonar/scan', SonarScan, queue_size=1)
def scans():
    r = rospy.Rate(7)
    while not rospy.is_shutdown():
        s = SonarScan(); s.header.stamp = rospy.Time.now(); s.header.frame_id = 'base_link'
        s.ranges = [1.0 + 0.1 * (i % 5) for i in range(24)]; s.angles = [i * math.pi / 12 for i in range(24)]
        s.min_range, s.max_range = 0.2743, 7.7724
        scan_pub.publish(s); r.sleep()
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
c0, w0, m0 = cpu(), time.time(), count[0]
time.sleep(secs)
c1, w1, m1 = cpu(), time.time(), count[0]
print('== the node without a simulator: %d SIs, control_rate 100 Hz (wall clock)' % n)
print('motor commands: %.1f per s; CPU %.2f%% of one core' % ((m1 - m0) / (w1 - w0), 100 * (c1 - c0) / (w1 - w0)))
PY
