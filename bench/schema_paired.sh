#!/usr/bin/env bash
# The schema manager's cost, builds and floors compared fairly on a shared machine: each program runs at
# the same time as the others, each with its own master and its own load (bench/schema_load.py
# --wall: 50 SIs, 100 Hz, a static pose and a 7 Hz ring), so that all see the same load from the
# rest of the machine; each one's share of a core (scheduler run time of all its threads) and its
# wake-ups per control cycle (THREADS=1: a line per thread).
#   bench/schema_paired.sh OLD_BINARY [SECONDS=30] [PIN]     e.g. PIN="taskset -c 0"
#   ROUNDS=N: N rounds back to back, then each program's median share and wake-ups a cycle
#   NEW=PATH: the new build (default: devel's motor_schema_manager)
#   KINDS="old new floor": which programs (default); besides those three:
#     bare, send, ros, ros_pub, ros_sub: aura_loop_floor's floors (a bare 100 Hz loop on absolute
#     deadlines; + one UDP send a cycle; + roscpp started and spinOnce; + a MotorCommand
#     published a cycle; + the node's subscriptions), floor: aura_publish_floor (ros::Rate)
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
source "$ROOT/devel/setup.bash"
LIB="$ROOT/devel/lib/aura_schema_manager"
declare -A BINS=([old]="$1" [new]="${NEW:-$LIB/motor_schema_manager}" [floor]="$LIB/aura_publish_floor"
                 [bare]="$LIB/aura_loop_floor bare" [send]="$LIB/aura_loop_floor send" [ros]="$LIB/aura_loop_floor ros"
                 [ros_pub]="$LIB/aura_loop_floor ros_pub" [ros_sub]="$LIB/aura_loop_floor ros_sub" [ros_poll]="$LIB/aura_loop_floor ros_poll")
SECS="${2:-30}"; PIN="$3"; KINDS="${KINDS:-old new floor}"
ROUNDS="${ROUNDS:-1}"; ALL="$(mktemp)"
trap 'rm -f "$ALL"' EXIT
for round in $(seq "$ROUNDS"); do
  OUT="$(mktemp -d)"
  export ROS_HOME="$OUT/ros_home" ROS_LOG_DIR="$OUT/ros_log"
  port=$((12000 + RANDOM % 300 * 10)); jobs_=""
  for k in $KINDS; do
    [ -n "${BINS[$k]}" ] || { echo "schema_paired.sh: unknown kind '$k'" >&2; exit 2; }
    (
      export ROS_MASTER_URI="http://localhost:$port"
      roscore -p "$port" > /dev/null 2>&1 & core=$!
      until rosparam set /use_sim_time false 2> /dev/null; do sleep 0.5; done
      $PIN ${BINS[$k]} _control_rate:=100 __name:=motor_schema_manager > /dev/null 2>&1 & node=$!
      sleep 4
      /usr/bin/python3 "$ROOT/bench/schema_load.py" 50 "$SECS" "$node" --wall "--title=$k" ${THREADS:+--threads} > "$OUT/$k.txt" 2>&1 || true
      kill $node 2> /dev/null || true; kill $core 2> /dev/null || true; wait 2> /dev/null || true
    ) &
    jobs_="$jobs_ $!"; port=$((port + 1))
  done
  wait $jobs_
  for k in $KINDS; do
    [ -z "$THREADS" ] || grep '^  thread' "$OUT/$k.txt" | sed "s/^/$k /" || true
    echo "$k${PIN:+ ($PIN)}: $(tail -n 1 "$OUT/$k.txt")"
  done
  [ "$ROUNDS" -eq 1 ] || for k in $KINDS; do echo "$k $(tail -n 1 "$OUT/$k.txt")" >> "$ALL"; done
  rm -rf "$OUT"
done
if [ "$ROUNDS" -gt 1 ]; then
  echo "== medians over $ROUNDS rounds${PIN:+ ($PIN)}"
  /usr/bin/python3 - "$ALL" $KINDS <<'PY'
import re, statistics, sys
# A round counts only if every program in it kept its loop going: the publishers sent at least
# 90% of the rate, the others woke at least 0.9 times a cycle (a round in which the whole VM was
# held, everything at 40%, says nothing about any of them).
rounds, cur = [], {}
kinds = sys.argv[2:]
for line in open(sys.argv[1]):
    k = line.split()[0]
    m = re.search(r'motor commands: ([0-9.]+) per s.*CPU ([0-9.]+)% of one core .*; ([0-9.]+) wake-ups a cycle', line)
    if k in cur:
        rounds.append(cur)
        cur = {}
    cur[k] = (float(m.group(1)), float(m.group(2)), float(m.group(3))) if m else None
if cur:
    rounds.append(cur)
def ok(k, v):
    return v is not None and (v[2] >= 0.9 if k in ('bare', 'send', 'ros') else v[0] >= 90)
good = [r for r in rounds if all(ok(k, r.get(k)) for k in kinds)]
print('(%d of %d rounds kept: every program kept its loop going)' % (len(good), len(rounds)))
for k in kinds:
    r = [g[k] for g in good]
    if r:
        cpu = sorted(x[1] for x in r)
        print('%-9s CPU median %.2f%% of a core (min %.2f, max %.2f, %d rounds); %.2f wake-ups a cycle'
              % (k, statistics.median(cpu), cpu[0], cpu[-1], len(r), statistics.median(x[2] for x in r)))
    else:
        print('%-9s no figure' % k)
PY
fi
