// The find-landmark perceptual schema (Ch. VII §5, L3265-3395; digest ch3 §4.6-4.8): one SI per
// landmark the pilot chose for the leg. It hibernates until the robot may be within the
// landmark's activation criteria (L3284, digest G25), asks the Expecter for its window (L3315),
// runs the Fast Line Finder in it with buckets tuned to the lines the landmark must make
// (L2585), and turns what it finds into an identification relative to the robot: a bearing
// (Class I), a bearing and a range (Class II), or a ground line (Class III). Discovery is
// confirmed over several frames by the SI's activation level (L3331); once identified it tracks,
// posting every frame it sees the landmark again (L3335). ROS-free.
#pragma once

#include "aura_perception/camera_model.h"
#include "aura_perception/expecter.h"
#include "aura_perception/fast_line_finder.h"
#include "aura_perception/spatial_uncertainty_map.h"

#include <aura_cartographer/map_file.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace aura {
namespace vision {

struct FinderParams {
  double window_margin = 12.0;       // px (processed image): room for the FLF around the expectation (Fig. 77)
  double lost_margin_scale = 2.0;    // windows this much wider when the robot is lost (L3257)
  double pixel_tolerance = 3.0;      // px: where a found line may lie from the true one (digest G9)
  double ltm_tolerance = 0.05;       // m: a landmark's position uncertainty in LTM (digest G10)
  double end_shortfall = 6.0;        // px: a found line may stop this far short of the landmark's end
  double bucket_width = 0.6981317;   // rad: 40 deg, "more than adequate" (L3739)
  double max_angle = 0.1745329;      // rad: a line may lean this much more than the map allows
  double min_length = 12.0;          // px: shorter lines are texture, not landmarks
  double min_visible_fraction = 0.4; // of the expected visible extent of the landmark (digest A12)
  double gate_sigmas = 3.0;          // a line farther than this many sigmas from the filter's prediction is not the landmark
  double max_gate = 0.1047198;       // rad: 6 deg; a post or corner predicted no better than this is not identified
  double max_range = 25.0;           // m: activation range when the landmark gives none
  double min_range = 1.0;            // m: nearer, the landmark fills the image
  double ground_range = 12.0;        // m: the farthest ground point a Class III line is read from
  double miss_range = 10.0;          // m: a landmark predicted in view nearer than this and not found is missed (L3257)
  double min_ground_length = 1.0;    // m: a Class III line must span this much ground
  double rise = 0.5;                 // activation += rise (1 - activation) per sighting
  double decay = 0.5;                // activation *= 1 - decay per frame searched in vain
  FlfParams flf;                     // thresholds; buckets are set per landmark
};

// What one frame told one SI.
struct Sighting {
  bool active = false;    // out of hibernation
  bool searched = false;  // active and its window in the image
  bool found = false;     // a consistent line (or pair, or ground line) in the window
  bool missed = false;    // searched, wholly expected in view and not found
  bool identified = false;  // found, with the activation past the threshold: posted
  // The landmark's lines were there, but where the map says the robot cannot see them from: the
  // identification contradicts the map and is refused (L3337: a landmark moved, or misidentified).
  bool rejected = false;
  // Lines were there, but which of them is the landmark's cannot be told (another landmark's
  // lines as near the prediction): neither found nor missed.
  bool ambiguous = false;
  ExpectedWindow window;
  std::vector<Line> lines;       // the lines the measurement uses
  std::vector<Line> candidates;  // every line of the FLF's run in the window
  // The measurement, relative to the robot (base_footprint) at the frame's instant.
  int uncertainty_class = 0;
  Vec2 sensor = Vec2::Zero();    // m: the optical centre in the robot frame
  double bearing = 0.0, bearing_tolerance = 0.0;   // rad
  double range_min = 0.0, range_max = 0.0;          // m, Class II; 0 when not measured
  double line_distance = 0.0, line_distance_tolerance = 0.0;  // m, Class III
  double line_angle = 0.0, line_angle_tolerance = 0.0;        // rad, Class III
  double strength = 0.0;
};

// The geometry the SI must see: the landmark's 3-D extent for the Expecter.
LandmarkExtent extentOf(const ltm::Landmark& lm);

// What every SI looks at in one frame.
struct FrameContext {
  cv::Mat image;                  // the processed frame, CV_8UC1
  uncertainty::PoseRegion sum;    // the spatial uncertainty map at its instant
  // The most likely pose's covariance (x, y, heading; m, rad) when a filter gives one (beyond
  // the text): a line too far from the prediction is then not the landmark. Zero: none.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Intrinsics intrinsics;
  CameraMount mount;
  bool widened = false;           // the robot is lost: wider windows (L3257)
  // Where LTM's vertical landmarks in sight stand (map, m): a line nearer another of them than the SI's
  // own prediction is theirs, not the SI's landmark.
  std::vector<Vec2> verticals;
};

class FindLandmarkSI {
 public:
  FindLandmarkSI(std::string id, ltm::Landmark landmark, double certainty_threshold);

  // Activation criteria (L3284): distance from the robot and acceptable headings; 0 / false for
  // the finder's defaults.
  void setCriteria(double min_range, double max_range, bool has_heading, double heading_lo, double heading_hi);

  // One frame. `occluded(from, to)` says whether LTM's obstacles hide `to` from `from` (map).
  template <class Occluded>
  Sighting look(const FrameContext& f, const FinderParams& p, FastLineFinder& flf, Occluded occluded);

  // The landmark's identifications kept contradicting the map: discover it afresh (L3337).
  void rediscover();

  const std::string& id() const { return id_; }
  const ltm::Landmark& landmark() const { return lm_; }
  double activation() const { return activation_; }
  bool tracking() const { return tracking_; }

 private:
  bool mayActivate(const uncertainty::PoseRegion& sum, const FinderParams& p) const;
  Sighting lookActive(const FrameContext& f, bool in_sight, const FinderParams& p, FastLineFinder& flf);
  bool measureVertical(const PinholeCamera& cam, const FrameContext& f, const FinderParams& p, Sighting* s) const;
  bool measureGround(const PinholeCamera& cam, const FrameContext& f, const FinderParams& p, Sighting* s) const;

  std::string id_;
  ltm::Landmark lm_;
  double threshold_;
  double min_range_ = 0.0, max_range_ = 0.0;
  bool has_heading_ = false;
  double heading_lo_ = 0.0, heading_hi_ = 0.0;
  double activation_ = 0.0;
  bool tracking_ = false;
};

template <class Occluded>
Sighting FindLandmarkSI::look(const FrameContext& f, const FinderParams& p, FastLineFinder& flf, Occluded occluded) {
  if (!mayActivate(f.sum, p)) {
    activation_ = 0.0;
    tracking_ = false;
    return Sighting();
  }
  // A ground line is seen where it runs by; a post or corner may stand behind a building.
  const bool in_sight = lm_.segment.size() == 2 || !occluded(f.sum.center, lm_.position);
  return lookActive(f, in_sight, p, flf);
}

}  // namespace vision
}  // namespace aura
