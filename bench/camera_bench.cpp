// Frames per second of the simulated DRV camera (aura_drv_sim/scene_renderer.h): N frames along
// a straight path from the world's robot_start, rendered at the digitized 512 x 480 (and
// averaged to the processed 256 x 256, L2888) and, separately, at 256 x 256 directly. Run it
// pinned to one core:
//   taskset -c 0 camera_bench WORLD.yaml [FRAMES] [--step M] [--ceiling M] [--at X Y YAW_DEG] [--png PREFIX] [--edges]
// --step: metres the robot moves per frame (default 0.05); --ceiling: RenderParams::ceiling_height;
// --at: start there (m, map frame; deg) instead of at the world's robot_start;
// --png PREFIX: writes PREFIX_512x480.png, PREFIX_256x256_avg.png, PREFIX_256x256.png (and with
// --edges PREFIX_edges.png, the visible true edges drawn on the 512 x 480 frame) of the first frame.
#include "aura_cartographer/map_file.h"
#include "aura_drv_sim/scene_renderer.h"
#include "aura_perception/camera_model.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace aura;

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kFramePeriod = 0.5;  // s: the simulator renders 2 frames per simulated second

// The DRV's camera: 4.32 ft up on the mast, 1.2 ft ahead of the centre, 10 deg down.
vision::CameraMount drvMount() {
  vision::CameraMount m;
  m.position = Eigen::Vector3d(0.36576, 0.0, 1.18872);
  m.pitch = 0.174533;
  return m;
}

// Where each moving obstacle stands at time t: along its first waypoint leg at its speed.
std::vector<Eigen::Vector2d> movingAt(const ltm::WorldFile& w, double t) {
  std::vector<Eigen::Vector2d> out;
  for (const ltm::MovingObstacle& m : w.moving_obstacles) {
    if (m.waypoints.size() < 2) {
      out.push_back(m.waypoints.empty() ? Eigen::Vector2d::Zero() : m.waypoints.front());
      continue;
    }
    const Eigen::Vector2d a = m.waypoints[0], b = m.waypoints[1];
    const double len = (b - a).norm(), s = std::min(len, m.speed * t);
    out.push_back(len > 0 ? a + (b - a) * (s / len) : a);
  }
  return out;
}

vision::PinholeCamera cameraAt(const ltm::WorldFile& w, double s, const vision::Intrinsics& k) {
  const ltm::Pose2& p = w.robot_start;
  return vision::PinholeCamera(
      k, vision::CameraPose::fromRobot(p.x + s * std::cos(p.yaw), p.y + s * std::sin(p.yaw), p.yaw, drvMount()));
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double cpuMs() {  // this thread's CPU time: what the frame cost, whatever else the core ran
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Wall-clock mean and fastest frame, and the mean CPU time: on a shared machine the wall-clock
// mean counts other work too; the CPU time and the fastest frame are the least disturbed figures.
struct Timing {
  double total = 0.0, fastest = 1e300, cpu = 0.0;
  int n = 0;
  void add(double ms, double cpu_ms) { total += ms, fastest = std::min(fastest, ms), cpu += cpu_ms, ++n; }
};

void report(const char* what, const Timing& t) {
  const double per = t.total / t.n, cpu = t.cpu / t.n;
  std::printf("%-30s wall %7.3f ms/frame (fastest %7.3f)  cpu %7.3f ms/frame = %7.1f frames/s\n", what, per,
              t.fastest, cpu, 1000.0 / cpu);
}

void writeEdges(const drv::SceneRenderer& r, const vision::PinholeCamera& cam, const drv::Frame& f,
                const std::vector<Eigen::Vector2d>& moving, const std::string& path) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<drv::TrueEdge> edges = r.visibleEdges(cam, f, moving, 10.0);
  std::printf("visibleEdges: %zu edges (>= 10 px) in %.2f ms\n", edges.size(), msSince(t0));
  cv::Mat colour;
  cv::cvtColor(f.image, colour, cv::COLOR_GRAY2BGR);
  for (const drv::TrueEdge& e : edges) {
    cv::Scalar c(0, 0, 255);                                   // vertical_edge, silhouette: red
    if (e.kind == "base" || e.kind == "top") c = cv::Scalar(255, 0, 0);  // blue
    if (e.kind == "terrain_boundary" || e.kind == "path_edge") c = cv::Scalar(0, 200, 0);  // green
    if (e.kind == "door_frame") c = cv::Scalar(0, 200, 255);  // orange
    cv::line(colour, cv::Point2d(e.a.x(), e.a.y()), cv::Point2d(e.b.x(), e.b.y()), c, 1, cv::LINE_AA);
  }
  cv::imwrite(path, colour);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: camera_bench WORLD.yaml [FRAMES] [--step M] [--ceiling M] [--at X Y YAW_DEG] [--png PREFIX] [--edges]\n");
    return 2;
  }
  int frames = 100;
  double step = 0.05;
  std::string png;
  bool edges = false;
  std::vector<double> at;  // x, y (m), yaw (deg): instead of the world's robot_start
  drv::RenderParams params;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--step" && i + 1 < argc) step = std::atof(argv[++i]);
    else if (a == "--ceiling" && i + 1 < argc) params.ceiling_height = std::atof(argv[++i]);
    else if (a == "--png" && i + 1 < argc) png = argv[++i];
    else if (a == "--edges") edges = true;
    else if (a == "--at" && i + 3 < argc) at = {std::atof(argv[i + 1]), std::atof(argv[i + 2]), std::atof(argv[i + 3])}, i += 3;
    else frames = std::max(1, std::atoi(argv[i]));
  }
  ltm::WorldFile world = ltm::loadWorld(argv[1]);
  if (at.size() == 3) world.robot_start = ltm::Pose2{at[0], at[1], at[2] * kDegToRad};
  auto t0 = std::chrono::steady_clock::now();
  const drv::SceneRenderer renderer(world, params);
  std::printf("%s: scene built in %.1f ms; %d frames, %.3f m apart\n", argv[1], msSince(t0), frames, step);

  const vision::Intrinsics k512 = vision::Intrinsics::fromHorizontalFov(512, 480, 48.0 * kDegToRad);
  const vision::Intrinsics k256 = k512.scaled(256, 256);
  Timing render_t, average_t, both_t, direct_t;
  uint64_t checksum = 0;
  for (int f = 0; f < frames; ++f) {
    const std::vector<Eigen::Vector2d> moving = movingAt(world, f * kFramePeriod);
    const vision::PinholeCamera cam = cameraAt(world, f * step, k512);
    t0 = std::chrono::steady_clock::now();
    double c0 = cpuMs();
    const drv::Frame frame = renderer.render(cam, moving, static_cast<uint64_t>(f));
    const double render_ms = msSince(t0), render_cpu = cpuMs() - c0;
    t0 = std::chrono::steady_clock::now();
    c0 = cpuMs();
    const cv::Mat small = drv::averageDown(frame.image, 256, 256);
    const double average_ms = msSince(t0), average_cpu = cpuMs() - c0;
    render_t.add(render_ms, render_cpu);
    average_t.add(average_ms, average_cpu);
    both_t.add(render_ms + average_ms, render_cpu + average_cpu);
    const vision::PinholeCamera cam256 = cameraAt(world, f * step, k256);
    t0 = std::chrono::steady_clock::now();
    c0 = cpuMs();
    const drv::Frame direct = renderer.render(cam256, moving, static_cast<uint64_t>(f));
    direct_t.add(msSince(t0), cpuMs() - c0);
    checksum += static_cast<uint64_t>(cv::sum(small)[0]) + static_cast<uint64_t>(cv::sum(direct.image)[0]);
    if (f == 0 && !png.empty()) {
      cv::imwrite(png + "_512x480.png", frame.image);
      cv::imwrite(png + "_256x256_avg.png", small);
      cv::imwrite(png + "_256x256.png", direct.image);
      if (edges) writeEdges(renderer, cam, frame, moving, png + "_edges.png");
    }
  }
  report("render 512x480", render_t);
  report("averageDown 512x480 -> 256x256", average_t);
  report("render 512x480 + averageDown", both_t);
  report("render 256x256 directly", direct_t);
  std::printf("checksum %llu\n", static_cast<unsigned long long>(checksum));
  return 0;
}
