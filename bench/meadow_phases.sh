#!/usr/bin/env bash
# Fastest phase timings of a random-map meadow build, one core:
#   bench/meadow_phases.sh SEED OBSTACLES SIZE CORNER REPEAT [convex]   (SEED may be a .yaml map: that map)
# LIB=path/to/libaura_ltm.so times another build of the library (default: this worktree's).
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
LIB="${LIB:-$ROOT/devel/lib/libaura_ltm.so}"
BIN="${TMPDIR:-/tmp}/meadow_phases_$$"
g++ -O2 -std=c++17 -I"$ROOT/src/aura_cartographer/include" -I/usr/include/eigen3 "$ROOT/bench/meadow_phases.cpp" \
  "$LIB" -Wl,-rpath,"$(dirname "$LIB")" -o "$BIN"
taskset -c 0 env ${PRELOAD:+LD_PRELOAD=$PRELOAD} "$BIN" "$@"
rm -f "$BIN"
