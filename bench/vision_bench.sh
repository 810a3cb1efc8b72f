#!/usr/bin/env bash
# The vision figures, on one core (taskset -c 0):
#   1. camera frames per second: the scene renderer at 512 x 480 (+ averaging to 256 x 256) and at
#      256 x 256 directly, on the GRC and the hallway worlds (bench/camera_bench.cpp);
#   2. the Fast Line Finder against OpenCV's LSD and FLD on rendered frames along the GRC
#      mission's sidewalk: ms per full frame, ms per window, recall and precision of the true
#      edges the renderer knows (bench/flf_bench.cpp on frames written by ./aura camera);
#   3. the spatial uncertainty map's and the pose filter's cost per update (bench/sum_bench.cpp).
#   bench/vision_bench.sh [FRAMES]
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
FRAMES="${1:-200}"
"$ROOT/aura" build > /dev/null
OUT="${TMPDIR:-/tmp}/aura_vision_bench"
mkdir -p "$OUT"
S="$ROOT/src"
CXX=(g++ -std=c++17 -O2 -DNDEBUG -I"$S/aura_perception/include" -I"$S/aura_cartographer/include" -I"$S/aura_drv_sim/include"
  -I/usr/include/eigen3 $(pkg-config --cflags opencv4))
LIBS=(-L"$ROOT/devel/lib" -Wl,-rpath,"$ROOT/devel/lib" -laura_drv_core -laura_vision -laura_uncertainty -laura_ltm
  $(pkg-config --libs opencv4))

echo "== camera: ms per frame (one core)"
"${CXX[@]}" "$ROOT/bench/camera_bench.cpp" "${LIBS[@]}" -o "$OUT/camera_bench"
for w in grc_mission lgrc_hallway; do
  extra=()
  [ "$w" = lgrc_hallway ] && extra=(--ceiling 2.44)
  taskset -c 0 "$OUT/camera_bench" "$S/aura_drv_sim/worlds/$w.yaml" "$FRAMES" "${extra[@]}"
done

echo "== line finders on rendered frames of the GRC sidewalk"
rm -rf "$OUT/frames" && mkdir -p "$OUT/frames"
i=0
# Along the mission's sidewalk (feet, degrees): the robot's views east and back west.
for pose in "130 118 0" "140 116 -5" "150 114 0" "160 112 5" "170 116 -10" "180 115 0" "190 113 -15" "200 112 -5" \
            "210 110 -20" "220 104 -30" "225 100 -40" "240 100 0" "250 100 10" "260 101 20" "265 100 60" \
            "200 115 180" "170 118 170" "140 117 185" "120 110 -90" "117 60 90" "117 30 80" "230 60 90"; do
  d="$OUT/frames/$i"
  "$ROOT/devel/lib/aura_drv_sim/aura_camera" "$S/aura_drv_sim/worlds/grc_mission.yaml" --pose $pose --out "$d" > /dev/null
  n=$(printf '%03d' "$i")
  cp "$d/frame.png" "$OUT/frames/$n.png"
  /usr/bin/python3 -c "import json,sys; e=json.load(open(sys.argv[1])); json.dump({'edges': e['edges']}, open(sys.argv[2], 'w'))" \
    "$d/edges.json" "$OUT/frames/$n.json"
  rm -rf "$d"
  i=$((i + 1))
done
"${CXX[@]}" "$ROOT/bench/flf_bench.cpp" "$S/aura_perception/src/fast_line_finder.cpp" $(pkg-config --libs opencv4) -o "$OUT/flf_bench"
taskset -c 0 "$OUT/flf_bench" "$OUT/frames"

echo "== spatial uncertainty map and pose filter: cost per update"
"${CXX[@]}" "$ROOT/bench/sum_bench.cpp" "${LIBS[@]}" -o "$OUT/sum_bench"
taskset -c 0 "$OUT/sum_bench"
