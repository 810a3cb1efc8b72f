#include "aura_navigator/navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace aura {
namespace nav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-7;  // m: points this close to a meadow count as on it
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// q inside the counter-clockwise convex polygon p, or within eps of it.
bool inConvex(const Polygon& p, const Vec2& q, double eps) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e = p[i + 1 < n ? i + 1 : 0] - p[i];
    const double len = e.norm();
    if (len < 1e-15) continue;
    if (cross(e, q - p[i]) < -eps * len) return false;
  }
  return true;
}

// How far q lies outside the counter-clockwise convex polygon p (<= 0 inside).
double outside(const Polygon& p, const Vec2& q) {
  const size_t n = p.size();
  double worst = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e = p[(i + 1) % n] - p[i];
    const double len = e.norm();
    if (len < 1e-15) continue;
    worst = std::max(worst, -cross(e, q - p[i]) / len);
  }
  return worst;
}

// A*'s per-node state, kept per thread and reused across queries (and navigators): a node's
// values are current only when its stamp is this query's generation, so a query neither
// allocates nor clears arrays the size of the map. The open list is a binary heap holding each
// node once, with its key, and each node knows its place in it: an improved node moves up
// instead of being queued again. Order: f, ties to the deeper node (larger g), then lower id.
struct AStarScratch {
  struct State {
    uint32_t stamp = 0;
    int parent = -1;
    int at = -1;  // place in the heap; -1: not in it (never queued, or closed)
    bool done = false;
    double g = 0, h = 0;
  };
  struct Entry {
    double f, g;
    int v;
    bool operator<(const Entry& o) const { return f != o.f ? f < o.f : g != o.g ? g > o.g : v < o.v; }
  };
  uint32_t gen = 0;
  std::vector<State> node;
  std::vector<Entry> heap;

  void begin(size_t n) {
    if (node.size() < n) node.resize(n);
    if (++gen == 0) {  // wrapped: old stamps could match again
      for (State& x : node) x.stamp = 0;
      gen = 1;
    }
    heap.clear();
  }
  // v's state, fresh (g infinite, heuristic hv) when this query has not met it yet.
  bool seen(size_t v) const { return node[v].stamp == gen; }
  State& touch(size_t v, double hv) {
    State& x = node[v];
    x.stamp = gen;
    x.parent = -1;
    x.at = -1;
    x.done = false;
    x.g = std::numeric_limits<double>::infinity();
    x.h = hv;
    return x;
  }
  void place(size_t i, const Entry& e) {
    heap[i] = e;
    node[static_cast<size_t>(e.v)].at = static_cast<int>(i);
  }
  // Queue v with g (and f = g + h), or move it up when it is queued already (its key decreased).
  void push(int v) {
    State& x = node[static_cast<size_t>(v)];
    const Entry e{x.g + x.h, x.g, v};
    size_t i;
    if (x.at < 0) {
      heap.push_back(e);
      i = heap.size() - 1;
    } else {
      i = static_cast<size_t>(x.at);
    }
    while (i > 0) {
      const size_t p = (i - 1) / 2;
      if (!(e < heap[p])) break;
      place(i, heap[p]);
      i = p;
    }
    place(i, e);
  }
  int pop() {
    const int top = heap.front().v;
    node[static_cast<size_t>(top)].at = -1;
    node[static_cast<size_t>(top)].done = true;
    const Entry last = heap.back();
    heap.pop_back();
    const size_t n = heap.size();
    if (n > 0) {
      size_t i = 0;
      for (;;) {
        size_t c = 2 * i + 1;
        if (c >= n) break;
        if (c + 1 < n && heap[c + 1] < heap[c]) ++c;
        if (!(heap[c] < last)) break;
        place(i, heap[c]);
        i = c;
      }
      place(i, last);
    }
    return top;
  }
};

AStarScratch& astarScratch() {
  thread_local AStarScratch s;
  return s;
}

// Segment a-b leaves free space through wall p-q (a meadow's edge, the meadow on its left, the
// other side no meadow one may enter from it), for certain: it crosses the wall's line from left
// to right, well away from the wall's ends and from a and b (farther than a walk's tolerances,
// so that the walk would stop there too).
bool crossesWall(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q) {
  constexpr double kMargin = 1e-5;  // m; a walk's own tolerances are 1e-6 and below
  const Vec2 e = q - p;
  const double el = e.norm();
  if (el < 4 * kMargin) return false;
  const double sa = cross(e, a - p) / el, sb = cross(e, b - p) / el;  // signed distances to the line
  if (!(sa > kMargin && sb < -kMargin)) return false;
  const double u = (a + (sa / (sa - sb)) * (b - a) - p).dot(e) / el;  // the crossing, along the wall
  return u > kMargin && u < el - kMargin;
}

}  // namespace

std::string Navigator::fmt(const Vec2& q) const {
  std::ostringstream os;
  os.precision(2);
  os << std::fixed << "(" << q.x() / report_scale_ << ", " << q.y() / report_scale_ << ") " << report_unit_;
  return os.str();
}

std::string toString(Search s) { return s == Search::kA1 ? "a1" : "a3"; }
std::optional<Search> parseSearch(const std::string& s) {
  if (s == "a1" || s == "A1" || s == "a*-1") return Search::kA1;
  if (s == "a3" || s == "A3" || s == "a*-3") return Search::kA3;
  return std::nullopt;
}
std::string toString(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNoPath: return "no_path";
    case Status::kInvalidStart: return "invalid_start";
    case Status::kInvalidGoal: return "invalid_goal";
    default: return "invalid_map";
  }
}

// ---------------------------------------------------------------------------------------------

Navigator::Navigator(std::shared_ptr<const ltm::MeadowMapData> meadows, std::shared_ptr<const ltm::MapFile> map)
    : meadows_(std::move(meadows)), map_(std::move(map)) {
  if (!meadows_ || !map_) throw std::invalid_argument("Navigator needs a meadow map and its map file");
  const auto& ms = meadows_->meadows;
  const size_t n = ms.size();
  std::vector<std::vector<int>> meadow_portals(n);
  tz_of_meadow_.assign(n, -1);
  for (size_t z = 0; z < meadows_->transition_zones.size(); ++z) {
    const int id = meadows_->transition_zones[z].meadow_id;
    if (id >= 0 && static_cast<size_t>(id) < n) tz_of_meadow_[static_cast<size_t>(id)] = static_cast<int>(z);
  }
  // One portal per passable link: the edge copy in the lower-numbered meadow, matched with its
  // twin in the neighbour (same link id, or the same two end points reversed).
  for (size_t m = 0; m < n; ++m) {
    const auto& md = ms[m];
    const size_t k = md.polygon.size();
    for (size_t i = 0; i < k; ++i) {
      const auto& e = md.edges[i];
      if (!e.passable || e.neighbor < 0 || static_cast<size_t>(e.neighbor) <= m) continue;
      const auto& nb = ms[static_cast<size_t>(e.neighbor)];
      const Vec2 a = md.polygon[i], b = md.polygon[(i + 1) % k];
      int twin = -1;
      for (size_t j = 0; j < nb.polygon.size(); ++j) {
        const auto& f = nb.edges[j];
        if (!f.passable || f.neighbor != static_cast<int>(m)) continue;
        const Vec2 c = nb.polygon[j], d = nb.polygon[(j + 1) % nb.polygon.size()];
        const bool same_link = e.link_id >= 0 && f.link_id == e.link_id;
        const bool same_geom = (c - b).norm() < 1e-6 && (d - a).norm() < 1e-6;
        if (same_link || same_geom) {
          twin = static_cast<int>(j);
          if (same_geom) break;
        }
      }
      if (twin < 0) continue;  // a one-sided passable edge: not a way through
      Portal p;
      p.link = e.link_id;
      p.m1 = static_cast<int>(m);
      p.e1 = static_cast<int>(i);
      p.m2 = e.neighbor;
      p.e2 = twin;
      p.a = a;
      p.b = b;
      p.tz = md.transition_zone || nb.transition_zone;
      const int id = static_cast<int>(portals_.size());
      portals_.push_back(p);
      meadow_portals[m].push_back(id);
      meadow_portals[static_cast<size_t>(e.neighbor)].push_back(id);
    }
  }
  first_portal_.assign(n + 1, 0);
  tz_meadow_.assign(n, 0);
  for (size_t m = 0; m < n; ++m) {
    first_portal_[m + 1] = first_portal_[m] + static_cast<int>(meadow_portals[m].size());
    portal_list_.insert(portal_list_.end(), meadow_portals[m].begin(), meadow_portals[m].end());
    tz_meadow_[m] = ms[m].transition_zone ? 1 : 0;
  }
  buildMesh();
  default_tau_ = traversability(PlanOptions());
  default_tau_stats_ = tauStats(default_tau_);
  // A uniform grid of meadow boxes for point location.
  boxes_.reserve(n);
  Vec2 lo(kInf, kInf), hi(-kInf, -kInf);
  for (const auto& md : ms) {
    boxes_.push_back(geom::boundingBox(md.polygon));
    lo = lo.cwiseMin(boxes_.back().min);
    hi = hi.cwiseMax(boxes_.back().max);
  }
  if (n > 0) {
    const Vec2 span = (hi - lo).cwiseMax(Vec2(1e-3, 1e-3));
    grid_lo_ = lo;
    grid_h_ = std::max(1e-3, std::sqrt(span.x() * span.y() / static_cast<double>(n)));
    grid_nx_ = std::clamp(static_cast<long>(std::ceil(span.x() / grid_h_)), 1L, 2048L);
    grid_ny_ = std::clamp(static_cast<long>(std::ceil(span.y() / grid_h_)), 1L, 2048L);
    grid_h_ = std::max(grid_h_, std::max(span.x() / static_cast<double>(grid_nx_), span.y() / static_cast<double>(grid_ny_)));
    grid_.assign(static_cast<size_t>(grid_nx_ * grid_ny_), {});
    for (size_t m = 0; m < n; ++m) {
      const auto& b = boxes_[m];
      const long c0 = std::clamp(static_cast<long>(std::floor((b.min.x() - kEps - lo.x()) / grid_h_)), 0L, grid_nx_ - 1);
      const long c1 = std::clamp(static_cast<long>(std::floor((b.max.x() + kEps - lo.x()) / grid_h_)), 0L, grid_nx_ - 1);
      const long r0 = std::clamp(static_cast<long>(std::floor((b.min.y() - kEps - lo.y()) / grid_h_)), 0L, grid_ny_ - 1);
      const long r1 = std::clamp(static_cast<long>(std::floor((b.max.y() + kEps - lo.y()) / grid_h_)), 0L, grid_ny_ - 1);
      for (long r = r0; r <= r1; ++r)
        for (long c = c0; c <= c1; ++c) grid_[static_cast<size_t>(r * grid_nx_ + c)].push_back(static_cast<int>(m));
    }
  }
}

std::shared_ptr<const Navigator::SlotSet> Navigator::slotSet(Search search, double tm) const {
  std::lock_guard<std::mutex> lock(slot_mu_);
  const std::pair<int, double> key{search == Search::kA3 ? 3 : 1, search == Search::kA3 ? tm : 0.0};
  for (const auto& [k, v] : slot_cache_)
    if (k == key) return v;
  auto set = std::make_shared<SlotSet>();
  for (size_t i = 0; i < portals_.size(); ++i) {
    set->first.push_back(static_cast<int>(set->p.size()));
    const Portal& p = portals_[i];
    const Vec2 mid = 0.5 * (p.a + p.b);
    const double len = (p.b - p.a).norm();
    auto add = [&](const Vec2& q) {
      set->p.push_back(q);
      set->portal.push_back(static_cast<int>(i));
    };
    if (search == Search::kA3 && len > 2 * tm + 1e-9) {
      const Vec2 u = (p.b - p.a) / len;
      add(p.a + tm * u);
      add(mid);
      add(p.b - tm * u);
    } else {
      add(mid);
    }
  }
  set->first.push_back(static_cast<int>(set->p.size()));
  if (slot_cache_.size() > 8) slot_cache_.erase(slot_cache_.begin());
  slot_cache_.push_back({key, set});
  return set;
}

std::vector<int> Navigator::locateAll(const Vec2& q) const {
  std::vector<int> out;
  if (grid_.empty()) return out;
  const double fx = (q.x() - grid_lo_.x()) / grid_h_, fy = (q.y() - grid_lo_.y()) / grid_h_;
  if (fx < -1 || fy < -1 || fx > static_cast<double>(grid_nx_) + 1 || fy > static_cast<double>(grid_ny_) + 1) return out;
  const long c = std::clamp(static_cast<long>(std::floor(fx)), 0L, grid_nx_ - 1);
  const long r = std::clamp(static_cast<long>(std::floor(fy)), 0L, grid_ny_ - 1);
  for (int m : grid_[static_cast<size_t>(r * grid_nx_ + c)]) {
    const auto& b = boxes_[static_cast<size_t>(m)];
    if (q.x() < b.min.x() - kEps || q.x() > b.max.x() + kEps || q.y() < b.min.y() - kEps || q.y() > b.max.y() + kEps) continue;
    if (inConvex(meadows_->meadows[static_cast<size_t>(m)].polygon, q, kEps)) out.push_back(m);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int Navigator::locate(const Vec2& q) const {
  const auto all = locateAll(q);
  return all.empty() ? -1 : all.front();
}

bool Navigator::nearMapped(const Vec2& c, double d) const {
  if (geom::distanceToBoundary(c, map_->border) <= d || !geom::coveredBy(c, map_->border)) return true;
  for (const auto& ob : map_->obstacles)
    if (geom::distanceToBoundary(c, ob.polygon) <= d || geom::coveredBy(c, ob.polygon)) return true;
  return false;
}

double Navigator::wayWidth(const Vec2& a, const Vec2& b, double step, double cap) const {
  const auto& ms = meadows_->meadows;
  const Vec2 d = b - a;
  const double len = d.norm();
  const Vec2 n = len > 0 ? Vec2(-d.y() / len, d.x() / len) : Vec2(0, 1);
  const double grow = meadows_->robot_radius + meadows_->safety_margin;
  // The border of one terrain's free space: meadow edges of that terrain that do not lead to
  // another meadow of it (walls, obstacles, impassable edges, terrain borders, zone sides).
  std::map<std::string, std::vector<std::pair<Vec2, Vec2>>> borders;
  auto border = [&](const std::string& terrain) -> const std::vector<std::pair<Vec2, Vec2>>& {
    auto it = borders.find(terrain);
    if (it != borders.end()) return it->second;
    auto& out = borders[terrain];
    for (const auto& m : ms) {
      if (m.transition_zone || m.terrain != terrain) continue;
      const size_t k = m.polygon.size();
      for (size_t i = 0; i < k; ++i) {
        const auto& e = m.edges[i];
        const bool inner = e.passable && e.neighbor >= 0 && static_cast<size_t>(e.neighbor) < ms.size() &&
                           !ms[static_cast<size_t>(e.neighbor)].transition_zone && ms[static_cast<size_t>(e.neighbor)].terrain == terrain;
        if (!inner) out.emplace_back(m.polygon[i], m.polygon[(i + 1) % k]);
      }
    }
    return out;
  };
  // Distance from p along the unit ray u to the first border segment (cap when none).
  auto cast = [&](const Vec2& p, const Vec2& u, const std::vector<std::pair<Vec2, Vec2>>& segs) {
    double best = cap;
    for (const auto& [c, e] : segs) {
      const Vec2 s = e - c;
      const double den = u.x() * s.y() - u.y() * s.x();
      const Vec2 w = c - p;
      if (std::abs(den) < 1e-12) {
        // Parallel: only a segment through p counts (p on the border).
        const double ss = s.squaredNorm();
        const double f = ss > 0 ? -w.dot(s) / ss : 0.0;
        if (std::abs(w.x() * u.y() - w.y() * u.x()) < 1e-9 && f >= -1e-9 && f <= 1 + 1e-9) best = 0;
        continue;
      }
      const double t = (w.x() * s.y() - w.y() * s.x()) / den;
      const double v = (w.x() * u.y() - w.y() * u.x()) / den;
      if (t >= -1e-9 && v >= -1e-9 && v <= 1 + 1e-9) best = std::min(best, std::max(0.0, t));
    }
    return best;
  };
  const int samples = std::max(1, static_cast<int>(std::ceil(len / std::max(1e-3, step))));
  double width = -1;
  for (int i = 0; i <= samples; ++i) {
    const Vec2 p = a + d * (static_cast<double>(i) / samples);
    const int m = locate(p);
    if (m < 0 || ms[static_cast<size_t>(m)].transition_zone) continue;
    const auto& segs = border(ms[static_cast<size_t>(m)].terrain);
    const double w = std::min(cap, cast(p, n, segs) + cast(p, -n, segs) + 2 * grow);
    width = width < 0 ? w : std::min(width, w);
  }
  return std::max(0.0, width);
}

std::string Navigator::unknownTerrain(const PlanOptions& o) const {
  std::vector<std::string> named(o.impassable_terrain.begin(), o.impassable_terrain.end());
  for (const auto& kv : o.traversability) named.push_back(kv.first);
  for (const auto& t : named) {
    if (map_->traversability.count(t)) continue;
    std::string known;
    for (const auto& kv : map_->traversability) known += (known.empty() ? "" : ", ") + kv.first;
    return "terrain '" + t + "' is not a terrain type of map '" + meadows_->name + "' (it knows " + known + ")";
  }
  return "";
}

std::vector<double> Navigator::traversability(const PlanOptions& o) const {
  if (o.impassable_terrain.empty() && o.traversability.empty() && !default_tau_.empty()) return default_tau_;
  const auto& ms = meadows_->meadows;
  auto base = [&](const std::string& terrain, double fallback) {
    if (o.impassable_terrain.count(terrain)) return kInf;
    const auto it = o.traversability.find(terrain);
    if (it != o.traversability.end()) return it->second < 0 ? kInf : it->second;
    return fallback;
  };
  std::vector<double> tau(ms.size(), 1.0);
  for (size_t m = 0; m < ms.size(); ++m) {
    const auto& md = ms[m];
    const int z = tz_of_meadow_[m];
    if (md.transition_zone && z >= 0) {
      // A zone's traversability is the sum of its neighbours' (L1860): closing either closes it.
      const auto& tz = meadows_->transition_zones[static_cast<size_t>(z)];
      const bool overridden = o.impassable_terrain.count(tz.terrain_a) || o.impassable_terrain.count(tz.terrain_b) ||
                              o.traversability.count(tz.terrain_a) || o.traversability.count(tz.terrain_b);
      if (!overridden) {
        tau[m] = md.traversability;
      } else {
        auto factor = [&](const std::string& t) {
          const auto jt = map_->traversability.find(t);
          return base(t, jt != map_->traversability.end() ? jt->second : 1.0);
        };
        tau[m] = factor(tz.terrain_a) + factor(tz.terrain_b);
      }
    } else {
      tau[m] = base(md.terrain, md.traversability);
    }
    if (!(tau[m] > 0)) tau[m] = kInf;
  }
  return tau;
}

Navigator::TauStats Navigator::tauStats(const std::vector<double>& tau) {
  TauStats st;
  st.min = kInf;
  st.max = -kInf;
  for (double t : tau) {
    if (!std::isfinite(t)) {
      st.all_open = false;
      continue;
    }
    st.min = std::min(st.min, t);
    st.max = std::max(st.max, t);
  }
  if (!std::isfinite(st.min)) st.min = st.max = 1.0;
  return st;
}

SegmentWalk Navigator::walk(const Vec2& a, const Vec2& b, const std::vector<double>& tau, int from,
                            const std::vector<char>* allowed) const {
  return walkImpl(a, b, tau, from, allowed, nullptr, true, nullptr);
}

SegmentWalk Navigator::walkImpl(const Vec2& a, const Vec2& b, const std::vector<double>& tau, int from,
                                const std::vector<char>* allowed, const std::vector<int>* holding, bool record,
                                std::optional<std::pair<Vec2, Vec2>>* wall) const {
  SegmentWalk w;
  const Vec2 d = b - a;
  const double len = d.norm();
  const auto& ms = meadows_->meadows;
  auto ok = [&](int m) {
    return m >= 0 && std::isfinite(tau[static_cast<size_t>(m)]) && (!allowed || (*allowed)[static_cast<size_t>(m)]);
  };
  // The meadow the segment leaves a into: among those containing a, the one that also holds a
  // point a little way along it.
  int m = from;
  if (m < 0) {
    std::vector<int> located;
    if (!holding) located = locateAll(a);
    const std::vector<int>& cands = holding ? *holding : located;
    if (cands.empty()) return w;
    m = cands.front();
    if (len > 0 && cands.size() > 1) {
      // The one the point a little way along lies deepest in (a segment may run along a wall,
      // its points then on the meadow's boundary up to rounding).
      const Vec2 ahead = a + d * std::min(0.5, 1e-5 / len);
      double best = std::numeric_limits<double>::infinity();
      for (int c : cands) {
        if (!ok(c)) continue;
        const double v = outside(ms[static_cast<size_t>(c)].polygon, ahead);
        if (v < best) {
          best = v;
          m = c;
        }
      }
    }
  }
  if (len < 1e-12) {
    w.clear = ok(m);
    if (w.clear && record) w.meadows.push_back(m);
    return w;
  }
  double t = 0.0;
  const double t_eps = kEps / len;
  for (size_t step = 0; step < 4 * ms.size() + 8; ++step) {
    if (!ok(m)) return w;
    if (record && (w.meadows.empty() || w.meadows.back() != m)) w.meadows.push_back(m);
    const Corner* poly = &corners_[static_cast<size_t>(first_corner_[static_cast<size_t>(m)])];
    const size_t k = static_cast<size_t>(first_corner_[static_cast<size_t>(m) + 1] - first_corner_[static_cast<size_t>(m)]);
    double t_exit = kInf;
    int exit_edge = -1;
    for (size_t i = 0; i < k; ++i) {
      const Vec2 e = poly[i + 1 < k ? i + 1 : 0].p - poly[i].p;
      const double cd = cross(e, d);
      const double elen = e.norm();
      if (cd >= -1e-15 * elen * len) continue;  // not leaving through this edge's line
      const double ti = cross(e, a - poly[i].p) / -cd;
      if (ti < t_exit) {
        t_exit = ti;
        exit_edge = static_cast<int>(i);
      }
    }
    if (exit_edge < 0) return w;  // degenerate meadow
    t_exit = std::max(t_exit, t);
    const double t_end = std::min(t_exit, 1.0);
    w.cost += (t_end - t) * len * tau[static_cast<size_t>(m)];
    if (t_exit >= 1.0 - t_eps) {
      w.clear = true;
      return w;
    }
    const Vec2 x = a + t_exit * d;
    const size_t ei = static_cast<size_t>(exit_edge);
    const Vec2 p = poly[ei].p, q = poly[ei + 1 < k ? ei + 1 : 0].p;
    const double el = (q - p).norm();
    const double s = (x - p).dot(q - p) / (el * el);
    const bool at_vertex = s * el < 10 * kEps || (1 - s) * el < 10 * kEps;
    int next = -1;
    if (!at_vertex) {
      if (poly[ei].through < 0) {  // through a wall, obstacle or terrain border
        if (wall) *wall = {p, q};
        return w;
      }
      next = poly[ei].through;
    } else {
      // Through a vertex: grazing it is clear if the segment goes on into some meadow.
      const Vec2 beyond = x + d * std::max(t_eps * 10, 1e-9);
      for (int c : locateAll(beyond))
        if (c != m && inConvex(ms[static_cast<size_t>(c)].polygon, beyond, 1e-9)) {
          next = c;
          break;
        }
      if (next < 0)
        for (int c : locateAll(beyond))
          if (c != m) {
            next = c;
            break;
          }
      if (next < 0) return w;
    }
    t = t_exit;
    m = next;
  }
  return w;
}

std::string Navigator::invalidReason(const Vec2& q, const PlanOptions& o) const { return invalidReason(q, traversability(o)); }

std::string Navigator::invalidReason(const Vec2& q, const std::vector<double>& tau) const {
  const auto& map = *map_;
  if (!std::isfinite(q.x()) || !std::isfinite(q.y())) return "the point " + fmt(q) + " is not a finite position";
  const auto in = locateAll(q);
  if (!in.empty()) {  // in free space: only the terrain can forbid it
    for (int m : in)
      if (std::isfinite(tau[static_cast<size_t>(m)])) return "";
    const auto& md = meadows_->meadows[static_cast<size_t>(in.front())];
    return fmt(q) + " lies on " + (md.transition_zone ? "a transition zone" : md.terrain) +
           ", which is impassable for this mission";
  }
  if (!geom::coveredBy(q, map.border)) return fmt(q) + " is outside the map border";
  for (const auto& ob : map.obstacles)
    if (geom::coveredBy(q, ob.polygon)) return fmt(q) + " is inside obstacle " + ob.name;
  {
    for (const auto& z : meadows_->transition_zones)
      for (const Polygon& f : z.forbidden_zones)
        if (geom::coveredBy(q, f))
          return fmt(q) + " is in a forbidden zone of the transition zone between " + z.terrain_a + " and " + z.terrain_b;
    const double d = meadows_->robot_radius + meadows_->safety_margin;
    std::string nearest = "the border";
    double best = geom::distanceToBoundary(q, map.border);
    for (const auto& ob : map.obstacles) {
      const double dist = geom::distanceToBoundary(q, ob.polygon);
      if (dist < best) {
        best = dist;
        nearest = "obstacle " + ob.name;
      }
    }
    std::ostringstream os;
    os.precision(3);
    os << fmt(q) << " is within the robot radius plus safety margin (" << d / report_scale_ << " " << report_unit_
       << ") of " << nearest << " (" << best / report_scale_ << " " << report_unit_ << " away)";
    return os.str();
  }
}

// ---------------------------------------------------------------------------------------------
// The planner proper.

struct Navigator::Impl {
  const Navigator& nav;
  const PlanOptions& o;
  const std::vector<double>& tau;  // the navigator's default, or the mission's own
  const TauStats stats;
  const double tau_min;

  struct Node {
    Vec2 p;
    int portal = -1;   // -1: start or goal
    bool moved = false;
    bool fixed = false;  // a transition-zone crossing point during the per-terrain steps
    bool settled = false;  // iterate_until_stable: slid since its neighbours last changed
  };

  std::vector<std::pair<Vec2, double>> blockers;  // grown discs
  Vec2 start{0, 0}, goal{0, 0};
  std::vector<int> start_in, goal_in;  // the meadows holding them (locateAll)

  bool blocked(const Vec2& a, const Vec2& b) const {
    for (const auto& [c, r] : blockers) {
      const Vec2 d = b - a;
      const double l2 = d.squaredNorm();
      const double t = l2 > 0 ? std::clamp((c - a).dot(d) / l2, 0.0, 1.0) : 0.0;
      if ((a + t * d - c).norm() < r - 1e-9) return true;
    }
    return false;
  }

  Impl(const Navigator& n, const PlanOptions& opt, const std::vector<double>& t, const TauStats& ts)
      : nav(n), o(opt), tau(t), stats(ts), tau_min(ts.min) {}

  const Portal& portal(int i) const { return nav.portals_[static_cast<size_t>(i)]; }
  bool isTz(int m) const { return nav.tz_meadow_[static_cast<size_t>(m)] != 0; }

  // --- A* (Fig. 23) ------------------------------------------------------------------------
  std::shared_ptr<const SlotSet> slots;  // search nodes on portals

  // A*-3 inside a transition zone: a slot on one passable side goes only to the slot straight
  // across (A20), so that every crossing is perpendicular.
  bool tzPairOk(int m, int from_portal, const Vec2& x, const Vec2& y) const {
    if (!isTz(m) || from_portal < 0 || o.search != Search::kA3) return true;
    const Portal& P = portal(from_portal);
    const Vec2 u = (P.b - P.a).normalized();
    const Vec2 d = y - x;
    return std::fabs(u.dot(d)) <= 1e-6 * d.norm() + 1e-9;
  }

  bool search(const Vec2& start, const Vec2& goal, const std::vector<int>& start_m, const std::vector<int>& goal_m,
              std::vector<Node>* out, int* expanded) {
    slots = nav.slotSet(o.search, o.triad_margin >= 0 ? o.triad_margin : o.slide_margin);
    const SlotSet& sl = *slots;
    const int S = static_cast<int>(sl.p.size()), kStart = S, kGoal = S + 1;
    auto pos = [&](int v) { return v == kStart ? start : v == kGoal ? goal : sl.p[static_cast<size_t>(v)]; };
    AStarScratch& st = astarScratch();
    st.begin(static_cast<size_t>(S + 2));
    auto h = [&](const Vec2& x) { return (goal - x).norm() * tau_min; };
    auto inGoalMeadow = [&](int m) { return std::find(goal_m.begin(), goal_m.end(), m) != goal_m.end(); };
    st.touch(static_cast<size_t>(kStart), h(start)).g = 0;
    st.push(kStart);
    *expanded = 0;
    auto relax = [&](int u, int v, double c) {
      const size_t uv = static_cast<size_t>(v);
      const double ng = st.node[static_cast<size_t>(u)].g + c;
      AStarScratch::State& x = st.seen(uv) ? st.node[uv] : st.touch(uv, h(pos(v)));
      if (ng < x.g - 1e-12) {
        x.g = ng;
        x.parent = u;
        st.push(v);
      }
    };
    auto expandMeadow = [&](int u, int m, int from_portal) {
      const double t = tau[static_cast<size_t>(m)];
      if (!std::isfinite(t)) return;
      const Vec2 x = pos(u);
      const bool pair_check = o.search == Search::kA3 && from_portal >= 0 && isTz(m);
      const bool any_blockers = !blockers.empty();
      const double gu = st.node[static_cast<size_t>(u)].g;
      for (int k = nav.first_portal_[static_cast<size_t>(m)]; k < nav.first_portal_[static_cast<size_t>(m) + 1]; ++k) {
        const int q = nav.portal_list_[static_cast<size_t>(k)];
        if (q == from_portal) continue;
        for (int v = sl.first[static_cast<size_t>(q)]; v < sl.first[static_cast<size_t>(q) + 1]; ++v) {
          const size_t uv = static_cast<size_t>(v);
          const bool seen = st.seen(uv);
          if (seen && st.node[uv].done) continue;
          const Vec2& y = sl.p[uv];
          const double c = (y - x).norm() * t;
          if (seen && gu + c >= st.node[uv].g - 1e-12) continue;  // no better: skip the checks
          if ((pair_check && !tzPairOk(m, from_portal, x, y)) || (any_blockers && blocked(x, y))) continue;
          relax(u, v, c);
        }
      }
      if (inGoalMeadow(m) && !blocked(x, goal)) relax(u, kGoal, (goal - x).norm() * t);
    };
    while (!st.heap.empty()) {
      const int v = st.pop();
      ++*expanded;
      if (v == kGoal) break;
      if (v == kStart) {
        for (int m : start_m) expandMeadow(kStart, m, -1);
      } else {
        const int pv = sl.portal[static_cast<size_t>(v)];
        const Portal& P = portal(pv);
        expandMeadow(v, P.m1, pv);
        expandMeadow(v, P.m2, pv);
      }
    }
    if (!st.seen(static_cast<size_t>(kGoal)) || !std::isfinite(st.node[static_cast<size_t>(kGoal)].g)) return false;
    std::vector<Node> rev;
    for (int v = kGoal; v >= 0; v = st.node[static_cast<size_t>(v)].parent) {
      Node nd;
      nd.p = pos(v);
      nd.portal = v < S ? sl.portal[static_cast<size_t>(v)] : -1;
      rev.push_back(nd);
      if (v == kStart) break;
    }
    out->assign(rev.rbegin(), rev.rend());
    return true;
  }

  // --- Costs ----------------------------------------------------------------------------------
  // The meadow both nodes' portals border, when the segment between them lies in one (as every
  // raw A* segment does): the walk can start there instead of locating the point.
  int via(const Node& x, const Node& y) const {
    if (x.portal < 0 || y.portal < 0) return -1;
    const Portal &P = portal(x.portal), &Q = portal(y.portal);
    for (int m : {P.m1, P.m2})
      if (m == Q.m1 || m == Q.m2) return m;
    return -1;
  }
  SegmentWalk segNodes(const Node& x, const Node& y, const std::vector<char>* mask = nullptr, bool record = false) const {
    const int v = via(x, y);
    return seg(x.p, y.p, mask, v >= 0 ? v : side(x.portal, y.p - x.p), record);
  }
  // The meadow a segment leaving a point of portal pi in direction d enters (-1: along it, or no
  // portal). m1's interior lies left of the portal's a -> b.
  int side(int pi, const Vec2& d) const {
    if (pi < 0) return -1;
    const Portal& P = portal(pi);
    const Vec2 e = P.b - P.a;
    const double c = cross(e, d), tol = 1e-9 * e.norm() * d.norm();
    return c > tol ? P.m1 : c < -tol ? P.m2 : -1;
  }
  // From a point on portal pi (or anywhere, pi = -1) to b.
  SegmentWalk segFrom(int pi, const Vec2& a, const Vec2& b, const std::vector<char>* mask = nullptr) const {
    return seg(a, b, mask, side(pi, b - a));
  }
  // The walk of a-b (its meadows listed only when `record`; `wall` as in walkImpl); the start and
  // goal, which many segments leave from, are not located again.
  SegmentWalk seg(const Vec2& a, const Vec2& b, const std::vector<char>* mask = nullptr, int from = -1, bool record = false,
                  std::optional<std::pair<Vec2, Vec2>>* wall = nullptr) const {
    const std::vector<int>* holding = from >= 0 ? nullptr : a == start ? &start_in : a == goal ? &goal_in : nullptr;
    SegmentWalk w = nav.walkImpl(a, b, tau, from, mask, holding, record, wall);
    if (w.clear && !blockers.empty() && blocked(a, b)) w.clear = false;
    return w;
  }
  double pathCost(const std::vector<Node>& path) const { return path.empty() ? 0.0 : runCost(path, 0, path.size() - 1); }
  double runCost(const std::vector<Node>& path, size_t lo, size_t hi) const {
    double c = 0;
    for (size_t i = lo; i < hi; ++i) {
      const SegmentWalk w = segNodes(path[i], path[i + 1]);
      c += w.clear ? w.cost : kInf;
    }
    return c;
  }

  // Points of a portal `s` short of its ends (none when it is shorter than 2s: the midpoint
  // is all there is, A13).
  std::vector<Vec2> slidePositions(int pi) const {
    const Portal& P = portal(pi);
    const double len = (P.b - P.a).norm(), s = o.slide_margin;
    if (len <= 2 * s + 1e-9) return {};
    const Vec2 u = (P.b - P.a) / len;
    return {P.a + s * u, P.b - s * u};
  }

  // The continuous slide (beyond the text): the point of portal pi, s short of its ends, where
  // the straight-line length prev -> x -> next is least. It is convex along the edge, so the
  // point where the segment to next (or to its mirror image, when both lie on one side of the
  // edge's line) crosses the line, clamped to the edge, is the least. None on an edge shorter
  // than 2s (the midpoint is all there is, A13).
  std::optional<Vec2> shortestOnEdge(int pi, const Vec2& prev, const Vec2& next) const {
    const Portal& P = portal(pi);
    const double len = (P.b - P.a).norm(), s = o.slide_margin;
    if (len <= 2 * s + 1e-9) return std::nullopt;
    const Vec2 u = (P.b - P.a) / len, nrm(-u.y(), u.x());
    const double dp = nrm.dot(prev - P.a);
    double dn = nrm.dot(next - P.a);
    Vec2 n = next;
    if (dp * dn > 0) {
      n -= 2 * dn * nrm;
      dn = -dn;
    }
    const double t = std::fabs(dp - dn) < 1e-15 ? u.dot(prev - P.a) : u.dot(prev + (dp / (dp - dn)) * (n - prev) - P.a);
    return P.a + std::clamp(t, s, len - s) * u;
  }

  // --- Tautness (Fig. 24 top; L1591): one forward pass, three positions per node ------------
  // skip_settled: leave out the nodes whose neighbours have not changed since they were slid.
  bool tautness(std::vector<Node>& path, size_t lo, size_t hi, bool only_unmoved, const std::vector<char>* mask,
                bool skip_settled = false) {
    bool changed = false;
    for (size_t i = lo + 1; i < hi; ++i) {
      Node& nd = path[i];
      if (nd.portal < 0 || nd.fixed || (only_unmoved && nd.moved) || (skip_settled && nd.settled)) continue;
      nd.settled = true;
      const Vec2 prev = path[i - 1].p, next = path[i + 1].p;
      const int prev_portal = path[i - 1].portal;
      auto cost = [&](const Vec2& x) {
        const SegmentWalk a = segFrom(prev_portal, prev, x, mask), b = segFrom(nd.portal, x, next, mask);
        return a.clear && b.clear ? a.cost + b.cost : kInf;
      };
      double best = cost(nd.p);
      Vec2 best_p = nd.p;
      for (const Vec2& c : slidePositions(nd.portal)) {
        const double k = cost(c);
        if (k < best - 1e-12) {
          best = k;
          best_p = c;
        }
      }
      if (o.slide == "continuous") {
        // A point not clear (or, across terrains, not cheaper) is pulled back halfway towards
        // the best so far, a few times; a node left short of the point may get nearer to it
        // another time, so it is not settled.
        if (auto x = shortestOnEdge(nd.portal, prev, next)) {
          for (int halve = 0; halve < 6 && (*x - best_p).squaredNorm() > 1e-18; ++halve) {
            const double k = cost(*x);
            if (k < best - 1e-12) {
              best = k;
              best_p = *x;
              nd.settled = halve == 0;
              break;
            }
            *x = 0.5 * (*x + best_p);
          }
        }
      }
      if ((best_p - nd.p).norm() > 0) {
        nd.p = best_p;
        nd.moved = true;
        changed = true;
        path[i - 1].settled = path[i + 1].settled = false;
      }
    }
    return changed;
  }

  // --- Straightness (Fig. 24 middle; L1593): from each node, the farthest node ahead that a
  // clear segment reaches; the nodes between are dropped. A shortcut must not cost more than
  // the chain it replaces (equal when the terrain is uniform) nor pass a fixed node.
  bool straighten(std::vector<Node>& path, size_t lo, size_t& hi, const std::vector<char>* mask) {
    bool changed = false;
    // segc[k]: cost of path[k] -> path[k+1], kept up to date as nodes are dropped.
    std::vector<double> segc(path.size(), 0.0);
    for (size_t k = lo; k < hi; ++k) {
      const SegmentWalk w = segNodes(path[k], path[k + 1]);
      segc[k] = w.clear ? w.cost : kInf;
    }
    // Walls the tests ran into lately: a segment crossing one out of its meadow, well inside
    // it, cannot be clear and needs no walk. Most tests fail (farthest first), and the nodes a
    // node cannot see mostly hide behind the same few walls.
    std::vector<std::pair<Vec2, Vec2>> walls;
    std::vector<double> chain;  // chain[j]: cost cur -> j along the path
    for (size_t cur = lo; cur + 1 < hi; ++cur) {
      size_t limit = hi;
      for (size_t k = cur + 1; k < hi; ++k)
        if (path[k].fixed) {
          limit = k;
          break;
        }
      chain.assign(limit + 1, 0.0);
      for (size_t j = cur + 1; j <= limit; ++j) chain[j] = chain[j - 1] + segc[j - 1];
      for (size_t j = limit; j >= cur + 2; --j) {
        const Vec2 &a = path[cur].p, &b = path[j].p;
        if (std::any_of(walls.rbegin(), walls.rend(), [&](const auto& e) { return crossesWall(a, b, e.first, e.second); }))
          continue;
        std::optional<std::pair<Vec2, Vec2>> wall;
        const SegmentWalk w = seg(a, b, mask, side(path[cur].portal, b - a), false, &wall);
        if (wall) {
          if (walls.size() == 16) walls.erase(walls.begin());
          walls.push_back(*wall);
        }
        if (w.clear && w.cost <= chain[j] + 1e-9) {
          path.erase(path.begin() + static_cast<long>(cur + 1), path.begin() + static_cast<long>(j));
          segc.erase(segc.begin() + static_cast<long>(cur + 1), segc.begin() + static_cast<long>(j));
          path[cur].settled = path[cur + 1].settled = false;  // both have a new neighbour
          segc[cur] = w.cost;
          hi -= j - cur - 1;
          changed = true;
          break;
        }
      }
    }
    return changed;
  }

  // Uni-terrain improvement of path[lo..hi] (Fig. 24): tautness (A*-1 only: A*-3 has done it,
  // L1591), straightness, the clean-up slide of unmoved nodes if anything was dropped, and a
  // last straightening if the clean-up moved a node (so that no node can be dropped).
  void improveRun(std::vector<Node>& path, size_t lo, size_t& hi, const std::vector<char>* mask, bool initial_taut) {
    if (o.iterate_until_stable) {
      // A16's option: slides converge by ever smaller steps, so a pass gaining under 1 mm ends it.
      // A node is slid again only once a neighbour has changed.
      double before = runCost(path, lo, hi);
      for (bool taut = initial_taut;; taut = true) {
        bool changed = taut && tautness(path, lo, hi, false, mask, true);
        changed = straighten(path, lo, hi, mask) || changed;
        const double after = runCost(path, lo, hi);
        if (!changed || !(after < before - 1e-3)) break;
        before = after;
      }
      return;
    }
    if (initial_taut) tautness(path, lo, hi, false, mask);
    const bool dropped = straighten(path, lo, hi, mask);
    if (dropped || !initial_taut) {
      if (tautness(path, lo, hi, true, mask)) straighten(path, lo, hi, mask);
    }
  }

  // Transition-zone crossings: consecutive nodes on the two passable sides of one zone.
  std::vector<size_t> crossings(const std::vector<Node>& path) const {
    std::vector<size_t> out;
    for (size_t i = 1; i + 2 < path.size(); ++i) {
      const int a = path[i].portal, b = path[i + 1].portal;
      if (a < 0 || b < 0 || a == b || !portal(a).tz || !portal(b).tz) continue;
      const int za = isTz(portal(a).m1) ? portal(a).m1 : portal(a).m2;
      const int zb = isTz(portal(b).m1) ? portal(b).m1 : portal(b).m2;
      if (za == zb) out.push_back(i);
    }
    return out;
  }

  // Runs of the path within one terrain: [lo, hi] node ranges between the crossings cs, with
  // the mask of the meadows a shortcut may use (that terrain's, no zones). With no crossing the
  // one run needs no mask.
  struct Run {
    size_t lo, hi;
    std::vector<char> mask;
  };
  std::vector<Run> runs(const std::vector<Node>& path, const std::vector<size_t>& cs) const {
    std::vector<Run> out;
    if (cs.empty()) {
      if (path.size() > 1) out.push_back({0, path.size() - 1, {}});
      return out;
    }
    size_t lo = 0;
    auto add = [&](size_t a, size_t b) {
      if (b <= a) return;
      Run r{a, b, {}};
      const SegmentWalk w = seg(path[a].p, path[a + 1].p, nullptr, -1, true);
      std::string terrain;
      bool tz = false;
      for (int m : w.meadows) {
        if (isTz(m)) {
          tz = true;
          continue;
        }
        terrain = nav.meadows_->meadows[static_cast<size_t>(m)].terrain;
        break;
      }
      r.mask.assign(nav.meadows_->meadows.size(), 0);
      for (size_t m = 0; m < r.mask.size(); ++m) {
        const auto& md = nav.meadows_->meadows[m];
        r.mask[m] = (!md.transition_zone && md.terrain == terrain) ? 1 : 0;
      }
      if (terrain.empty() && tz)  // wholly inside one zone (start and goal in it, A22)
        for (int m : w.meadows) r.mask[static_cast<size_t>(m)] = 1;
      out.push_back(std::move(r));
    };
    for (size_t c : cs) {
      add(lo, c);
      lo = c + 1;
    }
    add(lo, path.size() - 1);
    return out;
  }

  void forEachRun(std::vector<Node>& path, const std::function<void(size_t, size_t&, const std::vector<char>*)>& f) {
    const auto cs = crossings(path);
    for (Node& n : path) n.fixed = false;
    for (size_t c : cs) path[c].fixed = path[c + 1].fixed = true;
    auto rs = runs(path, cs);
    // Back to front, so that dropping nodes in one run leaves the earlier runs' indices valid.
    for (auto it = rs.rbegin(); it != rs.rend(); ++it) {
      size_t hi = it->hi;
      f(it->lo, hi, cs.empty() ? nullptr : &it->mask);
    }
    for (Node& n : path) n.fixed = false;
  }

  // A crossing's second point: straight across the zone from x on side P to side Q.
  std::optional<Vec2> across(int pq, const Vec2& x) const {
    const Portal& Q = portal(pq);
    const Vec2 e = Q.b - Q.a;
    const double len = e.norm();
    if (len < 1e-12) return std::nullopt;
    const Vec2 u = e / len;
    const double t = (x - Q.a).dot(u);
    if (t < -1e-9 || t > len + 1e-9) return std::nullopt;
    return Q.a + std::clamp(t, 0.0, len) * u;
  }

  // Cost of the three segments around crossing i if its first point were x (the second
  // straight across), or infinity when a segment is not clear or leaves the zone's sides.
  double crossingCost(const std::vector<Node>& path, size_t i, const Vec2& x, Vec2* y_out) const {
    const auto y = across(path[i + 1].portal, x);
    if (!y) return kInf;
    const Portal& P = portal(path[i].portal);
    const Portal& Q = portal(path[i + 1].portal);
    const double s = o.slide_margin;
    auto within = [&](const Portal& R, const Vec2& q) {
      const double len = (R.b - R.a).norm();
      const double t = (q - R.a).dot(R.b - R.a) / len;
      if (len <= 2 * s + 1e-9) return std::fabs(t - len / 2) < 1e-6;
      return t >= s - 1e-9 && t <= len - s + 1e-9;
    };
    if (!within(P, x) || !within(Q, *y)) return kInf;
    const SegmentWalk a = segFrom(path[i - 1].portal, path[i - 1].p, x), b = segFrom(path[i].portal, x, *y),
                      c = segFrom(path[i + 1].portal, *y, path[i + 2].p);
    if (!a.clear || !b.clear || !c.clear) return kInf;
    if (y_out) *y_out = *y;
    return a.cost + b.cost + c.cost;
  }

  // Fig. 35 step 3: both crossing points slid in tandem to each end (s short) or left.
  void tandemSlide(std::vector<Node>& path) {
    for (size_t i : crossings(path)) {
      Vec2 y;
      double best = crossingCost(path, i, path[i].p, &y);
      Vec2 bx = path[i].p, by = path[i + 1].p;
      for (const Vec2& c : slidePositions(path[i].portal)) {
        const double k = crossingCost(path, i, c, &y);
        if (k < best - 1e-12) {
          best = k;
          bx = c;
          by = y;
        }
      }
      if ((bx - path[i].p).norm() > 0) {
        path[i].p = bx;
        path[i + 1].p = by;
        path[i].moved = path[i + 1].moved = true;
      }
    }
  }

  // Fig. 35 step 5 (L1872, L4359): displace each crossing by one step either way along its
  // zone; keep a strictly cheaper position and go on from it; stop when no displacement of any
  // crossing lowers the cost.
  int relax(std::vector<Node>& path) {
    int moves = 0;
    for (int sweep = 0; sweep < o.max_relax_sweeps; ++sweep) {
      bool improved = false;
      for (size_t i : crossings(path)) {
        const Portal& P = portal(path[i].portal);
        const Vec2 u = (P.b - P.a).normalized();
        double cur = crossingCost(path, i, path[i].p, nullptr);
        for (int dir : {-1, 1}) {
          for (;;) {
            Vec2 y;
            const Vec2 x = path[i].p + dir * o.relax_step * u;
            const double k = crossingCost(path, i, x, &y);
            if (!(k < cur - 1e-9)) break;
            path[i].p = x;
            path[i + 1].p = y;
            path[i].moved = path[i + 1].moved = true;
            cur = k;
            improved = true;
            ++moves;
          }
        }
      }
      if (!improved) break;
    }
    return moves;
  }

  // --- Funnel (beyond the text): shortest path inside the channel of meadows --------------------
  std::vector<Vec2> funnel(const std::vector<Node>& raw, const Vec2& start, const Vec2& goal) const {
    // Portal sequence with (left, right) seen in the direction of travel.
    std::vector<std::pair<Vec2, Vec2>> gates{{start, start}};
    for (size_t i = 1; i + 1 < raw.size(); ++i) {
      const Portal& P = portal(raw[i].portal);
      // The segment into this node lies in the meadow we leave; m1's interior is left of a->b.
      const SegmentWalk w = seg(raw[i - 1].p, raw[i].p, nullptr, -1, true);
      const int leaving = w.meadows.empty() ? P.m1 : w.meadows.back();
      if (leaving == P.m1) gates.push_back({P.b, P.a});
      else gates.push_back({P.a, P.b});
    }
    gates.push_back({goal, goal});
    auto cr = [](const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); };
    std::vector<Vec2> out{start};
    Vec2 apex = start, L = start, R = start;
    size_t apex_i = 0, left_i = 0, right_i = 0;
    for (size_t i = 1; i < gates.size(); ++i) {
      const Vec2 pl = gates[i].first, pr = gates[i].second;
      // Right side: pr must not be right of apex->R.
      if (cr(apex, R, pr) >= 0) {
        if (apex == R || cr(apex, L, pr) < 0) {
          R = pr;
          right_i = i;
        } else {
          out.push_back(L);
          apex = L;
          apex_i = left_i;
          R = L = apex;
          right_i = left_i = apex_i;
          i = apex_i;
          continue;
        }
      }
      if (cr(apex, L, pl) <= 0) {
        if (apex == L || cr(apex, R, pl) > 0) {
          L = pl;
          left_i = i;
        } else {
          out.push_back(R);
          apex = R;
          apex_i = right_i;
          R = L = apex;
          right_i = left_i = apex_i;
          i = apex_i;
          continue;
        }
      }
    }
    if ((out.back() - goal).norm() > 0) out.push_back(goal);
    return out;
  }
};

PathResult Navigator::plan(const Vec2& start, const Vec2& goal, const PlanOptions& o) const {
  PathResult r;
  if (meadows_->meadows.empty()) {
    r.status = Status::kInvalidMap;
    r.reason = "the meadow map has no meadows";
    return r;
  }
  if (!(o.slide_margin >= 0) || !(o.relax_step > 0)) {
    r.status = Status::kInvalidMap;
    r.reason = "slide_margin must be >= 0 and relax_step > 0";
    return r;
  }
  if (o.slide != "ends" && o.slide != "continuous") {
    r.status = Status::kInvalidMap;
    r.reason = "slide '" + o.slide + "' is neither ends nor continuous";
    return r;
  }
  const std::string unknown = unknownTerrain(o);
  if (!unknown.empty()) {
    r.status = Status::kInvalidMap;
    r.reason = unknown;
    return r;
  }
  // The default traversability and its figures are the navigator's; a mission's overrides make
  // their own (no per-query copy or scan of every meadow otherwise).
  const bool overridden = !o.impassable_terrain.empty() || !o.traversability.empty();
  std::vector<double> own;
  if (overridden) own = traversability(o);
  const std::vector<double>& tau = overridden ? own : default_tau_;
  std::string why = invalidReason(start, tau);
  if (!why.empty() && o.start_snap > 0) {
    // The nearest point of a passable meadow, nudged 1 mm towards its centroid (inside, as the
    // meadow is convex).
    double best = o.start_snap;
    Vec2 moved = start;
    for (size_t m = 0; m < meadows_->meadows.size(); ++m) {
      if (!std::isfinite(tau[m])) continue;
      const Polygon& poly = meadows_->meadows[m].polygon;
      const geom::Box& bx = boxes_[m];
      if (start.x() < bx.min.x() - best || start.x() > bx.max.x() + best || start.y() < bx.min.y() - best ||
          start.y() > bx.max.y() + best)
        continue;
      Vec2 c = Vec2::Zero();
      for (const Vec2& v : poly) c += v;
      c /= static_cast<double>(poly.size());
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
        const Vec2 d = b - a;
        const double l2 = d.squaredNorm();
        const double t = l2 > 0 ? std::clamp((start - a).dot(d) / l2, 0.0, 1.0) : 0.0;
        Vec2 q = a + t * d;
        const double dist = (q - start).norm();
        if (dist >= best) continue;
        const Vec2 in = c - q;
        if (in.norm() > 1e-9) q += in * std::min(1.0, 1e-3 / in.norm());
        if (!invalidReason(q, tau).empty()) continue;
        best = dist;
        moved = q;
      }
    }
    if (moved != start) {
      PlanOptions again = o;
      again.start_snap = 0.0;
      PathResult p = plan(moved, goal, again);
      std::ostringstream os;
      os << "start moved " << (moved - start).norm() << " m to the nearest free point (it was " << why << ")";
      p.start_note = os.str();
      p.start_moved = (moved - start).norm();
      return p;
    }
  }
  if (!why.empty()) {
    r.status = Status::kInvalidStart;
    r.reason = "start " + why;
    return r;
  }
  why = invalidReason(goal, tau);
  if (!why.empty()) {
    r.status = Status::kInvalidGoal;
    r.reason = "goal " + why;
    return r;
  }
  if (o.planner != "aura") {
    if (o.planner != "rrtstar" && o.planner != "prmstar") {
      r.status = Status::kInvalidMap;
      r.reason = "planner '" + o.planner + "' is none of aura, rrtstar, prmstar";
      return r;
    }
    return planOmpl(start, goal, o, tau);
  }
  Impl im(*this, o, tau, overridden ? tauStats(tau) : default_tau_stats_);
  // The result from the final path: waypoints, legs with their meadows and costs.
  // `stage`, when given, names the stage that left the path final: it is recorded with the
  // final cost, so that the path is walked once for both.
  auto finish = [&](const std::vector<Impl::Node>& path, const char* what, const char* stage = nullptr) {
    for (const auto& n : path) {
      r.waypoints.push_back(n.p);
      r.waypoint_portal.push_back(n.portal);
    }
    r.cost = 0;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const SegmentWalk w = im.segNodes(path[i], path[i + 1], nullptr, true);
      r.leg_meadows.push_back(w.meadows);
      r.leg_cost.push_back(w.clear ? w.cost : kInf);
      r.cost += r.leg_cost.back();
      r.length += (path[i + 1].p - path[i].p).norm();
    }
    if (stage) r.stages.push_back({stage, r.cost});
    r.stages.push_back({"final", r.cost});
    if (!std::isfinite(r.cost)) {
      r.status = Status::kNoPath;
      r.reason = std::string("internal error: the ") + what + " path left the passable free space";
      return r;
    }
    r.status = Status::kOk;
    return r;
  };
  auto passable = [&](std::vector<int> ms) {
    ms.erase(std::remove_if(ms.begin(), ms.end(), [&](int m) { return !std::isfinite(im.tau[static_cast<size_t>(m)]); }),
             ms.end());
    return ms;
  };
  im.start = start;
  im.goal = goal;
  im.start_in = locateAll(start);
  im.goal_in = locateAll(goal);
  const auto sm = passable(im.start_in), gm = passable(im.goal_in);
  bool same_component = false;
  for (int a : sm)
    for (int b : gm)
      if (meadows_->meadows[static_cast<size_t>(a)].component == meadows_->meadows[static_cast<size_t>(b)].component)
        same_component = true;
  if (!same_component) {
    r.status = Status::kNoPath;
    r.reason = "start and goal are in separate parts of the free space";
    return r;
  }
  const double grow = meadows_->robot_radius + meadows_->safety_margin;
  std::vector<std::pair<Vec2, double>> obstacles_now;  // the blockers as obstacles (re-decomposition)
  for (const auto& [c, rad_seen] : o.blockers) {
    if (!std::isfinite(c.x()) || !std::isfinite(c.y()) || !(rad_seen >= 0)) continue;
    if (o.known_tolerance > 0 && nearMapped(c, rad_seen + o.known_tolerance)) continue;  // the map has it
    if ((goal - c).norm() < rad_seen + grow) {
      r.status = Status::kNoPath;
      r.reason = "goal is blocked by an obstacle seen at " + fmt(c);
      return r;
    }
    // The extra room (blocker_margin), at most what leaves the goal outside.
    const double rad = std::max(rad_seen, std::min(rad_seen + std::max(0.0, o.blocker_margin), (goal - c).norm() - grow - 2e-3));
    double r_grown = rad + grow;
    // The robot stands within the grown disc (it was stopped there, close to what blocked it):
    // shrink the disc to leave the start just outside, so that a path may leave but not cross it;
    // only a disc the robot stands in with its centre (a track on the robot itself) is dropped.
    const double to_start = (start - c).norm();
    if (to_start < r_grown + 1e-6) {
      if (to_start <= rad + 1e-6) continue;
      r_grown = to_start - 1e-6;
    }
    // The obstacle itself for the re-decomposition: what is left of it once grown by r + m
    // (a little less, so the start stays in free space); none when the robot stands on it.
    const double r_obst = std::min(rad, to_start - grow - 2e-3);
    if (r_obst > 0.02) obstacles_now.push_back({c, r_obst});
    im.blockers.push_back({c, r_grown});
  }
  if (o.redecompose && !im.blockers.empty() && map_) {
    // L2057-2063: the obstacles STM holds go into the map, the free space is decomposed again
    // and the path planned over the new meadows. The mapped obstacles keep their names; the new
    // ones are stm_<i>, each a 12-gon circumscribing its disc.
    auto local = std::make_shared<ltm::MapFile>(*map_);
    for (size_t i = 0; i < obstacles_now.size(); ++i) {
      const auto& [c, rad] = obstacles_now[i];
      ltm::Obstacle ob;
      ob.name = "stm_" + std::to_string(i);
      ob.height = 1.0;
      const double R = rad / std::cos(M_PI / 12);
      for (int k = 0; k < 12; ++k) ob.polygon.push_back(c + R * Vec2(std::cos(2 * M_PI * k / 12), std::sin(2 * M_PI * k / 12)));
      local->obstacles.push_back(ob);
    }
    try {
      auto data = std::make_shared<const ltm::MeadowMapData>(ltm::buildMeadowMap(*local, meadows_->params));
      Navigator sub(data, local);
      sub.setReportUnits(report_scale_, report_unit_);
      PlanOptions so = o;
      so.blockers.clear();
      PathResult rr = sub.plan(start, goal, so);
      rr.redecomposed = true;
      rr.redecomposed_meadows = static_cast<int>(data->meadows.size());
      if (rr.status == Status::kOk) {
        // The legs through this navigator's meadows (the route names them for the pilot and the
        // meadow instantiator): the same segments walked over the standing map.
        bool walked = true;
        for (size_t i = 0; i + 1 < rr.waypoints.size(); ++i) {
          const SegmentWalk w = walk(rr.waypoints[i], rr.waypoints[i + 1], tau);
          if (!w.clear) walked = false;
          rr.leg_meadows[i] = w.meadows;
        }
        if (walked) return rr;
      } else if (rr.status == Status::kNoPath) {
        return rr;
      }
      // An invalid start or goal in the new map (an obstacle STM holds too close to it): the
      // standing meadows with the discs kept out, below.
    } catch (const ltm::BuildError&) {
      // The map with them cannot be decomposed: the standing meadows with the discs, below.
    }
  }
  if (o.funnel && o.channel == "exact") {
    // Uniform traversability over the open meadows: the exact interval search gives the
    // optimum directly (its string-pulled channel).
    if (im.stats.max - im.stats.min <= 1e-12 && im.blockers.empty()) {
      const auto t0 = Clock::now();
      const auto pts = anyAngle(start, goal, im.tau, im.stats.all_open, &r.nodes_expanded);
      r.ms_search = msSince(t0);
      if (!pts) {
        r.status = Status::kNoPath;
        r.reason = "no route over passable meadows joins start and goal";
        return r;
      }
      std::vector<Impl::Node> path;
      for (const Vec2& p : *pts) path.push_back({p, -1, false, false});
      r.raw_waypoints = *pts;
      finish(path, "exact", "exact");  // the raw path is the final one
      r.raw_cost = r.cost;
      r.raw_length = r.length;
      return r;
    }
  }
  auto t0 = Clock::now();
  std::vector<Impl::Node> path;
  const bool found = im.search(start, goal, sm, gm, &path, &r.nodes_expanded);
  r.ms_search = msSince(t0);
  if (!found) {
    r.status = Status::kNoPath;
    std::string closed;
    for (const auto& t : o.impassable_terrain) closed += (closed.empty() ? "" : ", ") + t;
    r.reason = "no route over passable meadows joins start and goal" +
               (closed.empty() ? std::string() : " with " + closed + " impassable");
    return r;
  }
  for (const auto& n : path) r.raw_waypoints.push_back(n.p);
  r.raw_cost = im.pathCost(path);
  for (size_t i = 0; i + 1 < path.size(); ++i) r.raw_length += (path[i + 1].p - path[i].p).norm();
  r.stages.push_back({"raw", r.raw_cost});

  t0 = Clock::now();
  bool multi = false;
  if (o.funnel) {
    const auto pts = im.funnel(path, start, goal);
    std::vector<Impl::Node> f;
    for (const Vec2& p : pts) f.push_back({p, -1, false, false});
    // Keep the funnel only if its segments are clear (they are, inside the channel).
    const double c = im.pathCost(f);
    if (std::isfinite(c)) path = f;
    r.stages.push_back({"funnel", std::isfinite(c) ? c : r.raw_cost});
  } else if (o.improve) {
    const bool a1 = o.search == Search::kA1;
    multi = !im.crossings(path).empty();
    // Fig. 35 step 2 (or the whole of Fig. 24 when no zone is crossed: the path is final then).
    im.forEachRun(path, [&](size_t lo, size_t& hi, const std::vector<char>* mask) { im.improveRun(path, lo, hi, mask, a1); });
    if (multi) {
      r.stages.push_back({"terrain_improvement", im.pathCost(path)});
      im.tandemSlide(path);  // step 3
      r.stages.push_back({"tz_slide", im.pathCost(path)});
      // Step 4: tautness and straightness again on the unmoved vertices.
      im.forEachRun(path, [&](size_t lo, size_t& hi, const std::vector<char>* mask) {
        im.tautness(path, lo, hi, true, mask);
        im.straighten(path, lo, hi, mask);
      });
      r.stages.push_back({"cleanup", im.pathCost(path)});
      if (o.relax) im.relax(path);  // step 5
      r.stages.push_back({"relaxation", im.pathCost(path)});
      // Step 6: re-straighten within each terrain.
      im.forEachRun(path, [&](size_t lo, size_t& hi, const std::vector<char>* mask) { im.straighten(path, lo, hi, mask); });
    }
  }
  r.ms_improve = msSince(t0);
  r.tz_crossings = static_cast<int>(im.crossings(path).size());
  return finish(path, "improved", o.improve && !o.funnel && !multi ? "terrain_improvement" : nullptr);
}

// ---------------------------------------------------------------------------------------------
// The exact optimum over the free configuration space, for tests and benchmarks.

namespace {

double distToSeg(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((q - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - q).norm();
}

bool properCross(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q, double tol) {
  const double lab = (b - a).norm(), lpq = (q - p).norm();
  if (lab < tol || lpq < tol) return false;
  const double o1 = cross(b - a, p - a) / lab, o2 = cross(b - a, q - a) / lab;
  const double o3 = cross(q - p, a - p) / lpq, o4 = cross(q - p, b - p) / lpq;
  return ((o1 > tol && o2 < -tol) || (o1 < -tol && o2 > tol)) && ((o3 > tol && o4 < -tol) || (o3 < -tol && o4 > tol));
}

bool pointInRegion(const std::vector<Polygon>& comp, const Vec2& q, double tol) {
  if (comp.empty()) return false;
  if (!geom::coveredBy(q, comp.front()) && geom::distanceToBoundary(q, comp.front()) > tol) return false;
  for (size_t h = 1; h < comp.size(); ++h)
    if (geom::strictlyInside(q, comp[h]) && geom::distanceToBoundary(q, comp[h]) > tol) return false;
  return true;
}

bool segmentInComponent(const std::vector<Polygon>& comp, const Vec2& a, const Vec2& b, double tol) {
  std::vector<double> ts{0.0, 1.0};
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  for (const Polygon& ring : comp) {
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &p = ring[i], &q = ring[(i + 1) % n];
      if (properCross(a, b, p, q, tol)) return false;
      if (l2 > 0 && distToSeg(p, a, b) < tol) ts.push_back(std::clamp((p - a).dot(d) / l2, 0.0, 1.0));
    }
  }
  std::sort(ts.begin(), ts.end());
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    if (ts[i + 1] - ts[i] < 1e-12) continue;
    if (!pointInRegion(comp, a + 0.5 * (ts[i] + ts[i + 1]) * d, tol)) return false;
  }
  return pointInRegion(comp, a, tol) && pointInRegion(comp, b, tol);
}

}  // namespace

bool segmentInFreeSpace(const std::vector<std::vector<Polygon>>& fs, const Vec2& a, const Vec2& b, double tol) {
  for (const auto& comp : fs)
    if (segmentInComponent(comp, a, b, tol)) return true;
  return false;
}

ExactPath exactShortestPath(const std::vector<std::vector<Polygon>>& fs, const Vec2& a, const Vec2& b) {
  ExactPath out;
  const std::vector<Polygon>* comp = nullptr;
  for (const auto& c : fs)
    if (pointInRegion(c, a, 1e-6) && pointInRegion(c, b, 1e-6)) {
      comp = &c;
      break;
    }
  if (!comp) return out;
  // Nodes: a, b and the free space's reflex vertices (the only ones a shortest path bends at).
  std::vector<Vec2> v{a, b};
  for (size_t r = 0; r < comp->size(); ++r) {
    Polygon ring = (*comp)[r];
    const bool outer = r == 0;
    // Free space on the left: outer counter-clockwise, holes clockwise.
    if (geom::isCounterClockwise(ring) != outer) std::reverse(ring.begin(), ring.end());
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &x = ring[(i + n - 1) % n], &y = ring[i], &z = ring[(i + 1) % n];
      if (cross(y - x, z - y) < 0) v.push_back(y);  // right turn: reflex in free space
    }
  }
  const size_t N = v.size();
  std::vector<double> dist(N, kInf);
  std::vector<int> parent(N, -1);
  std::vector<char> done(N, 0);
  using E = std::pair<double, size_t>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  dist[0] = 0;
  q.push({0, 0});
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u == 1) break;
    for (size_t w = 0; w < N; ++w) {
      if (done[w]) continue;
      const double nd = d + (v[w] - v[u]).norm();
      if (nd >= dist[w]) continue;
      if (!segmentInComponent(*comp, v[u], v[w], 1e-6)) continue;
      dist[w] = nd;
      parent[w] = static_cast<int>(u);
      q.push({nd, w});
    }
  }
  if (!std::isfinite(dist[1])) return out;
  out.found = true;
  out.length = dist[1];
  for (int x = 1; x >= 0; x = parent[static_cast<size_t>(x)]) out.waypoints.push_back(v[static_cast<size_t>(x)]);
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  return out;
}

VisibilityGraph::VisibilityGraph(const Navigator& nav) : nav_(nav), tau_(nav.traversability(PlanOptions())) {
  for (size_t i = 0; i < tau_.size(); ++i) tau_[i] = 1.0;  // Euclidean: every meadow counts 1
  for (const auto& comp : nav.meadows().free_space) {
    for (size_t r = 0; r < comp.size(); ++r) {
      Polygon ring = comp[r];
      if (geom::isCounterClockwise(ring) != (r == 0)) std::reverse(ring.begin(), ring.end());
      const size_t n = ring.size();
      for (size_t i = 0; i < n; ++i) {
        const Vec2 &x = ring[(i + n - 1) % n], &y = ring[i], &z = ring[(i + 1) % n];
        if (cross(y - x, z - y) < 0) {
          v_.push_back(y);
          prev_.push_back(x);
          next_.push_back(z);
        }
      }
    }
  }
  adj_.assign(v_.size(), {});
  for (size_t i = 0; i < v_.size(); ++i)
    for (size_t j = i + 1; j < v_.size(); ++j) {
      if (!tangent(i, v_[j]) || !tangent(j, v_[i])) continue;
      if (!nav_.walk(v_[i], v_[j], tau_).clear) continue;
      const double d = (v_[j] - v_[i]).norm();
      adj_[i].push_back({static_cast<int>(j), d});
      adj_[j].push_back({static_cast<int>(i), d});
    }
}

size_t VisibilityGraph::edges() const {
  size_t e = 0;
  for (const auto& a : adj_) e += a.size();
  return e / 2;
}

// A shortest path may bend at vertex i towards `other` only if both ring neighbours of i lie on
// one side of the line through i and other.
bool VisibilityGraph::tangent(size_t i, const Vec2& other) const {
  const Vec2 d = other - v_[i];
  const double a = cross(d, prev_[i] - v_[i]), b = cross(d, next_[i] - v_[i]);
  const double tol = 1e-12 * d.norm();
  return !((a > tol && b < -tol) || (a < -tol && b > tol));
}

ExactPath VisibilityGraph::shortest(const Vec2& a, const Vec2& b) const {
  ExactPath out;
  const size_t N = v_.size(), S = N, G = N + 1;
  std::vector<double> dist(N + 2, kInf);
  std::vector<int> parent(N + 2, -1);
  using E = std::pair<double, size_t>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  dist[S] = 0;
  q.push({0, S});
  const bool direct = nav_.walk(a, b, tau_).clear;
  std::vector<char> to_goal_known(N, 0), to_goal(N, 0);
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (u == G) break;
    auto relax = [&](size_t w, double c) {
      if (d + c < dist[w]) {
        dist[w] = d + c;
        parent[w] = static_cast<int>(u);
        q.push({dist[w], w});
      }
    };
    if (u == S) {
      if (direct) relax(G, (b - a).norm());
      for (size_t j = 0; j < N; ++j)
        if (tangent(j, a) && nav_.walk(a, v_[j], tau_).clear) relax(j, (v_[j] - a).norm());
      continue;
    }
    for (const auto& [w, c] : adj_[u]) relax(static_cast<size_t>(w), c);
    if (!to_goal_known[u]) {
      to_goal_known[u] = 1;
      to_goal[u] = tangent(u, b) && nav_.walk(v_[u], b, tau_).clear;
    }
    if (to_goal[u]) relax(G, (b - v_[u]).norm());
  }
  if (!std::isfinite(dist[G])) return out;
  out.found = true;
  out.length = dist[G];
  for (int x = static_cast<int>(G); x >= 0; x = parent[static_cast<size_t>(x)]) {
    const size_t ux = static_cast<size_t>(x);
    out.waypoints.push_back(ux == S ? a : ux == G ? b : v_[ux]);
    if (ux == S) break;
  }
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  return out;
}

}  // namespace nav
}  // namespace aura
