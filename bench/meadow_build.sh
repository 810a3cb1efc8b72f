#!/usr/bin/env bash
# Meadow-map build time against map size (Ch. IV §2; Table 6 gives 39-48 CPU s on a VAX-11/750
# for the Fig. 18 map, L4293-4310). Seeded random maps (scattered obstacles of every shape,
# and a structured street grid) from about 10 to 10,000 obstacle vertices, one core, the
# fastest of 3 builds each; then the fitted growth exponent, the Table 6 analogue and the
# MissionLab reference case (1000 x 1000 ft, 200 random convex obstacles).
#   bench/meadow_build.sh [CORNER=arc]
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
CORNER="${1:-arc}"
"$ROOT/aura" build > /dev/null
TOOL="$ROOT/devel/lib/aura_cartographer/aura_meadows"
OUT="$(mktemp)"
run() {  # label, args...
  local label="$1"; shift
  local json; json="$(mktemp --suffix=.json)"
  taskset -c 0 "$TOOL" "$@" --corner "$CORNER" --repeat 3 --json "$json" > /dev/null
  /usr/bin/python3 - "$json" "$label" >> "$OUT" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); s = j['stats']
print('%s\t%d\t%d\t%.3f\t%.3f\t%.3f\t%.3f\t%.3f' % (sys.argv[2], s['original_vertices'], s['meadows'], j['build_ms'],
      s['timings_ms']['cspace'], s['timings_ms']['bridge'], s['timings_ms']['decompose'], s['timings_ms']['merge']))
PY
  rm -f "$json"
}
for n in 1 3 10 30 100 300 1000 1600; do
  size=$(/usr/bin/python3 -c "import math; print(max(60, 25 * math.sqrt($n)))")
  run "scatter_$n" --random $((100 + n)) --obstacles "$n" --size "$size"
done
for n in 4 16 64 256 1024 1600; do
  size=$(/usr/bin/python3 -c "import math; print(max(60, 30 * math.sqrt($n)))")
  run "structured_$n" --random $((200 + n)) --obstacles "$n" --size "$size" --structured
done
run "table6_analogue" "$ROOT/maps/table6_indoor.yaml" --single-terrain
run "missionlab_200_convex" --random 7 --obstacles 200 --size 304.8 --convex-only
/usr/bin/python3 - "$OUT" "$CORNER" <<'PY'
import math, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])]
print('corner mode: %s; one core; fastest of 3 builds' % sys.argv[2])
print('%-24s %9s %8s %10s %9s %9s %10s %8s' % ('map', 'vertices', 'meadows', 'total_ms', 'cspace', 'links', 'decompose', 'merge'))
for r in rows:
    print('%-24s %9s %8s %10s %9s %9s %10s %8s' % tuple(r))
pts = [(math.log(float(r[1])), math.log(float(r[3]))) for r in rows if r[0].startswith(('scatter', 'structured')) and float(r[1]) >= 50]
n = len(pts); mx = sum(p[0] for p in pts) / n; my = sum(p[1] for p in pts) / n
slope = sum((p[0] - mx) * (p[1] - my) for p in pts) / sum((p[0] - mx) ** 2 for p in pts)
print('fitted growth: build time ~ vertices^%.2f (least squares on log-log, maps of 50+ vertices)' % slope)
print('Table 6 (VAX-11/750, Fig. 18 map): 39.3-48.3 s total, 3.2-12.2 s decomposition + merge (L4293-4310)')
PY
rm -f "$OUT"
