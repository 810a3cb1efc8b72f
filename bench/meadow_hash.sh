#!/usr/bin/env bash
# Hashes every meadow map of bench/meadow_hash.cpp's set, built with this worktree's library
# (devel/lib/libaura_ltm.so, or LIB=path/to/libaura_ltm.so), one line per build, to stdout:
#   bench/meadow_hash.sh [quick] > before.txt; (change, rebuild) ...; bench/meadow_hash.sh > after.txt; diff
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
LIB="${LIB:-$ROOT/devel/lib/libaura_ltm.so}"
BIN="${TMPDIR:-/tmp}/meadow_hash_$$"
g++ -O2 -std=c++17 -I"$ROOT/src/aura_cartographer/include" -I/usr/include/eigen3 "$ROOT/bench/meadow_hash.cpp" \
  "$LIB" -Wl,-rpath,"$(dirname "$LIB")" -o "$BIN"
"$BIN" "$ROOT" "$@"
rm -f "$BIN"
