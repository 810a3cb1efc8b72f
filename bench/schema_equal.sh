#!/usr/bin/env bash
# The motor schema manager's equality harness: two builds of the node, driven through the same
# script (bench/schema_replay.py) in lockstep and outside it, must send the same motor commands,
# vectors, status and markers, stamp for stamp and bit for bit.
#   bench/schema_equal.sh OLD_BINARY [NEW_BINARY=devel's] [TICKS=300]
#   NEW_ARGS="_v_max:=0.1": extra arguments for the new one (to see the harness catch a change)
# e.g. git worktree add /tmp/old HEAD~1 && (cd /tmp/old && ./aura build) &&
#      bench/schema_equal.sh /tmp/old/devel/lib/aura_schema_manager/motor_schema_manager
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
source "$ROOT/devel/setup.bash"
OLD="$1"; NEW="${2:-$ROOT/devel/lib/aura_schema_manager/motor_schema_manager}"; TICKS="${3:-300}"
OUT="$(mktemp -d)"
export ROS_HOME="$OUT/ros_home" ROS_LOG_DIR="$OUT/ros_log"
core=""; mgr=""
trap 'kill $mgr 2>/dev/null; kill $core 2>/dev/null; wait 2>/dev/null || true' EXIT
replay() {  # BINARY LOCKSTEP OUT PORT [ARGS]
  export ROS_MASTER_URI="http://localhost:$4"
  roscore -p "$4" > /dev/null 2>&1 & core=$!
  until rosparam set /use_sim_time true 2> /dev/null; do sleep 0.5; done
  "$1" _control_rate:=10 _lockstep:="$2" $5 __name:=motor_schema_manager > "$3.log" 2>&1 & mgr=$!
  /usr/bin/python3 "$ROOT/bench/schema_replay.py" "$3" "$TICKS" "$2"
  kill $mgr 2>/dev/null || true; kill $core 2>/dev/null || true; wait 2>/dev/null || true
}
rc=0; port=11871
for lockstep in true false; do
  replay "$OLD" $lockstep "$OUT/old.$lockstep" $port; port=$((port + 1))
  replay "$NEW" $lockstep "$OUT/new.$lockstep" $port "$NEW_ARGS"; port=$((port + 1))
  for k in M V S K; do
    a=$(grep -c "^$k " "$OUT/old.$lockstep" || true); b=$(grep -c "^$k " "$OUT/new.$lockstep" || true)
    if cmp -s <(grep "^$k " "$OUT/old.$lockstep") <(grep "^$k " "$OUT/new.$lockstep") && [ "$a" -gt 0 ]; then
      echo "lockstep=$lockstep $k: the same ($a messages)"
    else
      echo "lockstep=$lockstep $k: DIFFERENT ($a and $b messages; $OUT/old.$lockstep, $OUT/new.$lockstep)"; rc=1
    fi
  done
done
[ $rc -ne 0 ] || rm -rf "$OUT"
exit $rc
