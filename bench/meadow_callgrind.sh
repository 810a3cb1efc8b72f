#!/usr/bin/env bash
# Instructions executed inside buildMeadowMap (callgrind, load-independent) for one random-map
# build, the same arguments as bench/meadow_phases.sh (REPEAT builds are summed; use 1):
#   bench/meadow_callgrind.sh SEED OBSTACLES SIZE CORNER REPEAT [convex]
# LIB=path/to/libaura_ltm.so measures another build of the library. OUT=file keeps the profile
# (callgrind_annotate OUT for the functions).
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
LIB="${LIB:-$ROOT/devel/lib/libaura_ltm.so}"
BIN="${TMPDIR:-/tmp}/meadow_cg_$$"
PROF="${OUT:-${TMPDIR:-/tmp}/meadow_cg_$$.out}"
g++ -O2 -std=c++17 -I"$ROOT/src/aura_cartographer/include" -I/usr/include/eigen3 "$ROOT/bench/meadow_phases.cpp" \
  "$LIB" -Wl,-rpath,"$(dirname "$LIB")" -o "$BIN"
valgrind --tool=callgrind --toggle-collect='aura::ltm::buildMeadowMap(aura::ltm::MapFile const&, aura::ltm::BuildParams const&)' --callgrind-out-file="$PROF" "$BIN" "$@" \
  2>&1 | grep -E 'meadows|Collected' | sed 's/==[0-9]*== //'
rm -f "$BIN"
[ -n "${OUT:-}" ] || rm -f "$PROF"
