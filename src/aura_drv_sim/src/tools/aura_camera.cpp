// aura_camera WORLD --pose X Y YAW_DEG [--out DIR] [--urdf URDF] [--seed N]
// The frame the DRV's camera sees standing at a pose of WORLD (interfaces.md section 3): rendered
// as the simulator renders it (the URDF's camera, the world's obstacles at their start), and the
// Fast Line Finder run on all of it with its default buckets. Writes DIR/frame.png, DIR/camera.json
// (width, height, K as 3x3 rows, the camera's pose in the map frame: x, y, z m and yaw, pitch,
// roll rad, REP 103), DIR/lines.json ([[u1, v1, u2, v2, strength], ...], pixels, origin top left)
// and DIR/edges.json (the scene's true visible edges, for the line finder's benchmarks).
// X and Y are in the world file's units, the yaw in degrees.
#include <aura_cartographer/command_line.h>
#include "aura_drv_sim/monochrome_camera.h"
#include "aura_drv_sim/robot_model.h"
#include "aura_drv_sim/scene_renderer.h"

#include <aura_cartographer/map_file.h>
#include <aura_perception/fast_line_finder.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

using namespace aura;

namespace {

int usage(const std::string& why) {
  std::cerr << "aura camera: " << why << "\n"
            << "usage: ./aura camera WORLD --pose X Y YAW_DEG [--out DIR] [--urdf URDF] [--seed N]\n"
            << "  X, Y in the world file's units, YAW_DEG in degrees counter-clockwise from the map's x axis\n";
  return 2;
}

double number(const std::string& s, const std::string& what) { return ltm::commandLineNumber(s, what); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  std::string world_path, out = "camera_out", urdf = AURA_DRV_URDF;
  double x = 0, y = 0, yaw_deg = 0;
  bool have_pose = false;
  uint32_t seed = 0;
  try {
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] == "--pose" && i + 3 < a.size()) {
        x = number(a[i + 1], "X");
        y = number(a[i + 2], "Y");
        yaw_deg = number(a[i + 3], "YAW_DEG");
        have_pose = true;
        i += 3;
      } else if (a[i] == "--out" && i + 1 < a.size()) {
        out = a[++i];
      } else if (a[i] == "--urdf" && i + 1 < a.size()) {
        urdf = a[++i];
      } else if (a[i] == "--seed" && i + 1 < a.size()) {
        seed = static_cast<uint32_t>(number(a[++i], "N"));
      } else if (a[i].rfind("--", 0) == 0) {
        return usage("unknown or incomplete option " + a[i]);
      } else if (world_path.empty()) {
        world_path = a[i];
      } else {
        return usage("one world file only");
      }
    }
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  if (world_path.empty() || !have_pose) return usage("a world file and --pose X Y YAW_DEG are required");
  try {
    const ltm::WorldFile world = ltm::loadWorld(world_path);
    const double unit = world.file_units == "feet" ? ltm::kMetresPerFoot : 1.0;
    const drv::RobotModel robot = drv::loadRobotModel(urdf);
    if (robot.cameras.empty()) throw std::runtime_error(urdf + ": the robot has no <aura_camera>");
    const drv::SensorMount& m = robot.cameras.front();
    drv::MonochromeCamera camera;
    camera.initialize(m.name, m.params, world, seed);
    const vision::CameraMount mount = drv::cameraMount(m);
    const vision::CameraPose pose = vision::CameraPose::fromRobot(x * unit, y * unit, yaw_deg * M_PI / 180.0, mount);
    std::vector<Eigen::Vector2d> moving;
    for (const auto& o : world.moving_obstacles) moving.push_back(o.waypoints.front());
    const drv::CameraFrame f = camera.capture(pose, moving, 0);
    const vision::Intrinsics& k = camera.intrinsics();
    // The true edges, from a noise-free render at the published resolution.
    drv::RenderParams clean;
    clean.pixel_noise = clean.exposure_noise = false;
    const drv::SceneRenderer renderer(world, clean);
    const vision::PinholeCamera cam(k, pose);
    const drv::Frame truth = renderer.render(cam, moving, 0);
    const auto edges = renderer.visibleEdges(cam, truth, moving, 8.0);
    const auto lines = vision::findLines(f.image, vision::FlfParams());

    std::filesystem::create_directories(out);
    if (!cv::imwrite(out + "/frame.png", f.image)) throw std::runtime_error("cannot write " + out + "/frame.png");
    std::ofstream cj(out + "/camera.json");
    cj.precision(10);
    const Eigen::Vector3d rpy = pose.linkRpy();
    cj << "{\"width\": " << k.width << ", \"height\": " << k.height << ", \"K\": [[" << k.fx << ", 0, " << k.cx
       << "], [0, " << k.fy << ", " << k.cy << "], [0, 0, 1]],\n \"frame\": \"" << m.link << "\", \"x\": "
       << pose.position.x() << ", \"y\": " << pose.position.y() << ", \"z\": " << pose.position.z()
       << ", \"yaw\": " << rpy.x() << ", \"pitch\": " << rpy.y() << ", \"roll\": " << rpy.z()
       << ",\n \"world\": \"" << world_path << "\", \"robot\": {\"x\": " << x * unit << ", \"y\": " << y * unit
       << ", \"yaw\": " << yaw_deg * M_PI / 180.0 << "}, \"units\": \"meters\"}\n";
    std::ofstream lj(out + "/lines.json");
    lj.precision(6);
    lj << "[";
    for (size_t i = 0; i < lines.size(); ++i)
      lj << (i ? ",\n " : "") << "[" << lines[i].p1.x() << ", " << lines[i].p1.y() << ", " << lines[i].p2.x() << ", "
         << lines[i].p2.y() << ", " << lines[i].strength() << "]";
    lj << "]\n";
    std::ofstream ej(out + "/edges.json");
    ej.precision(6);
    ej << "{\"edges\": [";
    for (size_t i = 0; i < edges.size(); ++i)
      ej << (i ? ",\n " : "") << "[" << edges[i].a.x() << ", " << edges[i].a.y() << ", " << edges[i].b.x() << ", "
         << edges[i].b.y() << "]";
    ej << "],\n \"kinds\": [";
    for (size_t i = 0; i < edges.size(); ++i) ej << (i ? ", " : "") << "\"" << edges[i].kind << "\"";
    ej << "]}\n";
    std::cout << "camera at (" << pose.position.x() << ", " << pose.position.y() << ", " << pose.position.z()
              << ") m, " << k.width << "x" << k.height << " px, " << k.horizontalFov() * 180.0 / M_PI << " deg wide: "
              << lines.size() << " lines found, " << edges.size() << " true edges in view\n"
              << "  wrote " << out << "/frame.png, camera.json, lines.json, edges.json\n";
  } catch (const ltm::MapError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "aura camera: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
