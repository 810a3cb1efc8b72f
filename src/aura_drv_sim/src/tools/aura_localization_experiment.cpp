// aura_localization_experiment [WORLD] [--out DIR] [--seed N] [--k K] [--heading-deg D] [--discover]
// Ch. VIII §4 (L3882-3961) and the Ch. VII simulations (L3397-3407, Figs. 79-80), reproduced
// with the project's own camera, line finder, Expecter and spatial uncertainty map.
//
// The localization run (Fig. 103): the robot stands at WORLD's start, known to +-1 ft (L3886),
// and takes an image there and after 10, 20 and 40 ft of travel along its heading (cumulative,
// digest G13). Between images the map grows by Table 3 (concrete) and the robot really moves
// with Table 3 errors drawn from the seed. At each image one landmark reduces the map, as
// Class I (L3947): the concrete lamppost, the telephone pole, the lamppost, the building corner.
// The text ran the line finder in the Expecter's windows and picked the landmarks' image
// positions by hand (L3953); so does this program (of the lines found, the one nearest the true
// image position), or, with --discover, the find-landmark SI's own discovery. At the third
// image the windows of all three landmarks are computed, from the map before and after pruning
// (Fig. 104).
//
// The Ch. VII simulations: the same five moves (a turn and a run each) without recognition
// (Fig. 79: the map grows without bound) and with it (Fig. 80: a building edge after the
// second move, a lamppost after the fourth), the identifications injected as the text injected
// them, exact.
//
// Writes DIR/experiment.json (every map before and after, windows, bearings) and prints the
// tables; tools/plot_localization_experiment.py draws them.
#include "aura_drv_sim/monochrome_camera.h"
#include "aura_drv_sim/robot_model.h"

#include <aura_cartographer/map_file.h>
#include <aura_cartographer/terrain.h>
#include <aura_perception/convex_polygon.h>
#include <aura_perception/expecter.h>
#include <aura_perception/landmark_finder.h>
#include <aura_perception/spatial_uncertainty_map.h>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

using namespace aura;
using uncertainty::PoseRegion;
using uncertainty::SpatialUncertaintyMap;
using vision::Vec2;

namespace {

constexpr double kFt = 0.3048;
constexpr double kDeg = M_PI / 180.0;

struct Pose {
  double x = 0, y = 0, yaw = 0;
};

void jsonRegion(std::ostream& o, const PoseRegion& r) {
  o << "{\"polygon\": [";
  for (size_t i = 0; i < r.polygon.size(); ++i) o << (i ? ", " : "") << "[" << r.polygon[i].x() << ", " << r.polygon[i].y() << "]";
  o << "], \"center\": [" << r.center.x() << ", " << r.center.y() << "], \"heading\": " << r.heading << ", \"cw\": " << r.cw
    << ", \"ccw\": " << r.ccw << ", \"area_ft2\": " << convex::area(r.polygon) / (kFt * kFt) << "}";
}

const ltm::Landmark& landmark(const ltm::MapFile& m, const std::string& name) {
  for (const auto& l : m.landmarks)
    if (l.name == name) return l;
  throw std::runtime_error("the map has no landmark " + name);
}

double wedgeDeg(const PoseRegion& r) { return (r.cw + r.ccw) / kDeg; }

vision::PinholeCamera robotCamera(const vision::Intrinsics& k, const vision::CameraMount& m) {
  return vision::PinholeCamera(k, vision::CameraPose::fromRobot(0.0, 0.0, 0.0, m));
}

// The experimenter's hand (L3953: "the landmark image positions were picked by hand"): among the
// vertical lines the FLF found in the Expecter's window, those along the landmark's true image
// line (its silhouette edges), their midpoint taken as the landmark's image position, and its
// bearing read from it: the horizontal direction of the ray through a point of a vertical line.
void pickByHand(vision::Sighting& s, const vision::PinholeCamera& truth_cam, const ltm::Landmark& lm,
                const vision::PinholeCamera& robot_cam, const vision::FinderParams& p) {
  const auto base = truth_cam.project(vision::Vec3(lm.position.x(), lm.position.y(), 0.0));
  const auto top = truth_cam.project(vision::Vec3(lm.position.x(), lm.position.y(), std::max(lm.height, 0.1)));
  if (!base || !top) return;
  // The true image line (a vertical leans under the camera's pitch) and a found line's distance
  // from it at the found line's middle.
  const Vec2 a(base->u, base->v), d = (Vec2(top->u, top->v) - a).normalized();
  auto off = [&](const vision::Line& l) {
    const Vec2 m = 0.5 * (l.p1 + l.p2) - a;
    return std::fabs(m.x() * d.y() - m.y() * d.x());
  };
  const double range = std::max(0.5, (lm.position - Vec2(truth_cam.pose().position.x(), truth_cam.pose().position.y())).norm());
  const double half_px = truth_cam.intrinsics().fx * std::max(lm.radius, 0.05) / range;
  std::vector<vision::Line> picked;
  for (const vision::Line& l : s.candidates)
    if (l.length >= p.min_length && std::fabs(std::remainder(l.direction - M_PI / 2, M_PI)) <= p.max_angle &&
        off(l) <= half_px + p.pixel_tolerance)
      picked.push_back(l);
  if (picked.empty()) return;  // nothing there: the experimenter would pick none
  Vec2 m = Vec2::Zero();
  for (const auto& l : picked) m += 0.5 * (l.p1 + l.p2);
  m /= static_cast<double>(picked.size());
  const vision::Vec3 r = robot_cam.ray(m.x(), m.y());
  s.found = true;
  s.lines = picked;
  s.bearing = std::atan2(r.y(), r.x());
  // The pixel tolerance, the landmark's LTM uncertainty and, from one edge alone, its half width.
  s.bearing_tolerance = std::atan(p.pixel_tolerance / truth_cam.intrinsics().fx) + p.ltm_tolerance / range +
                        (picked.size() == 1 ? std::atan(std::max(lm.radius, 0.05) / range) : 0.0);
}

// The Ch. VII simulations of Figs. 79-80: five turn-and-runs, without and with recognition.
void chapter7(std::ostream& json, double k) {
  const auto concrete = *ltm::table3Stats("concrete");
  uncertainty::SumParams sp;
  sp.k_sigma = k;
  const double turns[] = {45, 30, -60, 90, -45}, runs[] = {30, 30, 40, 30, 40};  // deg, ft
  SpatialUncertaintyMap without(sp), with(sp);
  const PoseRegion start = uncertainty::squareRegion(Vec2(0, 0), 1.0 * kFt, 0.0, 2.0 * kDeg);
  without.reset(start);
  with.reset(start);
  Pose truth;  // the robot goes the mean of every move (the simulation's landmarks are exact there)
  json << ",\n \"chapter7\": {\"moves\": [";
  std::printf("\nCh. VII simulations (concrete, k = %g; five turn-and-runs):\n", k);
  std::printf("  move   without recognition (Fig. 79)   with recognition (Fig. 80)\n");
  for (int i = 0; i < 5; ++i) {
    without.turnAndRun(turns[i] * kDeg, runs[i] * kFt, concrete);
    with.turnAndRun(turns[i] * kDeg, runs[i] * kFt, concrete);
    truth.yaw += turns[i] * kDeg * (1 - concrete.mean_rotational_error);
    const double d = runs[i] * kFt * (1 - concrete.mean_translational_error) - concrete.mean_inertial_error * kFt;
    truth.x += d * std::cos(truth.yaw);
    truth.y += d * std::sin(truth.yaw);
    json << (i ? ",\n   " : "\n   ") << "{\"turn_deg\": " << turns[i] << ", \"run_ft\": " << runs[i] << ", \"without\": ";
    jsonRegion(json, without.region());
    json << ", \"with_before\": ";
    jsonRegion(json, with.region());
    std::string what;
    const Vec2 sensor(0.0, 0.0);
    if (i == 1) {
      // (b) a building edge: a line 6 m to the robot's left, along its heading.
      const Vec2 dir(std::cos(truth.yaw), std::sin(truth.yaw)), left(-dir.y(), dir.x());
      const Vec2 a = Vec2(truth.x, truth.y) + 6.0 * left - 10.0 * dir, b = a + 30.0 * dir;
      with.reduceLine(a, b, -6.0, 0.1, 0.0, 0.5 * kDeg, sensor);
      what = "building edge (Class III)";
    } else if (i == 3) {
      // (d) a lamppost ahead and to the right: one-sided, the right of the polygon and the cw side
      // of the wedge (Fig. 73d).
      const Vec2 L(truth.x + 12.0 * std::cos(truth.yaw - 0.5), truth.y + 12.0 * std::sin(truth.yaw - 0.5));
      with.reduceBearing(L, -0.5, 0.5 * kDeg, sensor);
      what = "lamppost (Class I)";
    }
    json << ", \"with_after\": ";
    jsonRegion(json, with.region());
    json << ", \"truth\": [" << truth.x << ", " << truth.y << ", " << truth.yaw << "], \"landmark\": \"" << what << "\"}";
    std::printf("  %d      %8.1f ft^2  wedge %5.1f deg    %8.1f ft^2  wedge %5.1f deg%s%s\n", i + 1,
                without.area() / (kFt * kFt), wedgeDeg(without.region()), with.area() / (kFt * kFt),
                wedgeDeg(with.region()), what.empty() ? "" : "   pruned by a ", what.c_str());
  }
  json << "]}";
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_path = AURA_EE_WORLD, out = "localization_experiment", urdf = AURA_DRV_URDF;
  uint32_t seed = 1;
  double k = 2.0, heading_tol_deg = 5.0;
  bool discover = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--seed" && i + 1 < argc) seed = static_cast<uint32_t>(std::stoul(argv[++i]));
    else if (a == "--k" && i + 1 < argc) k = std::stod(argv[++i]);
    else if (a == "--heading-deg" && i + 1 < argc) heading_tol_deg = std::stod(argv[++i]);
    else if (a == "--urdf" && i + 1 < argc) urdf = argv[++i];
    else if (a == "--discover") discover = true;
    else if (a.rfind("--", 0) == 0) {
      std::cerr << "usage: aura_localization_experiment [WORLD] [--out DIR] [--seed N] [--k K] [--heading-deg D] [--discover]\n";
      return 2;
    } else world_path = a;
  }
  try {
    const ltm::WorldFile world = ltm::loadWorld(world_path);
    const drv::RobotModel robot = drv::loadRobotModel(urdf);
    if (robot.cameras.empty()) throw std::runtime_error(urdf + ": no <aura_camera>");
    const drv::SensorMount& cm = robot.cameras.front();
    drv::MonochromeCamera camera;
    camera.initialize(cm.name, cm.params, world, seed);
    const vision::CameraMount mount = drv::cameraMount(cm);
    const vision::Intrinsics& K = camera.intrinsics();
    const auto concrete = *ltm::table3Stats("concrete");
    uncertainty::SumParams sp;
    sp.k_sigma = k;
    SpatialUncertaintyMap sum(sp);
    const Pose start{world.robot_start.x, world.robot_start.y, world.robot_start.yaw};
    // Known to +-1 ft (L3886) and, for the heading, +-heading_tol_deg (the text gives none).
    sum.reset(uncertainty::squareRegion(Vec2(start.x, start.y), 1.0 * kFt, start.yaw, heading_tol_deg * kDeg));
    std::mt19937 rng(seed);
    std::normal_distribution<double> loss(concrete.mean_translational_error, concrete.translational_stddev);
    std::normal_distribution<double> drift(concrete.mean_drift, concrete.drift_stddev);
    // The robot's true start somewhere in the +-1 ft box, its heading within the tolerance.
    std::uniform_real_distribution<double> box(-1.0 * kFt, 1.0 * kFt), turn(-heading_tol_deg * kDeg, heading_tol_deg * kDeg);
    Pose truth{start.x + box(rng), start.y + box(rng), start.yaw + 0.5 * turn(rng)};
    const double at_ft[] = {0, 10, 20, 40};
    const char* uses[] = {"LAMPPOST_109", "TELEPHONE_POLE_1", "LAMPPOST_109", "EE_SW"};
    const char* all3[] = {"TELEPHONE_POLE_1", "LAMPPOST_109", "EE_SW"};
    vision::FinderParams fp;
    vision::FastLineFinder flf;
    std::filesystem::create_directories(out);
    std::ofstream json(out + "/experiment.json");
    json.precision(9);
    json << "{\"world\": \"" << world_path << "\", \"k_sigma\": " << k << ", \"heading_tolerance_deg\": " << heading_tol_deg
         << ", \"seed\": " << seed << ",\n \"images\": [";
    std::printf("Ch. VIII §4 on %s (concrete, k = %g, start +-1 ft and +-%g deg; seed %u)\n", world_path.c_str(), k,
                heading_tol_deg, seed);
    std::printf("  image  at    landmark           area before  after (ft^2)   wedge before  after (deg)   bearing err (deg)\n");
    double travelled = 0;
    for (int n = 0; n < 4; ++n) {
      const double d = (at_ft[n] - travelled) * kFt;
      if (d > 0) {
        // Grown by the run the encoders report; the robot itself goes Table 3's way.
        sum.turnAndRun(0.0, d, concrete);
        const double dd = d * (1 - loss(rng)) - concrete.mean_inertial_error * kFt;
        const double dr = (std::bernoulli_distribution(0.5)(rng) ? 1 : -1) * std::max(0.0, drift(rng)) * kDeg / kFt * d;
        truth.x += dd * std::cos(truth.yaw + 0.5 * dr);
        truth.y += dd * std::sin(truth.yaw + 0.5 * dr);
        truth.yaw += dr;
        travelled = at_ft[n];
      }
      const PoseRegion before = sum.region();
      auto holds = [&](const PoseRegion& r) {
        SpatialUncertaintyMap m(sp);
        m.reset(r);
        return m.contains(Vec2(truth.x, truth.y), truth.yaw);
      };
      const vision::CameraPose pose = vision::CameraPose::fromRobot(truth.x, truth.y, truth.yaw, mount);
      const drv::CameraFrame frame = camera.capture(pose, {}, static_cast<uint64_t>(n));
      cv::imwrite(out + "/image_" + std::to_string(n + 1) + ".png", frame.image);
      const ltm::Landmark& lm = landmark(world.map, uses[n]);
      ltm::Landmark as_class1 = lm;
      if (as_class1.cls == "building_corner") as_class1.cls = "vertical_line";  // L3947: all used as Class I
      vision::FindLandmarkSI si(uses[n], as_class1, 0.0);
      vision::FrameContext f;
      f.image = frame.image;
      f.sum = before;
      f.intrinsics = K;
      f.mount = mount;
      vision::Sighting s = si.look(f, fp, flf, [](const Vec2&, const Vec2&) { return false; });
      const Vec2 sensor = Vec2(truth.x, truth.y) + Eigen::Rotation2D<double>(truth.yaw) * s.sensor;
      const double true_bearing = std::remainder(std::atan2(lm.position.y() - sensor.y(), lm.position.x() - sensor.x()) - truth.yaw, 2 * M_PI);
      if (!discover && s.searched) pickByHand(s, vision::PinholeCamera(K, pose), lm, robotCamera(K, mount), fp);
      std::string outcome = "not found";
      if (s.found) {
        const auto o = sum.reduceBearing(lm.position, s.bearing, s.bearing_tolerance, s.sensor);
        outcome = o == SpatialUncertaintyMap::Outcome::kContradiction ? "contradiction" : "reduced";
      }
      const PoseRegion after = sum.region();
      json << (n ? ",\n  " : "\n  ") << "{\"image\": " << n + 1 << ", \"at_ft\": " << at_ft[n] << ", \"landmark\": \"" << uses[n]
           << "\", \"found\": " << (s.found ? "true" : "false") << ", \"outcome\": \"" << outcome << "\", \"bearing\": " << s.bearing
           << ", \"bearing_tolerance\": " << s.bearing_tolerance << ", \"true_bearing\": " << true_bearing << ", \"truth\": ["
           << truth.x << ", " << truth.y << ", " << truth.yaw << "], \"contains_truth_before\": "
           << (holds(before) ? "true" : "false") << ", \"before\": ";
      jsonRegion(json, before);
      json << ", \"after\": ";
      jsonRegion(json, after);
      json << ", \"contains_truth_after\": " << (holds(after) ? "true" : "false");
      if (n == 2) {
        // Fig. 104: the windows of all three landmarks at the third image, before and after pruning.
        json << ", \"windows\": [";
        for (int w = 0; w < 3; ++w) {
          const auto ext = vision::extentOf(landmark(world.map, all3[w]));
          const auto wb = vision::expect(before, ext, K, mount, fp.window_margin);
          const auto wa = vision::expect(after, ext, K, mount, fp.window_margin);
          json << (w ? ", " : "") << "{\"landmark\": \"" << all3[w] << "\", \"before\": [" << wb.u0 << ", " << wb.v0 << ", "
               << wb.u1 << ", " << wb.v1 << "], \"after\": [" << wa.u0 << ", " << wa.v0 << ", " << wa.u1 << ", " << wa.v1
               << "], \"area_before_px\": " << wb.area() << ", \"area_after_px\": " << wa.area() << "}";
          std::printf("         window of %-16s %6.0f px^2 unpruned, %6.0f px^2 pruned\n", all3[w], wb.area(), wa.area());
        }
        json << "]";
      }
      json << "}";
      std::printf("  %d      %2.0f ft %-18s %8.2f %9.2f      %8.2f %8.2f      %s\n", n + 1, at_ft[n], uses[n],
                  convex::area(before.polygon) / (kFt * kFt), convex::area(after.polygon) / (kFt * kFt), wedgeDeg(before),
                  wedgeDeg(after),
                  s.found ? (std::to_string((s.bearing - true_bearing) / kDeg).substr(0, 6) + " (" + outcome + ")").c_str()
                          : "not found");
    }
    json << "]";
    chapter7(json, k);
    json << "}\n";
    std::cout << "  wrote " << out << "/experiment.json and image_1..4.png\n";
  } catch (const std::exception& e) {
    std::cerr << "aura_localization_experiment: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
