#!/usr/bin/env bash
# Real-time factor of drv_sim on a world with all 24 sonar plugins and the camera, on one core,
# and its ring rate. Runs the simulator alone (no vehicle interface, no lockstep) as fast as
# possible for SIM_SECONDS of simulated time and divides by the wall time it took. The camera
# renders only for a subscriber: one listens to camera/image_raw unless CAMERA=0.
#   [CAMERA=0] bench/sim_rtf.sh [WORLD] [SIM_SECONDS]
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
WORLD="${1:-$ROOT/src/aura_drv_sim/worlds/grc_mission.yaml}"
SIM="${2:-120}"
"$ROOT/aura" build > /dev/null
set +u
source "$ROOT/devel/setup.bash"
export ROS_MASTER_URI=http://localhost:11399
roscore -p 11399 > /dev/null 2>&1 &
CORE=$!
trap 'kill $CORE 2>/dev/null; wait 2>/dev/null' EXIT
sleep 3
rosparam set /use_sim_time true
rosparam set /robot_description "$(cat "$ROOT/src/aura_drv_sim/urdf/drv.urdf")"
rostopic echo -p /sonar/scan/header/stamp > /tmp/aura_bench_scans.txt 2>/dev/null &
ECHO=$!
CAM=""
if [ "${CAMERA:-1}" != 0 ]; then
  rostopic echo -p /camera/camera_info/header/stamp > /tmp/aura_bench_frames.txt 2>/dev/null &
  CAM=$!
  # camera_info goes out only beside a rendered frame: the frames themselves need a subscriber.
  rostopic hz /camera/image_raw > /dev/null 2>&1 &
  CAM="$CAM $!"
fi
sleep 1
start=$(date +%s.%N)
taskset -c 0 "$ROOT/devel/lib/aura_drv_sim/drv_sim" _world:="$WORLD" _real_time_factor:=0 _max_sim_time:="$SIM" \
  __name:=drv_sim > /dev/null 2>&1
end=$(date +%s.%N)
kill $ECHO $CAM 2>/dev/null || true
[ -n "$CAM" ] || : > /tmp/aura_bench_frames.txt
/usr/bin/python3 - "$start" "$end" "$SIM" /tmp/aura_bench_scans.txt "$WORLD" /tmp/aura_bench_frames.txt <<'PY'
import collections, sys
start, end, sim, scans, world = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
wall = end - start
stamps = sorted(int(l.split(',')[1]) * 1e-9 for l in open(scans) if l[:1].isdigit())
# At hundreds of times real time a Python subscriber drops scans; the period between the scans
# it did get is still exact, so the commonest gap is the ring period.
gaps = collections.Counter(round(b - a, 3) for a, b in zip(stamps, stamps[1:]) if b > a)
period = gaps.most_common(1)[0][0] if gaps else float('nan')
print('world: %s' % world)
print('simulated %.0f s in %.2f s of wall time on one core: real-time factor %.0fx' % (sim, wall, sim / wall))
print('sonar ring: period %.3f s = %.2f Hz (3 banks x 2 x 25.5 ft / 343 m/s = 0.136 s); %d scans sampled' % (period, 1 / period, len(stamps)))
frames = [l for l in open(sys.argv[6]) if l[:1].isdigit()]
print('camera: %s' % ('%d frames received (%.1f per simulated second)' % (len(frames), len(frames) / sim) if frames else 'off (no subscriber)'))
PY
