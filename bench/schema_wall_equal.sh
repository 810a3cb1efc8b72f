#!/usr/bin/env bash
# The schema manager's equality check on the wall clock (bench/schema_wall_replay.py: no stamps;
# motor commands and vectors cycle by cycle from the SIs' coming, status changes): what
# bench/schema_equal.sh cannot see, since its script runs on simulated time.
#   bench/schema_wall_equal.sh OLD_BINARY [NEW_BINARY=devel's] [TICKS=400] [RATE=100]
#   NEW_ARGS="_poll_thread:=false": extra arguments for the new one
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
source "$ROOT/devel/setup.bash"
OLD="$1"; NEW="${2:-$ROOT/devel/lib/aura_schema_manager/motor_schema_manager}"; TICKS="${3:-400}"; RATE="${4:-100}"
OUT="$(mktemp -d)"
export ROS_HOME="$OUT/ros_home" ROS_LOG_DIR="$OUT/ros_log"
core=""; mgr=""
trap 'kill $mgr 2>/dev/null; kill $core 2>/dev/null; wait 2>/dev/null || true' EXIT
replay() {  # BINARY OUT PORT [ARGS]
  export ROS_MASTER_URI="http://localhost:$3"
  roscore -p "$3" > /dev/null 2>&1 & core=$!
  until rosparam set /use_sim_time false 2> /dev/null; do sleep 0.5; done
  "$1" _control_rate:="$RATE" $4 __name:=motor_schema_manager > "$2.log" 2>&1 & mgr=$!
  /usr/bin/python3 "$ROOT/bench/schema_wall_replay.py" "$2" "$TICKS"
  kill $mgr 2>/dev/null || true; kill $core 2>/dev/null || true; wait 2>/dev/null || true
}
rc=0
replay "$OLD" "$OUT/old" 11881
replay "$NEW" "$OUT/new" 11882 "$NEW_ARGS"
for k in M V S; do
  a=$(grep -c "^$k " "$OUT/old" || true); b=$(grep -c "^$k " "$OUT/new" || true)
  if cmp -s <(grep "^$k " "$OUT/old") <(grep "^$k " "$OUT/new") && [ "$a" -gt 0 ]; then
    echo "wall clock $k: the same ($a lines)"
  else
    echo "wall clock $k: DIFFERENT ($a and $b lines; $OUT/old, $OUT/new)"; rc=1
  fi
done
[ $rc -ne 0 ] || rm -rf "$OUT"
exit $rc
