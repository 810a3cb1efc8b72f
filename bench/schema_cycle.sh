#!/usr/bin/env bash
# Motor schema manager cost: (1) one control cycle of the schema library
# against the number of SIs (1 to 200), one core; (2) the motor_schema_manager node itself at a
# 100 Hz control loop with 50 SIs, driving the simulated DRV in real time; (3) the same node
# without a simulator (wall clock, a static pose and a 7 Hz sonar ring: the node's own cost, the
# node's own figure), free to run on any CPU and then pinned to one (taskset -c 0); (4) the floor
# under (3): aura_publish_floor, a roscpp node that only wakes at 100 Hz and publishes one
# MotorCommand, in the same two ways. A node's share of a core is the scheduler's run time of all
# its threads over SECONDS of wall time (with /proc/PID/stat's tick-sampled figure beside it).
#   bench/schema_cycle.sh [SIS=50] [SECONDS=20]
#   NO_BUILD=1: skip ./aura build; MSM=PATH: another build of the node (to compare two, back to back)
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
[ -n "$NO_BUILD" ] || "$ROOT/aura" build > /dev/null
source "$ROOT/devel/setup.bash"
BIN="$ROOT/devel/lib/aura_schema_manager"
MSM="${MSM:-$BIN/motor_schema_manager}"
echo "== the schema library, one cycle"
taskset -c 0 "$BIN/aura_schema_bench"
echo "== the same, a 10 ms sleep before each cycle (its caches cold, as in a 100 Hz loop)"
taskset -c 0 "$BIN/aura_schema_bench" 10000
N="${1:-50}"; SECS="${2:-20}"
core=""; sim=""; mgr=""
trap 'kill $sim $mgr 2>/dev/null; kill $core 2>/dev/null; wait 2>/dev/null || true' EXIT
start_core() {  # a fresh master on port $1
  export ROS_MASTER_URI="http://localhost:$1"
  roscore -p "$1" > /dev/null 2>&1 & core=$!
  until rosparam set /use_sim_time "$2" 2> /dev/null; do sleep 0.5; done
}
stop_all() {
  kill $sim $mgr 2>/dev/null || true; kill $core 2>/dev/null || true; wait 2>/dev/null || true
  sim=""; mgr=""; core=""
}

start_core 11467 true
roslaunch "$ROOT/launch/sim.launch" world:="$ROOT/src/aura_schema_manager/test/data/cone_yard.yaml" > /dev/null 2>&1 & sim=$!
"$MSM" _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & mgr=$!
sleep 5
/usr/bin/python3 "$ROOT/bench/schema_load.py" "$N" "$SECS" "$mgr"
stop_all

# (3) and (4) without a simulator (wall-clock time, as on a robot): a static pose and a sonar ring
# at 7 Hz from the load script, so that only the node's own cost is counted, not the simulated
# clock's hundreds of wake-ups a second.
PORT=11468
for pin in "" "taskset -c 0"; do
  where="${pin:+, pinned to CPU 0}"
  start_core $PORT false; PORT=$((PORT + 1))
  $pin "$MSM" _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & mgr=$!
  sleep 2
  /usr/bin/python3 "$ROOT/bench/schema_load.py" "$N" "$SECS" "$mgr" --wall \
    "--title=the node without a simulator (wall clock): $N SIs, control_rate 100 Hz$where"
  stop_all
  start_core $PORT false; PORT=$((PORT + 1))
  $pin "$BIN/aura_publish_floor" _control_rate:=100 > /dev/null 2>&1 & mgr=$!
  sleep 2
  /usr/bin/python3 "$ROOT/bench/schema_load.py" "$N" "$SECS" "$mgr" --wall \
    "--title=the floor: aura_publish_floor, a bare 100 Hz MotorCommand publisher, same load$where"
  stop_all
done
