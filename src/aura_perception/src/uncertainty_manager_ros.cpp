#include "aura_perception/uncertainty_manager_ros.h"

#include "aura_perception/convex_polygon.h"

#include <aura_cartographer/map_file.h>
#include <aura_cartographer/meadow_map_msg.h>
#include <aura_cartographer/terrain.h>
#include <aura_msgs/SpatialUncertaintyMap.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace aura {
namespace uncertainty {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = ltm::kMetresPerFoot;
constexpr double kDeg = kPi / 180.0;
// Odometry kept for frames applied after later ticks (a few vision latencies).
constexpr double kHistorySeconds = 10.0;

double yawOf(const geometry_msgs::Quaternion& q) {
  double r, p, y;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(r, p, y);
  return y;
}

geometry_msgs::Quaternion quaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

geometry_msgs::Point point(const Vec2& v, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = z;
  return p;
}


}  // namespace

void UncertaintyManagerConfig::loadRosParam(const ros::NodeHandle& pnh) {
  pnh.param("k_sigma", k_sigma, k_sigma);
  double ft = initial_uncertainty / kFoot, deg = initial_heading / kDeg, area_ft2 = lost_area / (kFoot * kFoot);
  pnh.param("initial_uncertainty_ft", ft, ft);
  pnh.param("initial_heading_deg", deg, deg);
  pnh.param("lost_area_ft2", area_ft2, area_ft2);
  initial_uncertainty = ft * kFoot;
  initial_heading = deg * kDeg;
  lost_area = area_ft2 * kFoot * kFoot;
  pnh.param("lost_missed", lost_missed, lost_missed);
  pnh.param("vision_latency", vision_latency, vision_latency);
  pnh.param("mode", mode, mode);
  pnh.param("lockstep_input_timeout", input_timeout, input_timeout);
  pnh.param("suspect_after", suspect_after, suspect_after);
  double margin_ft = sum_margin / kFoot, margin_deg = sum_angle_margin / kDeg;
  pnh.param("sum_margin_ft", margin_ft, margin_ft);
  pnh.param("sum_margin_deg", margin_deg, margin_deg);
  sum_margin = margin_ft * kFoot;
  sum_angle_margin = margin_deg * kDeg;
  pnh.param("map_frame", map_frame, map_frame);
  pnh.param("odom_frame", odom_frame, odom_frame);
  pnh.param("robot_frame", robot_frame, robot_frame);
  pnh.param("lockstep", lockstep, lockstep);
  pnh.param("memory_period", memory_period, memory_period);
  if (mode != "filter" && mode != "sum")
    throw std::runtime_error("uncertainty_manager: ~mode is filter or sum, not '" + mode + "'");
  if (!(k_sigma > 0) || !(initial_uncertainty >= 0) || !(lost_area > 0) || !(vision_latency >= 0) ||
      !(memory_period >= 0))
    throw std::runtime_error("uncertainty_manager: need k_sigma > 0, initial_uncertainty_ft >= 0, lost_area_ft2 > 0, "
                             "vision_latency >= 0, memory_period >= 0");
}

UncertaintyManager::UncertaintyManager(ros::NodeHandle& nh, ros::NodeHandle& pnh) : memory_(pnh) {
  cfg_.loadRosParam(pnh);
  SumParams sp;
  sp.k_sigma = cfg_.k_sigma;
  sp.lost_area = cfg_.lost_area;
  sum_ = std::make_unique<SpatialUncertaintyMap>(sp);
  default_stats_ = *ltm::table3Stats("concrete");
  sum_pub_ = nh.advertise<aura_msgs::SpatialUncertaintyMap>("aura/sum", 20, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("aura/sum/markers", 2, true);
  map_sub_ = nh.subscribe("aura/meadow_map", 1, &UncertaintyManager::onMap, this);
  pose_sub_ = nh.subscribe("initialpose", 1, &UncertaintyManager::onInitialPose, this);
  odom_sub_ = nh.subscribe("odom", 50, &UncertaintyManager::onOdom, this, ros::TransportHints().tcpNoDelay());
  // Identifications on their own queue: a lockstep tick waiting for a frame's takes them in.
  ros::SubscribeOptions so = ros::SubscribeOptions::create<aura_msgs::LandmarkIdentifications>(
      "aura/landmarks/identified", 50, boost::bind(&UncertaintyManager::onIdentified, this, boost::placeholders::_1),
      ros::VoidPtr(), &id_queue_);
  so.transport_hints = ros::TransportHints().tcpNoDelay();
  id_sub_ = nh.subscribe(so);
  if (cfg_.lockstep) {
    std::string name;
    pnh.param<std::string>("lockstep_client", name, "uncertainty_manager");
    hold_.start(nh,
                [this] {
                  return initialized_ && map_ && odom_sub_.getNumPublishers() > 0 &&
                         hold_.subscribersConnected();
                },
                name, 0.5);
  }
  double x, y, yaw;
  if (restore()) return;
  if (pnh.getParam("initial_x", x) && pnh.getParam("initial_y", y) && pnh.getParam("initial_yaw", yaw))
    initialize(x, y, yaw, cfg_.initial_uncertainty, cfg_.initial_heading);
}

void UncertaintyManager::onMap(const aura_msgs::MeadowMap::ConstPtr& m) {
  map_ = ltm::fromMsg(*m).second;
  stats_.clear();
  for (const auto& kv : map_->traversability)
    if (auto s = ltm::table3Stats(kv.first)) stats_[kv.first] = *s;
  if (auto s = ltm::table3Stats(map_->default_terrain)) default_stats_ = *s;
  ROS_INFO("uncertainty_manager: long-term memory '%s': %zu landmarks, %zu terrain regions", map_->name.c_str(),
           map_->landmarks.size(), map_->regions.size());
}

const ltm::TerrainErrorStats& UncertaintyManager::statsAt(const Vec2& p) const {
  if (!map_) return default_stats_;
  auto it = stats_.find(map_->terrainAt(p));
  return it == stats_.end() ? default_stats_ : it->second;
}

void UncertaintyManager::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
  // The simulator's start pose is latched: a respawned manager gets it again and keeps what it knows.
  if (m->header.stamp.toSec() < known_since_) return;
  const auto& c = m->pose.covariance;
  // The covariance's 3 sigma, or the configured start uncertainty when it gives none.
  const double sxy = c[0] > 0 ? std::sqrt(std::max(c[0], c[7])) : cfg_.initial_uncertainty / 3.0;
  const double syaw = c[35] > 0 ? std::sqrt(c[35]) : cfg_.initial_heading / 3.0;
  initialize(m->pose.pose.position.x, m->pose.pose.position.y, yawOf(m->pose.pose.orientation), 3.0 * sxy,
             3.0 * syaw);
  ROS_INFO("uncertainty_manager: start at (%.2f, %.2f) m, %.1f deg, known to +-%.2f m and +-%.1f deg",
           m->pose.pose.position.x, m->pose.pose.position.y, yawOf(m->pose.pose.orientation) / kDeg, 3.0 * sxy,
           3.0 * syaw / kDeg);
}

// The start known to a box of +-half around (x, y) and +-dyaw (L3886: +-1 ft).
void UncertaintyManager::initialize(double x, double y, double yaw, double half, double dyaw) {
  PoseRegion r;
  half = std::max(half, 1e-3);
  r.polygon = {Vec2(x - half, y - half), Vec2(x + half, y - half), Vec2(x + half, y + half), Vec2(x - half, y + half)};
  r.center = Vec2(x, y);
  r.heading = yaw;
  r.cw = r.ccw = dyaw;
  sum_->reset(r);
  filter_.reset(x, y, yaw, half / cfg_.k_sigma, std::max(dyaw, 1e-4) / cfg_.k_sigma, statsAt(r.center));
  initialized_ = true;
  have_odom_ = false;  // the next odometry report anchors map -> odom
  history_.clear();
  lost_ = false;
  missed_run_ = 0;
  kept_at_ = -1e9;  // the new start is kept at the next report
}

void UncertaintyManager::onOdom(const nav_msgs::Odometry::ConstPtr& m) {
  if (!initialized_) return;
  if (!camera_period_known_) {
    // The simulator says how often its camera takes a frame (0: it has none).
    double p;
    if (ros::NodeHandle().getParam("drv_sim/camera_period", p)) cfg_.camera_period = p;
    camera_period_known_ = true;
  }
  OdomPose now;
  now.t = m->header.stamp.toSec();
  now.rx = now.x = m->pose.pose.position.x;
  now.ry = now.y = m->pose.pose.position.y;
  now.ryaw = now.yaw = yawOf(m->pose.pose.orientation);
  now.v = m->twist.twist.linear.x;
  now.w = m->twist.twist.angular.z;
  if (resumed_ && now.t > last_.t) {
    // The frames stamped before this report went out while no manager listened: none is owed.
    if (cfg_.camera_period > 0)
      frames_done_until_ =
          std::max(frames_done_until_, cfg_.camera_period * (std::ceil(now.t / cfg_.camera_period - 1e-6) - 1.0));
    resumed_ = false;
  }
  if (have_odom_ && now.t > last_.t) now = dequantize(last_, now);
  if (have_odom_ && now.t <= last_.t) {
    // The simulator repeats its first state while its consumers start: answer it again.
    publish(last_);
    return;
  }
  if (have_odom_) grow(last_, now);
  last_ = now;
  have_odom_ = true;
  history_.push_back(now);
  while (!history_.empty() && history_.front().t < now.t - kHistorySeconds) history_.pop_front();
  if (cfg_.lockstep) awaitFrames(now.t);
  id_queue_.callAvailable();
  applyDue(now.t);
  publish(now);
  if (cfg_.lockstep && map_) hold_.taken(now.t);
}

UncertaintyManager::OdomPose UncertaintyManager::dequantize(const OdomPose& prev, OdomPose now) const {
  const double dt = now.t - prev.t, w = 0.5 * (prev.w + now.w), v = 0.5 * (prev.v + now.v);
  const double mid = prev.yaw + 0.5 * w * dt;
  const double q = 0.5 * 0.1 * kFoot, qa = 0.5 * 0.1 * kDeg;  // half the report's quanta
  now.x = std::clamp(prev.x + v * dt * std::cos(mid), now.rx - q, now.rx + q);
  now.y = std::clamp(prev.y + v * dt * std::sin(mid), now.ry - q, now.ry + q);
  now.yaw = now.ryaw + std::clamp(std::remainder(prev.yaw + w * dt - now.ryaw, 2.0 * kPi), -qa, qa);
  return now;
}

// One encoder report's motion: the map grows (L3153-3194) and the filter predicts.
void UncertaintyManager::grow(const OdomPose& prev, const OdomPose& now) {
  const double dx = now.x - prev.x, dy = now.y - prev.y;
  const double turn = std::remainder(now.yaw - prev.yaw, 2.0 * kPi);
  const double mid = prev.yaw + 0.5 * turn;
  const double along = dx * std::cos(mid) + dy * std::sin(mid);
  // Moving by the wheels' speeds: the encoders' reports move in 0.1 ft and 0.1 deg steps (L2894),
  // so a slow robot shows no change for several reports while it is still under way.
  const bool run = std::fabs(now.v) > 1e-6;
  const bool moving = run || std::fabs(now.w) > 1e-6;
  // Statistics of the terrain under the map: the worst of its centre's and its vertices' (G11).
  const PoseRegion& r = sum_->region();
  ltm::TerrainErrorStats s = statsAt(r.center);
  std::string terrain = map_ ? map_->terrainAt(r.center) : "";
  for (const Vec2& v : r.polygon) s = worstTerrain(s, statsAt(v));
  // A new move: from rest, or onto new terrain (Table 3's errors belong to a move, L3110).
  if (run && (!moving_ || terrain != terrain_)) filter_.newMove(statsAt(r.center));
  moving_ = run;
  terrain_ = terrain;
  sum_->advance(now.x, now.y, now.yaw, moving, s);
  filter_.predict(along, turn, !run, statsAt(Vec2(filter_.x(), filter_.y())));
}

// Lockstep: the frames owed up to t - latency are taken in before the tick at t goes out.
void UncertaintyManager::awaitFrames(double t) {
  if (!wait_frames_) return;
  if (cfg_.camera_period <= 0) return;
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(cfg_.input_timeout);
  while (ros::ok()) {
    id_queue_.callAvailable();
    // Frames come at k * period from k = 1 (the simulator's camera schedule).
    const double next = frames_done_until_ < 0 ? cfg_.camera_period : frames_done_until_ + cfg_.camera_period;
    if (next > t - cfg_.vision_latency + 1e-6) return;
    if (ros::WallTime::now() > give_up) {
      ROS_WARN("uncertainty_manager: no identifications for the frame of %.3f s at t=%.3f after %.1f s; ticks no "
               "longer wait for them until a later frame's come", next, t, cfg_.input_timeout);
      wait_frames_ = false;
      gave_up_on_ = next;
      return;
    }
    id_queue_.callAvailable(ros::WallDuration(0.0005));  // until the next identification comes
  }
}

void UncertaintyManager::onIdentified(const aura_msgs::LandmarkIdentifications::ConstPtr& m) {
  const double t = m->header.stamp.toSec();
  pending_[t] = m;
  frames_done_until_ = std::max(frames_done_until_, t);
  if (!wait_frames_ && t > gave_up_on_ + 1e-6) {
    // The landmark finder speaks again (it came back): ticks wait for its frames again.
    ROS_WARN("uncertainty_manager: identifications come again (the frame of %.3f s); ticks wait for them", t);
    wait_frames_ = true;
  }
}

// Frames whose latency has passed, oldest first.
void UncertaintyManager::applyDue(double t) {
  while (!pending_.empty() && pending_.begin()->first <= t - cfg_.vision_latency + 1e-6) {
    const auto frame = pending_.begin()->second;
    pending_.erase(pending_.begin());
    if (map_) apply(*frame, last_);
  }
}

// A frame's identifications (L3057: the map is grown to the frame's instant, then reduced).
// The frame is older than `now`: the robot's motion since, from the encoders, carries the
// sensor's pose then into the robot's frame now (its error over a fraction of a second is
// negligible next to the measurements').
void UncertaintyManager::apply(const aura_msgs::LandmarkIdentifications& frame, const OdomPose& now) {
  const double tf = frame.header.stamp.toSec();
  OdomPose then = now;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it)
    if (it->t <= tf + 1e-6) {
      then = *it;
      break;
    }
  const double dyaw = std::remainder(now.yaw - then.yaw, 2.0 * kPi);
  const double c = std::cos(now.yaw), s = std::sin(now.yaw), c0 = std::cos(then.yaw), s0 = std::sin(then.yaw);
  sum_->flush(statsAt(sum_->region().center));
  struct Candidate {
    const aura_msgs::LandmarkIdentification* id;
    const ltm::Landmark* lm;
    Vec2 offset;
    double surprise;
  };
  std::vector<Candidate> candidates;
  for (const auto& id : frame.identified) {
    auto it = std::find_if(map_->landmarks.begin(), map_->landmarks.end(),
                           [&](const ltm::Landmark& l) { return l.name == id.landmark; });
    if (it == map_->landmarks.end()) continue;
    // The sensor then, in the robot's frame now.
    const Vec2 in_odom(then.x + c0 * id.sensor.x - s0 * id.sensor.y, then.y + s0 * id.sensor.x + c0 * id.sensor.y);
    const Vec2 d = in_odom - Vec2(now.x, now.y);
    const Vec2 offset(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    PoseFilter trial = filter_;
    double surprise = 0.0;
    weigh(trial, id, *it, offset, dyaw, &surprise);
    candidates.push_back({&id, &*it, offset, surprise});
  }
  // The most compatible first (sequential compatibility, beyond the text): a landmark that
  // contradicts the others of its frame (one moved since the map was made) is then weighed
  // against a pose they have already tightened, and refused, instead of pulling the pose first.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.surprise < b.surprise; });
  int accepted = 0;
  for (const Candidate& cand : candidates) {
    if (applyOne(*cand.id, *cand.lm, cand.offset, dyaw)) {
      ++accepted;
      ++fixes_;
      rejected_run_[cand.id->landmark] = 0;
    } else {
      ++rejections_;
      ++rejected_run_[cand.id->landmark];
    }
  }
  // The finder's own refusals: the landmark's lines in the window, out of the map's reach.
  for (const auto& name : frame.rejected) {
    ++rejections_;
    ++rejected_run_[name];
  }
  updateLost(frame, accepted);
}

// One identification against the map and the filter: taken only if both accept it (a map that
// would be emptied, or a filter innovation beyond its gate, is a contradiction, L3337).
bool UncertaintyManager::applyOne(const aura_msgs::LandmarkIdentification& id, const ltm::Landmark& lm,
                                  const Vec2& offset, double turned) {
  SpatialUncertaintyMap trial = *sum_;
  PoseFilter f = filter_;
  using O = SpatialUncertaintyMap::Outcome;
  O out = O::kUnchanged;
  const double bearing = id.bearing - turned;
  // The map slices with the identification's tolerance and a margin, the filter weighs it with
  // its tolerance alone: the map's promise (L3084) must survive the finder's small systematic
  // errors (sub-pixel edge bias, a landmark a few centimetres off in LTM).
  const double dm = cfg_.sum_margin, am = cfg_.sum_angle_margin;
  if (id.uncertainty_class == aura_msgs::Landmark::CLASS_III && lm.segment.size() == 2) {
    out = trial.reduceLine(lm.segment[0], lm.segment[1], id.line_distance, id.line_distance_tolerance + dm,
                           id.line_angle - turned, id.line_angle_tolerance + am, offset);
  } else if (id.uncertainty_class == aura_msgs::Landmark::CLASS_II && id.range_max > id.range_min && id.range_min > 0) {
    out = trial.reduceRangeBearing(lm.position, bearing, id.bearing_tolerance + am, std::max(0.0, id.range_min - dm),
                                   id.range_max + dm, offset);
  } else {
    out = trial.reduceBearing(lm.position, bearing, id.bearing_tolerance + am, offset);
  }
  const bool ok = weigh(f, id, lm, offset, turned);
  if (out == O::kContradiction || !ok) return false;
  *sum_ = trial;
  filter_ = f;
  return true;
}

bool UncertaintyManager::weigh(PoseFilter& f, const aura_msgs::LandmarkIdentification& id, const ltm::Landmark& lm,
                               const Vec2& offset, double turned, double* surprise) const {
  bool ok = true;
  double worst = 0.0;
  auto part = [&](bool taken) {
    worst = std::max(worst, f.lastSurprise());
    ok = ok && taken;
    return ok;
  };
  const double bearing = id.bearing - turned;
  if (id.uncertainty_class == aura_msgs::Landmark::CLASS_III && lm.segment.size() == 2) {
    part(f.updateLine(lm.segment[0], lm.segment[1], offset, id.line_distance, id.line_distance_tolerance,
                      id.line_angle - turned, id.line_angle_tolerance));
  } else if (id.uncertainty_class == aura_msgs::Landmark::CLASS_II && id.range_max > id.range_min && id.range_min > 0) {
    if (part(f.updateBearing(lm.position, offset, bearing, id.bearing_tolerance)))
      part(f.updateRange(lm.position, offset, id.range_min, id.range_max));
  } else {
    part(f.updateBearing(lm.position, offset, bearing, id.bearing_tolerance));
  }
  if (surprise) *surprise = worst;
  return ok;
}

// Lost (L3257, G12): the map past its area limit, or predicted landmarks unseen frame after frame.
void UncertaintyManager::updateLost(const aura_msgs::LandmarkIdentifications& frame, int accepted) {
  if (accepted > 0)
    missed_run_ = 0;
  else if (!frame.missed.empty())
    ++missed_run_;
  const bool lost = sum_->area() > cfg_.lost_area || missed_run_ >= cfg_.lost_missed;
  if (lost && !lost_) {
    ++lost_events_;
    ROS_WARN("uncertainty_manager: lost at t=%.1f s: map of %.1f m^2 (limit %.1f), %d frames with predicted landmarks "
             "unseen", frame.header.stamp.toSec(), sum_->area(), cfg_.lost_area, missed_run_);
  }
  // Found again once a fix has brought the map well under its limit.
  if (lost_ && accepted > 0 && sum_->area() < 0.5 * cfg_.lost_area) {
    ROS_INFO("uncertainty_manager: reoriented at t=%.1f s (map of %.1f m^2)", frame.header.stamp.toSec(), sum_->area());
    lost_ = false;
    missed_run_ = 0;
  } else {
    lost_ = lost_ || lost;
  }
}

// The map as it stands now: the pieces of motion not yet applied (advance() cuts motion into
// 1 ft / 5 deg pieces) applied to a copy, so that what goes out never lags the encoders.
PoseRegion UncertaintyManager::current() const {
  SpatialUncertaintyMap now = *sum_;
  now.flush(statsAt(now.region().center));
  return now.region();
}

void UncertaintyManager::belief(const PoseRegion& r, double* x, double* y, double* yaw) const {
  if (cfg_.mode == "sum") {
    *x = r.center.x();
    *y = r.center.y();
    *yaw = r.heading;
    return;
  }
  Vec2 p(filter_.x(), filter_.y());
  if (!r.polygon.empty()) p = convex::closestPoint(r.polygon, p);
  double h = filter_.heading();
  const double off = std::remainder(h - r.heading, 2.0 * kPi);
  h = r.heading + std::clamp(off, -r.cw, r.ccw);
  *x = p.x();
  *y = p.y();
  *yaw = h;
}

void UncertaintyManager::publish(const OdomPose& now) {
  const ros::Time stamp(now.t);
  const PoseRegion r = current();
  double bx, by, byaw;
  belief(r, &bx, &by, &byaw);
  // map -> odom = belief * (odom -> robot)^-1 (REP 105).
  // Composed with the report itself (what odom -> base_footprint says), so that map ->
  // base_footprint is the belief exactly.
  const double yaw = std::remainder(byaw - now.ryaw, 2.0 * kPi);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = cfg_.map_frame;
  t.child_frame_id = cfg_.odom_frame;
  t.transform.translation.x = bx - (cy * now.rx - sy * now.ry);
  t.transform.translation.y = by - (sy * now.rx + cy * now.ry);
  t.transform.rotation = quaternion(yaw);
  tf_.sendTransform(t);

  aura_msgs::SpatialUncertaintyMap m;
  m.header.stamp = stamp;
  m.header.frame_id = cfg_.map_frame;
  for (const Vec2& v : r.polygon) m.polygon.push_back(point(v));
  m.center = point(Vec2(bx, by));
  m.heading = byaw;
  m.cw_limit = std::max(0.0, std::remainder(byaw - (r.heading - r.cw), 2.0 * kPi));
  m.ccw_limit = std::max(0.0, std::remainder(r.heading + r.ccw - byaw, 2.0 * kPi));
  m.k_sigma = cfg_.k_sigma;
  m.terrain = terrain_;
  m.area = convex::area(r.polygon);
  if (cfg_.mode == "filter")
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.covariance[3 * i + j] = filter_.covariance()(i, j);
  m.lost = lost_;
  m.fixes = fixes_;
  m.rejections = rejections_;
  m.lost_events = lost_events_;
  for (const auto& kv : rejected_run_)
    if (kv.second >= cfg_.suspect_after) m.suspect_landmarks.push_back(kv.first);
  sum_pub_.publish(m);
  keep(now, r);
  // The drawing at 2 Hz (simulated).
  if (last_markers_ < 0 || now.t >= last_markers_ + 0.5 - 1e-6) {
    publishMarkers(stamp, r, bx, by, byaw);
    last_markers_ = now.t;
  }
}

void UncertaintyManager::publishMarkers(const ros::Time& stamp, const PoseRegion& r, double bx, double by, double byaw) {
  visualization_msgs::MarkerArray a;
  auto marker = [&](const std::string& ns, int type) {
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = cfg_.map_frame;
    m.ns = ns;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
  };
  auto poly = marker("uncertainty_polygon", visualization_msgs::Marker::LINE_STRIP);
  poly.scale.x = 0.04;
  poly.color.r = lost_ ? 1.0f : 0.1f;
  poly.color.g = lost_ ? 0.2f : 0.8f;
  poly.color.b = lost_ ? 0.1f : 1.0f;
  poly.color.a = 1.0f;
  for (const Vec2& v : r.polygon) poly.points.push_back(point(v, 0.05));
  if (!r.polygon.empty()) poly.points.push_back(point(r.polygon.front(), 0.05));
  a.markers.push_back(poly);
  // The heading wedge as a fan from the most likely point, 1.5 m long.
  auto wedge = marker("heading_wedge", visualization_msgs::Marker::TRIANGLE_LIST);
  wedge.scale.x = wedge.scale.y = wedge.scale.z = 1.0;
  wedge.color.r = 1.0f;
  wedge.color.g = 0.6f;
  wedge.color.b = 0.1f;
  wedge.color.a = 0.35f;
  const int n = 12;
  const double lo = r.heading - r.cw, hi = r.heading + r.ccw;
  for (int i = 0; i < n; ++i) {
    const double a0 = lo + (hi - lo) * i / n, a1 = lo + (hi - lo) * (i + 1) / n;
    wedge.points.push_back(point(Vec2(bx, by), 0.06));
    wedge.points.push_back(point(Vec2(bx + 1.5 * std::cos(a0), by + 1.5 * std::sin(a0)), 0.06));
    wedge.points.push_back(point(Vec2(bx + 1.5 * std::cos(a1), by + 1.5 * std::sin(a1)), 0.06));
  }
  a.markers.push_back(wedge);
  auto arrow = marker("most_likely_pose", visualization_msgs::Marker::ARROW);
  arrow.pose.position = point(Vec2(bx, by), 0.08);
  arrow.pose.orientation = quaternion(byaw);
  arrow.scale.x = 0.8;
  arrow.scale.y = arrow.scale.z = 0.08;
  arrow.color.r = 1.0f;
  arrow.color.g = 0.3f;
  arrow.color.b = 0.1f;
  arrow.color.a = 1.0f;
  a.markers.push_back(arrow);
  marker_pub_.publish(a);
}

// The state a respawned manager needs, under ~state: the map (flushed: the piece under way is
// in it) in a SpatialUncertaintyMap message with its own centre and wedge, and beside it the
// filter's state and covariance, the last encoder report and the counters. A landmark's run of
// rejections is kept as its name repeated (up to suspect_after times).
namespace {
const char* const kReportFields[] = {"t", "x", "y", "yaw", "rx", "ry", "ryaw", "v", "w"};
}  // namespace

void UncertaintyManager::keep(const OdomPose& now, const PoseRegion& r) {
  if (cfg_.memory_period <= 0 || now.t < kept_at_ + cfg_.memory_period - 1e-6) return;
  kept_at_ = now.t;
  aura_msgs::SpatialUncertaintyMap m;
  m.header.stamp = ros::Time(now.t);
  m.header.frame_id = cfg_.map_frame;
  for (const Vec2& v : r.polygon) m.polygon.push_back(point(v));
  m.center = point(r.center);
  m.heading = r.heading;
  m.cw_limit = r.cw;
  m.ccw_limit = r.ccw;
  m.k_sigma = cfg_.k_sigma;
  m.terrain = terrain_;
  m.lost = lost_;
  m.fixes = fixes_;
  m.rejections = rejections_;
  m.lost_events = lost_events_;
  for (const auto& kv : rejected_run_)
    for (int i = 0; i < std::min(kv.second, cfg_.suspect_after); ++i) m.suspect_landmarks.push_back(kv.first);
  const double report[] = {now.t, now.x, now.y, now.yaw, now.rx, now.ry, now.ryaw, now.v, now.w};
  std::vector<std::pair<std::string, double>> extra;
  for (int i = 0; i < 9; ++i) extra.emplace_back(kReportFields[i], report[i]);
  for (int i = 0; i < 5; ++i) {
    extra.emplace_back("mean" + std::to_string(i), filter_.mean()(i));
    for (int j = 0; j < 5; ++j) extra.emplace_back("cov" + std::to_string(5 * i + j), filter_.covariance()(i, j));
  }
  extra.emplace_back("missed_run", missed_run_);
  extra.emplace_back("moving", moving_ ? 1.0 : 0.0);
  extra.emplace_back("frames_done_until", frames_done_until_);
  memory_.keep("state", m, extra);
}

bool UncertaintyManager::restore() {
  std::vector<std::pair<std::string, double>> extra;
  for (const char* f : kReportFields) extra.emplace_back(f, NAN);
  for (int i = 0; i < 5; ++i) {
    extra.emplace_back("mean" + std::to_string(i), NAN);
    for (int j = 0; j < 5; ++j) extra.emplace_back("cov" + std::to_string(5 * i + j), NAN);
  }
  for (const char* f : {"missed_run", "moving", "frames_done_until"}) extra.emplace_back(f, NAN);
  const auto m = memory_.kept<aura_msgs::SpatialUncertaintyMap>("state", &extra);
  if (!m) return false;
  std::map<std::string, double> v(extra.begin(), extra.end());
  for (const auto& kv : v)
    if (!std::isfinite(kv.second) || m->polygon.empty()) {
      ROS_WARN("uncertainty_manager: the kept state lacks '%s'; starting afresh", kv.first.c_str());
      memory_.forget("state");
      return false;
    }
  PoseRegion r;
  for (const auto& p : m->polygon) r.polygon.emplace_back(p.x, p.y);
  r.center = Vec2(m->center.x, m->center.y);
  r.heading = m->heading;
  r.cw = m->cw_limit;
  r.ccw = m->ccw_limit;
  sum_->reset(r);
  PoseFilter::State x;
  PoseFilter::Cov P;
  for (int i = 0; i < 5; ++i) {
    x(i) = v["mean" + std::to_string(i)];
    for (int j = 0; j < 5; ++j) P(i, j) = v["cov" + std::to_string(5 * i + j)];
  }
  filter_.restore(x, P);
  last_ = OdomPose{v["t"], v["x"], v["y"], v["yaw"], v["rx"], v["ry"], v["ryaw"], v["v"], v["w"]};
  history_.assign(1, last_);
  have_odom_ = initialized_ = resumed_ = true;
  moving_ = v["moving"] > 0.5;
  terrain_ = m->terrain;
  lost_ = m->lost;
  fixes_ = m->fixes;
  rejections_ = m->rejections;
  lost_events_ = m->lost_events;
  missed_run_ = static_cast<int>(v["missed_run"]);
  frames_done_until_ = v["frames_done_until"];
  for (const auto& name : m->suspect_landmarks) ++rejected_run_[name];
  // The map's odometry goes on from the kept report.
  sum_->advance(last_.x, last_.y, last_.yaw, moving_, default_stats_);
  known_since_ = kept_at_ = last_.t;
  ROS_WARN("uncertainty_manager: respawned; taking up the state kept at t=%.1f s: map of %.2f m^2, pose (%.2f, %.2f) "
           "m, %.1f deg%s", last_.t, sum_->area(), filter_.x(), filter_.y(), filter_.heading() / kDeg,
           lost_ ? ", lost" : "");
  return true;
}

}  // namespace uncertainty
}  // namespace aura
