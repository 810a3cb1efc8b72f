#!/usr/bin/env bash
# Two builds of the meadow library timed back to back: R processes of each (default 10),
# alternating, each the fastest of REPEAT builds (bench/meadow_phases.cpp); prints the minimum and
# the median of those per-process figures for both and the ratio of the medians. One process can
# run several per cent faster or slower than the next on this machine, so one run proves little.
#   bench/meadow_ab.sh BASE_LIB NEW_LIB [SEED OBSTACLES SIZE CORNER REPEAT [convex]]
# (each LIB a libaura_ltm.so: copy devel/lib/libaura_ltm.so somewhere before a change; the
# default arguments are the 200-obstacle map: 7 200 304.8 extend 300 convex)
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
if [ $# -lt 2 ]; then
  echo "usage: bench/meadow_ab.sh BASE_LIB NEW_LIB [SEED OBSTACLES SIZE CORNER REPEAT [convex]]" >&2
  exit 2
fi
BASE="$1"
NEW="$2"
shift 2
ARGS=("$@")
[ ${#ARGS[@]} -gt 0 ] || ARGS=(7 200 304.8 extend 300 convex)
R="${R:-10}"
CPU="${CPU:-1}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
for side in base new; do
  lib="$BASE"
  [ "$side" = new ] && lib="$NEW"
  [ -f "$lib" ] || { echo "bench/meadow_ab.sh: no such library: $lib" >&2; exit 2; }
  g++ -O2 -std=c++17 -I"$ROOT/src/aura_cartographer/include" -I/usr/include/eigen3 "$ROOT/bench/meadow_phases.cpp" \
    "$lib" -Wl,-rpath,"$(cd "$(dirname "$lib")" && pwd)" -o "$TMP/$side"
done
for _ in $(seq "$R"); do
  for side in base new; do
    taskset -c "$CPU" "$TMP/$side" "${ARGS[@]}" | grep -o "total [0-9.]*" | cut -d' ' -f2 >> "$TMP/$side.txt"
  done
done
python3 - "$TMP/base.txt" "$TMP/new.txt" <<'EOF'
import statistics
import sys
b = [float(x) for x in open(sys.argv[1])]
n = [float(x) for x in open(sys.argv[2])]
print("base min %.3f median %.3f ms | new min %.3f median %.3f ms | median ratio %.3f (%d processes each)"
      % (min(b), statistics.median(b), min(n), statistics.median(n), statistics.median(n) / statistics.median(b), len(b)))
EOF
