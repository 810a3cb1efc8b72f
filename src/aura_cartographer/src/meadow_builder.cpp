#include "aura_cartographer/meadow_builder.h"

#include "boost_geometry.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace aura {
namespace ltm {

using namespace bgeo;
using geom::Polygon;
using geom::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
double orient(const Vec2& o, const Vec2& a, const Vec2& b) { return cross(a - o, b - o); }
// Angle of the CCW rotation taking direction a to direction b, in [0, 2 pi).
double ccwAngle(const Vec2& a, const Vec2& b) {
  double t = std::atan2(cross(a, b), a.dot(b));
  if (t < 0) t += 2 * kPi;
  return t;
}
Vec2 leftNormal(const Vec2& d) { return Vec2(-d.y(), d.x()).normalized(); }
// clamp(floor(t), 0, n - 1) for a grid index, without a call to libm's floor (the baseline
// x86-64 target has no rounding instruction): a cast truncates, which is floor for t >= 0, and
// below 0 (or NaN) both give 0.
inline long gridIndex(double t, long n) {
  if (!(t > 0)) return 0;
  if (t >= static_cast<double>(n)) return n - 1;
  return static_cast<long>(t);
}
// std::floor to an integer, inline (exact below 2^63 in magnitude).
inline long long floorToInt(double x) {
  const long long t = static_cast<long long>(x);
  return static_cast<double>(t) > x ? t - 1 : t;
}
// std::llround, inline: x - trunc(x) is exact, so the half-way test is too.
inline long long roundHalfAway(double x) {
  const long long t = static_cast<long long>(x);
  const double f = x - static_cast<double>(t);
  return f >= 0.5 ? t + 1 : (f <= -0.5 ? t - 1 : t);
}
// A monotone stand-in for atan2(y, x) on (-2, 2] (the "diamond angle"): same order, same sign.
double pseudoAngle(double x, double y) {
  const double s = std::fabs(x) + std::fabs(y);
  if (s == 0) return 0.0;
  double a = y >= 0 ? (x >= 0 ? y / s : 1 - x / s) : (x < 0 ? 2 - y / s : 3 + x / s);
  return a > 2 ? a - 4 : a;
}

// A ring as geom::strictlyInside hands it to Boost (counter-clockwise, open, as it stands):
// converted once for the many points tested against one ring.
BPolygon plainBoost(const Polygon& p) {
  BPolygon out;
  for (const Vec2& v : geom::counterClockwise(p)) out.outer().emplace_back(v.x(), v.y());
  return out;
}

Polygon ringOf(const std::vector<BPoint>& r) {
  Polygon out;
  for (const BPoint& q : r) out.emplace_back(q.x(), q.y());
  return out;
}

// Rings of the Boolean operation in a canonical form. Where Clipper starts a ring, and in what
// order it lists rings, depends on geometry far away (its sweep over everything it was given);
// the canonical form does not, so the free space is the same whether obstacles far apart are
// unioned together or apart. It is the form Clipper itself gives a ring that nothing else
// disturbs: the ring ends at its lowest vertex (least y, then greatest x; where that vertex
// occurs more than once, at the occurrence that makes the least sequence), the holes of a
// component come by their highest vertex from the top down (greatest y, then least x), and
// the components, as they were taken off the operation's tree, from the bottom up.
bool vecLess(const Vec2& a, const Vec2& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); }
bool lowerThan(const Vec2& a, const Vec2& b) { return a.y() != b.y() ? a.y() < b.y() : a.x() > b.x(); }
void canonicalStart(Polygon* ring) {
  const size_t n = ring->size();
  if (n < 2) return;
  const Polygon& r = *ring;
  size_t best = 0;  // the start: the vertex after the lowest
  auto low = [&](size_t i) -> const Vec2& { return r[(i + n - 1) % n]; };
  for (size_t i = 1; i < n; ++i) {
    if (lowerThan(low(i), low(best))) {
      best = i;
    } else if (low(i) == low(best)) {
      for (size_t k = 0; k < n; ++k) {  // the rotation from i against the one from best
        const Vec2 &x = r[(i + k) % n], &y = r[(best + k) % n];
        if (x == y) continue;
        if (vecLess(x, y)) best = i;
        break;
      }
    }
  }
  std::rotate(ring->begin(), ring->begin() + static_cast<long>(best), ring->end());
}
// The highest vertex (greatest y, then least x).
const Vec2& topOf(const Polygon& r) {
  size_t t = 0;
  for (size_t i = 1; i < r.size(); ++i)
    if (r[i].y() > r[t].y() || (r[i].y() == r[t].y() && r[i].x() < r[t].x())) t = i;
  return r[t];
}
// a before b: holes from the top down; equal tops by length, then by sequence.
bool ringLess(const Polygon& a, const Polygon& b) {
  if (a.empty() || b.empty()) return a.size() < b.size();
  const Vec2 &ta = topOf(a), &tb = topOf(b);
  if (ta.y() != tb.y()) return ta.y() > tb.y();
  if (ta.x() != tb.x()) return ta.x() < tb.x();
  if (a.size() != b.size()) return a.size() < b.size();
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), vecLess);
}

// Quantized-coordinate lookup from generated C-space vertices to the original vertex they came
// from; Boolean operations keep input vertices exactly, new intersection points are looked up
// by nearest original.
// (An open-addressing table: one slot array, no allocation per entry.)
class OriginLookup {
 public:
  void add(const Vec2& p, int orig) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    const Key k = key(p);
    Slot& s = slots_[probe(k)];
    if (s.value < 0) ++used_;
    s.k = k;
    s.value = orig;  // a later vertex at the same key replaces the earlier
  }
  // Room for n entries without growing (the table's contents do not depend on its size).
  void reserve(size_t n) {
    size_t slots = 64;
    while (slots < 2 * n + 2) slots *= 2;
    if (slots > slots_.size()) {
      std::vector<Slot> old;
      old.swap(slots_);
      slots_.assign(slots, Slot());
      for (const Slot& s : old)
        if (s.value >= 0) slots_[probe(s.k)] = s;
    }
  }
  int find(const Vec2& p) const {
    if (used_ == 0) return -1;
    const Key k = key(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const Slot& s = slots_[probe({k.x + dx, k.y + dy})];
        if (s.value >= 0) return s.value;
      }
    return -1;
  }

 private:
  struct Key {
    long long x, y;
  };
  struct Slot {
    Key k{0, 0};
    int value = -1;  // -1: empty
  };
  static Key key(const Vec2& p) { return {roundHalfAway(p.x() * 1e6), roundHalfAway(p.y() * 1e6)}; }
  // The slot holding k, or the empty slot where it would go.
  size_t probe(const Key& k) const {
    uint64_t h = static_cast<uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL ^ (static_cast<uint64_t>(k.y) + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
    h ^= h >> 29;
    const size_t mask = slots_.size() - 1;
    for (size_t i = static_cast<size_t>(h) & mask;; i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (s.value < 0 || (s.k.x == k.x && s.k.y == k.y)) return i;
    }
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(std::max<size_t>(64, 2 * old.size()), Slot());
    for (const Slot& s : old)
      if (s.value >= 0) slots_[probe(s.k)] = s;
  }
  std::vector<Slot> slots_;
  size_t used_ = 0;
};

struct Grower {
  double d;
  const BuildParams& p;
  double chop_distance;
  double chop_max_angle;  // rad
  OriginLookup* origins;
  double overlap;  // m: pieces overlap by this much

  // The chain of C-space vertices that replaces a corner around which free space wraps:
  // from V + d n1 to V + d n2 (n1, n2 unit normals into free space of the two edges).
  // (Into *chain, which it clears first: one buffer serves every corner of a build.)
  void corner(const Vec2& V, const Vec2& n1, const Vec2& n2, int orig, std::vector<Vec2>* chain) const {
    std::vector<Vec2>& out = *chain;
    out.clear();
    const double delta = std::atan2(cross(n1, n2), n1.dot(n2));  // signed turn from n1 to n2
    const double turn = std::fabs(delta);
    out.push_back(V + d * n1);
    if (turn < 1e-9) {
      return;  // collinear edges: one point
    }
    const Vec2 b = (n1 + n2).normalized();
    const double alpha = kPi - turn;  // obstacle-side interior angle
    const double miter = d / std::cos(turn / 2);
    CornerMode mode = p.corner;
    if (mode == CornerMode::kChop && !(chop_distance < miter && alpha < chop_max_angle)) mode = CornerMode::kExtend;
    if (mode == CornerMode::kExtend) {
      out.push_back(V + miter * b);
    } else if (mode == CornerMode::kChop) {
      // The cut: points X with (X - V).b = chop_distance, met on each extended offset line.
      for (const Vec2* n : {&n1, &n2}) {
        Vec2 e = b - b.dot(*n) * *n;
        e.normalize();
        const double s = (chop_distance - d * n->dot(b)) / e.dot(b);
        out.push_back(V + d * *n + s * e);
      }
    } else {
      const double tmax = 2 * std::acos(d / (d + p.arc_tolerance));
      const int k = std::max(1, static_cast<int>(std::ceil(turn / tmax)));
      const double r = d / std::cos(turn / (2 * k));
      const double a0 = std::atan2(n1.y(), n1.x());
      for (int j = 0; j < k; ++j) {
        const double a = a0 + (j + 0.5) * delta / k;
        out.push_back(V + r * Vec2(std::cos(a), std::sin(a)));
      }
    }
    out.push_back(V + d * n2);
    for (const Vec2& q : out) origins->add(q, orig);
  }
  mutable std::vector<Vec2> chain_;
  mutable Polygon poly_;
  mutable std::vector<int> ids_;

  // The pieces whose union is an obstacle grown by d (ids: original vertex per vertex): for a
  // convex obstacle one convex ring; otherwise the polygon, a strip along every edge and a
  // corner piece at every convex corner. Strips are symmetric about their edge (their inner
  // half lies within d of the edge, inside the grown shape whatever the corner rule) and
  // overlap their neighbours, so the union never rests on pieces that merely abut.
  void growObstacle(const Polygon& poly_in, const std::vector<int>& ids_in, std::vector<Polygon>* pieces) const {
    // (Counter-clockwise copies in buffers kept from obstacle to obstacle.)
    Polygon& poly = poly_;
    std::vector<int>& ids = ids_;
    poly.assign(poly_in.begin(), poly_in.end());
    ids.assign(ids_in.begin(), ids_in.end());
    if (geom::signedArea(poly) < 0) {
      std::reverse(poly.begin(), poly.end());
      std::reverse(ids.begin(), ids.end());
    }
    const size_t n = poly.size();
    bool convex = true;
    for (size_t i = 0; i < n; ++i)
      if (orient(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]) < -1e-12) convex = false;
    auto normal = [&](size_t i) {  // outward (right-hand) normal of edge i -> i+1
      const Vec2 e = poly[(i + 1) % n] - poly[i];
      return Vec2(e.y(), -e.x()).normalized();
    };
    if (convex) {
      // The chains' end points (the offset edges' feet, V + d n) lie on the segments joining
      // neighbouring chains: collinear vertices that would only lengthen every ring scan.
      Polygon ring;
      ring.reserve(3 * n);
      for (size_t i = 0; i < n; ++i) {
        std::vector<Vec2>& chain = chain_;
        corner(poly[i], normal((i + n - 1) % n), normal(i), ids[i], &chain);
        if (chain.size() > 2) ring.insert(ring.end(), chain.begin() + 1, chain.end() - 1);
        else ring.insert(ring.end(), chain.begin(), chain.end());
      }
      pieces->push_back(std::move(ring));
      return;
    }
    pieces->push_back(poly);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % n], nn = normal(i);
      origins->add(a + d * nn, ids[i]);
      origins->add(b + d * nn, ids[(i + 1) % n]);
      const Vec2 t = (b - a).normalized() * overlap;
      pieces->push_back({a - t - d * nn, b + t - d * nn, b + t + d * nn, a - t + d * nn});
      if (orient(poly[(i + n - 1) % n], a, b) > 1e-12) {
        std::vector<Vec2> chain;
        corner(a, normal((i + n - 1) % n), nn, ids[i], &chain);
        chain.insert(chain.begin(), a);
        pieces->push_back(chain);
      }
    }
  }

  // The pieces of what the walls of a domain boundary (counter-clockwise, free space inside)
  // forbid: a strip of half-width d along every edge and the corner pieces where free space
  // wraps round a wall corner that juts in.
  void wallZone(const Polygon& ring, const std::vector<int>& ids, std::vector<Polygon>* pieces) const {
    const size_t n = ring.size();
    auto inward = [&](size_t i) { return leftNormal(ring[(i + 1) % n] - ring[i]); };
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % n], nn = inward(i);
      origins->add(a + d * nn, ids[i]);
      origins->add(b + d * nn, ids[(i + 1) % n]);
      const Vec2 t = (b - a).normalized() * overlap;
      pieces->push_back({a - t - d * nn, b + t - d * nn, b + t + d * nn, a - t + d * nn});
      if (orient(ring[(i + n - 1) % n], a, b) < -1e-12) {  // reflex: juts into free space
        std::vector<Vec2> chain;
        corner(a, inward((i + n - 1) % n), nn, ids[i], &chain);
        chain.insert(chain.begin(), a);
        pieces->push_back(chain);
      }
    }
  }
};

// ---------------------------------------------------------------------------------------------
// A region of the decomposition: a ring of vertex occurrences (bridge endpoints occur twice),
// free space on the left, with the kind and link of the edge that leaves each vertex.

struct RVertex {
  Vec2 p;
  int orig = -1;
  long seq = 0;  // position in the bridged ring: FIRST mode scans from the lowest
};
enum class EdgeKind : uint8_t { kWall, kObstacle, kSplit, kBridge };
const char* kindName(EdgeKind k) {
  switch (k) {
    case EdgeKind::kWall: return "wall";
    case EdgeKind::kObstacle: return "obstacle";
    case EdgeKind::kSplit: return "split";
    default: return "bridge";
  }
}
struct REdge {
  EdgeKind kind = EdgeKind::kWall;
  int link = -1;
};
struct Region {
  std::vector<RVertex> v;
  std::vector<REdge> e;  // e[i]: v[i] -> v[i+1]
  int component = 0;
  std::string terrain;
};

// The convex pieces of the decomposition and of the merge: each a range of one pool of
// vertices and edges (two allocations for them all, not two per piece).
struct Pieces {
  struct Piece {
    size_t first = 0, n = 0;  // its ring: v[first, first + n), e likewise
    int component = 0;
    const std::string* terrain = nullptr;  // its initial region's
  };
  std::vector<RVertex> v;
  std::vector<REdge> e;  // e[i]: v[i] -> v[i+1] (within a piece, round)
  std::vector<Piece> list;
  // Room for n more vertices, growing geometrically.
  void reserveMore(size_t n) {
    if (v.capacity() < v.size() + n) {
      v.reserve(std::max(2 * v.capacity(), v.size() + n));
      e.reserve(v.capacity());
    }
  }
};

// The cells of a uniform grid over the map's box, about one item per cell on average.
struct GridFrame {
  Vec2 lo;
  double h = 1.0;
  long nx = 1, ny = 1;

  GridFrame(const Vec2& lo_in, const Vec2& hi, size_t expected, double eps) : lo(lo_in) {
    const Vec2 span = (hi - lo).cwiseMax(Vec2(eps, eps));
    const double cell = std::sqrt(span.x() * span.y() / std::max<double>(1.0, static_cast<double>(expected)));
    h = std::max(cell, 1e3 * eps);
    nx = std::max(1L, std::min(4096L, static_cast<long>(std::ceil(span.x() / h))));
    ny = std::max(1L, std::min(4096L, static_cast<long>(std::ceil(span.y() / h))));
    h = std::max(h, std::max(span.x() / static_cast<double>(nx), span.y() / static_cast<double>(ny)));
  }
  long col(double x) const { return gridIndex((x - lo.x()) / h, nx); }
  long row(double y) const { return gridIndex((y - lo.y()) / h, ny); }
  size_t cells() const { return static_cast<size_t>(nx * ny); }
};

// All edges laid so far (walls, bridges, diagonals), for clear-segment tests: a uniform grid
// over the map's box, each edge listed in every cell its eps-widened segment meets. A query
// walks the cells its own segment meets and stops at the first blocking edge. (A Boost R-tree
// did the same job at several times the cost: its segment-box predicate dominated the build.)
class EdgeIndex {
 public:
  EdgeIndex(double eps, const Vec2& lo, const Vec2& hi, size_t expected_edges)
      : eps_(eps), g_(lo, hi, expected_edges, eps), head_(g_.cells(), -1), tail_(g_.cells(), -1) {
    segs_.reserve(2 * expected_edges);
    mark_.reserve(2 * expected_edges);
    chain_.reserve(4 * expected_edges);
  }
  const GridFrame& frame() const { return g_; }
  // The edges laid before the first query are filed in one block per cell (counted, then
  // placed); later ones are chained to their cells. Either way a cell lists its edges in the
  // order they were laid.
  void add(const Vec2& a, const Vec2& b) {
    const int id = static_cast<int>(segs_.size());
    segs_.push_back({a, b, (b - a).norm(), a.cwiseMin(b), a.cwiseMax(b)});
    mark_.push_back(0);
    if (!frozen_) return;
    forCells(a, b, [&](size_t c) {
      const int e = static_cast<int>(chain_.size());
      chain_.push_back({id, -1});
      if (tail_[c] < 0) head_[c] = e;
      else chain_[static_cast<size_t>(tail_[c])].next = e;
      tail_[c] = e;
      return true;
    });
  }
  // The open segment a-b crosses no edge and passes through no edge endpoint.
  bool clear(const Vec2& a, const Vec2& b) {
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len < eps_) return false;
    freeze();
    nextStamp();
    // An edge blocks only if it comes within eps of the segment: one whose box is farther
    // from the segment's box cannot.
    const Vec2 lo = a.cwiseMin(b) - Vec2(2 * eps_, 2 * eps_), hi = a.cwiseMax(b) + Vec2(2 * eps_, 2 * eps_);
    auto blocking = [&](int id) {
      const Seg& s = segs_[static_cast<size_t>(id)];
      if (s.hi.x() < lo.x() || s.lo.x() > hi.x() || s.hi.y() < lo.y() || s.lo.y() > hi.y()) return false;
      return blocks(a, b, d, len, s);
    };
    // The edge that blocked the last query first: queries come in runs round one obstacle or
    // one region, and what hid one candidate often hides the next.
    if (last_blocker_ >= 0 && blocking(last_blocker_)) return false;
    return forCells(a, b, [&](size_t c) {
      return eachIn(c, [&](int id) {
        unsigned& m = mark_[static_cast<size_t>(id)];
        if (m == stamp_) return true;
        m = stamp_;
        if (!blocking(id)) return true;
        last_blocker_ = id;
        return false;
      });
    });
  }
  // The open segment a-b crosses none of the edges p[i]-p[i+1] of a closed ring (given as a
  // callable yielding the ring's points in turn, n of them), by the same test as clear().
  template <class At>
  bool clearOfRing(const Vec2& a, const Vec2& b, size_t n, At&& at) const {
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len < eps_) return false;
    const Vec2 lo = a.cwiseMin(b) - Vec2(2 * eps_, 2 * eps_), hi = a.cwiseMax(b) + Vec2(2 * eps_, 2 * eps_);
    Vec2 p = at(n - 1);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 q = at(i);
      Seg s{p, q, 0.0, p.cwiseMin(q), p.cwiseMax(q)};
      p = q;
      if (s.hi.x() < lo.x() || s.lo.x() > hi.x() || s.hi.y() < lo.y() || s.lo.y() > hi.y()) continue;
      s.len = (s.q - s.p).norm();
      if (blocks(a, b, d, len, s)) return false;
    }
    return true;
  }
  // An edge the ray o + t dir meets at the least t > t_min (its end points in *p, *q), walking
  // the cells along the ray until the nearest meeting is behind it. False if there is none.
  bool firstHit(const Vec2& o, const Vec2& dir, double t_min, Vec2* p, Vec2* q) {
    freeze();
    nextStamp();
    long cx = g_.col(o.x()), cy = g_.row(o.y());
    const long sx = dir.x() > 0 ? 1 : -1, sy = dir.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    // Ray parameter of the next vertical and horizontal cell boundary, and per cell.
    double tx = inf, ty = inf, dtx = inf, dty = inf;
    if (dir.x() != 0) {
      tx = (g_.lo.x() + static_cast<double>(cx + (sx > 0 ? 1 : 0)) * g_.h - o.x()) / dir.x();
      dtx = g_.h / std::fabs(dir.x());
    }
    if (dir.y() != 0) {
      ty = (g_.lo.y() + static_cast<double>(cy + (sy > 0 ? 1 : 0)) * g_.h - o.y()) / dir.y();
      dty = g_.h / std::fabs(dir.y());
    }
    double best = inf;
    int hit = -1;
    for (;;) {
      eachIn(static_cast<size_t>(cy * g_.nx + cx), [&](int id) {
        unsigned& m = mark_[static_cast<size_t>(id)];
        if (m == stamp_) return true;
        m = stamp_;
        const Seg& s = segs_[static_cast<size_t>(id)];
        const Vec2 e = s.q - s.p, w = s.p - o;
        const double den = cross(dir, e);
        if (den == 0) return true;
        const double t = cross(w, e) / den, f = cross(w, dir) / den;
        if (f >= 0 && f <= 1 && t > t_min && t < best) {
          best = t;
          hit = id;
        }
        return true;
      });
      if (best <= std::min(tx, ty)) break;
      if (tx < ty) {
        cx += sx;
        if (cx < 0 || cx >= g_.nx) break;
        tx += dtx;
      } else {
        cy += sy;
        if (cy < 0 || cy >= g_.ny) break;
        ty += dty;
      }
    }
    if (hit < 0) return false;
    *p = segs_[static_cast<size_t>(hit)].p;
    *q = segs_[static_cast<size_t>(hit)].q;
    return true;
  }

 private:
  // Files the edges laid so far, block by block, once.
  void freeze() {
    if (frozen_) return;
    frozen_ = true;
    // (One walk per edge: its cells are noted, then counted and placed in edge order.)
    std::vector<std::pair<unsigned, int>> filed;  // (cell, edge)
    filed.reserve(3 * segs_.size());
    for (size_t id = 0; id < segs_.size(); ++id)
      forCells(segs_[id].p, segs_[id].q, [&](size_t c) {
        filed.push_back({static_cast<unsigned>(c), static_cast<int>(id)});
        return true;
      });
    start_.assign(g_.cells() + 1, 0);
    for (const auto& [c, id] : filed) ++start_[c + 1];
    for (size_t c = 0; c < g_.cells(); ++c) start_[c + 1] += start_[c];
    block_.resize(filed.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (const auto& [c, id] : filed) block_[static_cast<size_t>(fill[c]++)] = id;
  }
  // Calls f(id) for cell c's edges in the order they were laid, until f says stop.
  template <class F>
  bool eachIn(size_t c, F&& f) const {
    for (int i = start_[c], e = start_[c + 1]; i < e; ++i)
      if (!f(block_[static_cast<size_t>(i)])) return false;
    for (int e = head_[c]; e >= 0; e = chain_[static_cast<size_t>(e)].next)
      if (!f(chain_[static_cast<size_t>(e)].id)) return false;
    return true;
  }
  void nextStamp() {
    if (++stamp_ == 0) {
      std::fill(mark_.begin(), mark_.end(), 0u);
      stamp_ = 1;
    }
  }
  // Calls f(cell) for every cell within w of the segment a-b, row by row, until f says stop.
  template <class F>
  bool forCells(const Vec2& a, const Vec2& b, F&& f) const {
    const double w = 2 * eps_;
    const double ymin = std::min(a.y(), b.y()), ymax = std::max(a.y(), b.y());
    const double dy = b.y() - a.y(), dx = b.x() - a.x();
    const long r0 = g_.row(ymin - w), r1 = g_.row(ymax + w);
    for (long r = r0; r <= r1; ++r) {
      // The part of the segment whose y lies within w of this row.
      const double y0 = std::max(ymin, g_.lo.y() + static_cast<double>(r) * g_.h - w);
      const double y1 = std::min(ymax, g_.lo.y() + static_cast<double>(r + 1) * g_.h + w);
      double x0, x1;
      if (r0 == r1 || std::fabs(dy) < 1e-300) {
        x0 = std::min(a.x(), b.x());
        x1 = std::max(a.x(), b.x());
      } else {
        const double xa = a.x() + (std::clamp(y0, ymin, ymax) - a.y()) * dx / dy;
        const double xb = a.x() + (std::clamp(y1, ymin, ymax) - a.y()) * dx / dy;
        x0 = std::min(xa, xb);
        x1 = std::max(xa, xb);
      }
      const long c1 = g_.col(x1 + w);
      for (long c = g_.col(x0 - w); c <= c1; ++c)
        if (!f(static_cast<size_t>(r * g_.nx + c))) return false;
    }
    return true;
  }
  bool same(const Vec2& x, const Vec2& y) const { return (x - y).squaredNorm() < eps_ * eps_; }
  bool onOpen(const Vec2& a, const Vec2& d, double len, const Vec2& q) const {
    const double dist = cross(d, q - a) / len;
    if (std::fabs(dist) > eps_) return false;
    const double t = d.dot(q - a) / (len * len);
    return t > eps_ / len && t < 1 - eps_ / len;
  }
  struct Seg {
    Vec2 p, q;
    double len;
    Vec2 lo, hi;  // its box
  };
  bool blocks(const Vec2& a, const Vec2& b, const Vec2& d, double len, const Seg& s) const {
    const Vec2 &p = s.p, &q = s.q;
    // An edge that ends exactly where the segment does (the usual case: the edges at the
    // segment's own ends) blocks only if its other end lies on the segment: the tests below
    // come to that (its distance from the line is exactly 0, and it shares an end).
    if ((p.x() == a.x() && p.y() == a.y()) || (p.x() == b.x() && p.y() == b.y()))
      return !same(q, a) && !same(q, b) && onOpen(a, d, len, q);
    if ((q.x() == a.x() && q.y() == a.y()) || (q.x() == b.x() && q.y() == b.y()))
      return !same(p, a) && !same(p, b) && onOpen(a, d, len, p);
    // Both ends farther than eps from the line on the same side: neither lies on the segment
    // (onOpen measures the same distances) and the two cannot cross.
    const double e1 = cross(d, p - a) / len, e2 = cross(d, q - a) / len;
    if ((e1 > eps_ && e2 > eps_) || (e1 < -eps_ && e2 < -eps_)) return false;
    if (!same(p, a) && !same(p, b) && onOpen(a, d, len, p)) return true;
    if (!same(q, a) && !same(q, b) && onOpen(a, d, len, q)) return true;
    const bool shares = same(p, a) || same(p, b) || same(q, a) || same(q, b);
    if (shares) return false;
    const double o1 = orient(a, b, p), o2 = orient(a, b, q);
    const double elen = s.len;
    if (elen < eps_) return false;
    const double o3 = orient(p, q, a), o4 = orient(p, q, b);
    const double t1 = eps_ * len, t2 = eps_ * elen;
    return ((o1 > t1 && o2 < -t1) || (o1 < -t1 && o2 > t1)) && ((o3 > t2 && o4 < -t2) || (o3 < -t2 && o4 > t2));
  }

  double eps_;
  GridFrame g_;
  bool frozen_ = false;
  std::vector<int> start_, block_;  // cell c's block: block_[start_[c], start_[c + 1])
  struct Link {
    int id, next;
  };
  std::vector<int> head_, tail_;  // cell c's chain of later edges
  std::vector<Link> chain_;
  std::vector<Seg> segs_;
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  int last_blocker_ = -1;  // the edge found blocking last
};

// Points (vertex occurrences of the decomposition) on the edge index's grid, for "which
// vertices lie near this triangle" without a scan of the region.
class PointGrid {
 public:
  explicit PointGrid(const GridFrame& g) : g_(g), head_(g.cells(), -1), tail_(g.cells(), -1) {}
  // As in EdgeIndex: the points added before the first query are filed in one block per cell,
  // later ones chained to their cells; a cell lists its points in the order they came.
  void reserve(size_t n) { pending_.reserve(n); }
  void add(const Vec2& p, int id) {
    const size_t c = cellOf(p);
    if (!frozen_) {
      pending_.push_back({{p, id}, c});
      return;
    }
    const int e = static_cast<int>(chain_.size());
    chain_.push_back({{p, id}, -1});
    if (tail_[c] < 0) head_[c] = e;
    else chain_[static_cast<size_t>(tail_[c])].next = e;
    tail_[c] = e;
  }
  // Calls f(id) for every point within m of each side line of the triangle x, y, z (a
  // superset of the points within m of the triangle), visiting the cells of the triangle's
  // x-extent within each row's band.
  template <class F>
  void nearTriangle(const Vec2& x, const Vec2& y, const Vec2& z, double m, F&& f) {
    freeze();
    const Vec2* corner[3] = {&x, &y, &z};
    if (orient(x, y, z) < 0) std::swap(corner[1], corner[2]);
    // Inward unit normals and offsets of the sides: n.q >= off - m holds near the triangle.
    Vec2 normal[3];
    double off[3];
    for (int k = 0; k < 3; ++k) {
      const Vec2 e = *corner[(k + 1) % 3] - *corner[k];
      const double len = e.norm();
      normal[k] = len > 0 ? Vec2(-e.y() / len, e.x() / len) : Vec2(0, 0);
      off[k] = normal[k].dot(*corner[k]) - m;
    }
    const double ymin = std::min({x.y(), y.y(), z.y()}), ymax = std::max({x.y(), y.y(), z.y()});
    const long r0 = g_.row(ymin - m), r1 = g_.row(ymax + m);
    for (long r = r0; r <= r1; ++r) {
      const double y0 = g_.lo.y() + static_cast<double>(r) * g_.h - m, y1 = y0 + g_.h + 2 * m;
      double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
      for (int k = 0; k < 3; ++k) {
        const Vec2 &p = *corner[k], &q = *corner[(k + 1) % 3];
        const double lo = std::min(p.y(), q.y()), hi = std::max(p.y(), q.y());
        if (hi < y0 || lo > y1) continue;
        for (double yy : {std::clamp(y0, lo, hi), std::clamp(y1, lo, hi)}) {
          const double xx = hi > lo ? p.x() + (yy - p.y()) * (q.x() - p.x()) / (q.y() - p.y()) : p.x();
          x0 = std::min({x0, xx, hi > lo ? xx : q.x()});
          x1 = std::max({x1, xx, hi > lo ? xx : q.x()});
        }
      }
      if (!(x0 <= x1)) continue;
      const long c1 = g_.col(x1 + m);
      for (long c = g_.col(x0 - m); c <= c1; ++c)
        eachIn(static_cast<size_t>(r * g_.nx + c), [&](const Item& it) {
          if (normal[0].dot(it.p) >= off[0] && normal[1].dot(it.p) >= off[1] && normal[2].dot(it.p) >= off[2]) f(it.id);
        });
    }
  }

 private:
  struct Item {
    Vec2 p;
    int id;
  };
  size_t cellOf(const Vec2& p) const { return static_cast<size_t>(g_.row(p.y()) * g_.nx + g_.col(p.x())); }
  void freeze() {
    if (frozen_) return;
    frozen_ = true;
    start_.assign(g_.cells() + 1, 0);
    for (const Pending& x : pending_) ++start_[x.cell + 1];
    for (size_t c = 0; c < g_.cells(); ++c) start_[c + 1] += start_[c];
    block_.resize(pending_.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (const Pending& x : pending_) block_[static_cast<size_t>(fill[x.cell]++)] = x.item;
    std::vector<Pending>().swap(pending_);
  }
  template <class F>
  void eachIn(size_t c, F&& f) const {
    for (int i = start_[c], e = start_[c + 1]; i < e; ++i) f(block_[static_cast<size_t>(i)]);
    for (int e = head_[c]; e >= 0; e = chain_[static_cast<size_t>(e)].next) f(chain_[static_cast<size_t>(e)].item);
  }
  struct Link {
    Item item;
    int next;
  };
  struct Pending {
    Item item;
    size_t cell;
  };
  GridFrame g_;
  bool frozen_ = false;
  std::vector<Pending> pending_;
  std::vector<Item> block_;
  std::vector<int> start_;
  std::vector<int> head_, tail_;
  std::vector<Link> chain_;
};

// The reflex angles (pseudo-angles) in the decomposition, with their counts, bucketed by
// 2^-38 (3.6e-12): whether another angle lies within 2e-12 of one, in constant time.
class NearTies {
 public:
  // Room for n angles without growing (what the table answers does not depend on its size).
  void reserve(size_t n) {
    size_t slots = 256;
    while (slots < 2 * (n + 1)) slots *= 2;
    if (slots > slots_.size()) grow(slots);
  }
  void add(double v) {
    if (2 * (used_ + 1) > slots_.size()) grow(std::max<size_t>(256, 2 * slots_.size()));
    const long long k = key(v);
    for (size_t i = home(k);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (!s.used) {
        s = {v, k, 1, true};
        ++used_;
        return;
      }
      if (s.k == k && s.w == v) {
        ++s.n;
        return;
      }
    }
  }
  void remove(double v) {
    if (slots_.empty()) return;
    const long long k = key(v);
    for (size_t i = home(k);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (!s.used) return;
      if (s.k == k && s.w == v) {
        if (s.n > 0) --s.n;  // at 0 the slot stays, counted as no angle
        return;
      }
    }
  }
  // An angle other than v in [lo, hi] (an interval under 2^-38 wide).
  bool other(double v, double lo, double hi) const {
    if (slots_.empty()) return false;
    for (long long k = key(lo); k <= key(hi); ++k)
      for (size_t i = home(k);; i = (i + 1) & (slots_.size() - 1)) {
        const Slot& s = slots_[i];
        if (!s.used) break;
        if (s.k == k && s.n > 0 && s.w != v && s.w >= lo && s.w <= hi) return true;
      }
    return false;
  }

 private:
  // (One open-addressing table of (angle, count) slots, probed from the angle's bucket.)
  struct Slot {
    double w = 0.0;
    long long k = 0;
    int n = 0;
    bool used = false;
  };
  static long long key(double v) { return floorToInt(v * 0x1p38); }
  size_t home(long long k) const {
    uint64_t h = static_cast<uint64_t>(k) * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 31;
    return static_cast<size_t>(h) & (slots_.size() - 1);
  }
  void grow(size_t slots) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(slots, Slot());
    used_ = 0;
    for (const Slot& s : old)
      if (s.used && s.n > 0) {
        size_t i = home(s.k);
        while (slots_[i].used) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = s;
        ++used_;
      }
  }
  std::vector<Slot> slots_;
  size_t used_ = 0;
};

// q strictly inside the simple ring p (either orientation), by the parity of the edges a ray
// from q towards +x crosses, orientation signs deciding; false on an edge. (For a point well off
// the ring, what geom::strictlyInside answers, without a copy of the ring for Boost.)
bool insideRing(const Vec2& q, const Polygon& p) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const Vec2 &a = p[j], &b = p[i];
    const double o = orient(a, b, q);
    if (o == 0 && q.x() >= std::min(a.x(), b.x()) && q.x() <= std::max(a.x(), b.x()) && q.y() >= std::min(a.y(), b.y()) &&
        q.y() <= std::max(a.y(), b.y()))
      return false;
    if ((a.y() > q.y()) != (b.y() > q.y()) && (b.y() > a.y() ? o > 0 : o < 0)) in = !in;
  }
  return in;
}

// Direction dir leaves vertex cur (ring neighbours prev, next; free space on the left) into the
// free space strictly inside its wedge (by more than eps_angle radians from either side), by
// orientation tests alone: this runs for every candidate split and link.
bool inWedgeAt(const Vec2& prev, const Vec2& cur, const Vec2& next, const Vec2& dir, double eps_angle) {
  const Vec2 out = next - cur, in = prev - cur;
  const double nd = dir.norm();
  const double tol_o = eps_angle * out.norm() * nd, tol_i = eps_angle * in.norm() * nd;
  const double s = cross(out, in);
  if (s > 0) return cross(out, dir) > tol_o && cross(dir, in) > tol_i;         // convex wedge
  if (s < 0) return !(cross(in, dir) >= -tol_i && cross(dir, out) >= -tol_o);  // reflex: not in the complement
  if (out.dot(in) < 0) return cross(out, dir) > tol_o;                          // straight: a half-plane
  return false;                                                                 // a needle: no wedge
}
bool inWedge(const std::vector<RVertex>& v, size_t i, const Vec2& dir, double eps_angle) {
  const size_t n = v.size();
  return inWedgeAt(v[(i + n - 1) % n].p, v[i].p, v[(i + 1) % n].p, dir, eps_angle);
}

// The interior angle at y (ring x -> y -> z) as a pseudo-angle in [0, 4) (monotone in the
// angle; 2 is a straight angle) where the turn is to the right (a reflex vertex), else 2:
// enough to rank concave vertices without trigonometry.
double reflexPseudoAngle(const Vec2& x, const Vec2& y, const Vec2& z) {
  const double o = orient(x, y, z);
  if (!(o < 0 || (o == 0 && (y - x).dot(z - y) < 0))) return 2.0;
  const Vec2 out = z - y, in = x - y;
  const double a = pseudoAngle(out.dot(in), cross(out, in));
  return a < 0 ? a + 4 : a;
}

// Recursive convex decomposition (L1441-1504) with an explicit stack of regions. The regions
// share one pool of vertex occurrences linked into rings, so a split costs two new occurrences
// and the relabelling of its smaller child, not copies of both. In a large region the concave
// vertex comes from its heap of reflex occurrences and the "opposite" victim from the vertices
// near the bisector (nearVictim); a small region, and every other victim mode, is scanned, which
// is cheaper there. Either way the choice is the scan's, tie for tie.
struct Decomposer {
  const BuildParams& p;
  EdgeIndex& edges;
  int& next_link;
  BuildStats& stats;
  double eps;  // the build's scale-relative tolerance

  static constexpr double kEpsAngle = 1e-9;
  struct Occ {
    Vec2 p;
    int orig = -1;
    int label = 0;      // index in its initial region's ring: the order of the region's scans
    double th = 2.0;    // reflexPseudoAngle in the current region
    REdge e;            // the edge to next
    int next = -1, prev = -1;
    int region = -1;
    unsigned version = 0;  // bumped with every new th: heap entries of older ones are stale
    bool counted = false;  // th is in `ties`
  };
  std::vector<Occ> occ;
  // A reflex occurrence as its region's heap holds it (stale once the occurrence has left the
  // region or changed its angle).
  struct Ranked {
    double th;
    long label;
    int o;
    unsigned version;
  };
  static constexpr int kLarge = 64;  // occurrences from which a region is searched, not scanned
  // A region's scans run round its ring from its start (A5). A bridged ring is numbered
  // (RVertex::seq) and the halves of a split start at their lowest number, as the parent's
  // order runs; a component without holes is not, and its halves start at the split's ends.
  struct RegionInfo {
    int start;  // the occurrence its scans start from
    int root;   // the initial region (component, terrain, numbering) it came from
    int size;
    bool heaped;               // large and of a numbered ring
    std::vector<Ranked> heap;  // if heaped: best (by split mode, then label) first
  };
  std::vector<RegionInfo> regions;
  struct Root {
    long ring;      // its ring's length: labels are below it
    bool numbered;  // a bridged ring
  };
  std::vector<Root> roots;
  NearTies ties;  // the reflex angles in heaps (and some that were)
  std::optional<PointGrid> points;
  double delta = 0.0;  // pseudo-angle within which a ray past a vertex passes within eps of it
  struct Cand {
    double key;
    double phi;
    long seq;  // position in the region's scan order
    int o;
    bool wedge;
  };
  std::vector<Cand> cands;
  std::vector<long> pick_heap;
  std::vector<int> band;
  std::vector<Ranked> popped;

  Decomposer(const BuildParams& params, EdgeIndex& index, int& link_counter, BuildStats& build_stats, double tolerance)
      : p(params), edges(index), next_link(link_counter), stats(build_stats), eps(tolerance) {}

  static bool isReflex(double th) { return th > 2.0 + 1e-9; }
  // a ranks below b in a heap: by angle (most: largest first; least: smallest; first: none),
  // then by ring order.
  bool below(const Ranked& a, const Ranked& b) const {
    if (p.split != SplitMode::kFirst && a.th != b.th) return p.split == SplitMode::kMost ? a.th < b.th : a.th > b.th;
    return a.label > b.label;
  }
  bool heapable(int root, int size) const { return size >= kLarge && roots[static_cast<size_t>(root)].numbered; }
  void push(int r, const Ranked& e) {
    auto& h = regions[static_cast<size_t>(r)].heap;
    h.push_back(e);
    std::push_heap(h.begin(), h.end(), [&](const Ranked& a, const Ranked& b) { return below(a, b); });
  }
  // Position of o in its region's scan order.
  long position(int o) const {
    const Occ& x = occ[static_cast<size_t>(o)];
    const RegionInfo& r = regions[static_cast<size_t>(x.region)];
    const long d = x.label - occ[static_cast<size_t>(r.start)].label;
    return d >= 0 ? d : d + roots[static_cast<size_t>(r.root)].ring;
  }
  const Vec2& pos(int o) const { return occ[static_cast<size_t>(o)].p; }
  int nxt(int o) const { return occ[static_cast<size_t>(o)].next; }
  int prv(int o) const { return occ[static_cast<size_t>(o)].prev; }
  // (Re)computes the angle at o from its current neighbours and lists it if reflex.
  void rank(int o) {
    Occ& x = occ[static_cast<size_t>(o)];
    if (x.counted) ties.remove(x.th);
    x.th = reflexPseudoAngle(pos(x.prev), x.p, pos(x.next));
    ++x.version;
    x.counted = isReflex(x.th) && regions[static_cast<size_t>(x.region)].heaped;
    if (x.counted) {
      ties.add(x.th);
      push(x.region, {x.th, x.label, o, x.version});
    }
  }

  // Splits until every region is convex; explicit stack (L1504): the last region pushed is
  // split first, the two halves of a split are pushed in ring order.
  Pieces run(const std::vector<Region>& initial) {
    Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), hi = -lo;
    // A split adds two occurrences and a region; there are fewer splits than reflex vertices.
    size_t total = 0;
    for (const Region& r : initial) total += r.v.size();
    occ.reserve(3 * total);
    regions.reserve(initial.size() + total + 1);
    ties.reserve(total);
    for (size_t ri = 0; ri < initial.size(); ++ri) {
      const Region& r = initial[ri];
      const int base = static_cast<int>(occ.size()), n = static_cast<int>(r.v.size());
      for (int i = 0; i < n; ++i) {
        Occ x;
        x.p = r.v[static_cast<size_t>(i)].p;
        x.orig = r.v[static_cast<size_t>(i)].orig;
        x.label = i;
        x.e = r.e[static_cast<size_t>(i)];
        x.next = base + (i + 1) % n;
        x.prev = base + (i + n - 1) % n;
        x.region = static_cast<int>(ri);
        occ.push_back(x);
        lo = lo.cwiseMin(x.p);
        hi = hi.cwiseMax(x.p);
      }
      roots.push_back({n, n > 1 && r.v[0].seq != r.v[1].seq});
      regions.push_back({base, static_cast<int>(ri), n, heapable(static_cast<int>(ri), n), {}});
      if (regions.back().heaped) regions.back().heap.reserve(static_cast<size_t>(n));
    }
    points.emplace(edges.frame());
    points->reserve(occ.size());
    for (size_t o = 0; o < occ.size(); ++o) {
      if (regions[static_cast<size_t>(occ[o].region)].size >= kLarge) points->add(occ[o].p, static_cast<int>(o));
      rank(static_cast<int>(o));
    }
    delta = occ.empty() ? 0.0 : eps / (2 * std::max(eps, (hi - lo).norm()));
    std::vector<int> stack;
    for (size_t ri = 0; ri < initial.size(); ++ri) stack.push_back(static_cast<int>(ri));
    Pieces out;
    out.list.reserve(initial.size() + total / 2);
    out.reserveMore(occ.capacity());  // every occurrence ends in one piece
    while (!stack.empty()) {
      const int r = stack.back();
      stack.pop_back();
      const int c = concave(r);
      if (c < 0) {
        std::vector<Ranked>().swap(regions[static_cast<size_t>(r)].heap);
        const Region& root = initial[static_cast<size_t>(regions[static_cast<size_t>(r)].root)];
        Pieces::Piece piece{out.v.size(), 0, root.component, &root.terrain};
        out.reserveMore(static_cast<size_t>(regions[static_cast<size_t>(r)].size));
        appendRing(r, &out.v, &out.e);
        piece.n = out.v.size() - piece.first;
        out.list.push_back(piece);
        continue;
      }
      const int v = victim(c);
      if (v < 0) {
        const Region reg = flatten(r);
        std::ostringstream os;
        os << "no clear split from the concave vertex at (" << pos(c).x() << ", " << pos(c).y() << ") of a "
           << reg.v.size() << "-vertex region";
        if (std::getenv("AURA_DEBUG_SPLIT")) {
          os.precision(12);
          const size_t n = reg.v.size();
          for (size_t i = 0; i < n; ++i)
            os << "\n  " << i << " (" << reg.v[i].p.x() << ", " << reg.v[i].p.y() << ") theta "
               << ccwAngle(reg.v[(i + 1) % n].p - reg.v[i].p, reg.v[(i + n - 1) % n].p - reg.v[i].p) * 180 / kPi
               << " edge " << kindName(reg.e[i].kind);
        }
        throw BuildError(os.str());
      }
      const auto [r1, r2] = split(r, c, v);
      stack.push_back(r1);
      stack.push_back(r2);
      ++stats.splits;
    }
    return out;
  }

  // The region's ring from its start, appended to *v and *e.
  void appendRing(int r, std::vector<RVertex>* v, std::vector<REdge>* e) const {
    const int start = regions[static_cast<size_t>(r)].start;
    int o = start;
    do {
      const Occ& x = occ[static_cast<size_t>(o)];
      v->push_back({x.p, x.orig, x.label});
      e->push_back(x.e);
      o = x.next;
    } while (o != start);
  }
  Region flatten(int r) const {
    Region reg;
    appendRing(r, &reg.v, &reg.e);
    return reg;
  }

  // Concave (reflex) vertex by mode (A5), or -1 if the region is convex. The text's rule is a
  // scan in ring order that moves to a vertex only when its angle beats the one held by more
  // than 1e-12; so near-equal angles go to the earlier vertex, not always the largest. Its
  // result depends only on the band of angles down to the first gap wider than that (every
  // vertex below the gap loses to every vertex in it): the band's values, each at its first
  // occurrence, are scanned the same way. A numbered ring's heap yields the band in order (the
  // best angle alone unless another angle lies within 2e-12 of it); other rings are scanned.
  int concave(int r) {
    const bool most = p.split == SplitMode::kMost, first = p.split == SplitMode::kFirst;
    RegionInfo& reg = regions[static_cast<size_t>(r)];
    if (!reg.heaped) {
      int c = -1;
      int o = reg.start;
      do {
        const double th = occ[static_cast<size_t>(o)].th;
        if (isReflex(th)) {
          if (c < 0) {
            c = o;
            if (first) break;
          } else if (most && th > occ[static_cast<size_t>(c)].th + 1e-12) {
            c = o;
          } else if (!most && !first && th < occ[static_cast<size_t>(c)].th - 1e-12) {
            c = o;
          }
        }
        o = nxt(o);
      } while (o != reg.start);
      return c;
    }
    auto& h = reg.heap;
    auto lower = [&](const Ranked& a, const Ranked& b) { return below(a, b); };
    auto valid = [&](const Ranked& e) {
      const Occ& x = occ[static_cast<size_t>(e.o)];
      return x.region == r && x.version == e.version;
    };
    auto drop = [&]() {
      std::pop_heap(h.begin(), h.end(), lower);
      h.pop_back();
    };
    while (!h.empty() && !valid(h.front())) drop();
    if (h.empty()) return -1;
    const double v = h.front().th;
    if (first || !ties.other(v, most ? v - 2e-12 : v, most ? v : v + 2e-12)) return h.front().o;
    band.clear();
    popped.clear();
    for (double last = v; !h.empty();) {
      const Ranked e = h.front();
      if (!valid(e)) {
        drop();
        continue;
      }
      if (most ? e.th < last - 2e-12 : e.th > last + 2e-12) break;
      drop();
      popped.push_back(e);
      if (band.empty() || occ[static_cast<size_t>(band.back())].th != e.th) band.push_back(e.o);  // lowest label first
      last = e.th;
    }
    for (const Ranked& e : popped) push(r, e);
    std::sort(band.begin(), band.end(), [&](int a, int b) { return occ[static_cast<size_t>(a)].label < occ[static_cast<size_t>(b)].label; });
    int c = band.front();
    for (int x : band) {
      const double th = occ[static_cast<size_t>(x)].th, thc = occ[static_cast<size_t>(c)].th;
      if (most ? th > thc + 1e-12 : th < thc - 1e-12) c = x;
    }
    return c;
  }

  // The candidate o for a split from c (bisector u), ranked by victim mode.
  Cand candidate(int o, const Vec2& c, const Vec2& u, const Vec2& out, const Vec2& in, double out_n, double in_n) const {
    const Vec2 d = pos(o) - c;
    // Signed angle from the bisector (+ to the left) as a pseudo-angle: monotone in the
    // angle, odd, no atan2.
    const double phi = pseudoAngle(u.dot(d), cross(u, d));
    // The resolving wedge: both new angles at c at most 180 degrees.
    // (Its length only where a cross product is negative: a tolerance below zero passes the rest.)
    const double co = cross(out, d), ci = cross(d, in);
    bool wedge = co >= 0 && ci >= 0;
    if (!wedge) {
      const double dn = d.norm();
      wedge = co >= -1e-9 * out_n * dn && ci >= -1e-9 * in_n * dn;
    }
    double key;
    switch (p.victim) {
      case VictimMode::kOpposite: key = std::fabs(phi) + (phi < 0 ? 0.0 : 1e-12); break;
      case VictimMode::kLeftmost: key = -phi; break;
      default: key = phi; break;
    }
    return {key, phi, position(o), o, wedge};
  }
  bool excluded(int o, int c) const {
    return o == c || o == nxt(c) || o == prv(c) || (pos(o) - pos(c)).squaredNorm() < 1e-18;
  }

  int victim(int c) {
    const Vec2& cp = pos(c);
    const Vec2 out = pos(nxt(c)) - cp, in = pos(prv(c)) - cp;
    // Bisector of the reflex interior angle, into the region, without trigonometry: with unit
    // vectors o along out and i along in (the interior angle T from o to i), rot90(o - i) and
    // -(o + i) both point along it, 2 sin(T/2) and -2 cos(T/2) long; their sum is at least 2
    // long for every reflex T, so it never comes from a cancellation.
    const Vec2 uo = out.normalized(), ui = in.normalized();
    const Vec2 w = Vec2(ui.y() - uo.y(), uo.x() - ui.x()) - (uo + ui);
    const Vec2 u = w / w.norm();
    int v = -1;
    if (p.victim == VictimMode::kOpposite && regions[static_cast<size_t>(occ[static_cast<size_t>(c)].region)].size >= kLarge &&
        nearVictim(c, u, out, in, &v))
      return v;
    cands.clear();
    const double out_n = out.norm(), in_n = in.norm();
    for (int o = nxt(c); o != c; o = nxt(o))
      if (!excluded(o, c)) cands.push_back(candidate(o, cp, u, out, in, out_n, in_n));
    return cands.empty() ? -1 : cands[static_cast<size_t>(pick(c).first)].o;
  }

  // The first clear candidate in rank order, resolving-wedge candidates first (A7): its index
  // in cands and the pass (0 wedge, 1 any), or (-1, -1).
  std::pair<long, int> pick(int c) {
    // Best key first, lazily: the best candidate is usually clear, so it is tried on its own
    // before a heap (linear to build) orders the rest.
    auto worse = [](const Cand& a, const Cand& b) { return a.key != b.key ? a.key > b.key : a.seq > b.seq; };
    {
      const Cand* top = nullptr;
      for (const Cand& k : cands)
        if ((!p.resolving_wedge || k.wedge) && (!top || worse(*top, k))) top = &k;
      if (top && clear(c, top->o)) return {top - cands.data(), p.resolving_wedge ? 0 : 1};
    }
    std::vector<long>& heap = pick_heap;
    for (int pass = p.resolving_wedge ? 0 : 1; pass < 2; ++pass) {
      heap.clear();
      for (size_t i = 0; i < cands.size(); ++i)
        if (pass == 1 || cands[i].wedge) heap.push_back(static_cast<long>(i));
      auto later = [&](long a, long b) { return worse(cands[static_cast<size_t>(a)], cands[static_cast<size_t>(b)]); };
      std::make_heap(heap.begin(), heap.end(), later);
      while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), later);
        const long k = heap.back();
        heap.pop_back();
        if (clear(c, cands[static_cast<size_t>(k)].o)) return {k, pass};
      }
    }
    return {-1, -1};
  }

  // The "opposite" victim from the vertices near the bisector, when that provably gives what
  // a scan of the whole region would. The bisector ray from c meets an edge a-b; every vertex
  // behind it, seen from c between a and b, is hidden by it, so only vertices in or near the
  // triangle c, a, b compete below the smaller of a's and b's angles from the bisector (and a
  // hair beyond: a sight line that close to a passes within eps of it, and so is blocked).
  // The search stands if its winner ranks below that bound, and, when no candidate of the
  // resolving wedge is clear, the whole wedge lies within it. Otherwise: false (scan).
  bool nearVictim(int c, const Vec2& u, const Vec2& out, const Vec2& in, int* v) {
    const Vec2& cp = pos(c);
    const double m = 1e4 * eps;  // the margin round the triangle: far above every tolerance
    Vec2 a, b;
    if (!edges.firstHit(cp, u, m, &a, &b)) return false;
    auto phiOf = [&](const Vec2& d) { return pseudoAngle(u.dot(d), cross(u, d)); };
    double pa = phiOf(a - cp), pb = phiOf(b - cp);
    if (pa < pb) {
      std::swap(a, b);
      std::swap(pa, pb);
    }
    const double ab = (b - a).norm();
    // a left of the ray, b right, less than 180 degrees apart; c well off the edge's line and
    // the ray not grazing it (a sight line near the line then meets it near the segment).
    if (!(pb <= 0 && pa >= 0 && pa - pb < 2) || ab < m || (a - cp).norm() < m || (b - cp).norm() < m) return false;
    if (std::fabs(orient(a, b, cp)) < std::max(m, 1e-3 * std::max((a - cp).norm(), (b - cp).norm())) * ab) return false;
    cands.clear();
    const double out_n = out.norm(), in_n = in.norm();
    const int r = occ[static_cast<size_t>(c)].region;
    points->nearTriangle(cp, a, b, m, [&](int o) {
      if (occ[static_cast<size_t>(o)].region == r && !excluded(o, c)) cands.push_back(candidate(o, cp, u, out, in, out_n, in_n));
    });
    const auto [w, pass] = pick(c);
    if (w < 0) return false;
    const double bound = std::min(pa, -pb) + delta / 2;
    if (cands[static_cast<size_t>(w)].key >= bound) return false;
    if (pass == 1 && p.resolving_wedge) {
      // The resolving wedge runs from -in to -out (with the candidates' tolerance).
      const double wedge = std::max(std::fabs(phiOf(-out)), std::fabs(phiOf(-in))) + 1e-8;
      if (wedge >= bound) return false;
    }
    *v = cands[static_cast<size_t>(w)].o;
    return true;
  }

  // A diagonal is clear if it leaves a and b into the region and meets no edge laid so far. In
  // a small region the region's own edges are tested instead of the map's: a segment that
  // starts and ends inside the region's wedges and crosses none of its edges lies inside it,
  // where no other edge comes (the edges never cross), so it is a valid split either way; on
  // every map of bench/meadow_hash.sh the two tests agree build for build.
  bool clear(int a, int b) {
    const Vec2 d = pos(b) - pos(a);
    if (!inWedgeAt(pos(prv(a)), pos(a), pos(nxt(a)), d, kEpsAngle) || !inWedgeAt(pos(prv(b)), pos(b), pos(nxt(b)), -d, kEpsAngle))
      return false;
    const RegionInfo& reg = regions[static_cast<size_t>(occ[static_cast<size_t>(a)].region)];
    if (reg.size <= kOwnEdges) {
      // (The ring's points are gathered once per region and split: pick tests several
      // diagonals of one region in a row.)
      const int r = occ[static_cast<size_t>(a)].region;
      if (r != ring_region || ring_split != split_count) {
        ring_region = r;
        ring_split = split_count;
        ring_pts.clear();
        int o = reg.start;
        do {
          ring_pts.push_back(pos(o));
          o = nxt(o);
        } while (o != reg.start);
      }
      return edges.clearOfRing(pos(a), pos(b), ring_pts.size(), [&](size_t i) -> const Vec2& { return ring_pts[i]; });
    }
    return edges.clear(pos(a), pos(b));
  }
  static constexpr int kOwnEdges = 32;
  std::vector<Vec2> ring_pts;  // region ring_region's points, as of split number ring_split
  int ring_region = -1;
  long ring_split = -1, split_count = 0;

  // Splits region r along a-b: the half a ... b (then the split edge back to a) and the half
  // b ... a. Each end gets a second occurrence; the smaller half takes a new region number.
  // Returns the halves' regions in that order.
  std::pair<int, int> split(int r, int a, int b) {
    const int link = next_link++;
    ++split_count;
    // Only a large region's diagonals go into the map's edge grid: the halves of a small one
    // are small, and test their diagonals against their own edges (clear); the grid's other
    // users, the large regions, lie outside it.
    if (regions[static_cast<size_t>(r)].size > kOwnEdges) edges.add(pos(a), pos(b));
    const int a2 = static_cast<int>(occ.size()), b2 = a2 + 1;
    for (int o : {a, b}) {
      Occ x = occ[static_cast<size_t>(o)];
      x.e = {EdgeKind::kSplit, link};
      x.th = 2.0;  // ranked below, once linked
      x.counted = false;
      occ.push_back(x);
    }
    // a ... pb -> b2 -> a (b2 closes the first half), b ... pa -> a2 -> b.
    const int pa = prv(a), pb = prv(b);
    occ[static_cast<size_t>(b2)].prev = pb;
    occ[static_cast<size_t>(b2)].next = a;
    occ[static_cast<size_t>(pb)].next = b2;
    occ[static_cast<size_t>(a)].prev = b2;
    occ[static_cast<size_t>(a2)].prev = pa;
    occ[static_cast<size_t>(a2)].next = b;
    occ[static_cast<size_t>(pa)].next = a2;
    occ[static_cast<size_t>(b)].prev = a2;
    // Where the halves' scans start: a numbered ring's order runs up from its start, so a half
    // that wraps past the end holds the parent's start (or the copy of it at the split's end).
    const int root = regions[static_cast<size_t>(r)].root, start = regions[static_cast<size_t>(r)].start;
    int start1 = a, start2 = b;
    if (roots[static_cast<size_t>(root)].numbered) {
      const long la = occ[static_cast<size_t>(a)].label, lb = occ[static_cast<size_t>(b)].label;
      if (lb < la) start1 = start == b ? b2 : start;
      if (la < lb) start2 = start == a ? a2 : start;
    }
    // Walk both halves in step: the one that closes first (after `steps`) is relabelled.
    int x = nxt(a), y = nxt(b), steps = 1;
    while (x != a && y != b) {
      x = nxt(x);
      y = nxt(y);
      ++steps;
    }
    const int fresh = static_cast<int>(regions.size());
    const int small = x == a ? a : b;
    RegionInfo& kept = regions[static_cast<size_t>(r)];
    kept.start = small == a ? start2 : start1;
    kept.size += 2 - steps;
    if (kept.heaped && !heapable(root, kept.size)) {
      kept.heaped = false;
      std::vector<Ranked>().swap(kept.heap);
    }
    regions.push_back({small == a ? start1 : start2, root, steps, heapable(root, steps), {}});
    // Its reflex occurrences go to the new region's heap; the parent's copies go stale.
    std::vector<Ranked>& h = regions.back().heap;
    const bool heaped = regions.back().heaped;
    if (heaped) h.reserve(static_cast<size_t>(steps));  // (its reflex occurrences, at most)
    int o = small;
    do {
      Occ& z = occ[static_cast<size_t>(o)];
      z.region = fresh;
      if (heaped && isReflex(z.th)) h.push_back({z.th, z.label, o, z.version});
      o = z.next;
    } while (o != small);
    std::make_heap(h.begin(), h.end(), [&](const Ranked& e, const Ranked& f) { return below(e, f); });
    for (int e : {a2, b2})
      if (regions[static_cast<size_t>(occ[static_cast<size_t>(e)].region)].size >= kLarge) points->add(pos(e), e);
    for (int e : {a, b2, b, a2}) rank(e);  // new neighbours
    return small == a ? std::make_pair(fresh, r) : std::make_pair(r, fresh);
  }
};

// ---------------------------------------------------------------------------------------------
// Attaching the obstacles (holes) of a free-space component to its border (L1439, A4): the
// globally nearest pair (vertex of an unattached obstacle, vertex of the region so far) whose
// segment is clear, repeatedly, each as two coincident passable links.

constexpr int kBlockedBudget = 12;  // blocked link candidates before a ring counts as hidden

struct Ring {
  std::vector<RVertex> v;
  std::vector<REdge> e;
};

// A large ring's vertices in order of squared distance from a point (the R-tree's own measure,
// so its order wherever the distances differ), found lazily on a uniform grid over the ring's
// box: squares of cells grow round the point's cell, and a vertex takes its place in the order
// once no vertex outside the square searched can come before it.
class RingNearest {
 public:
  using Entry = std::pair<double, unsigned>;  // squared distance, vertex
  explicit RingNearest(const std::vector<RVertex>& v) : v_(v) {
    Vec2 lo = v.front().p, hi = lo;
    for (const RVertex& x : v) {
      lo = lo.cwiseMin(x.p);
      hi = hi.cwiseMax(x.p);
    }
    lo_ = lo;
    const Vec2 span = hi - lo;
    const double n = static_cast<double>(v.size()), ext = std::max(span.x(), span.y());
    // About two vertices per cell (a thin box: cells as wide as it is).
    double h = std::sqrt(std::max(span.x() * span.y(), ext * ext / n) / std::max(1.0, n / 2));
    if (!(h > 0)) h = 1.0;
    nx_ = std::max(1L, std::min(1024L, static_cast<long>(std::ceil(span.x() / h))));
    ny_ = std::max(1L, std::min(1024L, static_cast<long>(std::ceil(span.y() / h))));
    h_ = std::max({h, span.x() / static_cast<double>(nx_), span.y() / static_cast<double>(ny_)});
    // Far above the rounding of a cell boundary; it only delays a vertex's placing.
    margin_ = 1e-9 * (h_ + ext + std::max(std::fabs(lo.x()), std::fabs(lo.y())));
    start_.assign(static_cast<size_t>(nx_ * ny_) + 1, 0);
    for (const RVertex& x : v) ++start_[cellOf(x.p) + 1];
    for (size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    idx_.resize(v.size());
    std::vector<unsigned> fill(start_.begin(), start_.end() - 1);
    for (size_t k = 0; k < v.size(); ++k) idx_[fill[cellOf(v[k].p)]++] = static_cast<unsigned>(k);
  }
  // A new query point.
  void reset(const Vec2& q) {
    q_ = q;
    found_.clear();
    pending_.clear();
    layer_ = -1;
    done_ = false;
    cx_ = col(q.x());
    cy_ = row(q.y());
  }
  // The i-th nearest vertex (i below the ring's size).
  const Entry& at(size_t i) {
    ensure(i);
    return found_[i];
  }
  // The (i+1)-th nearest lies as far as the i-th.
  bool tieAfter(size_t i) {
    ensure(i);
    return i + 1 < found_.size() && found_[i + 1].first == found_[i].first;
  }

 private:
  long col(double x) const { return gridIndex((x - lo_.x()) / h_, nx_); }
  long row(double y) const { return gridIndex((y - lo_.y()) / h_, ny_); }
  size_t cellOf(const Vec2& p) const { return static_cast<size_t>(row(p.y()) * nx_ + col(p.x())); }
  void ensure(size_t i) {
    while (found_.size() < i + 2 && !done_) expand();
  }
  void addCell(long c, long r) {
    const size_t cell = static_cast<size_t>(r * nx_ + c);
    for (unsigned k = start_[cell]; k < start_[cell + 1]; ++k) {
      const unsigned vi = idx_[k];
      const Vec2& p = v_[vi].p;
      const double dx = p.x() - q_.x(), dy = p.y() - q_.y();
      pending_.push_back({dx * dx + dy * dy, vi});
    }
  }
  // The next ring of cells round the query's cell; then the vertices nearer than everything
  // outside the square so far, in order.
  void expand() {
    const long L = ++layer_;
    const long c0 = cx_ - L, c1 = cx_ + L, r0 = cy_ - L, r1 = cy_ + L;
    for (long r = std::max(r0, 0L); r <= std::min(r1, ny_ - 1); ++r) {
      if (r == r0 || r == r1) {
        for (long c = std::max(c0, 0L); c <= std::min(c1, nx_ - 1); ++c) addCell(c, r);
      } else {
        if (c0 >= 0) addCell(c0, r);
        if (c1 < nx_ && c1 != c0) addCell(c1, r);
      }
    }
    double bound2 = std::numeric_limits<double>::infinity();
    if (c0 <= 0 && r0 <= 0 && c1 >= nx_ - 1 && r1 >= ny_ - 1) {
      done_ = true;
    } else {
      double R = std::numeric_limits<double>::infinity();
      if (c0 > 0) R = std::min(R, q_.x() - (lo_.x() + static_cast<double>(c0) * h_));
      if (c1 < nx_ - 1) R = std::min(R, lo_.x() + static_cast<double>(c1 + 1) * h_ - q_.x());
      if (r0 > 0) R = std::min(R, q_.y() - (lo_.y() + static_cast<double>(r0) * h_));
      if (r1 < ny_ - 1) R = std::min(R, lo_.y() + static_cast<double>(r1 + 1) * h_ - q_.y());
      R -= margin_;
      bound2 = R > 0 ? R * R : -1.0;
    }
    const size_t first = found_.size();
    size_t keep = 0;
    for (const Entry& e : pending_) {
      if (done_ || e.first < bound2) found_.push_back(e);
      else pending_[keep++] = e;
    }
    pending_.resize(keep);
    std::sort(found_.begin() + static_cast<long>(first), found_.end());
  }

  const std::vector<RVertex>& v_;
  Vec2 lo_;
  double h_ = 1.0, margin_ = 0.0;
  long nx_ = 1, ny_ = 1;
  std::vector<unsigned> start_, idx_;
  Vec2 q_;
  long cx_ = 0, cy_ = 0, layer_ = -1;
  bool done_ = false;
  std::vector<Entry> found_, pending_;
};

// The k boxes nearest a box, by the squared gap between them (Boost's box-box comparable
// distance, the same operations in the same order), from a uniform grid of the boxes: squares
// of cells grow round the query's cells until no box outside them can come among the k. Where
// the k-th and the next distance are equal, or within a hair, which k the R-tree returns is its
// own affair: nearest() says so (false) and the caller asks the R-tree.
class BoxNearest {
 public:
  // Cells sized so that the square of nine round a box holds about twice k boxes.
  BoxNearest(const std::vector<BBox>& boxes, size_t k, double eps) : boxes_(boxes), g_(frameOf(boxes, k, eps)) {
    start_.assign(g_.cells() + 1, 0);
    forCells([&](size_t c, unsigned) { ++start_[c + 1]; });
    for (size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    idx_.resize(start_.back());
    std::vector<unsigned> fill(start_.begin(), start_.end() - 1);
    forCells([&](size_t c, unsigned i) { idx_[fill[c]++] = i; });
    mark_.assign(boxes_.size(), 0);
  }
  // The squared gap along one axis between [a0, a1] and [b0, b1] (at most one side is apart).
  static double axisGap2(double a0, double a1, double b0, double b1) {
    const double d = a1 < b0 ? b0 - a1 : (a0 > b1 ? a0 - b1 : 0.0);
    return d * d;
  }
  // y first, then x: Boost's order.
  static double gap2(const BBox& a, const BBox& b) {
    double r = 0;
    r += axisGap2(a.min_corner().y(), a.max_corner().y(), b.min_corner().y(), b.max_corner().y());
    r += axisGap2(a.min_corner().x(), a.max_corner().x(), b.min_corner().x(), b.max_corner().x());
    return r;
  }
  // The k boxes nearest box q (q itself among them), by index, in *out; false on a tie at k.
  bool nearest(size_t q, size_t k, std::vector<unsigned>* out) {
    out->clear();
    if (boxes_.size() <= k) {
      for (unsigned i = 0; i < boxes_.size(); ++i) out->push_back(i);
      return true;
    }
    if (++stamp_ == 0) {
      std::fill(mark_.begin(), mark_.end(), 0u);
      stamp_ = 1;
    }
    const BBox& Q = boxes_[q];
    const long c0 = col(Q.min_corner().x()), c1 = col(Q.max_corner().x());
    const long r0 = row(Q.min_corner().y()), r1 = row(Q.max_corner().y());
    found_.clear();
    for (long ring = 0;; ++ring) {
      const long x0 = c0 - ring, x1 = c1 + ring, y0 = r0 - ring, y1 = r1 + ring;
      for (long r = std::max(0L, y0); r <= std::min(g_.ny - 1, y1); ++r) {
        const bool edge_row = ring == 0 || r == y0 || r == y1;
        for (long c = std::max(0L, x0); c <= std::min(g_.nx - 1, x1); ++c) {
          if (!edge_row && c != x0 && c != x1) {  // the inside was searched: jump to the right side
            if (x1 > c) c = x1 - 1;
            continue;
          }
          const size_t cell = static_cast<size_t>(r * g_.nx + c);
          for (unsigned j = start_[cell]; j < start_[cell + 1]; ++j) {
            const unsigned i = idx_[j];
            if (mark_[i] == stamp_) continue;
            mark_[i] = stamp_;
            // Keep the k + 1 smallest met, in order.
            const double g = gap2(Q, boxes_[i]);
            if (found_.size() > k && !(g < found_.back().first)) continue;
            if (found_.size() > k) found_.pop_back();
            size_t at = found_.size();
            found_.push_back({g, i});
            while (at > 0 && found_[at - 1].first > g) {
              found_[at] = found_[at - 1];
              --at;
            }
            found_[at] = {g, i};
          }
        }
      }
      const bool all = x0 <= 0 && y0 <= 0 && x1 >= g_.nx - 1 && y1 >= g_.ny - 1;
      // A box not met yet lies wholly in cells beyond this square: at least `ring` cells away.
      const double reach = std::max(0.0, static_cast<double>(ring) - 1e-3) * g_.h;
      if (found_.size() > k) {
        const double next = found_[k].first;  // the (k+1)-th smallest met
        if (all || next < reach * reach) {
          const double kth = found_[k - 1].first;
          if (next <= kth + 1e-12 * std::max(1.0, kth)) return false;
          for (size_t j = 0; j < k; ++j) out->push_back(found_[j].second);
          return true;
        }
      }
      if (all) return false;  // (not reached: more than k boxes exist and all were met)
    }
  }

 private:
  static GridFrame frameOf(const std::vector<BBox>& boxes, size_t k, double eps) {
    Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), hi = -lo;
    for (const BBox& b : boxes) {
      lo = lo.cwiseMin(Vec2(b.min_corner().x(), b.min_corner().y()));
      hi = hi.cwiseMax(Vec2(b.max_corner().x(), b.max_corner().y()));
    }
    return GridFrame(lo, hi, (9 * boxes.size() + 2 * k - 1) / (2 * k), eps);
  }
  long col(double x) const { return g_.col(x); }
  long row(double y) const { return g_.row(y); }
  template <class F>
  void forCells(F&& f) const {
    for (unsigned i = 0; i < boxes_.size(); ++i) {
      const BBox& b = boxes_[i];
      for (long r = row(b.min_corner().y()); r <= row(b.max_corner().y()); ++r)
        for (long c = col(b.min_corner().x()); c <= col(b.max_corner().x()); ++c) f(static_cast<size_t>(r * g_.nx + c), i);
    }
  }
  const std::vector<BBox>& boxes_;
  GridFrame g_;
  std::vector<unsigned> start_, idx_, mark_;
  unsigned stamp_ = 0;
  std::vector<std::pair<double, unsigned>> found_;
};

Region bridgeComponent(const Ring& outer, const std::vector<Ring>& holes, EdgeIndex& edges, int& next_link,
                       BuildStats& stats, double eps) {
  Region region;
  region.v = outer.v;
  region.e = outer.e;
  if (holes.empty()) return region;
  const size_t H = holes.size();
  // Rings: 0 is the region's border, 1..H the holes. Prim's order from the border: each step
  // ties the unattached hole with the shortest clear link to what is attached so far. Link
  // lengths are computed between a hole and its nearest rings (by bounding box) and the
  // border, so each step costs a few nearest-vertex queries, not a scan of the map.
  std::vector<const Ring*> ring(H + 1);
  ring[0] = &outer;
  for (size_t h = 0; h < H; ++h) ring[h + 1] = &holes[h];
  // A ring's vertices nearest a point, in order: a small ring's from a sort of all its vertices
  // by squared distance, the R-tree's own measure, which gives the R-tree's order wherever the
  // distances differ; a large ring's the same way from a grid over it (RingNearest). Where equal
  // distances meet in the part of the order a query used, the query is made again on the R-tree
  // (built only then), whose order among equals is the one the build has always followed.
  using VertexTree = bgi::rtree<PointValue, bgi::quadratic<16>>;
  std::vector<std::optional<VertexTree>> vtree(H + 1);
  auto treeOf = [&](size_t g) -> const VertexTree& {
    if (!vtree[g]) {
      std::vector<PointValue> pts;
      pts.reserve(ring[g]->v.size());
      for (size_t k = 0; k < ring[g]->v.size(); ++k) pts.push_back({BPoint(ring[g]->v[k].p.x(), ring[g]->v[k].p.y()), static_cast<int>(k)});
      vtree[g].emplace(pts.begin(), pts.end());  // packed
    }
    return *vtree[g];
  };
  constexpr size_t kScanRing = 64;  // rings up to this many vertices are sorted, not searched
  std::vector<std::optional<RingNearest>> vgrid(H + 1);  // larger rings' grids, built on first need
  std::vector<BBox> rbox(H + 1);
  for (size_t g = 0; g <= H; ++g) {
    Vec2 lo = ring[g]->v.front().p, hi = lo;
    for (const RVertex& x : ring[g]->v) {
      lo = lo.cwiseMin(x.p);
      hi = hi.cwiseMax(x.p);
    }
    rbox[g] = BBox(BPoint(lo.x(), lo.y()), BPoint(hi.x(), hi.y()));
  }
  // Each hole's nearest holes by box (the grid's answer, the R-tree's where it meets a tie).
  constexpr unsigned kNeighbours = 8;
  std::vector<std::vector<size_t>> near(H + 1);  // symmetric candidate graph
  {
    const std::vector<BBox> hole_box(rbox.begin() + 1, rbox.end());
    BoxNearest grid(hole_box, kNeighbours + 1, eps);
    std::optional<bgi::rtree<BoxValue, bgi::quadratic<16>>> hole_boxes;
    std::vector<unsigned> nn;
    std::vector<BoxValue> tree_nn;
    for (size_t h = 1; h <= H; ++h) near[h].reserve(2 * kNeighbours);
    for (size_t h = 1; h <= H; ++h) {
      auto tie = [&](size_t g) {
        if (g == h) return;
        near[h].push_back(g);
        near[g].push_back(h);
      };
      if (grid.nearest(h - 1, kNeighbours + 1, &nn)) {
        for (unsigned i : nn) tie(i + 1);
        continue;
      }
      if (!hole_boxes) {
        std::vector<BoxValue> box_values;
        for (size_t g = 1; g <= H; ++g) box_values.push_back({rbox[g], static_cast<int>(g)});
        hole_boxes.emplace(box_values.begin(), box_values.end());  // packed
      }
      tree_nn.clear();
      hole_boxes->query(bgi::nearest(rbox[h], kNeighbours + 1), std::back_inserter(tree_nn));
      for (const BoxValue& bv : tree_nn) tie(static_cast<size_t>(bv.second));
    }
  }
  for (auto& v : near) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // The region as a linked ring of occurrences (a link endpoint occurs twice): splicing a hole
  // in costs its own length, not the region's. The occurrences of ring g's vertex k, in the
  // order they were made: from first_occ[base[g] + k] along next_occ.
  std::vector<size_t> base(H + 2, 0);
  for (size_t g = 0; g <= H; ++g) base[g + 1] = base[g] + ring[g]->v.size();
  std::vector<int> first_occ(base[H + 1], -1), last_occ(base[H + 1], -1), next_occ;
  std::vector<RVertex> node_v(region.v);
  std::vector<REdge> node_e(region.e);
  std::vector<int> nxt(region.v.size()), prv(region.v.size());
  node_v.reserve(base[H + 1] + 3 * H);
  node_e.reserve(base[H + 1] + 3 * H);
  nxt.reserve(base[H + 1] + 3 * H);
  prv.reserve(base[H + 1] + 3 * H);
  next_occ.reserve(base[H + 1] + 3 * H);
  for (size_t i = 0; i < region.v.size(); ++i) {
    nxt[i] = static_cast<int>((i + 1) % region.v.size());
    prv[i] = static_cast<int>((i + region.v.size() - 1) % region.v.size());
  }
  std::vector<std::pair<size_t, size_t>> owner;  // occurrence -> (ring, vertex)
  owner.reserve(base[H + 1] + 3 * H);
  auto addOcc = [&](size_t g, size_t vi, int id) {
    const size_t x = base[g] + vi;
    next_occ.push_back(-1);
    if (last_occ[x] < 0) first_occ[x] = id;
    else next_occ[static_cast<size_t>(last_occ[x])] = id;
    last_occ[x] = id;
    owner.push_back({g, vi});
  };
  for (size_t i = 0; i < region.v.size(); ++i) addOcc(0, i, static_cast<int>(i));
  auto wedgeAt = [&](int o, const Vec2& dir) {
    const size_t u = static_cast<size_t>(o);
    return inWedgeAt(node_v[static_cast<size_t>(prv[u])].p, node_v[u].p, node_v[static_cast<size_t>(nxt[u])].p, dir, 1e-9);
  };
  std::vector<char> attached(H + 1, 0);  // (char, not bool: plain loads)
  attached[0] = true;

  struct Link {
    double dist = std::numeric_limits<double>::infinity();
    size_t hole_vertex = 0;
    int occ = -1;  // region occurrence
  };
  // The shortest clear link from hole h to attached ring g. Candidate pairs come roughly
  // nearest first; after `budget` blocked candidates the ring is taken to be hidden behind
  // others (no link to it), which keeps a ring screened by its neighbours from costing a
  // clear-segment test for every vertex pair. Only the last resort searches without limit.
  std::vector<std::pair<double, size_t>> order;
  std::vector<std::pair<double, unsigned>> by_dist;
  auto linkTo = [&](size_t h, size_t g, int budget = kBlockedBudget) {
    Link best;
    int blocked = 0;
    const Ring& hole = *ring[h];
    // Hole vertices nearest the target's box first, so that a short link found early prunes
    // the rest.
    order.clear();
    for (size_t k = 0; k < hole.v.size(); ++k)
      order.push_back({bg::distance(BPoint(hole.v[k].p.x(), hole.v[k].p.y()), rbox[g]), k});
    std::sort(order.begin(), order.end());
    enum class Step { kNext, kDone, kGiveUp };
    for (const auto& [box_dist, k] : order) {
      if (box_dist >= best.dist) break;
      const Vec2& q = hole.v[k].p;
      // Ring g's vertex vi (at r) as the far end of the link from q.
      auto visit = [&, k = k](const Vec2& r, size_t vi) {
        const double dist = (r - q).norm();
        if (dist >= best.dist) return Step::kDone;
        if (dist < eps || !inWedge(hole.v, k, r - q, 1e-9)) return Step::kNext;
        for (int o = first_occ[base[g] + vi]; o >= 0; o = next_occ[static_cast<size_t>(o)]) {
          if (!wedgeAt(o, q - r)) continue;
          if (!edges.clear(r, q)) {
            if (budget >= 0 && ++blocked > budget) return Step::kGiveUp;
            break;
          }
          best = {dist, k, o};
          return Step::kDone;
        }
        return Step::kNext;
      };
      // The vertices nearest q first, in growing batches (16, 128, ...) as the R-tree gave them:
      // place(i) settles position i of the order (false: it ties with the next, and the R-tree
      // decides; what the walk found is then undone), vertex(i) is the vertex there.
      const size_t total = ring[g]->v.size();
      auto walk = [&](auto&& place, auto&& vertex) -> std::pair<bool, Step> {
        const Link best_before = best;
        const int blocked_before = blocked;
        Step step = Step::kNext;
        size_t placed = 0;  // positions checked for a tie with the next
        bool tie = false;
        for (size_t want = std::min<size_t>(16, total); !tie; want = std::min(total, want * 8)) {
          for (size_t i = 0; i < want; ++i) {
            if (i == placed) {
              tie = !place(i);
              if (tie) break;
              ++placed;
            }
            const size_t vi = vertex(i);
            step = visit(ring[g]->v[vi].p, vi);
            if (step != Step::kNext) break;
          }
          if (tie || step != Step::kNext || want == total) break;
        }
        if (tie) {
          best = best_before;
          blocked = blocked_before;
        }
        return {tie, step};
      };
      std::pair<bool, Step> walked;
      if (total <= kScanRing) {
        by_dist.clear();
        for (size_t vi = 0; vi < total; ++vi) {
          const Vec2& r = ring[g]->v[vi].p;
          const double dx = r.x() - q.x(), dy = r.y() - q.y();
          by_dist.push_back({dx * dx + dy * dy, static_cast<unsigned>(vi)});
        }
        // Sorted lazily, by selection: a query seldom looks past its first few vertices.
        walked = walk(
            [&](size_t i) {
              // The nearest left, and whether its distance occurs twice among those left.
              size_t m = i;
              bool twice = false;
              for (size_t j = i + 1; j < total; ++j) {
                if (by_dist[j].first < by_dist[m].first) {
                  m = j;
                  twice = false;
                } else if (by_dist[j].first == by_dist[m].first) {
                  twice = true;
                }
              }
              std::swap(by_dist[i], by_dist[m]);
              return !twice;
            },
            [&](size_t i) { return static_cast<size_t>(by_dist[i].second); });
      } else {
        // The same from the ring's grid.
        if (!vgrid[g]) vgrid[g].emplace(ring[g]->v);
        RingNearest& order_g = *vgrid[g];
        order_g.reset(q);
        walked = walk([&](size_t i) { return !order_g.tieAfter(i); }, [&](size_t i) { return static_cast<size_t>(order_g.at(i).second); });
      }
      if (!walked.first) {
        if (walked.second == Step::kGiveUp) return best;
        continue;
      }
      const VertexTree& tree = treeOf(g);
      bool stop = false;
      for (size_t want = std::min<size_t>(16, total);; want = std::min(total, want * 8)) {
        size_t seen = 0;
        Step step = Step::kNext;
        for (auto it = tree.qbegin(bgi::nearest(BPoint(q.x(), q.y()), static_cast<unsigned>(want))); it != tree.qend(); ++it) {
          ++seen;
          step = visit(Vec2(bg::get<0>(it->first), bg::get<1>(it->first)), static_cast<size_t>(it->second));
          if (step != Step::kNext) break;
        }
        if (step == Step::kGiveUp) stop = true;
        if (step != Step::kNext || seen < want || want == total) break;
      }
      if (stop) return best;
    }
    return best;
  };
  std::vector<Link> best(H + 1);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  auto refresh = [&](size_t h) {  // from every attached candidate ring and the border
    Link b = linkTo(h, 0);
    for (size_t g : near[h])
      if (attached[g]) {
        const Link c = linkTo(h, g);
        if (c.dist < b.dist) b = c;
      }
    best[h] = b;
    queue.push({b.dist, h});
  };
  // The link to the border is measured only when its lower bound (the hole's distance to the
  // nearest border vertex, seen or not: links join vertices) comes up in the queue; most
  // holes attach to nearer holes first.
  std::vector<char> measured(H + 1, 0);
  for (size_t h = 1; h <= H; ++h) {
    // (From the hole's box: one query per hole, and still a lower bound.)
    double lb = std::numeric_limits<double>::infinity();
    if (ring[0]->v.size() <= kScanRing) {
      for (const RVertex& x : ring[0]->v) lb = std::min(lb, bg::distance(BPoint(x.p.x(), x.p.y()), rbox[h]));
    } else {
      std::vector<PointValue> nn;
      treeOf(0).query(bgi::nearest(rbox[h], 1), std::back_inserter(nn));
      if (!nn.empty()) lb = bg::distance(nn.front().first, rbox[h]);
    }
    best[h].dist = lb;
    queue.push({lb, h});
  }
  size_t left = H;
  while (left > 0) {
    if (queue.empty()) throw BuildError("an obstacle cannot be tied to the border by a clear link");
    const auto [dist, h] = queue.top();
    queue.pop();
    if (attached[h] || dist != best[h].dist) continue;
    if (!measured[h]) {
      measured[h] = true;
      const Link lb = best[h];
      refresh(h);
      if (best[h].occ < 0 && lb.occ >= 0) best[h] = lb;  // keep a neighbour's link found meanwhile
      continue;
    }
    if (!std::isfinite(dist)) {
      // None of its near rings nor the border sees it: try every attached ring.
      Link b;
      for (size_t g = 0; g <= H; ++g)
        if (attached[g]) {
          const Link c = linkTo(h, g, -1);
          if (c.dist < b.dist) b = c;
        }
      if (!std::isfinite(b.dist)) throw BuildError("an obstacle cannot be tied to the border by a clear link");
      best[h] = b;
      queue.push({b.dist, h});
      continue;
    }
    const Ring& hole = *ring[h];
    const int ro = best[h].occ;
    const size_t k = best[h].hole_vertex;
    const Vec2 r = node_v[static_cast<size_t>(ro)].p, q = hole.v[k].p;
    // An earlier link may have come between since this one was measured.
    if (!edges.clear(r, q) || !wedgeAt(ro, q - r)) {
      refresh(h);
      continue;
    }
    const int link = next_link++;
    edges.add(r, q);
    // Splice: ... r -> [q, hole..., q] -> r' -> (what followed r) ...
    const int after = nxt[static_cast<size_t>(ro)];
    const REdge r_edge = node_e[static_cast<size_t>(ro)];
    node_e[static_cast<size_t>(ro)] = {EdgeKind::kBridge, link};
    const size_t m = hole.v.size();
    int last = ro;
    auto append = [&](const RVertex& v, const REdge& e, size_t g, size_t vi) {
      const int id = static_cast<int>(node_v.size());
      node_v.push_back(v);
      node_e.push_back(e);
      nxt.push_back(-1);
      prv.push_back(last);
      nxt[static_cast<size_t>(last)] = id;
      addOcc(g, vi, id);
      last = id;
    };
    for (size_t j = 0; j <= m; ++j) {
      const size_t hi = (k + j) % m;
      append(hole.v[hi], j == m ? REdge{EdgeKind::kBridge, link} : hole.e[hi], h, hi);
    }
    {
      const auto [og, ov] = owner[static_cast<size_t>(ro)];  // r again: its second occurrence
      append(node_v[static_cast<size_t>(ro)], r_edge, og, ov);
    }
    nxt[static_cast<size_t>(last)] = after;
    prv[static_cast<size_t>(after)] = last;
    attached[h] = true;
    --left;
    ++stats.bridges;
    // Its unattached neighbours may now have a shorter link (to it); a link the new one
    // crosses is found stale when popped.
    for (size_t g : near[h]) {
      if (attached[g]) continue;
      // A link from g to h can change nothing unless it may come below g's best (or, g's
      // border unmeasured, reach it): every link from g to h is at least as long as the
      // distance from g's box, and from each of g's vertices, to h's box (the same rounding
      // as linkTo's lengths, so the bound holds exactly).
      if (best[g].occ >= 0 || measured[g]) {
        const double bound = best[g].dist;
        auto futile = [&](double lb) { return measured[g] ? lb >= bound : lb > bound; };
        if (futile(bg::distance(rbox[g], rbox[h]))) continue;
        double lb = std::numeric_limits<double>::infinity();
        for (const RVertex& x : ring[g]->v) lb = std::min(lb, bg::distance(BPoint(x.p.x(), x.p.y()), rbox[h]));
        if (futile(lb)) continue;
      }
      const Link c = linkTo(g, h);
      if (c.occ >= 0 && (c.dist < best[g].dist || !measured[g])) {
        // A real link below the border's lower bound: the border need not be measured.
        if (!measured[g] && c.dist <= best[g].dist) measured[g] = true;
        if (c.dist < best[g].dist || best[g].occ < 0) {
          best[g] = c;
          queue.push({c.dist, g});
        }
      }
    }
  }
  // Flatten the ring; its order is kept for FIRST mode.
  region.v.clear();
  region.e.clear();
  int o = 0;
  do {
    region.v.push_back(node_v[static_cast<size_t>(o)]);
    region.e.push_back(node_e[static_cast<size_t>(o)]);
    o = nxt[static_cast<size_t>(o)];
  } while (o != 0 && region.v.size() <= node_v.size());
  for (size_t i = 0; i < region.v.size(); ++i) region.v[i].seq = static_cast<long>(i);
  return region;
}

// The (piece, edge) copies of one passable link, in the order they were listed: two, nearly
// always, held in place (a vector only for any beyond).
class LinkOwners {
 public:
  using Entry = std::pair<size_t, size_t>;
  size_t size() const { return n_ + more_.size(); }
  const Entry& operator[](size_t i) const { return i < 2 ? in_[i] : more_[i - 2]; }
  void push_back(const Entry& x) {
    if (n_ < 2) in_[n_++] = x;
    else more_.push_back(x);
  }
  void clear() {
    n_ = 0;
    more_.clear();
  }
  // Drops the copies in piece pi, keeping the others' order.
  void dropPiece(size_t pi) {
    if (more_.empty()) {
      size_t w = 0;
      for (size_t i = 0; i < n_; ++i)
        if (in_[i].first != pi) in_[w++] = in_[i];
      n_ = w;
      return;
    }
    std::vector<Entry> keep;
    for (size_t i = 0; i < size(); ++i)
      if ((*this)[i].first != pi) keep.push_back((*this)[i]);
    clear();
    for (const Entry& x : keep) push_back(x);
  }

 private:
  Entry in_[2];
  size_t n_ = 0;
  std::vector<Entry> more_;
};

// Union of two meadows across shared link edge ia (of piece pa) / ib (of pb), if it is convex:
// then appended to the pieces (true).
bool mergeIfConvex(Pieces& P, size_t pa, size_t ia, size_t pb, size_t ib, double eps) {
  const Pieces::Piece a = P.list[pa], b = P.list[pb];
  const size_t na = a.n, nb = b.n;
  // The union's ring, as built below, judged before it is built (most unions are refused).
  const size_t n = na + nb - 2;
  auto at = [&](size_t j) -> const Vec2& {
    return j < na ? P.v[a.first + (ia + 1 + j) % na].p : P.v[b.first + (ib + 2 + j - na) % nb].p;
  };
  // Every turn a left turn: the two seam vertices (q at 0, p at na - 1), where a refusal
  // nearly always shows, first; the turning sum only for a union that passes.
  auto turnsLeft = [&](size_t i) {
    const Vec2 &x = at((i + n - 1) % n), &y = at(i), &z = at((i + 1) % n);
    // The turn's sine: a scale-free measure, as strict as the decomposition's reflex test.
    const double o = orient(x, y, z);
    const double lens = (y - x).norm() * (z - y).norm();
    if (o < -eps * lens) return false;
    // A collinear u-turn (the two meadows also share another link) is no convex region.
    if (std::fabs(o) <= eps * lens && (y - x).dot(z - y) <= 0) return false;
    return true;
  };
  if (!turnsLeft(0) || !turnsLeft(na - 1)) return false;
  for (size_t i = 1; i + 1 < na; ++i)
    if (!turnsLeft(i)) return false;
  for (size_t i = na; i < n; ++i)
    if (!turnsLeft(i)) return false;
  double turning = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &x = at((i + n - 1) % n), &y = at(i), &z = at((i + 1) % n);
    turning += std::atan2(orient(x, y, z), (y - x).dot(z - y));
  }
  // Convex and simple: the exterior angles add up to one full turn.
  if (std::fabs(turning - 2 * kPi) > 1e-6) return false;
  P.reserveMore(n);  // (so that the copies below read from where they are)
  const Pieces::Piece u{P.v.size(), n, a.component, a.terrain};
  // a from q = a[ia+1] round to p = a[ia], then b after p: b[ib+2] ... b[ib-1], back to q.
  for (size_t j = 0; j < na; ++j) {
    const size_t i = a.first + (ia + 1 + j) % na;
    P.v.push_back(P.v[i]);
    P.e.push_back(P.e[i]);
  }
  // The last edge is a's shared edge p->q: replace it by b's edge leaving p.
  P.e.back() = P.e[b.first + (ib + 1) % nb];
  for (size_t j = 2; j < nb; ++j) {
    const size_t i = b.first + (ib + j) % nb;
    P.v.push_back(P.v[i]);
    P.e.push_back(P.e[i]);
  }
  P.list.push_back(u);
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string toString(CornerMode m) {
  return m == CornerMode::kExtend ? "extend" : m == CornerMode::kChop ? "chop" : "arc";
}
std::string toString(SplitMode m) { return m == SplitMode::kMost ? "most" : m == SplitMode::kLeast ? "least" : "first"; }
std::string toString(VictimMode m) {
  return m == VictimMode::kOpposite ? "opposite" : m == VictimMode::kLeftmost ? "leftmost" : "rightmost";
}
std::optional<CornerMode> parseCornerMode(const std::string& s) {
  if (s == "extend") return CornerMode::kExtend;
  if (s == "chop") return CornerMode::kChop;
  if (s == "arc") return CornerMode::kArc;
  return std::nullopt;
}
std::optional<SplitMode> parseSplitMode(const std::string& s) {
  if (s == "most") return SplitMode::kMost;
  if (s == "least") return SplitMode::kLeast;
  if (s == "first") return SplitMode::kFirst;
  return std::nullopt;
}
std::optional<VictimMode> parseVictimMode(const std::string& s) {
  if (s == "opposite") return VictimMode::kOpposite;
  if (s == "leftmost") return VictimMode::kLeftmost;
  if (s == "rightmost") return VictimMode::kRightmost;
  return std::nullopt;
}

namespace {
// Calls f(a, b) for every two items listed in one cell ((cell, item) entries, sorted here).
template <class F>
void forCellPairs(std::vector<std::pair<long long, size_t>>* entries, F&& f) {
  std::sort(entries->begin(), entries->end());
  for (size_t lo = 0, hi = 0; lo < entries->size(); lo = hi) {
    while (hi < entries->size() && (*entries)[hi].first == (*entries)[lo].first) ++hi;
    for (size_t a = lo; a < hi; ++a)
      for (size_t b = a + 1; b < hi; ++b) f((*entries)[a].second, (*entries)[b].second);
  }
}
}  // namespace

int meadowAt(const MeadowMapData& m, const Vec2& q) {
  for (const BuiltMeadow& md : m.meadows)
    if (geom::coveredBy(q, md.polygon)) return md.id;
  return -1;
}

MeadowMapData buildMeadowMap(const MapFile& map, const BuildParams& params_in) {
  const auto t_start = Clock::now();
  MeadowMapData out;
  out.name = map.name;
  out.source_file = map.source_file;
  BuildParams params = params_in;
  const double r = params.robot_radius >= 0 ? params.robot_radius : map.robot_radius;
  const double m = params.safety_margin >= 0 ? params.safety_margin : map.safety_margin;
  params.robot_radius = r;
  params.safety_margin = m;
  out.robot_radius = r;
  out.safety_margin = m;
  const double d = r + m;
  const std::string where = map.source_file.empty() ? map.name : map.source_file;
  auto fail = [&](const std::string& why) -> BuildError {
    return BuildError(where + ": cannot build the meadow map: " + why);
  };
  if (!(d > 0) || !std::isfinite(d)) throw fail("robot radius + safety margin must be a positive number");
  if (!(params.arc_tolerance > 0)) throw fail("arc_tolerance must be positive");
  // Clipper's integer grid (0.1 um) holds coordinates up to about 4.6e11 m; maps are far smaller.
  {
    double far = 0.0;
    for (const Vec2& v : map.border) far = std::max({far, std::fabs(v.x()), std::fabs(v.y())});
    if (far + d > 1e9) throw fail("coordinates beyond 1e9 m from the origin cannot be built");
  }
  if (params.chop_distance < 0) params.chop_distance = std::max(2 * r, d);
  out.params = params;
  const double chop_max = params.chop_max_angle_deg < 0 ? kPi : params.chop_max_angle_deg * kPi / 180.0;

  // Original vertices: border, obstacles, terrain regions.
  std::vector<int> border_ids, obstacle_base, region_base;
  {
    size_t n = map.border.size();
    for (const Obstacle& o : map.obstacles) n += o.polygon.size();
    for (const TerrainRegion& t : map.regions) n += t.polygon.size();
    out.originals.reserve(n);
  }
  for (const Vec2& v : map.border) {
    border_ids.push_back(static_cast<int>(out.originals.size()));
    out.originals.push_back({v, "border"});
  }
  for (const Obstacle& o : map.obstacles) {
    obstacle_base.push_back(static_cast<int>(out.originals.size()));
    for (const Vec2& v : o.polygon) out.originals.push_back({v, o.name});
  }
  for (const TerrainRegion& t : map.regions) {
    region_base.push_back(static_cast<int>(out.originals.size()));
    for (const Vec2& v : t.polygon) out.originals.push_back({v, "region:" + t.name});
  }
  out.stats.originals = static_cast<int>(out.originals.size());
  // The original vertex nearest a point: from a grid over them (RingNearest, built on first
  // need), which finds the R-tree's answer unless another vertex lies exactly as far; then
  // from the R-tree (built on first such need), whose choice among equals the build follows.
  std::vector<RVertex> original_list;
  std::optional<RingNearest> original_grid;
  std::optional<bgi::rtree<PointValue, bgi::quadratic<16>>> original_points;
  auto nearestOriginal = [&](const Vec2& v) -> int {
    if (out.originals.empty()) return -1;
    if (!original_grid) {
      original_list.reserve(out.originals.size());
      for (size_t i = 0; i < out.originals.size(); ++i) original_list.push_back({out.originals[i].position, static_cast<int>(i), 0});
      original_grid.emplace(original_list);
    }
    original_grid->reset(v);
    if (!original_grid->tieAfter(0)) return static_cast<int>(original_grid->at(0).second);
    if (!original_points) {
      std::vector<PointValue> values;
      values.reserve(out.originals.size());
      for (size_t i = 0; i < out.originals.size(); ++i)
        values.push_back({BPoint(out.originals[i].position.x(), out.originals[i].position.y()), static_cast<int>(i)});
      original_points.emplace(values.begin(), values.end());  // packed
    }
    std::vector<PointValue> nn;
    original_points->query(bgi::nearest(BPoint(v.x(), v.y()), 1), std::back_inserter(nn));
    return nn.empty() ? -1 : nn.front().second;
  };

  // Scale-relative tolerance for predicates.
  const geom::Box bb = geom::boundingBox(map.border);
  const double scale = std::max({1.0, bb.max.x() - bb.min.x(), bb.max.y() - bb.min.y()});
  const double eps = 1e-9 * scale;

  // Boost.Geometry (1.74) rounds intersection points to an integer grid scaled to the input
  // (about 1e-7 of its size): grow by a hair more than d so that clearance is never below d.
  const double guard = 5e-7 * scale;
  const double sliver = 1e-8 * scale * scale;  // m^2: holes and pieces below this are rounding debris
  OriginLookup origins;
  {
    // Each original vertex gives a corner chain of about three C-space points, arcs more.
    size_t n = map.border.size();
    for (const Obstacle& o : map.obstacles) n += o.polygon.size();
    for (const TerrainRegion& t : map.regions) n += 2 * t.polygon.size();
    origins.reserve((params.corner == CornerMode::kArc ? 6 : 4) * n);
  }
  Grower grower{d + guard, params, params.chop_distance + guard, chop_max, &origins, 1e-7 * scale, {}, {}, {}};

  // --- Configuration space --------------------------------------------------------------
  // Pieces are built in floating point (with their back-pointers); the one Boolean operation,
  // domain minus the union of every piece, is Clipper's (integer coordinates at 0.1 um, exact
  // predicates): robust where abutting or nearly coincident pieces meet.
  auto t0 = Clock::now();
  std::vector<std::vector<Polygon>> grown(map.obstacles.size());
  std::vector<geom::Box> grown_box(map.obstacles.size());
  std::vector<int> ids;
  for (size_t i = 0; i < map.obstacles.size(); ++i) {
    ids.resize(map.obstacles[i].polygon.size());
    std::iota(ids.begin(), ids.end(), obstacle_base[i]);
    grower.growObstacle(map.obstacles[i].polygon, ids, &grown[i]);
    grown_box[i] = geom::boundingBox(map.obstacles[i].polygon);
    grown_box[i].min -= Vec2(3 * d, 3 * d);
    grown_box[i].max += Vec2(3 * d, 3 * d);
  }
  // Terrain parts (Fig. 33): each region is its own domain; the default terrain's domain is
  // the border with the regions cut out. A single-terrain build uses the border alone.
  struct Part {
    std::string terrain;
    std::vector<std::vector<Polygon>> domain;  // polygons: outer ring (ccw), then holes
  };
  std::vector<Part> parts;
  const BPolygon border_poly = toBoost(map.border);
  auto fromMulti = [&](const BMulti& mp) {
    std::vector<std::vector<Polygon>> out_polys;
    for (const BPolygon& q : mp) {
      std::vector<Polygon> rings{geom::counterClockwise(ringOf(q.outer()))};
      for (const auto& in : q.inners()) rings.push_back(geom::counterClockwise(ringOf(in)));
      out_polys.push_back(rings);
    }
    return out_polys;
  };
  if (params.multi_terrain && !map.regions.empty()) {
    BMulti rest{border_poly};
    for (const TerrainRegion& t : map.regions) {
      BMulti inside, next;
      bg::intersection(border_poly, toBoost(t.polygon), inside);
      if (!inside.empty()) parts.push_back({t.type, fromMulti(inside)});
      bg::difference(rest, toBoost(t.polygon), next);
      rest.swap(next);
    }
    parts.insert(parts.begin(), Part{map.default_terrain, fromMulti(rest)});
  } else {
    parts.push_back({map.default_terrain, {{geom::counterClockwise(map.border)}}});
  }

  constexpr double kClipScale = 1e7;  // integer units of 0.1 um
  auto toClip = [&](const Polygon& p) {
    ClipperLib::Path path;
    path.reserve(p.size());
    for (const Vec2& v : p)
      path.push_back(ClipperLib::IntPoint(static_cast<ClipperLib::cInt>(roundHalfAway(v.x() * kClipScale)),
                                          static_cast<ClipperLib::cInt>(roundHalfAway(v.y() * kClipScale))));
    return path;
  };
  auto fromClip = [&](const ClipperLib::Path& path) {
    Polygon p;
    p.reserve(path.size());
    for (const auto& q : path) p.emplace_back(static_cast<double>(q.X) / kClipScale, static_cast<double>(q.Y) / kClipScale);
    return p;
  };

  struct Component {
    std::string terrain;
    Polygon outer;               // ccw
    std::vector<Polygon> holes;  // cw
    size_t clip_holes = 0;       // holes[0, clip_holes) came out of Clipper, the rest are isolated obstacles
  };
  // A convex obstacle whose grown ring meets nothing else (no other obstacle's grown shape, no
  // wall zone, no other terrain) needs no Boolean operation: it is a hole of the free space as it
  // stands. Only the rest go through Clipper; most obstacles of a scattered map are such.
  std::vector<char> isolated(map.obstacles.size(), 0);
  std::vector<char> own_hole(map.obstacles.size(), 0);  // an isolated obstacle whose grown ring is a hole
  std::vector<geom::Box> ring_box(map.obstacles.size());
  std::vector<geom::Box> any_box(map.obstacles.size());  // of all an obstacle's grown pieces
  {
    for (size_t i = 0; i < grown.size(); ++i) {
      if (grown[i].size() != 1) continue;
      ring_box[i] = geom::boundingBox(grown[i].front());
      isolated[i] = 1;
    }
    // Pairwise overlaps of grown boxes through a uniform grid.
    const double cell = std::max(4 * d, std::sqrt((bb.max.x() - bb.min.x()) * (bb.max.y() - bb.min.y()) /
                                                  std::max<double>(1.0, static_cast<double>(grown.size()))));
    std::vector<std::pair<long long, size_t>> grid;  // (cell, obstacle), sorted into cells below
    auto key = [&](long cx, long cy) { return (static_cast<long long>(cx) << 32) ^ static_cast<long long>(cy & 0xffffffff); };
    for (size_t i = 0; i < grown.size(); ++i) {
      geom::Box b{Vec2(1e300, 1e300), Vec2(-1e300, -1e300)};
      for (const Polygon& pc : grown[i]) {
        const geom::Box pb = geom::boundingBox(pc);
        b.min = b.min.cwiseMin(pb.min);
        b.max = b.max.cwiseMax(pb.max);
      }
      any_box[i] = b;
      for (long cx = static_cast<long>(floorToInt(b.min.x() / cell)); cx <= static_cast<long>(floorToInt(b.max.x() / cell)); ++cx)
        for (long cy = static_cast<long>(floorToInt(b.min.y() / cell)); cy <= static_cast<long>(floorToInt(b.max.y() / cell)); ++cy)
          grid.push_back({key(cx, cy), i});
    }
    forCellPairs(&grid, [&](size_t a, size_t b) {
      if (any_box[a].overlaps(any_box[b], 2 * eps)) isolated[a] = isolated[b] = 0;
    });
  }

  std::vector<Component> comps;
  for (const Part& part : parts) {
    ClipperLib::Paths subject, clip;
    std::vector<geom::Box> zone_boxes;  // wall zones and other terrains of this part
    std::vector<size_t> direct;         // isolated obstacles inside this part, holes as they are
    std::vector<size_t> rest;           // the other obstacles of this part
    geom::Box part_box{Vec2(1e300, 1e300), Vec2(-1e300, -1e300)};
    for (const auto& poly : part.domain) {
      const Polygon& outer = poly.front();
      const geom::Box ob = geom::boundingBox(outer);
      part_box.min = part_box.min.cwiseMin(ob.min);
      part_box.max = part_box.max.cwiseMax(ob.max);
      subject.push_back(toClip(outer));
      std::vector<int> ids;
      for (const Vec2& v : outer) ids.push_back(origins.find(v) >= 0 ? origins.find(v) : nearestOriginal(v));
      std::vector<Polygon> pieces;
      grower.wallZone(outer, ids, &pieces);
      // Holes of the domain (the other terrains, for the default part) grow like obstacles.
      for (size_t h = 1; h < poly.size(); ++h) {
        std::vector<int> hids;
        for (const Vec2& v : poly[h]) hids.push_back(nearestOriginal(v));
        grower.growObstacle(poly[h], hids, &pieces);
      }
      for (const Polygon& pc : pieces) {
        clip.push_back(toClip(pc));
        zone_boxes.push_back(geom::boundingBox(pc));
      }
    }
    std::optional<BPolygon> domain_bp;  // the part's one ring, for strictlyInside
    auto insideDomain = [&](const Vec2& q) {
      if (!domain_bp) domain_bp = plainBoost(part.domain.front().front());
      return bg::within(BPoint(q.x(), q.y()), *domain_bp);
    };
    for (size_t i = 0; i < grown.size(); ++i) {
      if (!grown_box[i].overlaps(part_box)) continue;
      bool alone = isolated[i] && part.domain.size() == 1 && part.domain.front().size() == 1 &&
                   insideDomain(grown[i].front().front());
      for (size_t z = 0; alone && z < zone_boxes.size(); ++z)
        if (zone_boxes[z].overlaps(ring_box[i], 2 * eps)) alone = false;
      if (alone) {
        direct.push_back(i);
        continue;
      }
      rest.push_back(i);
    }
    // The rest in groups of obstacles whose grown boxes come within `apart` of each other (far
    // above Clipper's unit, so that no two groups meet even once rounded to it). A group that
    // keeps as far from the wall zones, inside a part that is one simple polygon, is unioned on
    // its own: the union's outlines are holes of the free space and its holes islands of it, as
    // the one operation over everything would have found them (the rings made canonical, so in
    // the same form too). One Clipper sweep over a map spans all of it at every scan line.
    const double apart = 2 * eps + 1e-6;
    std::vector<size_t> group_of(rest.size());
    std::iota(group_of.begin(), group_of.end(), 0);
    auto groupRoot = [&](size_t x) {
      while (group_of[x] != x) x = group_of[x] = group_of[group_of[x]];
      return x;
    };
    const bool simple_part = part.domain.size() == 1 && part.domain.front().size() == 1;
    if (simple_part && rest.size() > 1) {
      const double cell = std::max(4 * d, std::sqrt((part_box.max.x() - part_box.min.x()) * (part_box.max.y() - part_box.min.y()) /
                                                    static_cast<double>(rest.size())));
      std::vector<std::pair<long long, size_t>> grid;
      auto key = [&](long cx, long cy) { return (static_cast<long long>(cx) << 32) ^ static_cast<long long>(cy & 0xffffffff); };
      for (size_t k = 0; k < rest.size(); ++k) {
        const geom::Box& b = any_box[rest[k]];
        for (long cx = static_cast<long>(floorToInt((b.min.x() - apart) / cell)); cx <= static_cast<long>(floorToInt((b.max.x() + apart) / cell)); ++cx)
          for (long cy = static_cast<long>(floorToInt((b.min.y() - apart) / cell)); cy <= static_cast<long>(floorToInt((b.max.y() + apart) / cell)); ++cy)
            grid.push_back({key(cx, cy), k});
      }
      forCellPairs(&grid, [&](size_t a, size_t b) {
        if (any_box[rest[a]].overlaps(any_box[rest[b]], apart)) group_of[groupRoot(a)] = groupRoot(b);
      });
    }
    // Groups (by their first member) that stand free: members in rest order.
    std::vector<char> free_group(rest.size(), simple_part ? 1 : 0);
    for (size_t k = 0; k < rest.size() && simple_part; ++k) {
      const size_t i = rest[k];
      bool ok = insideDomain(grown[i].front().front());
      for (size_t z = 0; ok && z < zone_boxes.size(); ++z)
        if (zone_boxes[z].overlaps(any_box[i], apart)) ok = false;
      if (!ok) free_group[groupRoot(k)] = 0;
    }
    std::vector<std::vector<size_t>> groups;
    {
      std::vector<long> slot(rest.size(), -1);
      for (size_t k = 0; k < rest.size(); ++k) {
        const size_t g = groupRoot(k);
        if (!free_group[g]) {
          for (const Polygon& pc : grown[rest[k]]) clip.push_back(toClip(pc));
          continue;
        }
        if (slot[g] < 0) {
          slot[g] = static_cast<long>(groups.size());
          groups.emplace_back();
        }
        groups[static_cast<size_t>(slot[g])].push_back(rest[k]);
      }
    }
    for (auto& path : clip)
      if (!ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
    ClipperLib::Clipper clipper;
    clipper.AddPaths(subject, ClipperLib::ptSubject, true);
    clipper.AddPaths(clip, ClipperLib::ptClip, true);
    ClipperLib::PolyTree tree;
    if (!clipper.Execute(ClipperLib::ctDifference, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero))
      throw fail("the configuration-space Boolean operation failed");
    // Outer nodes with their hole children are components; islands inside holes are outers too.
    const size_t comps_before = comps.size();
    std::vector<const ClipperLib::PolyNode*> stack;
    for (const ClipperLib::PolyNode* c : tree.Childs) stack.push_back(c);
    while (!stack.empty()) {
      const ClipperLib::PolyNode* node = stack.back();
      stack.pop_back();
      if (node->IsHole()) continue;
      Component comp;
      comp.terrain = part.terrain;
      comp.outer = geom::counterClockwise(fromClip(node->Contour));
      canonicalStart(&comp.outer);
      for (const ClipperLib::PolyNode* h : node->Childs) {
        Polygon hole = geom::counterClockwise(fromClip(h->Contour));
        std::reverse(hole.begin(), hole.end());
        canonicalStart(&hole);
        if (std::fabs(geom::signedArea(hole)) >= sliver) comp.holes.push_back(hole);
        for (const ClipperLib::PolyNode* island : h->Childs) stack.push_back(island);
      }
      std::sort(comp.holes.begin(), comp.holes.end(), ringLess);
      if (geom::area(comp.outer) >= sliver) comps.push_back(std::move(comp));
    }
    // The free-standing groups: each union's outer rings are holes (their homes found below),
    // its holes islands of free space, whose own holes are the union's rings inside them, and so on.
    auto holeRing = [&](const ClipperLib::Path& path) {
      Polygon hole = geom::counterClockwise(fromClip(path));
      std::reverse(hole.begin(), hole.end());
      canonicalStart(&hole);
      return hole;
    };
    std::vector<Polygon> outlines;
    for (const std::vector<size_t>& group : groups) {
      ClipperLib::Paths paths;
      for (size_t i : group)
        for (const Polygon& pc : grown[i]) {
          paths.push_back(toClip(pc));
          if (!ClipperLib::Orientation(paths.back())) ClipperLib::ReversePath(paths.back());
        }
      ClipperLib::Clipper uc;
      uc.AddPaths(paths, ClipperLib::ptSubject, true);
      ClipperLib::PolyTree utree;
      if (!uc.Execute(ClipperLib::ctUnion, utree, ClipperLib::pftNonZero, ClipperLib::pftNonZero))
        throw fail("the configuration-space Boolean operation failed");
      std::vector<const ClipperLib::PolyNode*> islands;
      for (const ClipperLib::PolyNode* o : utree.Childs) {
        if (o->IsHole()) continue;
        Polygon hole = holeRing(o->Contour);
        if (std::fabs(geom::signedArea(hole)) >= sliver) outlines.push_back(std::move(hole));
        for (const ClipperLib::PolyNode* island : o->Childs) islands.push_back(island);
      }
      while (!islands.empty()) {
        const ClipperLib::PolyNode* node = islands.back();
        islands.pop_back();
        Component comp;
        comp.terrain = part.terrain;
        comp.outer = geom::counterClockwise(fromClip(node->Contour));
        canonicalStart(&comp.outer);
        for (const ClipperLib::PolyNode* h : node->Childs) {
          Polygon hole = holeRing(h->Contour);
          if (std::fabs(geom::signedArea(hole)) >= sliver) comp.holes.push_back(std::move(hole));
          for (const ClipperLib::PolyNode* island : h->Childs) islands.push_back(island);
        }
        if (geom::area(comp.outer) >= sliver) comps.push_back(std::move(comp));
      }
    }
    std::sort(comps.begin() + static_cast<long>(comps_before), comps.end(),
              [](const Component& a, const Component& b) { return ringLess(b.outer, a.outer); });
    // The part's components' outer boxes, and the components smallest first.
    std::vector<geom::Box> outer_box(comps.size());
    std::vector<size_t> by_area;
    {
      std::vector<double> outer_area(comps.size(), 0.0);
      for (size_t c = comps_before; c < comps.size(); ++c) {
        outer_box[c] = geom::boundingBox(comps[c].outer);
        outer_area[c] = geom::area(comps[c].outer);
        by_area.push_back(c);
      }
      std::stable_sort(by_area.begin(), by_area.end(), [&](size_t a, size_t b) { return outer_area[a] < outer_area[b]; });
    }
    auto boxHolds = [&](size_t c, const Vec2& q) {
      const geom::Box& b = outer_box[c];
      return q.x() >= b.min.x() && q.x() <= b.max.x() && q.y() >= b.min.y() && q.y() <= b.max.y();
    };
    std::vector<std::optional<BPolygon>> outer_bp(comps.size());  // comps' outer rings, for strictlyInside
    // An outline's home: the innermost component whose outer ring holds it (components nest:
    // an island lies inside a hole of the one round it; the group keeps clear of every other
    // ring, so no hole of that component holds it). Of the components whose boxes hold it,
    // smallest first, the last needs no test: the outline lies in one of them.
    std::vector<size_t> cands;
    for (Polygon& hole : outlines) {
      const Vec2& probe = hole.front();
      cands.clear();
      for (size_t c : by_area)
        if (boxHolds(c, probe)) cands.push_back(c);
      if (cands.empty()) throw fail("internal error: an obstacle group lies in no free-space component");
      size_t home = cands.back();
      for (size_t k = 0; k + 1 < cands.size(); ++k) {
        const size_t c = cands[k];
        if (!outer_bp[c]) outer_bp[c] = plainBoost(comps[c].outer);
        if (bg::within(BPoint(probe.x(), probe.y()), *outer_bp[c])) {
          home = c;
          break;
        }
      }
      comps[home].holes.push_back(std::move(hole));
    }
    for (size_t c = comps_before; c < comps.size(); ++c) std::sort(comps[c].holes.begin(), comps[c].holes.end(), ringLess);
    const size_t part_comps = comps.size() - comps_before;
    // The isolated obstacles join the component round them (the part is one simple polygon, so
    // that is the one whose outer ring holds them and no hole of which does).
    const size_t first_comp = comps.size() - std::min(comps.size(), part_comps);
    std::vector<std::vector<geom::Box>> clip_hole_boxes(comps.size());
    std::vector<size_t> clip_holes(comps.size(), 0);
    for (size_t c = first_comp; c < comps.size(); ++c) {
      clip_holes[c] = comps[c].clip_holes = comps[c].holes.size();
      for (const Polygon& h : comps[c].holes) clip_hole_boxes[c].push_back(geom::boundingBox(h));
    }
    for (size_t i : direct) {
      const Vec2& probe = grown[i].front().front();
      Component* home = nullptr;
      // (One component whose box holds it: that one, no test needed.)
      size_t boxed = 0, last_boxed = 0;
      for (size_t c = first_comp; c < comps.size() && boxed < 2; ++c)
        if (boxHolds(c, probe)) {
          ++boxed;
          last_boxed = c;
        }
      if (boxed == 1) home = &comps[last_boxed];
      for (size_t c = first_comp; c < comps.size() && !home; ++c) {
        if (!boxHolds(c, probe)) continue;
        if (!outer_bp[c]) outer_bp[c] = plainBoost(comps[c].outer);
        if (!bg::within(BPoint(probe.x(), probe.y()), *outer_bp[c])) continue;
        bool in_hole = false;
        for (size_t h = 0; h < clip_holes[c] && !in_hole; ++h) {
          const geom::Box& hb = clip_hole_boxes[c][h];
          if (probe.x() < hb.min.x() || probe.x() > hb.max.x() || probe.y() < hb.min.y() || probe.y() > hb.max.y()) continue;
          if (geom::coveredBy(probe, comps[c].holes[h])) in_hole = true;
        }
        if (!in_hole) home = &comps[c];
      }
      if (!home) throw fail("internal error: an isolated obstacle lies in no free-space component");
      Polygon hole = geom::counterClockwise(grown[i].front());
      std::reverse(hole.begin(), hole.end());
      if (std::fabs(geom::signedArea(hole)) >= sliver) {
        home->holes.push_back(std::move(hole));
        own_hole[i] = 1;
      }
    }
  }
  // Which obstacles merged into the border: those not inside a hole of the free space. An
  // isolated obstacle's vertex lies inside its own grown ring, and no other obstacle's vertex
  // does (the ring's box meets no other obstacle's): only Clipper's holes need a look.
  {
    std::vector<const Polygon*> holes_all;
    std::vector<BoxValue> hole_boxes;
    for (const Component& c : comps)
      for (size_t hi = 0; hi < c.clip_holes; ++hi) {
        const geom::Box b = geom::boundingBox(c.holes[hi]);
        hole_boxes.push_back({BBox(BPoint(b.min.x(), b.min.y()), BPoint(b.max.x(), b.max.y())), static_cast<int>(holes_all.size())});
        holes_all.push_back(&c.holes[hi]);
      }
    const bgi::rtree<BoxValue, bgi::quadratic<16>> hole_index(hole_boxes.begin(), hole_boxes.end());  // packed
    for (size_t oi = 0; oi < map.obstacles.size(); ++oi) {
      if (own_hole[oi]) continue;
      const Obstacle& o = map.obstacles[oi];
      const Vec2& v = o.polygon.front();
      std::vector<BoxValue> hits;
      hole_index.query(bgi::contains(BPoint(v.x(), v.y())), std::back_inserter(hits));
      bool tied = false;
      for (const BoxValue& hv : hits)
        if (insideRing(v, *holes_all[static_cast<size_t>(hv.second)])) tied = true;
      if (!tied) ++out.stats.merged_into_border;
    }
  }
  out.stats.ms_cspace = msSince(t0);
  if (comps.empty()) throw fail("no free space is left once the border is shrunk and the obstacles grown by " + std::to_string(d) + " m");

  // --- Bridging and decomposition --------------------------------------------------------
  auto lookupOrig = [&](const Vec2& v) {
    int id = origins.find(v);
    if (id >= 0) return id;
    return nearestOriginal(v);
  };
  // Rings as the Boolean operations left them, cleaned of their rounding debris: vertices
  // closer than `dup` merged, needle spikes (the ring doubling back on itself) removed.
  const double dup = 1e-7 * scale;
  std::vector<Vec2> ring_q, ring_next;  // makeRing's buffers, kept from ring to ring
  auto makeRing = [&](const Polygon& pts, EdgeKind kind) {
    std::vector<Vec2>& q = ring_q;
    q.assign(pts.begin(), pts.end());
    bool changed = true;
    while (changed && q.size() >= 3) {
      changed = false;
      std::vector<Vec2>& next = ring_next;
      next.clear();
      for (const Vec2& v : q)
        if (next.empty() || (next.back() - v).norm() >= dup) next.push_back(v);
      while (next.size() > 1 && (next.back() - next.front()).norm() < dup) next.pop_back();
      changed = next.size() != q.size();
      if (changed) q.swap(next);  // (unchanged: the same points)
      for (size_t i = 0; q.size() >= 3 && i < q.size(); ++i) {
        const size_t n = q.size();
        const Vec2 a = q[(i + n - 1) % n] - q[i], b = q[(i + 1) % n] - q[i];
        const double c = cross(a, b), dt = a.dot(b);
        if (dt < 0 || std::fabs(c) > 1e-6 * dt) continue;  // the angle is beyond 1e-6: no needle
        const double ang = std::fabs(std::atan2(c, dt));
        if (ang < 1e-7) {  // a needle: a and b point the same way
          q.erase(q.begin() + static_cast<long>(i));
          changed = true;
          break;
        }
      }
    }
    Ring ring;
    ring.v.reserve(q.size());
    for (const Vec2& v : q) ring.v.push_back({v, lookupOrig(v), 0});
    ring.e.assign(ring.v.size(), REdge{kind, -1});
    return ring;
  };
  Vec2 box_lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Vec2 box_hi = -box_lo;
  size_t ring_vertices = 0;
  for (const auto& c : comps) {
    for (const Vec2& q : c.outer) {
      box_lo = box_lo.cwiseMin(q);
      box_hi = box_hi.cwiseMax(q);
    }
    ring_vertices += c.outer.size();
    for (const Polygon& h : c.holes) ring_vertices += h.size();
  }
  EdgeIndex edge_index(eps, box_lo, box_hi, ring_vertices);
  int next_link = 0;
  std::vector<Region> regions;
  double free_area = 0.0;
  t0 = Clock::now();
  for (size_t ci = 0; ci < comps.size(); ++ci) {
    Ring outer = makeRing(comps[ci].outer, EdgeKind::kWall);
    std::vector<Ring> holes;
    auto ringPoly = [](const Ring& r) {
      Polygon p;
      p.reserve(r.v.size());
      for (const RVertex& v : r.v) p.push_back(v.p);
      return p;
    };
    std::vector<Polygon> fs{ringPoly(outer)};
    double a = geom::signedArea(fs.front());
    for (const Polygon& inner : comps[ci].holes) {
      Ring h = makeRing(inner, EdgeKind::kObstacle);
      if (h.v.size() < 3) continue;
      fs.push_back(ringPoly(h));
      a += geom::signedArea(fs.back());
      holes.push_back(std::move(h));
    }
    free_area += a;
    out.free_space.push_back(std::move(fs));
    out.stats.cspace_vertices += static_cast<int>(outer.v.size());
    for (const Ring& h : holes) out.stats.cspace_vertices += static_cast<int>(h.v.size());
    if (outer.v.size() < 3) continue;
    for (const Ring* ring : {&outer}) {
      for (size_t i = 0; i < ring->v.size(); ++i) edge_index.add(ring->v[i].p, ring->v[(i + 1) % ring->v.size()].p);
    }
    for (const Ring& h : holes)
      for (size_t i = 0; i < h.v.size(); ++i) edge_index.add(h.v[i].p, h.v[(i + 1) % h.v.size()].p);
    Region reg = bridgeComponent(outer, holes, edge_index, next_link, out.stats, eps);
    reg.component = static_cast<int>(ci);
    reg.terrain = comps[ci].terrain;
    regions.push_back(std::move(reg));
  }
  out.stats.components = static_cast<int>(comps.size());
  out.stats.free_area = free_area;
  out.stats.ms_bridge = msSince(t0);

  t0 = Clock::now();
  Decomposer dec(params, edge_index, next_link, out.stats, eps);
  Pieces pieces;
  try {
    pieces = dec.run(regions);
  } catch (const BuildError& e) {
    throw fail(e.what());
  }
  out.stats.ms_decompose = msSince(t0);

  // --- Clean-up merge (L1508, A9) -----------------------------------------------------------
  t0 = Clock::now();
  std::vector<char> alive(pieces.list.size(), 1);
  // link -> (piece, edge) for both copies
  std::vector<LinkOwners> link_owner(static_cast<size_t>(next_link));
  auto edgeOf = [&](size_t pi, size_t k) -> const REdge& { return pieces.e[pieces.list[pi].first + k]; };
  auto index_piece = [&](size_t pi) {
    for (size_t k = 0; k < pieces.list[pi].n; ++k)
      if (edgeOf(pi, k).link >= 0) link_owner[static_cast<size_t>(edgeOf(pi, k).link)].push_back({pi, k});
  };
  for (size_t pi = 0; pi < pieces.list.size(); ++pi) index_piece(pi);
  // The pieces a link joined when their union was refused: pieces never change (a union is a
  // new piece), so the same two are refused again in a later pass and need no second test.
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  std::vector<std::pair<size_t, size_t>> refused(link_owner.size(), {kNone, kNone});
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t link = 0; link < link_owner.size(); ++link) {
      if (link_owner[link].size() != 2) continue;
      const auto [pa, ea] = link_owner[link][0];
      const auto [pb, eb] = link_owner[link][1];
      if (pa == pb || !alive[pa] || !alive[pb]) continue;
      if (refused[link] == std::make_pair(pa, pb)) continue;
      if (!mergeIfConvex(pieces, pa, ea, pb, eb, 1e-9)) {
        refused[link] = {pa, pb};
        continue;
      }
      // Drop every link entry of both pieces, then index the union (now the last piece).
      for (size_t pi : {pa, pb})
        for (size_t k = 0; k < pieces.list[pi].n; ++k) {
          const int l = edgeOf(pi, k).link;
          if (l < 0) continue;
          link_owner[static_cast<size_t>(l)].dropPiece(pi);
        }
      link_owner[link].clear();
      alive[pa] = alive[pb] = 0;
      alive.push_back(1);
      index_piece(pieces.list.size() - 1);
      ++out.stats.merges;
      changed = true;
    }
    if (params.single_pass_merge) break;
  }
  out.stats.ms_merge = msSince(t0);

  // --- Meadows with their attributes (§1.2) ----------------------------------------------------
  std::vector<int> meadow_of(pieces.list.size(), -1);
  out.meadows.reserve(static_cast<size_t>(std::count(alive.begin(), alive.end(), 1)));
  // A terrain's traversability and statistics, looked up when the terrain changes.
  const std::string* looked_up = nullptr;
  double traversability = 1.0;
  std::optional<TerrainErrorStats> terrain_stats;
  for (size_t pi = 0; pi < pieces.list.size(); ++pi) {
    if (!alive[pi]) continue;
    const Pieces::Piece& piece = pieces.list[pi];
    meadow_of[pi] = static_cast<int>(out.meadows.size());
    BuiltMeadow& md = out.meadows.emplace_back();
    md.id = meadow_of[pi];
    md.component = piece.component;
    md.terrain = *piece.terrain;
    md.polygon.reserve(piece.n);
    md.original_vertex.reserve(piece.n);
    md.edges.reserve(piece.n);
    for (size_t k = 0; k < piece.n; ++k) {
      const RVertex& v = pieces.v[piece.first + k];
      md.polygon.push_back(v.p);
      md.original_vertex.push_back(v.orig);
    }
    if (!looked_up || *looked_up != md.terrain) {
      looked_up = piece.terrain;
      auto tit = map.traversability.find(md.terrain);
      traversability = tit != map.traversability.end() ? tit->second : 1.0;
      terrain_stats = table3Stats(md.terrain);
    }
    md.traversability = traversability;
    md.stats = terrain_stats;
  }
  // An edge of each kind, copied (its kind's name with it) and then filled in.
  BuiltEdge kind_edge[4];
  for (EdgeKind k : {EdgeKind::kWall, EdgeKind::kObstacle, EdgeKind::kSplit, EdgeKind::kBridge})
    kind_edge[static_cast<size_t>(k)].kind = kindName(k);
  for (size_t pi = 0; pi < pieces.list.size(); ++pi) {
    if (!alive[pi]) continue;
    BuiltMeadow& md = out.meadows[static_cast<size_t>(meadow_of[pi])];
    for (size_t k = 0; k < pieces.list[pi].n; ++k) {
      const REdge& e = edgeOf(pi, k);
      BuiltEdge& be = md.edges.emplace_back(kind_edge[static_cast<size_t>(e.kind)]);
      be.link_id = e.link;
      be.passable = e.link >= 0;
      if (e.link >= 0) {
        const LinkOwners& owners = link_owner[static_cast<size_t>(e.link)];
        for (size_t j = 0; j < owners.size(); ++j)
          if (owners[j].first != pi && alive[owners[j].first]) be.neighbor = meadow_of[owners[j].first];
        if (be.neighbor < 0) throw fail("internal: a passable link lost its twin");
      }
    }
  }
  // --- Transition zones (Fig. 34, L1825-1858, digest A19) -------------------------------------
  // Where two terrain domains share an original border segment S, the meadows of each side
  // end on a grown edge d from S. Every pair of such edges (one per side) whose projections on
  // S overlap gets a rectangle 2d wide across S, its two long sides passable and linked to the
  // two meadows (their edges split where the rectangle ends), its short sides impassable; the
  // corners of the first quadrilateral outside the rectangle are forbidden zones.
  if (parts.size() > 1) {
    t0 = Clock::now();
    struct Seg {
      Vec2 a, b;
      size_t part;
    };
    std::vector<Seg> segs;
    for (size_t pi = 0; pi < parts.size(); ++pi)
      for (const auto& poly : parts[pi].domain)
        for (const Polygon& ring : poly)
          for (size_t i = 0; i < ring.size(); ++i) segs.push_back({ring[i], ring[(i + 1) % ring.size()], pi});
    const double tol = 1e-5 * scale;
    bg::model::linestring<BPoint> border_line;
    for (const Vec2& v : map.border) border_line.emplace_back(v.x(), v.y());
    border_line.emplace_back(map.border.front().x(), map.border.front().y());
    const double min_width = 2 * params.arc_tolerance + tol;
    auto terrainOf = [&](size_t pi) { return parts[pi].terrain; };
    auto tau = [&](const std::string& t) {
      auto it = map.traversability.find(t);
      return it != map.traversability.end() ? it->second : 1.0;
    };
    struct EdgeRef {
      int meadow;
      size_t edge;
      double t0, t1;  // extent along S
    };
    // Wall edges of meadows lying on the line S + off * n (|off| = d), with their extents.
    auto edgesOnLine = [&](const Vec2& s0, const Vec2& u, const Vec2& n, double off, const std::string& terrain) {
      std::vector<EdgeRef> found;
      for (const BuiltMeadow& md : out.meadows) {
        if (md.transition_zone || md.terrain != terrain) continue;
        const size_t k = md.polygon.size();
        for (size_t i = 0; i < k; ++i) {
          if (md.edges[i].passable) continue;
          const Vec2 &p = md.polygon[i], &q = md.polygon[(i + 1) % k];
          if (std::fabs((p - s0).dot(n) - off) > tol || std::fabs((q - s0).dot(n) - off) > tol) continue;
          const double a = (p - s0).dot(u), b = (q - s0).dot(u);
          found.push_back({md.id, i, std::min(a, b), std::max(a, b)});
        }
      }
      return found;
    };
    std::vector<std::pair<Vec2, Vec2>> shared;  // (S start, S end) with part A on the left
    std::vector<std::pair<size_t, size_t>> shared_parts;
    for (size_t i = 0; i < segs.size(); ++i)
      for (size_t j = i + 1; j < segs.size(); ++j) {
        if (segs[i].part == segs[j].part) continue;
        const Vec2 u = (segs[i].b - segs[i].a).normalized();
        const Vec2 n = leftNormal(segs[i].b - segs[i].a);
        if (std::fabs((segs[j].a - segs[i].a).dot(n)) > tol || std::fabs((segs[j].b - segs[i].a).dot(n)) > tol) continue;
        const double L = (segs[i].b - segs[i].a).norm();
        const double ja = (segs[j].a - segs[i].a).dot(u), jb = (segs[j].b - segs[i].a).dot(u);
        const double lo = std::max(0.0, std::min(ja, jb)), hi = std::min(L, std::max(ja, jb));
        if (hi - lo <= min_width) continue;
        shared.push_back({segs[i].a + lo * u, segs[i].a + hi * u});
        shared_parts.push_back({segs[i].part, segs[j].part});
      }
    // Returns the meadow's own points at t_lo and t_hi, which the zone then shares exactly.
    auto splitEdgeAt = [&](BuiltMeadow& md, size_t edge, const Vec2& s0, const Vec2& u, double t_lo, double t_hi,
                           int link, int neighbor) -> std::pair<Vec2, Vec2> {
      // Replace edge (p -> q) by p -> x -> y -> q with x -> y the passable part.
      const size_t k = md.polygon.size();
      const Vec2 p = md.polygon[edge], q = md.polygon[(edge + 1) % k];
      // The new vertices lie on the meadow's own edge (interpolated along it), so the meadow
      // stays exactly convex however the edge deviates from the ideal offset line.
      const bool forward = (q - p).dot(u) > 0;
      const double tp = (p - s0).dot(u), tq = (q - s0).dot(u);
      auto along = [&](double t) { return p + (q - p) * ((t - tp) / (tq - tp)); };
      const Vec2 x = along(forward ? t_lo : t_hi);
      const Vec2 y = along(forward ? t_hi : t_lo);
      const BuiltEdge wall = md.edges[edge];
      const int orig = md.original_vertex[edge];
      BuiltEdge pass;
      pass.passable = true;
      pass.neighbor = neighbor;
      pass.link_id = link;
      pass.kind = "tz_link";
      // Rebuild the ring with the new vertices after `edge`.
      std::vector<Vec2> np;
      std::vector<BuiltEdge> ne;
      std::vector<int> no;
      for (size_t i = 0; i < k; ++i) {
        if (i != edge) {
          np.push_back(md.polygon[i]);
          ne.push_back(md.edges[i]);
          no.push_back(md.original_vertex[i]);
          continue;
        }
        np.push_back(p);
        no.push_back(md.original_vertex[i]);
        if ((x - p).norm() > tol) {
          ne.push_back(wall);
          np.push_back(x);
          no.push_back(orig);
        }
        ne.push_back(pass);
        if ((q - y).norm() > tol) {
          np.push_back(y);
          no.push_back(orig);
          ne.push_back(wall);
        }
      }
      md.polygon = np;
      md.edges = ne;
      md.original_vertex = no;
      const Vec2 at_lo = (x - p).norm() > tol ? x : p, at_hi = (q - y).norm() > tol ? y : q;
      return forward ? std::make_pair(at_lo, at_hi) : std::make_pair(at_hi, at_lo);
    };
    for (size_t si = 0; si < shared.size(); ++si) {
      const Vec2 s0 = shared[si].first, s1 = shared[si].second;
      const Vec2 u = (s1 - s0).normalized(), n = leftNormal(s1 - s0);
      const double L = (s1 - s0).norm();
      const double off = d + guard;
      // Which part lies on the left of S (n side)?
      size_t pa = shared_parts[si].first, pb = shared_parts[si].second;
      auto sideA = edgesOnLine(s0, u, n, off, terrainOf(pa));
      auto sideB = edgesOnLine(s0, u, n, -off, terrainOf(pb));
      if (sideA.empty() || sideB.empty()) {
        std::swap(pa, pb);
        sideA = edgesOnLine(s0, u, n, off, terrainOf(pa));
        sideB = edgesOnLine(s0, u, n, -off, terrainOf(pb));
      }
      for (const EdgeRef& ea : sideA)
        for (const EdgeRef& eb : sideB) {
          double lo = std::max({ea.t0, eb.t0, 0.0}), hi = std::min({ea.t1, eb.t1, L});
          if (hi - lo <= min_width) continue;
          // Keep the whole rectangle d clear of every obstacle (their grown shapes bulge past
          // the meadows' edge ends at the terrain line).
          auto rect = [&](double a, double b) {
            return Polygon{s0 + a * u - off * n, s0 + b * u - off * n, s0 + b * u + off * n, s0 + a * u + off * n};
          };
          auto clear = [&](double a, double b) {
            const BPolygon r = toBoost(rect(a, b));
            if (bg::distance(r, border_line) < d || !bg::covered_by(r, border_poly)) return false;
            for (const Obstacle& o : map.obstacles)
              if (bg::distance(r, toBoost(o.polygon)) < d) return false;
            return true;
          };
          if (!clear(lo, hi)) {
            // Shrink from the end that is too close, by bisection.
            double a = lo, b = hi;
            for (int it = 0; it < 40 && !clear(a, b) && b - a > min_width; ++it) {
              const double mid = 0.5 * (a + b);
              if (!clear(a, mid) || !clear(mid, b)) {
                if (!clear(a, mid)) a += 0.25 * (mid - a);
                if (!clear(mid, b)) b -= 0.25 * (b - mid);
              }
            }
            if (!clear(a, b) || b - a <= min_width) continue;
            lo = a;
            hi = b;
          }
          BuiltMeadow tzm;
          tzm.id = static_cast<int>(out.meadows.size());
          tzm.polygon = rect(lo, hi);
          const int oa = lookupOrig(s0 + lo * u), ob = lookupOrig(s0 + hi * u);
          tzm.original_vertex = {oa, ob, ob, oa};
          const int link_b = next_link++, link_a = next_link++;
          BuiltEdge side_b{true, eb.meadow, link_b, "tz_link"}, side_a{true, ea.meadow, link_a, "tz_link"};
          BuiltEdge end_side{false, -1, -1, "tz_side"};
          tzm.edges = {side_b, end_side, side_a, end_side};
          tzm.terrain = terrainOf(pa) < terrainOf(pb) ? terrainOf(pa) + "|" + terrainOf(pb) : terrainOf(pb) + "|" + terrainOf(pa);
          tzm.traversability = tau(terrainOf(pa)) + tau(terrainOf(pb));  // L1858: the sum of its neighbours'
          tzm.transition_zone = true;
          tzm.component = out.meadows[static_cast<size_t>(ea.meadow)].component;
          const auto A = splitEdgeAt(out.meadows[static_cast<size_t>(ea.meadow)], ea.edge, s0, u, lo, hi, link_a, tzm.id);
          const auto B = splitEdgeAt(out.meadows[static_cast<size_t>(eb.meadow)], eb.edge, s0, u, lo, hi, link_b, tzm.id);
          tzm.polygon = {B.first, B.second, A.second, A.first};
          BuiltTransitionZone z;
          z.meadow_id = tzm.id;
          z.terrain_a = terrainOf(pa);
          z.terrain_b = terrainOf(pb);
          z.meadow_a = ea.meadow;
          z.meadow_b = eb.meadow;
          z.shared_start = s0 + lo * u;
          z.shared_end = s0 + hi * u;
          z.width = 2 * off;
          // The first quadrilateral (the two grown edges' ends) minus the rectangle (Fig. 34b-c).
          // Clipped to 2d beyond the rectangle: where one side's edge runs on far past the
          // other's, the rest faces no free space of the other terrain and is no corner.
          const double qa0 = std::max({0.0, std::min(ea.t0, eb.t0), lo - 2 * off});
          const double qa1 = std::min({L, std::max(ea.t1, eb.t1), hi + 2 * off});
          if (lo - qa0 > tol) {
            const Vec2 pa0 = s0 + std::max(qa0, ea.t0) * u + off * n, pb0 = s0 + std::max(qa0, eb.t0) * u - off * n;
            z.forbidden_zones.push_back(geom::counterClockwise({pa0, s0 + lo * u + off * n, s0 + lo * u - off * n, pb0}));
          }
          if (qa1 - hi > tol) {
            const Vec2 pa1 = s0 + std::min(qa1, ea.t1) * u + off * n, pb1 = s0 + std::min(qa1, eb.t1) * u - off * n;
            z.forbidden_zones.push_back(geom::counterClockwise({s0 + hi * u + off * n, pa1, pb1, s0 + hi * u - off * n}));
          }
          for (auto it = z.forbidden_zones.begin(); it != z.forbidden_zones.end();)
            it = geom::area(*it) < sliver ? z.forbidden_zones.erase(it) : it + 1;
          out.stats.free_area += geom::area(tzm.polygon);
          out.meadows.push_back(std::move(tzm));
          out.transition_zones.push_back(std::move(z));
          // The split edges changed the meadows: refresh the extents for later pairs.
          sideA = edgesOnLine(s0, u, n, off, terrainOf(pa));
          sideB = edgesOnLine(s0, u, n, -off, terrainOf(pb));
          goto next_shared_pair;
        }
      continue;
    next_shared_pair:
      --si;  // look at the same shared segment again: more pairs may face each other
    }
    // A corner of one zone's quadrilateral may reach into a neighbouring zone (several zones
    // along one border) or a meadow: the forbidden zones are what is left outside all of them.
    for (BuiltTransitionZone& z : out.transition_zones) {
      std::vector<Polygon> kept;
      for (const Polygon& f : z.forbidden_zones) {
        const geom::Box fb = geom::boundingBox(f);
        ClipperLib::Clipper clipper;
        clipper.AddPath(toClip(f), ClipperLib::ptSubject, true);
        for (const BuiltMeadow& md : out.meadows)
          if (geom::boundingBox(md.polygon).overlaps(fb, tol)) clipper.AddPath(toClip(md.polygon), ClipperLib::ptClip, true);
        ClipperLib::Paths rest;
        clipper.Execute(ClipperLib::ctDifference, rest, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        for (const auto& path : rest) {
          const Polygon q = geom::counterClockwise(fromClip(path));
          if (geom::area(q) >= sliver) kept.push_back(q);
        }
      }
      z.forbidden_zones = kept;
    }
    out.stats.ms_merge += msSince(t0);
  }

  // Landmarks visible from a meadow: within its max_range (30 m when none is given) of its centroid
  // or a vertex, with a line of sight that crosses no obstacle (the thesis's lists were hand-made,
  // L3278). A path edge is sighted at its point nearest the eye; a building corner may be seen past
  // its own building's outline, never through it; a post (a landmark inside its obstacle) from
  // every side.
  for (BuiltMeadow& md : out.meadows) {
    Vec2 c = Vec2::Zero();
    for (const Vec2& v : md.polygon) c += v;
    c /= static_cast<double>(md.polygon.size());
    for (size_t li = 0; li < map.landmarks.size(); ++li) {
      const ltm::Landmark& lm = map.landmarks[li];
      const double reach = lm.max_range > 0.0 ? lm.max_range : 30.0;
      std::vector<Vec2> eyes = md.polygon;
      eyes.push_back(c);
      bool seen = false;
      for (const Vec2& eye : eyes) {
        Vec2 L = lm.position;
        if (lm.segment.size() == 2) {
          const Vec2 a = lm.segment[0], d = lm.segment[1] - lm.segment[0];
          L = a + std::clamp((eye - a).dot(d) / d.squaredNorm(), 0.0, 1.0) * d;
        }
        if ((eye - L).norm() > reach) continue;
        bg::model::linestring<BPoint> sight{BPoint(eye.x(), eye.y()), BPoint(L.x(), L.y())};
        bool blocked = false;
        for (const Obstacle& o : map.obstacles) {
          // A post is its own obstacle, seen from every side.
          if (geom::strictlyInside(L, o.polygon)) continue;
          if (geom::coveredBy(L, o.polygon)) {
            // The landmark's own building: blocked only if the sight runs into its interior.
            const Vec2 step = L + 1e-3 * (eye - L).normalized();
            if ((eye - L).norm() > 1e-3 && geom::strictlyInside(step, o.polygon)) {
              blocked = true;
              break;
            }
            continue;
          }
          if (bg::intersects(sight, toBoost(o.polygon))) {
            blocked = true;
            break;
          }
        }
        if (!blocked) {
          seen = true;
          break;
        }
      }
      if (seen) md.visible_landmarks.push_back(static_cast<int>(li));
    }
  }
  out.stats.meadows = static_cast<int>(out.meadows.size());
  // Connected pieces of the meadow graph (transition zones join the terrains).
  {
    std::vector<int> parent(out.meadows.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int x) {
      int r = x;
      while (parent[static_cast<size_t>(r)] != r) r = parent[static_cast<size_t>(r)];
      while (parent[static_cast<size_t>(x)] != r) x = std::exchange(parent[static_cast<size_t>(x)], r);
      return r;
    };
    for (const BuiltMeadow& md : out.meadows)
      for (const BuiltEdge& e : md.edges)
        if (e.passable && e.neighbor >= 0) parent[static_cast<size_t>(root(md.id))] = root(e.neighbor);
    // Numbered in the order their first meadows come.
    std::vector<int> number(out.meadows.size(), -1);
    int count = 0;
    for (BuiltMeadow& md : out.meadows) {
      int& k = number[static_cast<size_t>(root(md.id))];
      if (k < 0) k = count++;
      md.component = k;
    }
    out.stats.components = count;
  }
  out.stats.ms_total = msSince(t_start);
  return out;
}

}  // namespace ltm
}  // namespace aura
