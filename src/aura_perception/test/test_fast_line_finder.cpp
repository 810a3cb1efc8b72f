// The Fast Line Finder (Appendix C, L4494-L4533) on synthetic images with known edges: polygons
// drawn 8x supersampled and area-averaged, so edges are anti-aliased at sub-pixel positions.
#include "aura_perception/fast_line_finder.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace aura {
namespace vision {
namespace {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kSize = 256;
constexpr int kSuper = 8;  // supersampling factor per axis
const Vec2 kCentre(127.5, 127.5);

struct Shape {
  Polygon polygon;  // pixel coordinates of the 256x256 image
  int grey;
};

// Polygons filled in order at kSuper x the resolution (4 fractional bits), area-averaged down.
cv::Mat render(const std::vector<Shape>& shapes, int background) {
  cv::Mat hi(kSize * kSuper, kSize * kSuper, CV_8UC1, cv::Scalar(background));
  for (const Shape& s : shapes) {
    std::vector<cv::Point> pts;
    for (const Vec2& p : s.polygon)  // pixel centre u sits at (u + 0.5) * kSuper - 0.5 up there
      pts.emplace_back(static_cast<int>(std::lround(((p.x() + 0.5) * kSuper - 0.5) * 16)),
                       static_cast<int>(std::lround(((p.y() + 0.5) * kSuper - 0.5) * 16)));
    cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(s.grey), cv::LINE_8, 4);
  }
  cv::Mat lo;
  cv::resize(hi, lo, cv::Size(kSize, kSize), 0, 0, cv::INTER_AREA);
  return lo;
}

Vec2 dirOf(double a) { return {std::cos(a), std::sin(a)}; }
Vec2 rightOf(double a) { return {-std::sin(a), std::cos(a)}; }  // the bright side of a Line

// A straight step edge through `point` with direction `a`: `bright` on its right, `dark` left.
cv::Mat stepEdge(double a, int bright, int dark, const Vec2& point = kCentre) {
  const Vec2 d = 400.0 * dirOf(a), n = 400.0 * rightOf(a);
  return render({{{point + d, point - d, point - d + n, point + d + n}, bright}}, dark);
}

// A square of half-side `half` rotated by `a`, its vertices in the order that keeps the inside
// on the right of each edge.
Polygon square(const Vec2& c, double half, double a) {
  Polygon p;
  for (int k = 0; k < 4; ++k) p.push_back(c + std::sqrt(2.0) * half * dirOf(a + kPi / 4 + k * kPi / 2));
  return p;
}

cv::Mat addNoise(const cv::Mat& img, double sigma, int seed) {
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  cv::Mat noise(img.size(), CV_32FC1), f, out;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  img.convertTo(f, CV_32FC1);
  f += noise;
  f.convertTo(out, CV_8UC1);
  return out;
}

double angleError(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * kPi)); }
double lineAngleError(double a, double b) { return std::fabs(std::remainder(a - b, kPi)); }

// Length of the line through `c` with direction `a` inside the labelled pixel centres [1, 254]
// (the one-pixel image border is never labelled), for lines through the image centre.
double visibleChord(double a) {
  return 2.0 * 126.5 / std::max(std::fabs(std::cos(a)), std::fabs(std::sin(a)));
}

std::vector<Line> longLines(const std::vector<Line>& lines, double min_length) {
  std::vector<Line> out;
  for (const Line& l : lines)
    if (l.length >= min_length) out.push_back(l);
  return out;
}

// The line matches the true edge through `point` with direction `a` (polarity kept).
void expectOnEdge(const Line& l, double a, const Vec2& point, double max_angle = 1.0 * kDeg,
                  double max_offset = 1.0) {
  EXPECT_LE(angleError(l.direction, a), max_angle);
  EXPECT_LE(std::fabs((l.centroid - point).dot(rightOf(a))), max_offset);
  EXPECT_LE(std::fabs((l.p1 - point).dot(rightOf(a))), max_offset + 0.5);
  EXPECT_LE(std::fabs((l.p2 - point).dot(rightOf(a))), max_offset + 0.5);
}

const cv::Rect kFull(0, 0, kSize, kSize);

TEST(FastLineFinder, StepEdgeAtEveryOrientationBothPolaritiesGivesOneLongLine) {
  FastLineFinder flf;
  for (int deg = 0; deg < 360; deg += 5) {  // 0-175 deg, each with both polarities
    const double a = deg * kDeg;
    const cv::Mat img = stepEdge(a, 170, 70);
    for (bool tuned : {false, true}) {
      SCOPED_TRACE(::testing::Message() << deg << " deg, tuned " << tuned);
      FlfParams p;
      if (tuned) p.buckets = bucketsForLine(a, kTunedBucketWidth, false);
      const std::vector<Line> lines = longLines(flf.find(img, kFull, p), 20.0);
      ASSERT_EQ(lines.size(), 1u);
      const Line& l = lines[0];
      expectOnEdge(l, a, kCentre);
      EXPECT_LE((0.5 * (l.p1 + l.p2) - kCentre).norm(), 1.0);
      EXPECT_NEAR(l.length, visibleChord(a), 3.0);
      EXPECT_NEAR((l.p2 - l.p1).norm(), l.length, 1e-9);
      EXPECT_LE(angleError(l.gradient_direction, a + kPi / 2), 2.0 * kDeg);
      EXPECT_NEAR(l.strength(), l.length * l.mean_magnitude, 1e-9);
    }
  }
}

TEST(FastLineFinder, TunedBucketsFindOnlyTheExpectedOrientationAndPolarity) {
  const double rot = 20.0 * kDeg;
  const Polygon sq = square(kCentre, 60.0, rot);
  const cv::Mat img = render({{sq, 180}}, 60);
  FastLineFinder flf;
  for (int k = 0; k < 4; ++k) {
    const Vec2& from = sq[static_cast<std::size_t>(k)];
    const Vec2& to = sq[static_cast<std::size_t>((k + 1) % 4)];
    const double a = std::atan2(to.y() - from.y(), to.x() - from.x());
    SCOPED_TRACE(::testing::Message() << "edge " << k);
    FlfParams p;
    p.buckets = bucketsForLine(a, kTunedBucketWidth, false);
    const std::vector<Line> one = flf.find(img, kFull, p);
    ASSERT_EQ(one.size(), 1u);
    expectOnEdge(one[0], a, from);
    EXPECT_NEAR(one[0].length, 120.0, 3.0);
    for (const Line& l : one) EXPECT_LE(angleError(l.gradient_direction, a + kPi / 2), 20.0 * kDeg);

    p.buckets = bucketsForLine(a, kTunedBucketWidth, true);  // the opposite side too
    const std::vector<Line> two = flf.find(img, kFull, p);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_LE(lineAngleError(two[0].direction, a), 1.0 * kDeg);
    EXPECT_LE(lineAngleError(two[1].direction, a), 1.0 * kDeg);
    EXPECT_NEAR(std::fabs((two[0].centroid - two[1].centroid).dot(rightOf(a))), 120.0, 1.0);
  }
  // Untuned, the default buckets give the four sides.
  EXPECT_EQ(longLines(flf.find(img, kFull, FlfParams{}), 20.0).size(), 4u);
}

TEST(FastLineFinder, BarGivesTwoParallelLinesOfOppositeGradient) {
  const double a = 30.0 * kDeg, width = 8.0;
  const Vec2 d = 400.0 * dirOf(a), n = rightOf(a);
  const Vec2 c = kCentre - 0.5 * width * n;
  const cv::Mat img = render({{{c + d, c - d, c - d + width * n, c + d + width * n}, 200}}, 50);
  const std::vector<Line> lines = longLines(findLines(img, FlfParams{}), 100.0);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_LE(angleError(lines[0].direction, lines[1].direction + kPi), 1.0 * kDeg);
  EXPECT_LE(angleError(lines[0].gradient_direction, lines[1].gradient_direction + kPi), 2.0 * kDeg);
  EXPECT_NEAR(std::fabs((lines[0].centroid - lines[1].centroid).dot(n)), width, 0.5);
  // The side whose bright half is the bar runs along a; the other against it.
  for (const Line& l : lines) {
    const bool along = angleError(l.direction, a) < kPi / 2;
    expectOnEdge(l, along ? a : a + kPi, along ? c : Vec2(c + width * n));
  }
}

TEST(FastLineFinder, FoldedPolarityPutsBothSidesOfABarInOneBucket) {
  const double a = 75.0 * kDeg, width = 10.0;
  const Vec2 d = 400.0 * dirOf(a), n = rightOf(a);
  const Vec2 c = kCentre - 0.5 * width * n;
  const cv::Mat img = render({{{c + d, c - d, c - d + width * n, c + d + width * n}, 200}}, 50);
  FlfParams p;
  p.buckets = bucketsForLine(a, kTunedBucketWidth, false);
  EXPECT_EQ(longLines(findLines(img, p), 100.0).size(), 1u);
  p.fold_polarity = true;
  const std::vector<Line> lines = longLines(findLines(img, p), 100.0);
  ASSERT_EQ(lines.size(), 2u);
  for (const Line& l : lines) {
    EXPECT_EQ(l.bucket, 0);
    EXPECT_LE(lineAngleError(l.direction, a), 1.0 * kDeg);
  }
}

TEST(FastLineFinder, WindowRestrictsOutputToItAndReportsFullImageCoordinates) {
  const Polygon sq = square(kCentre, 60.0, 20.0 * kDeg);
  const cv::Mat img = render({{sq, 180}}, 60);
  const cv::Rect window(30, 40, 90, 70);
  FastLineFinder flf;
  const std::vector<Line> lines = flf.find(img, window, FlfParams{});
  EXPECT_EQ(flf.window(), window);
  EXPECT_EQ(flf.bucketLabels().size(), window.size());
  ASSERT_FALSE(lines.empty());
  bool long_one = false;
  for (const Line& l : lines) {
    // Endpoints are projections of window pixels onto the line: inside, up to the band width.
    for (const Vec2& p : {l.p1, l.p2, l.centroid}) {
      EXPECT_GE(p.x(), window.x - 1.0);
      EXPECT_LE(p.x(), window.x + window.width - 1 + 1.0);
      EXPECT_GE(p.y(), window.y - 1.0);
      EXPECT_LE(p.y(), window.y + window.height - 1 + 1.0);
    }
    // Each line lies on one of the square's sides, in full-image coordinates.
    double best = 1e9;
    for (int k = 0; k < 4; ++k) {
      const Vec2& from = sq[static_cast<std::size_t>(k)];
      const Vec2& to = sq[static_cast<std::size_t>((k + 1) % 4)];
      const double a = std::atan2(to.y() - from.y(), to.x() - from.x());
      if (angleError(l.direction, a) > 1.0 * kDeg) continue;
      best = std::min(best, std::max(std::fabs((l.p1 - from).dot(rightOf(a))),
                                     std::fabs((l.p2 - from).dot(rightOf(a)))));
    }
    EXPECT_LE(best, 1.0);
    long_one = long_one || l.length > 40.0;
  }
  EXPECT_TRUE(long_one);
  EXPECT_LT(lines.size(), longLines(flf.find(img, kFull, FlfParams{}), 0.0).size() + 1);
}

TEST(FastLineFinder, ResultDoesNotDependOnWhereTheWindowSits) {
  const cv::Mat img = addNoise(render({{square(Vec2(120.3, 131.6), 22.0, 33.0 * kDeg), 150}}, 90), 3.0, 7);
  for (double sigma : {0.0, 1.0}) {
    SCOPED_TRACE(::testing::Message() << "smooth_sigma " << sigma);
    FlfParams p;
    p.smooth_sigma = sigma;
    p.min_region_pixels = 30;  // the square's sides, not the noise
    FastLineFinder flf, full;
    const cv::Rect window_a(82, 93, 77, 77), window_b(40, 61, 150, 123);
    // Pixels are labelled from the full image's gradient right up to the window's edge (an
    // edge crossing both windows' borders, compared with the full-frame labels).
    const cv::Mat crossing = addNoise(stepEdge(0.7, 170, 70, Vec2(100.0, 120.0)), 5.0, 8);
    full.find(crossing, kFull, p);
    const cv::Mat full_labels = full.bucketLabels().clone();
    for (const cv::Rect& w : {window_a, window_b}) {
      flf.find(crossing, w, p);
      EXPECT_GT(cv::countNonZero(flf.bucketLabels() != FastLineFinder::kIgnoreLabel), 100);
      EXPECT_EQ(cv::countNonZero(flf.bucketLabels() != full_labels(w)), 0);
    }
    const std::vector<Line> a = flf.find(img, window_a, p);
    const std::vector<Line> b = flf.find(img, window_b, p);
    ASSERT_EQ(a.size(), 4u);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].p1, b[k].p1);
      EXPECT_EQ(a[k].p2, b[k].p2);
      EXPECT_EQ(a[k].centroid, b[k].centroid);
      EXPECT_EQ(a[k].pixels, b[k].pixels);
      EXPECT_EQ(a[k].mean_magnitude, b[k].mean_magnitude);
      EXPECT_EQ(a[k].dispersion, b[k].dispersion);
    }
  }
}

TEST(FastLineFinder, SmallRegionsAreInsignificantAndMinLengthFilters) {
  std::vector<Shape> shapes{{{{-5, 200.2}, {300, 200.2}, {300, 300}, {-5, 300}}, 170},  // long edge
                            {square(Vec2(80, 80), 15.0, 0.0), 170}};                   // sides ~30 px
  for (int k = 0; k < 6; ++k) {  // 2x2 specks
    const double u = 150.0 + 15.0 * k, v = 60.0 + 9.0 * k;
    shapes.push_back({{{u, v}, {u + 1, v}, {u + 1, v + 1}, {u, v + 1}}, 170});
  }
  const cv::Mat img = render(shapes, 70);
  auto count_in = [](const std::vector<Line>& lines, const cv::Rect& r) {
    return std::count_if(lines.begin(), lines.end(), [&](const Line& l) {
      return r.contains(cv::Point(static_cast<int>(l.centroid.x()), static_cast<int>(l.centroid.y())));
    });
  };
  const cv::Rect specks(140, 50, 100, 70), square_box(55, 55, 50, 50);
  FlfParams p;
  p.min_length = 0.0;
  p.min_region_pixels = 1;
  EXPECT_GT(count_in(findLines(img, p), specks), 0);
  p.min_region_pixels = 10;  // digest A4
  const std::vector<Line> significant = findLines(img, p);
  EXPECT_EQ(count_in(significant, specks), 0);
  EXPECT_EQ(count_in(significant, square_box), 4);
  p.min_length = 35.0;
  const std::vector<Line> long_only = findLines(img, p);
  ASSERT_EQ(long_only.size(), 1u);
  expectOnEdge(long_only[0], 0.0, Vec2(100.0, 199.7));  // bright below: the line runs along +u
  // The same cut made after the run (the secondary filter, L2587).
  LineFilter f;
  f.min_length = 35.0;
  EXPECT_EQ(filterLines(significant, f).size(), 1u);
}

TEST(FastLineFinder, BlurredEdgeHasLargerDispersion) {
  const double a = 30.0 * kDeg;
  const cv::Mat sharp = stepEdge(a, 200, 40);
  cv::Mat blurred;
  cv::GaussianBlur(sharp, blurred, cv::Size(0, 0), 3.0);
  const std::vector<Line> s = longLines(findLines(sharp, FlfParams{}), 100.0);
  const std::vector<Line> b = longLines(findLines(blurred, FlfParams{}), 100.0);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  expectOnEdge(b[0], a, kCentre);
  EXPECT_GT(b[0].dispersion, 2.0 * s[0].dispersion);
  FlfParams p;
  p.max_dispersion = 0.5 * (s[0].dispersion + b[0].dispersion);
  EXPECT_EQ(longLines(findLines(sharp, p), 100.0).size(), 1u);
  EXPECT_TRUE(longLines(findLines(blurred, p), 100.0).empty());
  // Pre-smoothing (digest A1) widens the support of the sharp edge in the same way.
  FlfParams smoothing;
  smoothing.smooth_sigma = 2.0;
  const std::vector<Line> sm = longLines(findLines(sharp, smoothing), 100.0);
  ASSERT_EQ(sm.size(), 1u);
  expectOnEdge(sm[0], a, kCentre);
  EXPECT_GT(sm[0].dispersion, 2.0 * s[0].dispersion);
}

// Noise sigma 5 grey levels on a contrast of 100: with tuned buckets at every orientation, and
// with the default ones where the edge's gradient is at least 10 deg from a bucket boundary.
TEST(FastLineFinder, GaussianNoiseDoesNotBreakTheLongEdge) {
  FastLineFinder flf;
  for (int deg = 0; deg < 360; deg += 5) {
    const double a = deg * kDeg;
    const cv::Mat img = addNoise(stepEdge(a, 170, 70), 5.0, 1000 + deg);
    const double from_boundary = std::fabs(std::remainder(a - 22.5 * kDeg, 45.0 * kDeg));
    for (bool tuned : {false, true}) {
      if (!tuned && from_boundary < 10.0 * kDeg) continue;
      SCOPED_TRACE(::testing::Message() << deg << " deg, tuned " << tuned);
      FlfParams p;
      if (tuned) p.buckets = bucketsForLine(a, kTunedBucketWidth, false);
      const std::vector<Line> lines = longLines(flf.find(img, kFull, p), 0.5 * visibleChord(a));
      ASSERT_EQ(lines.size(), 1u);
      expectOnEdge(lines[0], a, kCentre);
      EXPECT_GE(lines[0].length, 0.95 * visibleChord(a));
    }
  }
}

// L2585: without knowledge of the orientation a long line fragments; buckets centred on the
// anticipated orientation keep it whole. Here the edge's gradient lies 2.5 deg from a default
// bucket boundary, so noise scatters its pixels over two buckets.
TEST(FastLineFinder, UntunedBucketsFragmentALineThatTunedBucketsKeepWhole) {
  const double a = 25.0 * kDeg;
  const cv::Mat img = addNoise(stepEdge(a, 170, 70), 5.0, 1025);
  const std::vector<Line> untuned = findLines(img, FlfParams{});
  FlfParams p;
  p.buckets = bucketsForLine(a, kTunedBucketWidth, false);
  const std::vector<Line> tuned = findLines(img, p);
  ASSERT_EQ(tuned.size(), 1u);
  EXPECT_GE(tuned[0].length, 0.95 * visibleChord(a));
  EXPECT_GE(untuned.size(), 3u);
  for (const Line& l : untuned) EXPECT_LT(l.length, 0.5 * visibleChord(a));
}

TEST(FastLineFinder, MagnitudeWeightedFitAgreesOnANoisyEdge) {
  const double a = 58.0 * kDeg;
  const cv::Mat img = addNoise(stepEdge(a, 170, 70), 5.0, 3);
  FlfParams p;
  p.magnitude_weighted = true;
  const std::vector<Line> lines = longLines(findLines(img, p), 200.0);
  ASSERT_EQ(lines.size(), 1u);
  expectOnEdge(lines[0], a, kCentre);
  p.magnitude_weighted = false;
  const std::vector<Line> plain = longLines(findLines(img, p), 200.0);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].pixels, lines[0].pixels);  // same region, only the fit differs
  EXPECT_NE(plain[0].centroid, lines[0].centroid);
}

TEST(FastLineFinder, OutputIsDeterministic) {
  const cv::Mat img = addNoise(render({{square(kCentre, 50.0, 12.0 * kDeg), 160}}, 80), 5.0, 11);
  const cv::Mat other = addNoise(stepEdge(1.0, 200, 20), 5.0, 12);
  FastLineFinder reused;
  const std::vector<Line> first = reused.find(img, kFull, FlfParams{});
  reused.find(other, cv::Rect(10, 20, 100, 50), FlfParams{});  // different size and buckets state
  FlfParams tuned;
  tuned.buckets = bucketsForLine(0.3, kTunedBucketWidth, true);
  reused.find(other, kFull, tuned);
  const std::vector<Line> again = reused.find(img, kFull, FlfParams{});
  const std::vector<Line> fresh = findLines(img, FlfParams{});
  ASSERT_GE(first.size(), 4u);
  for (const std::vector<Line>* run : {&again, &fresh}) {
    ASSERT_EQ(run->size(), first.size());
    for (std::size_t k = 0; k < first.size(); ++k) {
      EXPECT_EQ((*run)[k].p1, first[k].p1);
      EXPECT_EQ((*run)[k].p2, first[k].p2);
      EXPECT_EQ((*run)[k].gradient_direction, first[k].gradient_direction);
      EXPECT_EQ((*run)[k].bucket, first[k].bucket);
    }
  }
}

TEST(FastLineFinder, MagnitudeThresholdLetsPixelsInOrOut) {
  const cv::Mat img = stepEdge(10.0 * kDeg, 170, 70);  // contrast 100: slope at most 50 per px
  FlfParams p;
  p.magnitude_threshold = 60.0;
  EXPECT_TRUE(findLines(img, p).empty());
  p.magnitude_threshold = 20.0;
  EXPECT_EQ(longLines(findLines(img, p), 200.0).size(), 1u);
  p.min_mean_magnitude = 60.0;  // the per-line magnitude filter
  EXPECT_TRUE(findLines(img, p).empty());
}

TEST(FastLineFinder, RegionImageLabelsTheOutputLines) {
  const cv::Mat img = render({{square(kCentre, 40.0, 5.0 * kDeg), 160}}, 80);
  FlfParams p;
  p.build_region_image = true;
  FastLineFinder flf;
  const std::vector<Line> lines = flf.find(img, kFull, p);
  const cv::Mat labels = flf.regionLabels();
  ASSERT_EQ(labels.type(), CV_32SC1);
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t k = 0; k < lines.size(); ++k)
    EXPECT_EQ(cv::countNonZero(labels == static_cast<int>(k + 1)), lines[k].pixels);
  const cv::Mat buckets = flf.bucketLabels();
  EXPECT_EQ(cv::countNonZero((labels > 0) & (buckets == FastLineFinder::kIgnoreLabel)), 0);
  p.build_region_image = false;
  flf.find(img, kFull, p);
  EXPECT_TRUE(flf.regionLabels().empty());
}

TEST(FastLineFinder, SecondaryFilterPicksTheExpectedEdge) {
  const Polygon sq = square(kCentre, 60.0, 20.0 * kDeg);
  const std::vector<Line> lines = findLines(render({{sq, 180}}, 60), FlfParams{});
  ASSERT_EQ(lines.size(), 4u);
  const double a = std::atan2(sq[1].y() - sq[0].y(), sq[1].x() - sq[0].x());
  LineFilter f;
  f.use_expected = true;
  f.expected_point = sq[0] + Vec2(3.0, -2.0);  // a rough expectation (digest A7 tolerances)
  f.expected_direction = a + 4.0 * kDeg;
  f.max_angle = 20.0 * kDeg;
  f.max_distance = 15.0;
  const std::vector<Line> kept = filterLines(lines, f);
  ASSERT_EQ(kept.size(), 1u);
  expectOnEdge(kept[0], a, sq[0]);
  f.expected_direction = a + kPi + 4.0 * kDeg;  // opposite polarity
  EXPECT_EQ(filterLines(lines, f).size(), 1u);
  f.both_polarities = false;
  EXPECT_TRUE(filterLines(lines, f).empty());
  LineFilter strong;
  strong.min_strength = 1.01 * kept[0].strength();
  for (const Line& l : filterLines(lines, strong)) EXPECT_GT(l.strength(), kept[0].strength());
}

TEST(FastLineFinder, BucketHelpers) {
  const std::vector<Bucket> d = defaultBuckets();
  ASSERT_EQ(d.size(), 8u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    EXPECT_NEAR(std::remainder(d[k].center - k * 45.0 * kDeg, 2 * kPi), 0.0, 1e-12);
    EXPECT_NEAR(d[k].half_width, 22.5 * kDeg, 1e-12);
  }
  EXPECT_NEAR(defaultBuckets(4, true)[1].center, 45.0 * kDeg, 1e-12);
  const std::vector<Bucket> one = bucketsForLine(0.0, kTunedBucketWidth, false);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].center, kPi / 2, 1e-12);  // the gradient is perpendicular to the line
  EXPECT_NEAR(one[0].half_width, 20.0 * kDeg, 1e-12);
  const std::vector<Bucket> two = bucketsForLine(kPi / 2, kTunedBucketWidth, true);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(angleError(two[0].center, kPi), 0.0, 1e-12);
  EXPECT_NEAR(angleError(two[1].center, 0.0), 0.0, 1e-12);
}

TEST(FastLineFinder, EdgeCases) {
  const cv::Mat img = stepEdge(0.4, 170, 70);
  EXPECT_TRUE(findLines(img, cv::Rect(300, 300, 10, 10), FlfParams{}).empty());
  FlfParams none;
  none.buckets.clear();
  EXPECT_TRUE(findLines(img, none).empty());
  cv::Mat colour;
  cv::cvtColor(img, colour, cv::COLOR_GRAY2BGR);
  EXPECT_THROW(findLines(colour, FlfParams{}), std::invalid_argument);
  EXPECT_THROW(defaultBuckets(0), std::invalid_argument);
}

}  // namespace
}  // namespace vision
}  // namespace aura
