#include "aura_perception/fast_line_finder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace aura {
namespace vision {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// Resolution of the direction look-up table (L2581: "a look-up table" on a pipeline
// processor): 4096 bins over the circle, 0.088 deg each, so bucket edges fall within 0.05 deg
// of where the caller put them. Beyond the text.
constexpr int kAngleBins = 4096;
constexpr std::size_t kMaxBuckets = FastLineFinder::kIgnoreLabel - 1;
// The raw 3x3 Sobel response over 8 is the intensity slope in grey levels per pixel.
constexpr double kSobelScale = 8.0;

double wrapPi(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

// |a - b| on the circle, or on the half circle (both polarities alike) when fold.
double angleDistance(double a, double b, bool fold) {
  return fold ? 0.5 * std::fabs(wrapPi(2.0 * (a - b))) : std::fabs(wrapPi(a - b));
}

// The direction of (gx, gy), image frame, quantized to kAngleBins bins over [0, 2 pi). The
// arctangent on [0, 1] is Abramowitz and Stegun 4.4.49 (error below 1e-5 rad), far finer than
// a bin.
inline int angleBin(int gx, int gy) {
  constexpr float kHalfPi = static_cast<float>(0.5 * kPi);
  constexpr float kPiF = static_cast<float>(kPi);
  constexpr float kBinsPerRad = static_cast<float>(kAngleBins / kTwoPi);
  const float ax = static_cast<float>(std::abs(gx));
  const float ay = static_cast<float>(std::abs(gy));
  const bool steep = ay > ax;
  const float r = steep ? ax / ay : ay / ax;
  const float r2 = r * r;
  float a = r * (0.9998660f +
                 r2 * (-0.3302995f + r2 * (0.1801410f + r2 * (-0.0851330f + r2 * 0.0208351f))));
  if (steep) a = kHalfPi - a;
  if (gx < 0) a = kPiF - a;
  if (gy < 0) a = 2.0f * kPiF - a;
  return static_cast<int>(a * kBinsPerRad) & (kAngleBins - 1);
}

bool sameBuckets(const std::vector<Bucket>& a, const std::vector<Bucket>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].center != b[k].center || a[k].half_width != b[k].half_width) return false;
  return true;
}

}  // namespace

std::vector<Bucket> defaultBuckets(int count, bool fold_polarity) {
  if (count < 1) throw std::invalid_argument("defaultBuckets: count must be positive");
  const double width = (fold_polarity ? kPi : kTwoPi) / count;
  std::vector<Bucket> buckets(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) buckets[static_cast<std::size_t>(k)] = {wrapPi(k * width), 0.5 * width};
  return buckets;
}

std::vector<Bucket> bucketsForLine(double line_direction, double width, bool both_polarities) {
  // The gradient is perpendicular to the line, on its bright (right-hand) side.
  const double gradient = wrapPi(line_direction + 0.5 * kPi);
  std::vector<Bucket> buckets{{gradient, 0.5 * width}};
  if (both_polarities) buckets.push_back({wrapPi(gradient + kPi), 0.5 * width});
  return buckets;
}

bool passes(const Line& line, const LineFilter& f) {
  if (line.length < f.min_length || line.dispersion > f.max_dispersion ||
      line.mean_magnitude < f.min_mean_magnitude || line.strength() < f.min_strength ||
      line.pixels < f.min_pixels)
    return false;
  if (!f.use_expected) return true;
  // L2610: "filtered based on their distance from the anticipated image line and the expected
  // orientation". Beyond the text: the distance test holds both endpoints to the band.
  if (angleDistance(line.direction, f.expected_direction, f.both_polarities) > f.max_angle)
    return false;
  const Eigen::Vector2d normal(-std::sin(f.expected_direction), std::cos(f.expected_direction));
  return std::fabs((line.p1 - f.expected_point).dot(normal)) <= f.max_distance &&
         std::fabs((line.p2 - f.expected_point).dot(normal)) <= f.max_distance;
}

std::vector<Line> filterLines(const std::vector<Line>& lines, const LineFilter& filter) {
  std::vector<Line> kept;
  for (const Line& line : lines)
    if (passes(line, filter)) kept.push_back(line);
  return kept;
}

std::vector<Line> FastLineFinder::find(const cv::Mat& gray8, const cv::Rect& window,
                                       const FlfParams& params) {
  std::vector<Line> lines;
  find(gray8, window, params, lines);
  return lines;
}

void FastLineFinder::find(const cv::Mat& gray8, const cv::Rect& window, const FlfParams& params,
                          std::vector<Line>& lines) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("FastLineFinder: image must be CV_8UC1");
  if (params.buckets.size() > kMaxBuckets)
    throw std::invalid_argument("FastLineFinder: at most 254 buckets");
  lines.clear();
  region_image_ = false;
  window_ = window & cv::Rect(0, 0, gray8.cols, gray8.rows);
  if (window_.area() <= 0) {
    window_ = cv::Rect();
    return;
  }
  buildLut(params);
  prepareBuffers(gray8, params);
  labelBuckets(params.smooth_sigma > 0.0 ? smoothed_ : gray8, params);  // PASS 1, 1.1.1-1.1.3
  labelFragments();                                                      // 1.1.4
  resolveRegions(params.min_region_pixels);                              // 1.2
  accumulate(params);                                                    // PASS 2, 2.1
  fitLines(params, lines);                                               // 2.2
  if (params.build_region_image) writeRegionImage();
}

void FastLineFinder::buildLut(const FlfParams& params) {
  if (!lut_.empty() && lut_fold_ == params.fold_polarity && sameBuckets(lut_buckets_, params.buckets))
    return;
  lut_.assign(kAngleBins, kIgnoreLabel);
  for (int bin = 0; bin < kAngleBins; ++bin) {
    const double a = (bin + 0.5) * kTwoPi / kAngleBins;
    for (std::size_t k = 0; k < params.buckets.size(); ++k) {
      const Bucket& b = params.buckets[k];
      if (angleDistance(a, b.center, params.fold_polarity) <= b.half_width) {
        lut_[static_cast<std::size_t>(bin)] = static_cast<std::uint8_t>(k);
        break;  // the first bucket that holds the direction
      }
    }
  }
  lut_buckets_ = params.buckets;
  lut_fold_ = params.fold_polarity;
}

void FastLineFinder::prepareBuffers(const cv::Mat& gray8, const FlfParams& params) {
  const std::size_t n = static_cast<std::size_t>(window_.area());
  // resize() keeps capacity, so frames of one size allocate only on the first run.
  bucket_.resize(n);
  gx_.resize(n);
  gy_.resize(n);
  label_.resize(n);
  parent_.resize(n + 1);
  count_.resize(n + 1);
  region_of_.resize(n + 1);
  if (params.smooth_sigma > 0.0) smooth(gray8, params.smooth_sigma);
}

// Separable Gaussian (digest A1) over the window and the one-pixel ring the Sobel mask reads,
// image borders replicated. Each output pixel is the same sum in the same order whatever the
// window, so a line does not depend on where the window sits; cv::GaussianBlur on a view does
// not promise that (its result can differ from the full-image blur by a grey level).
void FastLineFinder::smooth(const cv::Mat& gray8, double sigma) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  kernel_.resize(static_cast<std::size_t>(2 * radius + 1));
  float total = 0.0f;
  for (int k = -radius; k <= radius; ++k)
    total += kernel_[static_cast<std::size_t>(k + radius)] =
        static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  for (float& k : kernel_) k /= total;
  smoothed_.create(gray8.size(), CV_8UC1);
  const cv::Rect ring = cv::Rect(window_.x - 1, window_.y - 1, window_.width + 2, window_.height + 2) &
                        cv::Rect(0, 0, gray8.cols, gray8.rows);
  const int rows = ring.height + 2 * radius, cols = ring.width;
  const std::size_t stride = static_cast<std::size_t>(cols);
  rows_.resize(static_cast<std::size_t>(rows) * stride);
  auto clamp = [](int i, int n) { return std::min(std::max(i, 0), n - 1); };
  for (int r = 0; r < rows; ++r) {  // horizontal pass over the ring's rows and radius more
    const std::uint8_t* src = gray8.ptr<std::uint8_t>(clamp(ring.y - radius + r, gray8.rows));
    float* dst = rows_.data() + static_cast<std::size_t>(r) * stride;
    for (int c = 0; c < cols; ++c) {
      float sum = 0.0f;
      for (int k = -radius; k <= radius; ++k)
        sum += kernel_[static_cast<std::size_t>(k + radius)] * src[clamp(ring.x + c + k, gray8.cols)];
      dst[c] = sum;
    }
  }
  for (int y = 0; y < ring.height; ++y) {  // vertical pass
    std::uint8_t* out = smoothed_.ptr<std::uint8_t>(ring.y + y) + ring.x;
    for (int c = 0; c < cols; ++c) {
      float sum = 0.0f;
      for (int k = 0; k <= 2 * radius; ++k)
        sum += kernel_[static_cast<std::size_t>(k)] * rows_[static_cast<std::size_t>(y + k) * stride + static_cast<std::size_t>(c)];
      out[c] = cv::saturate_cast<std::uint8_t>(sum);
    }
  }
}

// PASS 1, 1.1.1-1.1.3 (L4498-L4503): 3x3 Sobel gradient (digest A1), magnitude threshold,
// bucket label from the direction look-up table; everything else gets kIgnoreLabel.
void FastLineFinder::labelBuckets(const cv::Mat& source, const FlfParams& params) {
  const double scaled = std::max(0.0, params.magnitude_threshold) * kSobelScale;
  const double threshold2 = scaled * scaled;
  const int w = window_.width, x0 = window_.x;
  const int x_begin = std::max(x0, 1), x_end = std::min(x0 + w, source.cols - 1);
  for (int y = window_.y; y < window_.y + window_.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y - window_.y) * static_cast<std::size_t>(w);
    std::uint8_t* bucket = bucket_.data() + row;
    std::int16_t* gxs = gx_.data() + row;
    std::int16_t* gys = gy_.data() + row;
    std::fill(bucket, bucket + w, kIgnoreLabel);
    if (y == 0 || y == source.rows - 1) continue;  // the 3x3 mask does not fit
    const std::uint8_t* up = source.ptr<std::uint8_t>(y - 1);
    const std::uint8_t* mid = source.ptr<std::uint8_t>(y);
    const std::uint8_t* down = source.ptr<std::uint8_t>(y + 1);
    for (int x = x_begin; x < x_end; ++x) {
      const int gx = (up[x + 1] + 2 * mid[x + 1] + down[x + 1]) - (up[x - 1] + 2 * mid[x - 1] + down[x - 1]);
      const int gy = (down[x - 1] + 2 * down[x] + down[x + 1]) - (up[x - 1] + 2 * up[x] + up[x + 1]);
      if (static_cast<double>(gx * gx + gy * gy) <= threshold2) continue;
      bucket[x - x0] = lut_[static_cast<std::size_t>(angleBin(gx, gy))];
      gxs[x - x0] = static_cast<std::int16_t>(gx);
      gys[x - x0] = static_cast<std::int16_t>(gy);
    }
  }
}

int FastLineFinder::findRoot(int f) {
  while (parent_[static_cast<std::size_t>(f)] != f) {
    const std::size_t i = static_cast<std::size_t>(f);
    parent_[i] = parent_[static_cast<std::size_t>(parent_[i])];  // path halving
    f = parent_[i];
  }
  return f;
}

// PASS 1, 1.1.4 (L4505): one raster pass of 8-connected components (digest A4) over all bucket
// labels at once; pixels join only neighbours with the identical label, and label collisions
// go into the fragment equivalence list (parent_, union-find). Each root is the smallest
// fragment of its set, so regions come out in the raster order of their first pixel.
void FastLineFinder::labelFragments() {
  const int w = window_.width, h = window_.height;
  fragments_ = 0;
  auto unite = [this](int a, int b) {
    a = findRoot(a);
    b = findRoot(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const std::uint8_t b = bucket_[i];
      if (b == kIgnoreLabel) {
        label_[i] = 0;
        continue;
      }
      const std::size_t wz = static_cast<std::size_t>(w);
      // With the north neighbour in the same bucket, the west, north-west and north-east ones
      // (all adjacent to it) are already in its fragment set.
      int f = (y > 0 && bucket_[i - wz] == b) ? label_[i - wz] : 0;
      if (f == 0) {
        const int west = (x > 0 && bucket_[i - 1] == b) ? label_[i - 1] : 0;
        const int north_west = (x > 0 && y > 0 && bucket_[i - wz - 1] == b) ? label_[i - wz - 1] : 0;
        const int north_east = (x + 1 < w && y > 0 && bucket_[i - wz + 1] == b) ? label_[i - wz + 1] : 0;
        f = west != 0 ? west : north_west;  // the north-west pixel is the west one's north
        if (north_east != 0) {
          if (f != 0) unite(f, north_east);
          else f = north_east;
        }
      }
      if (f == 0) {
        f = ++fragments_;
        parent_[static_cast<std::size_t>(f)] = f;
        count_[static_cast<std::size_t>(f)] = 0;
      }
      label_[i] = f;
      ++count_[static_cast<std::size_t>(f)];
    }
  }
}

// PASS 1, 1.2 (L4507-L4511): merge fragments into line-support regions through the
// equivalence list, region size = sum of fragment sizes; small regions are "insignificant".
void FastLineFinder::resolveRegions(int min_region_pixels) {
  const std::size_t frags = static_cast<std::size_t>(fragments_);
  for (std::size_t f = 1; f <= frags; ++f) {
    const int root = findRoot(static_cast<int>(f));
    parent_[f] = root;  // a root is never larger than its members, so it is already summed
    if (static_cast<std::size_t>(root) != f) count_[static_cast<std::size_t>(root)] += count_[f];
  }
  int regions = 0;
  for (std::size_t f = 1; f <= frags; ++f) {
    const std::size_t root = static_cast<std::size_t>(parent_[f]);
    if (root == f) region_of_[f] = count_[f] >= min_region_pixels ? regions++ : -1;
    else region_of_[f] = region_of_[root];
  }
  sums_.assign(static_cast<std::size_t>(regions), Sums{});
}

// PASS 2, 2.1 (L4515-L4519): per significant pixel, the region's scatter-matrix sums and
// gradient sums (the magnitude image is read here, L4515); the fragment labels are rewritten
// as region labels (1-based) on the way.
void FastLineFinder::accumulate(const FlfParams& params) {
  centre_dir_.resize(params.buckets.size());
  for (std::size_t k = 0; k < params.buckets.size(); ++k)
    centre_dir_[k] = {std::cos(params.buckets[k].center), std::sin(params.buckets[k].center)};
  const int w = window_.width;
  for (int y = 0; y < window_.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (label_[i] == 0) continue;
      const int r = region_of_[static_cast<std::size_t>(label_[i])];
      label_[i] = r + 1;  // 0 for an insignificant region
      if (r < 0) continue;
      Sums& s = sums_[static_cast<std::size_t>(r)];
      double gx = gx_[i], gy = gy_[i];
      const double magnitude = std::sqrt(gx * gx + gy * gy) / kSobelScale;
      if (s.n == 0) s.bucket = bucket_[i];
      // Folded buckets hold both polarities; sum the gradients on the bucket centre's side so
      // that opposite ones do not cancel.
      const Eigen::Vector2d& c = centre_dir_[static_cast<std::size_t>(s.bucket)];
      if (params.fold_polarity && gx * c.x() + gy * c.y() < 0.0) {
        gx = -gx;
        gy = -gy;
      }
      const double px = window_.x + x, py = window_.y + y;
      const double wt = params.magnitude_weighted ? magnitude : 1.0;
      s.w += wt;
      s.wx += wt * px;
      s.wy += wt * py;
      s.wxx += wt * px * px;
      s.wxy += wt * px * py;
      s.wyy += wt * py * py;
      s.magnitude += magnitude;
      s.gx += gx;
      s.gy += gy;
      ++s.n;
    }
  }
}

// PASS 2, 2.2 (L4521-L4531): scatter matrix, principal-axis orientation, centroid anchor,
// endpoints from the extreme projections of the region's pixels on the line (a sweep over the
// region labels once the orientation is known, digest §2.3), and the pre-run line filters.
void FastLineFinder::fitLines(const FlfParams& params, std::vector<Line>& lines) {
  const std::size_t regions = sums_.size();
  fits_.resize(regions);
  line_of_.assign(regions, -1);
  for (std::size_t r = 0; r < regions; ++r) {
    const Sums& s = sums_[r];
    Fit& fit = fits_[r];
    fit.keep = false;
    if (s.w <= 0.0) continue;
    const double cx = s.wx / s.w, cy = s.wy / s.w;
    const double sxx = s.wxx / s.w - cx * cx, sxy = s.wxy / s.w - cx * cy, syy = s.wyy / s.w - cy * cy;
    const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // eigenvector of the larger eigenvalue
    const double smaller = 0.5 * (sxx + syy) - std::hypot(0.5 * (sxx - syy), sxy);
    fit.centroid = {cx, cy};
    fit.dir = {std::cos(theta), std::sin(theta)};
    // Orient the line so that the summed gradient points to its right (direction + pi/2).
    if (fit.dir.x() * s.gy - fit.dir.y() * s.gx < 0.0) fit.dir = -fit.dir;
    fit.dispersion = std::sqrt(std::max(0.0, smaller));  // digest A5
    fit.t_min = std::numeric_limits<double>::infinity();
    fit.t_max = -std::numeric_limits<double>::infinity();
    fit.keep = fit.dispersion <= params.max_dispersion &&
              s.magnitude / s.n >= params.min_mean_magnitude;
  }
  const int w = window_.width;
  for (int y = 0; y < window_.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const int label = label_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (label == 0) continue;
      Fit& fit = fits_[static_cast<std::size_t>(label - 1)];
      if (!fit.keep) continue;
      const double t = (window_.x + x - fit.centroid.x()) * fit.dir.x() + (window_.y + y - fit.centroid.y()) * fit.dir.y();
      fit.t_min = std::min(fit.t_min, t);
      fit.t_max = std::max(fit.t_max, t);
    }
  }
  for (std::size_t r = 0; r < regions; ++r) {
    const Fit& fit = fits_[r];
    if (!fit.keep || fit.t_max - fit.t_min < params.min_length) continue;
    const Sums& s = sums_[r];
    Line line;
    line.p1 = fit.centroid + fit.t_min * fit.dir;
    line.p2 = fit.centroid + fit.t_max * fit.dir;
    line.centroid = fit.centroid;
    line.length = fit.t_max - fit.t_min;
    line.direction = std::atan2(fit.dir.y(), fit.dir.x());
    line.gradient_direction = std::atan2(s.gy, s.gx);
    line.mean_magnitude = s.magnitude / s.n;
    line.dispersion = fit.dispersion;
    line.pixels = s.n;
    line.bucket = s.bucket;
    line_of_[r] = static_cast<std::int32_t>(lines.size());
    lines.push_back(line);
  }
}

// PASS 2, 2.1.2 (L4519): the region-labelled image, labels renumbered to the output lines.
void FastLineFinder::writeRegionImage() {
  for (std::int32_t& label : label_)
    if (label != 0) label = line_of_[static_cast<std::size_t>(label - 1)] + 1;
  region_image_ = true;
}

cv::Mat FastLineFinder::bucketLabels() const {
  if (window_.area() <= 0) return cv::Mat();
  return cv::Mat(window_.height, window_.width, CV_8UC1, const_cast<std::uint8_t*>(bucket_.data()));
}

cv::Mat FastLineFinder::regionLabels() const {
  if (!region_image_ || window_.area() <= 0) return cv::Mat();
  return cv::Mat(window_.height, window_.width, CV_32SC1, const_cast<std::int32_t*>(label_.data()));
}

std::vector<Line> findLines(const cv::Mat& gray8, const cv::Rect& window, const FlfParams& params) {
  FastLineFinder finder;
  return finder.find(gray8, window, params);
}

std::vector<Line> findLines(const cv::Mat& gray8, const FlfParams& params) {
  return findLines(gray8, cv::Rect(0, 0, gray8.cols, gray8.rows), params);
}

}  // namespace vision
}  // namespace aura
