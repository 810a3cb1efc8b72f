#!/usr/bin/env bash
# The navigator against the exact Euclidean optimum (figures in docs/navigation.md): random convex
# obstacles at the density of the MissionLab case (200 in 1000 x 1000 ft, robot radius 1.5 ft,
# margin 0.5 ft), 10 to 1,000 obstacles, random valid queries across each map. For A*-1 and
# A*-3 (raw, with the 1987 improvement, iterated with continuous slides (beyond the text), with
# the funnel in A*'s channel), the exact funnel (interval search) and OMPL RRT*/PRM* with fixed
# budgets: path length / optimum (median, p90, worst), time per query (the whole plan() call:
# validity, locating start and goal, search, improvement, legs) on one core, nodes expanded.
# Then the text's relative findings (A*-3/A*-1 search and improvement time ratios, L4312-4355).
#   bench/plan_bench.sh [QUERIES=50] [OMPL_QUERIES=10] [OMPL_TIME=0.1] [CORNER=arc]
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
"$ROOT/aura" build > /dev/null
taskset -c 0 "$ROOT/devel/lib/aura_navigator/aura_plan_bench" --sizes 10,30,100,200,300,1000 \
  --queries "${1:-50}" --ompl-queries "${2:-10}" --ompl-time "${3:-0.1}" --corner "${4:-arc}"
echo "reference (this kind of machine, 200 obstacles): navfn 26 ms at 1 ft cells, 1.005x; MissionLab AuRA 22 ms, 1.018x"
