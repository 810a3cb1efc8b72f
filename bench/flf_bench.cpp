// Fast Line Finder (Appendix C, L4494-L4533) against OpenCV's line detectors: LSD
// (cv::createLineSegmentDetector) and, when opencv_contrib's ximgproc is there, the Fast Line
// Detector (cv::ximgproc::createFastLineDetector). Time per frame and per window, recall and
// precision against known edges.
//
//   flf_bench [DIR] [--frames N] [--runs N] [--seed S] [--write DIR]
//
// DIR holds frames NNN.png (8-bit grey) with NNN.json = {"edges": [[u1, v1, u2, v2], ...]},
// pixels, u right, v down, pixel centres at integer coordinates. Without DIR a synthetic set is
// generated (random convex polygons of different grey levels on a two-level background, 8x
// supersampled, Gaussian noise sigma 5 grey levels; once sharp and once blurred), and --write
// stores it in that format.
//
// Scoring. A true edge counts as found when detected segments within 2 px of it (both ends of
// the part that overlaps it) and within 5 deg of its direction (either polarity) cover at least
// 50% of its length. Precision is the share of detected length that lies on a true edge by the
// same test; segments shorter than 10 px are dropped for every detector before scoring. The
// windowed run takes each frame's longest true edge, a window of its bounding box grown by
// 15 px (digest A7), and FLF buckets tuned to its direction (40 deg, both polarities, L3739);
// LSD and FLD run on the same crop. Times are medians over frames x runs, one thread.
//
// Build (from /work/main, one line):
//   g++ -std=c++17 -O2 -Wall -Wextra -Werror -Isrc/aura_perception/include -I/usr/include/eigen3
//       $(pkg-config --cflags opencv4) bench/flf_bench.cpp src/aura_perception/src/fast_line_finder.cpp
//       $(pkg-config --libs opencv4) -o /tmp/flf_bench
#include "aura_perception/fast_line_finder.h"

#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#if __has_include(<opencv2/ximgproc.hpp>)
#include <opencv2/ximgproc.hpp>
#define FLF_BENCH_HAVE_FLD 1
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using aura::vision::FastLineFinder;
using aura::vision::FlfParams;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxDistance = 2.0;            // px
constexpr double kMaxAngle = 5.0 * kPi / 180.0;  // rad
constexpr double kMinCover = 0.5;
constexpr double kMinSegment = 10.0;  // px, every detector
constexpr double kWindowMargin = 15.0;  // px (digest A7)
constexpr int kSize = 256;

struct Segment {
  Vec2 a, b;
  double length() const { return (b - a).norm(); }
};

struct Frame {
  std::string name;
  cv::Mat image;
  std::vector<Segment> edges;
};

// ---------------------------------------------------------------- scoring

// Length of `truth` covered by the segments of `found` that lie within kMaxDistance of it and
// within kMaxAngle of its direction (modulo pi).
double coveredLength(const Segment& truth, const std::vector<Segment>& found) {
  const double length = truth.length();
  if (length <= 0.0) return 0.0;
  const Vec2 u = (truth.b - truth.a) / length, n(-u.y(), u.x());
  std::vector<std::pair<double, double>> spans;
  for (const Segment& s : found) {
    const Vec2 d = s.b - s.a;
    const double sl = d.norm();
    if (sl <= 0.0) continue;
    const double cross = u.x() * d.y() - u.y() * d.x();
    if (std::fabs(std::atan2(std::fabs(cross), std::fabs(u.dot(d)))) > kMaxAngle) continue;
    double ta = (s.a - truth.a).dot(u), tb = (s.b - truth.a).dot(u);
    Vec2 pa = s.a, pb = s.b;
    if (ta > tb) {
      std::swap(ta, tb);
      std::swap(pa, pb);
    }
    const double lo = std::max(ta, 0.0), hi = std::min(tb, length);
    if (hi <= lo || tb - ta <= 0.0) continue;
    const Vec2 qa = pa + (lo - ta) / (tb - ta) * (pb - pa), qb = pa + (hi - ta) / (tb - ta) * (pb - pa);
    if (std::fabs((qa - truth.a).dot(n)) > kMaxDistance || std::fabs((qb - truth.a).dot(n)) > kMaxDistance)
      continue;
    spans.emplace_back(lo, hi);
  }
  std::sort(spans.begin(), spans.end());
  double covered = 0.0, end = -1.0;
  for (const auto& [lo, hi] : spans) {
    const double from = std::max(lo, end);
    if (hi > from) covered += hi - from;
    end = std::max(end, hi);
  }
  return covered;
}

struct Score {
  int edges = 0, found = 0;
  double detected_length = 0.0, true_length = 0.0;
  long segments = 0;
  void add(const std::vector<Segment>& truth, const std::vector<Segment>& detected) {
    for (const Segment& t : truth) {
      ++edges;
      if (coveredLength(t, detected) >= kMinCover * t.length()) ++found;
    }
    for (const Segment& d : detected) {
      ++segments;
      detected_length += d.length();
      true_length += std::min(d.length(), coveredLength(d, truth));
    }
  }
  double recall() const { return edges ? 100.0 * found / edges : 0.0; }
  double precision() const { return detected_length > 0.0 ? 100.0 * true_length / detected_length : 0.0; }
};

std::vector<Segment> longOnly(std::vector<Segment> s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](const Segment& x) { return x.length() < kMinSegment; }), s.end());
  return s;
}

// ---------------------------------------------------------------- detectors

using Detector = std::function<std::vector<Segment>(const cv::Mat&, const cv::Rect&)>;

std::vector<Segment> fromVec4f(const std::vector<cv::Vec4f>& v, const cv::Point& offset) {
  std::vector<Segment> out;
  for (const cv::Vec4f& l : v)
    out.push_back({Vec2(l[0] + offset.x, l[1] + offset.y), Vec2(l[2] + offset.x, l[3] + offset.y)});
  return out;
}

Detector flfDetector(FastLineFinder& flf, const FlfParams& params) {
  return [&flf, params, lines = std::vector<aura::vision::Line>()](const cv::Mat& img, const cv::Rect& w) mutable {
    flf.find(img, w, params, lines);
    std::vector<Segment> out;
    for (const auto& l : lines) out.push_back({l.p1, l.p2});
    return out;
  };
}

// ---------------------------------------------------------------- synthetic frames

constexpr int kSuper = 8;

cv::Point superPoint(const Vec2& p) {  // pixel centre u sits at (u + 0.5) * kSuper - 0.5
  return {static_cast<int>(std::lround(((p.x() + 0.5) * kSuper - 0.5) * 16)),
          static_cast<int>(std::lround(((p.y() + 0.5) * kSuper - 0.5) * 16))};
}

void fill(cv::Mat& hi, const std::vector<Vec2>& poly, int grey) {
  std::vector<cv::Point> pts;
  for (const Vec2& p : poly) pts.push_back(superPoint(p));
  cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(grey), cv::LINE_8, 4);
}

bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& p, double margin) {
  std::vector<cv::Point2f> pts;
  for (const Vec2& q : poly) pts.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
  return cv::pointPolygonTest(pts, cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y())), true) > -margin;
}

// The parts of the background's dividing line, clipped to the labelled image [1, 254], that
// no polygon hides (with 3 px to spare), as true edges of at least kMinSegment.
std::vector<Segment> visibleParts(const Vec2& c, const Vec2& d, const std::vector<std::vector<Vec2>>& polys) {
  std::vector<Segment> out;
  bool open = false;
  constexpr double kStep = 0.25;
  Vec2 start = c, last = c;
  for (double t = -400.0; t <= 400.0; t += kStep) {
    const Vec2 p = c + t * d;
    bool visible = p.x() >= 1.0 && p.y() >= 1.0 && p.x() <= kSize - 2.0 && p.y() <= kSize - 2.0;
    for (const auto& poly : polys) visible = visible && !insidePolygon(poly, p, 3.0);
    if (visible && !open) start = p;
    if (!visible && open && (last - start).norm() >= kMinSegment) out.push_back({start, last});
    open = visible;
    last = p;
  }
  if (open && (last - start).norm() >= kMinSegment) out.push_back({start, last});
  return out;
}

Frame syntheticFrame(int index, std::uint64_t seed, bool blurred) {
  cv::RNG rng(seed);
  Frame f;
  char name[32];
  std::snprintf(name, sizeof name, "%03d", index);
  f.name = name;
  const int bg1 = rng.uniform(50, 200);
  const int bg2 = std::clamp(bg1 + (rng.uniform(0, 2) ? 1 : -1) * rng.uniform(25, 80), 10, 245);
  cv::Mat hi(kSize * kSuper, kSize * kSuper, CV_8UC1, cv::Scalar(bg1));
  // The background's dividing line (a path edge or horizon) through a random point.
  const double theta = rng.uniform(0.0, kPi);
  const Vec2 c(rng.uniform(60.0, 196.0), rng.uniform(60.0, 196.0)), d(std::cos(theta), std::sin(theta));
  const Vec2 n(-d.y(), d.x());
  fill(hi, {c + 500.0 * d, c - 500.0 * d, c - 500.0 * d + 500.0 * n, c + 500.0 * d + 500.0 * n}, bg2);
  // Convex polygons, apart from each other, each clearly different from both backgrounds.
  std::vector<std::vector<Vec2>> polys;
  std::vector<std::pair<Vec2, double>> discs;
  const int wanted = rng.uniform(3, 7);
  for (int attempt = 0; attempt < 200 && static_cast<int>(polys.size()) < wanted; ++attempt) {
    const double r = rng.uniform(18.0, 55.0);
    const Vec2 centre(rng.uniform(r + 4.0, kSize - 5.0 - r), rng.uniform(r + 4.0, kSize - 5.0 - r));
    bool apart = true;
    for (const auto& [other, ro] : discs) apart = apart && (centre - other).norm() > r + ro + 6.0;
    if (!apart) continue;
    const int k = rng.uniform(3, 7);
    std::vector<double> angles;
    for (int i = 0; i < k; ++i) angles.push_back(rng.uniform(0.0, 2.0 * kPi));
    std::sort(angles.begin(), angles.end());
    bool spread = true;
    for (int i = 0; i < k; ++i) {
      const double gap = i + 1 < k ? angles[static_cast<std::size_t>(i + 1)] - angles[static_cast<std::size_t>(i)]
                                   : angles[0] + 2.0 * kPi - angles.back();
      spread = spread && gap > 30.0 * kPi / 180.0 && gap < kPi - 0.1;
    }
    if (!spread) continue;
    int grey = 0;
    do grey = rng.uniform(10, 246);
    while (std::abs(grey - bg1) < 20 || std::abs(grey - bg2) < 20);
    std::vector<Vec2> poly;
    for (double a : angles) poly.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
    fill(hi, poly, grey);
    polys.push_back(poly);
    discs.emplace_back(centre, r);
    for (std::size_t i = 0; i < poly.size(); ++i) f.edges.push_back({poly[i], poly[(i + 1) % poly.size()]});
  }
  for (const Segment& s : visibleParts(c, d, polys)) f.edges.push_back(s);
  cv::Mat lo, noise(kSize, kSize, CV_32FC1), sum;
  cv::resize(hi, lo, cv::Size(kSize, kSize), 0, 0, cv::INTER_AREA);
  if (blurred) cv::GaussianBlur(lo, lo, cv::Size(0, 0), 1.5);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 5.0);
  lo.convertTo(sum, CV_32FC1);
  sum += noise;
  sum.convertTo(f.image, CV_8UC1);
  return f;
}

// ---------------------------------------------------------------- frame files

bool writeFrame(const std::string& dir, const Frame& f) {
  if (!cv::imwrite(dir + "/" + f.name + ".png", f.image)) return false;
  FILE* out = std::fopen((dir + "/" + f.name + ".json").c_str(), "w");
  if (!out) return false;
  std::fprintf(out, "{\"edges\": [");
  for (std::size_t i = 0; i < f.edges.size(); ++i)
    std::fprintf(out, "%s[%.3f, %.3f, %.3f, %.3f]", i ? ", " : "", f.edges[i].a.x(), f.edges[i].a.y(),
                 f.edges[i].b.x(), f.edges[i].b.y());
  std::fprintf(out, "]}\n");
  return std::fclose(out) == 0;
}

std::vector<Frame> readFrames(const std::string& dir) {
  std::vector<cv::String> pngs;
  cv::glob(dir + "/*.png", pngs, false);
  std::sort(pngs.begin(), pngs.end());
  std::vector<Frame> frames;
  for (const cv::String& png : pngs) {
    Frame f;
    const std::string stem = png.substr(0, png.size() - 4);
    f.name = stem.substr(stem.find_last_of('/') + 1);
    f.image = cv::imread(png, cv::IMREAD_GRAYSCALE);
    cv::FileStorage fs(stem + ".json", cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
    if (f.image.empty() || !fs.isOpened()) {
      std::fprintf(stderr, "skipping %s (no image or no json)\n", png.c_str());
      continue;
    }
    for (const cv::FileNode& e : fs["edges"]) {
      if (e.size() != 4) continue;
      f.edges.push_back({Vec2(static_cast<double>(e[0]), static_cast<double>(e[1])),
                         Vec2(static_cast<double>(e[2]), static_cast<double>(e[3]))});
    }
    frames.push_back(f);
  }
  return frames;
}

// ---------------------------------------------------------------- timing and the table

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

struct Result {
  std::vector<double> ms;
  Score score;
};

// Runs `detect` `runs` times on the frame's image within `window`, keeps the times and scores
// the last output against `truth`.
void measure(const Detector& detect, const cv::Mat& img, const cv::Rect& window,
             const std::vector<Segment>& truth, int runs, Result& r) {
  std::vector<Segment> out;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    out = detect(img, window);
    const auto t1 = std::chrono::steady_clock::now();
    r.ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  r.score.add(truth, longOnly(out));
}

Segment longest(const std::vector<Segment>& edges) {
  return *std::max_element(edges.begin(), edges.end(),
                           [](const Segment& a, const Segment& b) { return a.length() < b.length(); });
}

cv::Rect windowAround(const Segment& s, const cv::Size& size) {
  const int x0 = static_cast<int>(std::floor(std::min(s.a.x(), s.b.x()) - kWindowMargin));
  const int y0 = static_cast<int>(std::floor(std::min(s.a.y(), s.b.y()) - kWindowMargin));
  const int x1 = static_cast<int>(std::ceil(std::max(s.a.x(), s.b.x()) + kWindowMargin));
  const int y1 = static_cast<int>(std::ceil(std::max(s.a.y(), s.b.y()) + kWindowMargin));
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & cv::Rect(0, 0, size.width, size.height);
}

void runSet(const char* title, const std::vector<Frame>& frames, int runs) {
  FastLineFinder flf;
  auto lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<std::pair<std::string, Detector>> full{
      {"FLF default buckets (8 x 45 deg)", flfDetector(flf, FlfParams{})},
      {"LSD (cv::createLineSegmentDetector)", [&lsd](const cv::Mat& img, const cv::Rect& w) {
         std::vector<cv::Vec4f> v;
         lsd->detect(img(w), v);
         return fromVec4f(v, w.tl());
       }}};
#ifdef FLF_BENCH_HAVE_FLD
  auto fld = cv::ximgproc::createFastLineDetector();
  full.push_back({"FLD (cv::ximgproc::createFastLineDetector)", [&fld](const cv::Mat& img, const cv::Rect& w) {
                    std::vector<cv::Vec4f> v;
                    fld->detect(img(w), v);
                    return fromVec4f(v, w.tl());
                  }});
#endif
  std::vector<Result> whole(full.size()), windowed(full.size());
  std::vector<double> cc_ms, window_px;
  std::pair<int, int> by_boundary[3] = {};  // edges, found; < 5, 5-10, >= 10 deg from a boundary
  long true_edges = 0;
  for (const Frame& f : frames) {
    if (f.edges.empty()) continue;
    true_edges += static_cast<long>(f.edges.size());
    const cv::Rect all(0, 0, f.image.cols, f.image.rows);
    for (std::size_t k = 0; k < full.size(); ++k)
      measure(full[k].second, f.image, all, f.edges, k == 0 ? 5 * runs : runs, whole[k]);
    // The same grouping done by OpenCV: one connectedComponentsWithStats per bucket on the
    // FLF's bucket-label image (PASS 1, 1.1.4, without the rest of the FLF).
    std::vector<aura::vision::Line> lines;
    flf.find(f.image, all, FlfParams{}, lines);
    const cv::Mat buckets = flf.bucketLabels().clone();
    // L2585: untuned buckets fragment lines. Default-bucket recall against how far each edge's
    // gradient lies from a boundary of the 8 x 45 deg partition.
    std::vector<Segment> found;
    for (const auto& l : lines) found.push_back({l.p1, l.p2});
    found = longOnly(found);
    for (const Segment& t : f.edges) {
      const double gradient = std::atan2(t.b.y() - t.a.y(), t.b.x() - t.a.x()) + 0.5 * kPi;
      const double from_boundary = std::fabs(std::remainder(gradient - kPi / 8.0, kPi / 4.0));
      const std::size_t bin = std::min<std::size_t>(2, static_cast<std::size_t>(from_boundary / (5.0 * kPi / 180.0)));
      ++by_boundary[bin].first;
      if (coveredLength(t, found) >= kMinCover * t.length()) ++by_boundary[bin].second;
    }
    cv::Mat mask, labels, stats, centroids;
    for (int i = 0; i < runs; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int b = 0; b < 8; ++b) {
        cv::compare(buckets, b, mask, cv::CMP_EQ);
        cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
      }
      cc_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    // One edge, windowed; FLF buckets tuned to it.
    const Segment target = longest(f.edges);
    const cv::Rect w = windowAround(target, f.image.size());
    window_px.push_back(w.area());
    FlfParams tuned;
    tuned.buckets = aura::vision::bucketsForLine(std::atan2(target.b.y() - target.a.y(), target.b.x() - target.a.x()),
                                                 aura::vision::kTunedBucketWidth, true);
    FastLineFinder flf_window;
    std::vector<Detector> win{flfDetector(flf_window, tuned)};
    for (std::size_t k = 1; k < full.size(); ++k) win.push_back(full[k].second);
    for (std::size_t k = 0; k < win.size(); ++k)
      measure(win[k], f.image, w, {target}, k == 0 ? 5 * runs : runs, windowed[k]);
  }
  std::printf("\n%s: %zu frames, %ld true edges, median window %.0f px\n", title, frames.size(), true_edges,
              median(window_px));
  std::printf("%-44s %9s %8s %8s %8s | %10s %8s %8s\n", "detector", "ms/frame", "recall%", "prec%", "seg/frm",
              "ms/window", "recall%", "seg/win");
  for (std::size_t k = 0; k < full.size(); ++k) {
    const std::string name = k == 0 ? "FLF (full: default; window: tuned 40 deg)" : full[k].first;
    std::printf("%-44s %9.3f %8.1f %8.1f %8.1f | %10.3f %8.1f %8.1f\n", name.c_str(), median(whole[k].ms),
                whole[k].score.recall(), whole[k].score.precision(),
                static_cast<double>(whole[k].score.segments) / frames.size(), median(windowed[k].ms),
                windowed[k].score.recall(), static_cast<double>(windowed[k].score.segments) / frames.size());
  }
  std::printf("%-44s %9.3f   (PASS 1 grouping alone, 8 x connectedComponentsWithStats)\n",
              "OpenCV CC per bucket on the FLF buckets", median(cc_ms));
  const char* bins[3] = {"< 5", "5-10", ">= 10"};
  std::printf("FLF default-bucket recall by the edge gradient's distance from a bucket boundary:");
  for (int b = 0; b < 3; ++b)
    std::printf("  %s deg %d/%d", bins[b], by_boundary[b].second, by_boundary[b].first);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir, write_dir;
  int frames = 20, runs = 20;
  std::uint64_t seed = 1987;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--frames") frames = std::atoi(next().c_str());
    else if (a == "--runs") runs = std::max(1, std::atoi(next().c_str()));
    else if (a == "--seed") seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--write") write_dir = next();
    else if (a == "-h" || a == "--help") {
      std::printf("usage: %s [DIR] [--frames N] [--runs N] [--seed S] [--write DIR]\n", argv[0]);
      return 0;
    } else dir = a;
  }
  cv::setNumThreads(1);
#ifndef FLF_BENCH_HAVE_FLD
  std::printf("opencv2/ximgproc.hpp not found: FLD skipped\n");
#endif
  std::printf("OpenCV %s; found = covered >= %.0f%% by segments within %.0f px and %.0f deg; segments < %.0f px dropped\n",
              CV_VERSION, 100.0 * kMinCover, kMaxDistance, kMaxAngle * 180.0 / kPi, kMinSegment);
  if (!dir.empty()) {
    const std::vector<Frame> set = readFrames(dir);
    if (set.empty()) {
      std::fprintf(stderr, "no frames in %s\n", dir.c_str());
      return 1;
    }
    runSet(dir.c_str(), set, runs);
    return 0;
  }
  for (bool blurred : {false, true}) {
    std::vector<Frame> set;
    for (int i = 0; i < frames; ++i) set.push_back(syntheticFrame(i, seed + 1000 * blurred + i, blurred));
    if (!write_dir.empty()) {
      const std::string sub = write_dir + (blurred ? "/blurred" : "/sharp");
      cv::utils::fs::createDirectories(sub);
      for (const Frame& f : set)
        if (!writeFrame(sub, f)) std::fprintf(stderr, "cannot write %s/%s\n", sub.c_str(), f.name.c_str());
    }
    runSet(blurred ? "synthetic, blurred (Gaussian sigma 1.5) + noise sigma 5" : "synthetic, sharp + noise sigma 5",
           set, runs);
  }
  return 0;
}
