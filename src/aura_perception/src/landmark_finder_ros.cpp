#include "aura_perception/landmark_finder_ros.h"

#include <aura_cartographer/geometry.h>
#include <aura_cartographer/meadow_map_msg.h>
#include <aura_msgs/LandmarkIdentifications.h>
#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/Header.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace aura {
namespace vision {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kPostWidth = 1.0;  // m: obstacles narrower across are posts, hydrants, benches

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

uncertainty::PoseRegion regionOf(const aura_msgs::SpatialUncertaintyMap& m) {
  uncertainty::PoseRegion r;
  for (const auto& p : m.polygon) r.polygon.emplace_back(p.x, p.y);
  r.center = Vec2(m.center.x, m.center.y);
  r.heading = m.heading;
  r.cw = m.cw_limit;
  r.ccw = m.ccw_limit;
  return r;
}

}  // namespace

void LandmarkFinderConfig::loadRosParam(const ros::NodeHandle& pnh) {
  FinderParams& f = finder;
  pnh.param("window_margin", f.window_margin, f.window_margin);
  pnh.param("refuse_repeated_frames", refuse_repeated, refuse_repeated);
  pnh.param("lost_margin_scale", f.lost_margin_scale, f.lost_margin_scale);
  pnh.param("pixel_tolerance", f.pixel_tolerance, f.pixel_tolerance);
  pnh.param("ltm_tolerance", f.ltm_tolerance, f.ltm_tolerance);
  pnh.param("end_shortfall", f.end_shortfall, f.end_shortfall);
  double deg = f.bucket_width / kDeg;
  pnh.param("bucket_width_deg", deg, deg);
  f.bucket_width = deg * kDeg;
  deg = f.max_angle / kDeg;
  pnh.param("max_angle_deg", deg, deg);
  f.max_angle = deg * kDeg;
  pnh.param("min_length", f.min_length, f.min_length);
  pnh.param("min_visible_fraction", f.min_visible_fraction, f.min_visible_fraction);
  pnh.param("gate_sigmas", f.gate_sigmas, f.gate_sigmas);
  deg = f.max_gate / kDeg;
  pnh.param("max_gate_deg", deg, deg);
  f.max_gate = deg * kDeg;
  pnh.param("max_range", f.max_range, f.max_range);
  pnh.param("min_range", f.min_range, f.min_range);
  pnh.param("ground_range", f.ground_range, f.ground_range);
  pnh.param("miss_range", f.miss_range, f.miss_range);
  pnh.param("min_ground_length", f.min_ground_length, f.min_ground_length);
  pnh.param("rise", f.rise, f.rise);
  pnh.param("decay", f.decay, f.decay);
  pnh.param("magnitude_threshold", f.flf.magnitude_threshold, f.flf.magnitude_threshold);
  pnh.param("min_region_pixels", f.flf.min_region_pixels, f.flf.min_region_pixels);
  pnh.param("smooth_sigma", f.flf.smooth_sigma, f.flf.smooth_sigma);
  pnh.param("default_threshold", default_threshold, default_threshold);
  pnh.param("seek_all", seek_all, seek_all);
  pnh.param("lockstep", lockstep, lockstep);
  pnh.param("lockstep_input_timeout", input_timeout, input_timeout);
  pnh.param("robot_frame", robot_frame, robot_frame);
  pnh.param("camera_link", camera_link, camera_link);
  if (!(f.pixel_tolerance > 0) || !(f.end_shortfall >= 0) || !(f.max_range > f.min_range) || !(f.rise > 0 && f.rise <= 1) ||
      !(f.decay >= 0 && f.decay <= 1) || !(default_threshold >= 0 && default_threshold < 1))
    throw std::runtime_error("landmark_finder: need pixel_tolerance > 0, end_shortfall >= 0, max_range > min_range, rise in (0, 1], "
                             "decay in [0, 1], default_threshold in [0, 1)");
}

LandmarkFinder::LandmarkFinder(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), it_(nh), tf_listener_(tf_) {
  cfg_.loadRosParam(pnh);
  id_pub_ = nh.advertise<aura_msgs::LandmarkIdentifications>("aura/landmarks/identified", 20);
  ack_pub_ = nh.advertise<std_msgs::Header>("aura/landmarks/find_ack", 20);
  debug_pub_ = it_.advertise("aura/vision/debug_image", 2);
  map_sub_ = nh.subscribe("aura/meadow_map", 1, &LandmarkFinder::onMap, this);
  find_sub_ = nh.subscribe("aura/landmarks/find", 10, &LandmarkFinder::onFind, this, ros::TransportHints().tcpNoDelay());
  ros::SubscribeOptions so = ros::SubscribeOptions::create<aura_msgs::SpatialUncertaintyMap>(
      "aura/sum", 50, boost::bind(&LandmarkFinder::onSum, this, boost::placeholders::_1), ros::VoidPtr(), &sum_queue_);
  so.transport_hints = ros::TransportHints().tcpNoDelay();
  sum_sub_ = nh.subscribe(so);
  camera_sub_ = it_.subscribeCamera("camera/image_raw", 10, &LandmarkFinder::onFrame, this,
                                    image_transport::TransportHints("raw", ros::TransportHints().tcpNoDelay()));
  if (cfg_.lockstep) {
    // Held from t = 0 until the camera, the map and LTM are connected, then to the next frame's
    // instant past the last frame processed: no frame goes unprocessed, and the simulation
    // standing at a frame's instant waits for it, so that the system at rest at t has taken
    // every frame up to t (a node killed then has done its part of t in every run).
    double period = 0.5;
    ros::NodeHandle().getParam("drv_sim/camera_period", period);
    std::string name;
    pnh.param<std::string>("lockstep_client", name, "landmark_finder");
    hold_.start(nh,
                [this] {
                  return camera_sub_.getNumPublishers() > 0 && sum_sub_.getNumPublishers() > 0 && map_ &&
                         hold_.subscribersConnected();
                },
                name, period + perception::LockstepHold::kWithinStep);
  }
}

void LandmarkFinder::onMap(const aura_msgs::MeadowMap::ConstPtr& m) {
  map_ = ltm::fromMsg(*m).second;
  if (find_) instantiate(*find_);
}

void LandmarkFinder::onSum(const aura_msgs::SpatialUncertaintyMap::ConstPtr& m) {
  if (!wait_sum_ && m->header.stamp > gave_up_on_) {
    // The uncertainty manager speaks again (it came back): frames wait for its maps again.
    ROS_WARN("landmark_finder: spatial uncertainty maps come again (t=%.3f s); frames wait for them", m->header.stamp.toSec());
    wait_sum_ = true;
  }
  sums_.push_back(m);
  if (sums_.size() > 64) sums_.erase(sums_.begin());
}

void LandmarkFinder::onFind(const ros::MessageEvent<aura_msgs::FindLandmarks const>& ev) {
  const auto& m = ev.getConstMessage();
  std_msgs::Header ack;
  ack.seq = m->header.seq;
  ack.stamp = m->header.stamp;
  ack.frame_id = ev.getPublisherName();
  ack_pub_.publish(ack);
  pending_find_ = m;
}

// The SIs of a command; an SI the command keeps keeps its activation and tracking.
void LandmarkFinder::instantiate(const aura_msgs::FindLandmarks& f) {
  if (!map_) return;
  std::vector<FindLandmarkSI> next;
  for (const auto& si : f.sis) {
    auto lm = std::find_if(map_->landmarks.begin(), map_->landmarks.end(),
                           [&](const ltm::Landmark& l) { return l.name == si.landmark; });
    if (lm == map_->landmarks.end() || lm->uncertaintyClass() == 0) {
      ROS_WARN_THROTTLE(10, "landmark_finder: SI %s: no recognizable landmark '%s' in LTM", si.id.c_str(),
                        si.landmark.c_str());
      continue;
    }
    auto old = std::find_if(sis_.begin(), sis_.end(), [&](const FindLandmarkSI& s) { return s.id() == si.id; });
    if (old != sis_.end() && old->landmark().name == si.landmark) {
      next.push_back(*old);
    } else {
      next.emplace_back(si.id, *lm, si.certainty_threshold > 0 ? si.certainty_threshold : cfg_.default_threshold);
    }
    next.back().setCriteria(si.min_range, si.max_range, si.has_view_heading, si.view_heading_min, si.view_heading_max);
  }
  sis_ = std::move(next);
}

bool LandmarkFinder::mount(CameraMount* m) {
  if (mount_) {
    *m = *mount_;
    return true;
  }
  try {
    const auto t = tf_.lookupTransform(cfg_.robot_frame, cfg_.camera_link, ros::Time(0));
    CameraMount c;
    c.position = Vec3(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
    const auto& q = t.transform.rotation;
    tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(c.roll, c.pitch, c.yaw);
    mount_ = c;
    *m = c;
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5, "landmark_finder: no camera mount (%s -> %s): %s", cfg_.robot_frame.c_str(),
                      cfg_.camera_link.c_str(), e.what());
    return false;
  }
}

// The map of the frame's instant: in lockstep the uncertainty manager publishes one every
// odometry tick, the frame's among them; otherwise the latest one not after it.
aura_msgs::SpatialUncertaintyMap::ConstPtr LandmarkFinder::sumAt(const ros::Time& t) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(cfg_.input_timeout);
  while (ros::ok()) {
    sum_queue_.callAvailable();
    aura_msgs::SpatialUncertaintyMap::ConstPtr best;
    for (const auto& s : sums_)
      if (s->header.stamp <= t + ros::Duration(1e-6)) best = s;
    const bool fresh = best && std::fabs((best->header.stamp - t).toSec()) < 1e-6;
    if (!cfg_.lockstep || !wait_sum_ || fresh) return best;
    if (ros::WallTime::now() > give_up) {
      ROS_WARN("landmark_finder: no spatial uncertainty map for the frame of %.3f s after %.1f s; frames no longer "
               "wait for it until one newer comes", t.toSec(), cfg_.input_timeout);
      wait_sum_ = false;
      gave_up_on_ = t;
      return best;
    }
    sum_queue_.callAvailable(ros::WallDuration(0.0005));  // until the next map comes
  }
  return nullptr;
}

// Two sightings rest on the same image line (midpoints within 2 px, directions within 3 deg).
bool LandmarkFinder::shareLine(const Sighting& a, const Sighting& b) {
  for (const Line& p : a.lines)
    for (const Line& q : b.lines)
      if ((0.5 * (p.p1 + p.p2) - 0.5 * (q.p1 + q.p2)).norm() < 2.0 &&
          std::fabs(std::remainder(p.direction - q.direction, kPi)) < 3.0 * kDeg)
        return true;
  return false;
}

bool LandmarkFinder::occluded(const Vec2& from, const Vec2& to, double min_width) const {
  if (!map_) return false;
  for (const auto& o : map_->obstacles) {
    const auto& p = o.polygon;
    if (min_width > 0) {
      double across = 0.0;
      for (const Vec2& a : p)
        for (const Vec2& b : p) across = std::max(across, (a - b).norm());
      if (across < min_width) continue;
    }
    // The landmark's own obstacle: a corner of it, or the post the landmark stands inside.
    bool own = geom::strictlyInside(to, p);
    for (const Vec2& v : p) own = own || (v - to).norm() < 0.05;
    for (size_t i = 0; i < p.size() && !own; ++i)
      if (segmentsCross(from, to, p[i], p[(i + 1) % p.size()])) return true;
  }
  return false;
}

void LandmarkFinder::onFrame(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info) {
  aura_msgs::LandmarkIdentifications out;
  out.header.stamp = image->header.stamp;
  out.header.frame_id = cfg_.robot_frame;
  const auto sum = sumAt(image->header.stamp);
  if (pending_find_ && pending_find_ != find_ && pending_find_->header.stamp <= image->header.stamp) {
    find_ = pending_find_;
    instantiate(*find_);
  }
  if (cfg_.seek_all && !find_ && map_ && sis_.empty()) {
    for (const auto& l : map_->landmarks)
      if (l.uncertaintyClass() > 0) sis_.emplace_back("seek_" + l.name, l, cfg_.default_threshold);
  }
  CameraMount m;
  cv_bridge::CvImageConstPtr cv;
  try {
    cv = cv_bridge::toCvShare(image, sensor_msgs::image_encodings::MONO8);
  } catch (const cv_bridge::Exception& e) {
    ROS_WARN_THROTTLE(5, "landmark_finder: frame dropped: %s", e.what());
  }
  bool repeated = false;
  if (cv) {
    repeated = cfg_.refuse_repeated && !previous_.empty() && previous_.size() == cv->image.size() && cv::norm(previous_, cv->image, cv::NORM_INF) == 0;
    previous_ = cv->image.clone();
    if (repeated && ++frozen_frames_ % 20 == 1)
      ROS_WARN("landmark_finder: the frame of t=%.2f s repeats the one before bit for bit (a frozen camera?): nothing is "
               "identified in it, and what was searched for counts as missed (%u such frames so far)",
               image->header.stamp.toSec(), frozen_frames_);
  }
  std::vector<Sighting> seen;
  if (sum && map_ && cv && mount(&m) && info->K[0] > 0) {
    Intrinsics k;
    k.width = static_cast<int>(info->width);
    k.height = static_cast<int>(info->height);
    k.fx = info->K[0];
    k.cx = info->K[2];
    k.fy = info->K[4];
    k.cy = info->K[5];
    FrameContext fc;
    fc.image = cv->image;
    fc.sum = regionOf(*sum);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) fc.covariance(i, j) = sum->covariance[3 * i + j];
    fc.intrinsics = k;
    fc.mount = m;
    fc.widened = sum->lost;
    // The vertical landmarks whose lines may be in the frame: those not behind a building from the
    // map's centre, however far (a far building's corner still makes a line). A post hides a far
    // line over its own width only, and a post moved since the map was made hides nothing.
    for (const auto& l : map_->landmarks)
      if (l.segment.empty() && l.uncertaintyClass() > 0 && !occluded(fc.sum.center, l.position, kPostWidth))
        fc.verticals.push_back(l.position);
    out.widened = sum->lost;
    // A landmark newly suspect is discovered afresh, once: it stays suspect until the map takes
    // one of its identifications again, which it could not if it never grew out of discovery.
    const std::set<std::string> suspect(sum->suspect_landmarks.begin(), sum->suspect_landmarks.end());
    for (FindLandmarkSI& si : sis_) {
      if (suspect.count(si.landmark().name) && !suspect_.count(si.landmark().name)) si.rediscover();
      Sighting s = si.look(fc, cfg_.finder, flf_, [this](const Vec2& a, const Vec2& b) { return occluded(a, b); });
      seen.push_back(std::move(s));
    }
    suspect_ = suspect;
    // One image line is one landmark's: a line two SIs claim identifies neither (ambiguous).
    for (size_t i = 0; i < seen.size(); ++i)
      for (size_t j = i + 1; j < seen.size(); ++j)
        if (seen[i].found && seen[j].found && shareLine(seen[i], seen[j])) {
          seen[i].identified = seen[j].identified = false;
        }
    if (repeated)
      for (Sighting& s : seen) {
        s.missed = s.missed || s.found;  // what it shows is not what is there now
        s.identified = s.rejected = false;
      }
    for (size_t n = 0; n < seen.size(); ++n) {
      const Sighting& s = seen[n];
      const FindLandmarkSI& si = sis_[n];
      if (s.active) out.active.push_back(si.landmark().name);
      if (s.searched) {
        out.searched.push_back(si.landmark().name);
        sensor_msgs::RegionOfInterest w;
        w.x_offset = static_cast<uint32_t>(std::max(0.0, std::floor(s.window.u0 + 0.5)));
        w.y_offset = static_cast<uint32_t>(std::max(0.0, std::floor(s.window.v0 + 0.5)));
        w.width = static_cast<uint32_t>(std::max(0.0, std::ceil(s.window.u1 + 0.5)) - w.x_offset);
        w.height = static_cast<uint32_t>(std::max(0.0, std::ceil(s.window.v1 + 0.5)) - w.y_offset);
        out.windows.push_back(w);
      }
      if (s.missed) out.missed.push_back(si.landmark().name);
      if (s.rejected) out.rejected.push_back(si.landmark().name);
      if (s.identified) {
        aura_msgs::LandmarkIdentification id;
        id.landmark = si.landmark().name;
        id.uncertainty_class = static_cast<uint8_t>(s.uncertainty_class);
        id.tracking = si.tracking();
        id.strength = s.strength;
        id.sensor.x = s.sensor.x();
        id.sensor.y = s.sensor.y();
        id.sensor.z = m.position.z();
        id.bearing = s.bearing;
        id.bearing_tolerance = s.bearing_tolerance;
        id.range_min = s.range_min;
        id.range_max = s.range_max;
        id.line_distance = s.line_distance;
        id.line_distance_tolerance = s.line_distance_tolerance;
        id.line_angle = s.line_angle;
        id.line_angle_tolerance = s.line_angle_tolerance;
        for (const Line& l : s.lines)
          for (double v : {l.p1.x(), l.p1.y(), l.p2.x(), l.p2.y()}) id.image_lines.push_back(static_cast<float>(v));
        out.identified.push_back(id);
      }
    }
  }
  id_pub_.publish(out);
  if (cfg_.lockstep) hold_.taken(image->header.stamp.toSec());
  if (cv && debug_pub_.getNumSubscribers() > 0) publishDebug(*image, cv->image, seen);
}

// The frame with each SI's window (green: identified, yellow: found, grey: searched in vain, red:
// missed), the FLF's lines in it (thin) and the lines of the identification (thick).
void LandmarkFinder::publishDebug(const sensor_msgs::Image& from, const cv::Mat& gray, const std::vector<Sighting>& seen) {
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  auto pt = [](const Vec2& p) { return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))); };
  for (const Sighting& s : seen) {
    if (!s.searched) continue;
    const cv::Scalar colour = s.identified ? cv::Scalar(0, 220, 0)
                              : s.found    ? cv::Scalar(0, 220, 220)
                              : s.missed   ? cv::Scalar(0, 0, 255)
                                           : cv::Scalar(160, 160, 160);
    cv::rectangle(bgr, pt(Vec2(s.window.u0, s.window.v0)), pt(Vec2(s.window.u1, s.window.v1)), colour, 1);
    for (const Line& l : s.candidates) cv::line(bgr, pt(l.p1), pt(l.p2), cv::Scalar(255, 200, 0), 1);
    for (const Line& l : s.lines) cv::line(bgr, pt(l.p1), pt(l.p2), cv::Scalar(255, 0, 255), 2);
  }
  std_msgs::Header h = from.header;
  debug_pub_.publish(cv_bridge::CvImage(h, sensor_msgs::image_encodings::BGR8, bgr).toImageMsg());
}

}  // namespace vision
}  // namespace aura
