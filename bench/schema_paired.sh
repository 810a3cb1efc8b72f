#!/usr/bin/env bash
# Issue 6's figure, two builds compared fairly on a shared machine: OLD, NEW and the floor
# (aura_publish_floor) run at the same time, each with its own master and its own load
# (bench/schema_load.py --wall: 50 SIs, 100 Hz, a static pose and a 7 Hz ring), so that all three
# see the same load from the other sessions; each one's share of a core (scheduler run time).
#   bench/schema_paired.sh OLD_BINARY [SECONDS=30] [PIN]     e.g. PIN="taskset -c 0"
#   NEW=PATH: the new build (default: devel's motor_schema_manager)
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
source "$ROOT/devel/setup.bash"
LIB="$ROOT/devel/lib/aura_schema_manager"
declare -A BINS=([old]="$1" [new]="${NEW:-$LIB/motor_schema_manager}" [floor]="$LIB/aura_publish_floor")
SECS="${2:-30}"; PIN="$3"
OUT="$(mktemp -d)"
export ROS_HOME="$OUT/ros_home" ROS_LOG_DIR="$OUT/ros_log"
port=$((12000 + RANDOM % 300 * 3)); jobs_=""
for k in old new floor; do
  (
    export ROS_MASTER_URI="http://localhost:$port"
    roscore -p "$port" > /dev/null 2>&1 & core=$!
    until rosparam set /use_sim_time false 2> /dev/null; do sleep 0.5; done
    $PIN "${BINS[$k]}" _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & node=$!
    sleep 4
    /usr/bin/python3 "$ROOT/bench/schema_load.py" 50 "$SECS" "$node" --wall "--title=$k" > "$OUT/$k.txt" 2>&1 || true
    kill $node 2> /dev/null || true; kill $core 2> /dev/null || true; wait 2> /dev/null || true
  ) &
  jobs_="$jobs_ $!"; port=$((port + 1))
done
wait $jobs_
for k in old new floor; do echo "$k${PIN:+ ($PIN)}: $(tail -n 1 "$OUT/$k.txt")"; done
rm -rf "$OUT"
