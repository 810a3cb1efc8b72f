// The Fast Line Finder (FLF) of Kahn, Kitchen and Riseman, after the line extractor of Burns,
// Hanson and Riseman (Ch. VI §2.1, L2581; outline in Appendix C, L4494-L4533; the text's "[64]"
// is bibliography entry [61], digest ch6 A30). ROS-free, OpenCV for the image type only.
//
// Pixels are grouped by gradient *orientation*: every pixel whose gradient magnitude passes the
// threshold gets the label of the orientation bucket that holds its gradient direction, adjacent
// pixels with identical labels form a line-support region, and one straight line is fitted to
// each region (L2581). The magnitude only lets pixels in or out; it does not shape the lines
// (L2581, L3739). The caller chooses the buckets (number, centres, widths), the window and the
// filters: the "action-oriented" controls of L2587.
//
// Frames and units: pixels, u (x) right, v (y) down, origin at the top-left pixel, pixel centres
// at integer coordinates (as camera_model.h). Angles in radians in that frame, so a positive
// angle turns from +u towards +v (clockwise on the screen). Gradient magnitude in grey levels
// per pixel (the 3x3 Sobel response divided by 8, so a linear ramp of slope s reads s).
//
// Polarity: a Line's `direction` runs from p1 to p2 with the brighter side on the right of the
// displayed image; its gradient then points along direction + pi/2.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace aura {
namespace vision {

// One orientation bucket: the gradient directions within half_width of center (rad, image
// frame). With FlfParams::fold_polarity the comparison is made modulo pi.
struct Bucket {
  double center = 0.0;
  double half_width = 0.0;
};

// `count` equal buckets tiling the full circle (or the half circle when fold_polarity), the
// first centred on direction 0. The default set is 8 x 45 deg keeping polarity (digest A3;
// Burns' coarse partition, L2581 "coarse quantization buckets").
std::vector<Bucket> defaultBuckets(int count = 8, bool fold_polarity = false);

// Buckets tuned to an expected image line of direction `line_direction` (Line::direction
// convention): the gradient is perpendicular to the line (L2585 "centered on the anticipated
// orientation of a road edge"). One bucket of full width `width` centred on
// line_direction + pi/2, and with both_polarities a second one on the opposite gradient. The
// text's path runs used a 40 deg range (L3739, kTunedBucketWidth).
std::vector<Bucket> bucketsForLine(double line_direction, double width, bool both_polarities);

// L3739: "a 40 degree range for line orientation proved more than adequate".
constexpr double kTunedBucketWidth_deg = 40.0;
constexpr double kTunedBucketWidth = kTunedBucketWidth_deg * 3.14159265358979323846 / 180.0;  // rad

// The 3x3 Sobel response to a full black-to-white step, in the units above (4 * 255 / 8).
constexpr double kFullStepMagnitude = 127.5;

struct FlfParams {
  // Orientation buckets (L2581: caller-specified number, centres and widths). A pixel takes the
  // first bucket that holds its direction; directions in no bucket are not of interest and are
  // ignored (L4502-L4503). At most 254 buckets.
  std::vector<Bucket> buckets = defaultBuckets();
  // Compare gradient directions modulo pi (both polarities in one bucket). Beyond the text
  // (digest A3 option).
  bool fold_polarity = false;
  // Pre-run filters (L2587). Pixels whose gradient magnitude does not exceed this are ignored
  // (L4500). The text gives no value; digest A2: 5% of the full-step response.
  double magnitude_threshold = 0.05 * kFullStepMagnitude;
  // Regions with fewer pixels are "insignificant" (L4509). Digest A4: 10 pixels at 256x256.
  int min_region_pixels = 10;
  // Lines shorter than this are not output (L2587 "length"; digest A5: 10 px).
  double min_length = 10.0;
  // Lines whose dispersion (sqrt of the smaller scatter eigenvalue, digest A5) exceeds this
  // are not output (L2587 "dispersion").
  double max_dispersion = std::numeric_limits<double>::infinity();
  // Lines whose mean gradient magnitude is below this are not output (L2587 "gradient
  // magnitude", Fig. 56d "lines of high gradient magnitude", L2636).
  double min_mean_magnitude = 0.0;
  // Gaussian pre-smoothing sigma in pixels, 0 = none. Beyond the text (digest A1; the text's
  // "smoothing ... may help" for the gravel path, digest §2.5).
  double smooth_sigma = 0.0;
  // Weight the scatter matrix by gradient magnitude. Beyond the text (digest A6); unweighted by
  // default.
  bool magnitude_weighted = false;
  // Keep a region-labelled image of the output lines (L4519 "If desired, build a region
  // labeled image"), see FastLineFinder::regionLabels().
  bool build_region_image = false;
};

// One fitted line and the statistics stored with it (L2587: statistics "stored with the
// endpoint data" make the secondary filtering possible).
struct Line {
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();        // endpoints, full-image pixels
  Eigen::Vector2d p2 = Eigen::Vector2d::Zero();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // the "anchor" (L4527)
  double length = 0.0;              // px, |p2 - p1|
  double direction = 0.0;           // rad, of p2 - p1, bright side on the right
  double gradient_direction = 0.0;  // rad, of the region's summed gradient vector
  double mean_magnitude = 0.0;      // grey levels per px
  double dispersion = 0.0;          // px, sqrt of the smaller scatter eigenvalue
  int pixels = 0;                   // region size
  int bucket = 0;                   // index into FlfParams::buckets

  // Landmark strength "measured by length and gradient magnitude" (L3387): their product.
  double strength() const { return length * mean_magnitude; }
};

// The secondary filter over stored line statistics, applied after a run (L2587), including the
// path-edge tests of L2610: closeness in orientation to an expected line and distance from it.
struct LineFilter {
  double min_length = 0.0;                                          // px
  double max_dispersion = std::numeric_limits<double>::infinity();  // px
  double min_mean_magnitude = 0.0;                                  // grey levels per px
  double min_strength = 0.0;                                        // px * grey levels per px
  int min_pixels = 0;
  // Expected image line (L2610), used when use_expected: a point on it and its direction.
  bool use_expected = false;
  Eigen::Vector2d expected_point = Eigen::Vector2d::Zero();
  double expected_direction = 0.0;  // rad, Line::direction convention
  bool both_polarities = true;      // compare directions modulo pi
  double max_angle = 3.14159265358979323846;                        // rad
  double max_distance = std::numeric_limits<double>::infinity();    // px, both endpoints
};

bool passes(const Line& line, const LineFilter& filter);
std::vector<Line> filterLines(const std::vector<Line>& lines, const LineFilter& filter);

// The FLF with its scratch buffers, so that repeated runs on frames of one size allocate
// nothing. Not thread-safe; one finder per thread.
class FastLineFinder {
 public:
  // Lines of the 8-bit grey image `gray8` (CV_8UC1) found inside `window` (clipped to the
  // image; L2587 "scope the image"), in full-image coordinates, in the raster order of each
  // region's first pixel. Gradients are taken from the full image, so a line does not depend on
  // where the window sits as long as its region lies inside. The one-pixel image border, where
  // the 3x3 mask does not fit, is never labelled (beyond the text).
  void find(const cv::Mat& gray8, const cv::Rect& window, const FlfParams& params,
            std::vector<Line>& lines);
  std::vector<Line> find(const cv::Mat& gray8, const cv::Rect& window, const FlfParams& params);

  // The last run's images over its window (views of internal buffers, valid until the next
  // run). bucketLabels: CV_8U bucket index per pixel, kIgnoreLabel for ignored pixels (L4503).
  // regionLabels: CV_32S, k > 0 for pixels of output line k - 1, 0 elsewhere; empty unless
  // FlfParams::build_region_image.
  cv::Mat bucketLabels() const;
  cv::Mat regionLabels() const;
  cv::Rect window() const { return window_; }

  static constexpr std::uint8_t kIgnoreLabel = 255;

 private:
  struct Sums {
    double w = 0, wx = 0, wy = 0, wxx = 0, wxy = 0, wyy = 0;  // scatter sums (weighted or not)
    double magnitude = 0, gx = 0, gy = 0;                      // gradient sums
    int n = 0;
    int bucket = 0;
  };
  struct Fit {
    Eigen::Vector2d centroid, dir;
    double t_min, t_max, dispersion;
    bool keep;  // passed the dispersion and magnitude filters
  };

  void prepareBuffers(const cv::Mat& gray8, const FlfParams& params);
  void buildLut(const FlfParams& params);
  void smooth(const cv::Mat& gray8, double sigma);
  void labelBuckets(const cv::Mat& source, const FlfParams& params);
  void labelFragments();
  void resolveRegions(int min_region_pixels);
  void accumulate(const FlfParams& params);
  void fitLines(const FlfParams& params, std::vector<Line>& lines);
  void writeRegionImage();
  int findRoot(int f);

  cv::Rect window_;
  cv::Mat smoothed_;                      // full-image buffer, only the window's ring is written
  std::vector<float> kernel_, rows_;      // Gaussian weights, horizontally smoothed rows
  std::vector<std::uint8_t> lut_;         // quantized gradient direction -> bucket label
  std::vector<Bucket> lut_buckets_;       // the buckets lut_ was built for
  bool lut_fold_ = false;
  std::vector<std::uint8_t> bucket_;      // per window pixel
  std::vector<std::int16_t> gx_, gy_;     // Sobel responses, raw
  std::vector<std::int32_t> label_;       // fragment label, then region label (1-based), 0 none
  std::vector<std::int32_t> parent_;      // the fragment equivalence list (L4505)
  std::vector<std::int32_t> count_;       // pixels per fragment, then per root
  std::vector<std::int32_t> region_of_;   // fragment -> region index, -1 insignificant
  std::vector<Sums> sums_;
  std::vector<Fit> fits_;
  std::vector<Eigen::Vector2d> centre_dir_;  // unit vector of each bucket centre
  std::vector<std::int32_t> line_of_;     // region index -> output line index, -1 filtered
  int fragments_ = 0;
  bool region_image_ = false;
};

// Convenience: one run with a fresh finder (allocates; hold a FastLineFinder for repeated runs).
std::vector<Line> findLines(const cv::Mat& gray8, const cv::Rect& window, const FlfParams& params);
std::vector<Line> findLines(const cv::Mat& gray8, const FlfParams& params);

}  // namespace vision
}  // namespace aura
