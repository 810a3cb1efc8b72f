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
/usr/bin/python3 "$ROOT/bench/schema_load.py" "$N" "$SECS" "$mgr"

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
/usr/bin/python3 "$ROOT/bench/schema_load.py" "$N" "$SECS" "$mgr" --wall
