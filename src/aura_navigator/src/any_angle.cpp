// The exact Euclidean shortest path over the meadows (beyond the text), for the funnel option:
// an interval search over the convex meadow mesh in the manner of Polyanya (Cui, Harabor and
// Grastien, IJCAI 2017), written from the paper's description. A search node is a root (the
// start or a corner the path bends at) and an interval of a passable edge seen from it; a
// node expands into the meadow beyond its interval, projecting the interval across it (the
// root stays) and, where an interval ends at a corner, starting again from that corner. With
// the admissible "through the interval" heuristic the first goal node taken is optimal, and
// the path it gives is the string-pulled path of its own channel of meadows.
#include "aura_navigator/navigator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <unordered_map>

namespace aura {
namespace nav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

void Navigator::buildMesh() {
  // Vertex identities by position (meadows share vertices exactly: they come from one ring).
  struct Key {
    long long x, y;
    bool operator==(const Key& o) const { return x == o.x && y == o.y; }
  };
  struct Hash {
    size_t operator()(const Key& k) const { return std::hash<long long>()(k.x * 1000003LL) ^ std::hash<long long>()(k.y); }
  };
  std::unordered_map<Key, int, Hash> ids;
  std::vector<std::vector<int>> vertex_meadows;  // per mesh vertex, flattened at the end
  const auto& ms = meadows_->meadows;
  first_corner_.assign(ms.size() + 1, 0);
  for (size_t m = 0; m < ms.size(); ++m) first_corner_[m + 1] = first_corner_[m] + static_cast<int>(ms[m].polygon.size());
  corners_.resize(static_cast<size_t>(first_corner_.back()));
  for (size_t m = 0; m < ms.size(); ++m) {
    Corner* c = &corners_[static_cast<size_t>(first_corner_[m])];
    const size_t n = ms[m].polygon.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& v = ms[m].polygon[i];
      const Key k{std::llround(v.x() * 1e6), std::llround(v.y() * 1e6)};
      auto it = ids.find(k);
      int id;
      if (it == ids.end()) {
        id = static_cast<int>(mesh_points_.size());
        ids.emplace(k, id);
        mesh_points_.push_back(v);
        vertex_meadows.emplace_back();
        static_corner_.push_back(0);
      } else {
        id = it->second;
      }
      c[i].p = v;
      c[i].vertex = id;
      vertex_meadows[static_cast<size_t>(id)].push_back(static_cast<int>(m));
    }
    for (size_t i = 0; i < n; ++i) {
      const auto& e = ms[m].edges[i];
      if (e.passable && e.neighbor >= 0) {
        c[i].through = e.neighbor;
        const auto& nb = ms[static_cast<size_t>(e.neighbor)];
        const Vec2& q = ms[m].polygon[(i + 1) % n];
        for (size_t j = 0; j < nb.edges.size(); ++j)
          if (nb.edges[j].neighbor == static_cast<int>(m) && (nb.polygon[j] - q).norm() < 1e-6) c[i].twin = static_cast<int>(j);
        if (c[i].twin >= 0) c[i].go = c[i].through;
      } else {
        static_corner_[static_cast<size_t>(c[i].vertex)] = 1;
        static_corner_[static_cast<size_t>(c[(i + 1) % n].vertex)] = 1;
      }
    }
  }
  vertex_meadow_first_.assign(1, 0);
  vertex_meadow_list_.clear();
  for (const auto& list : vertex_meadows) {
    vertex_meadow_list_.insert(vertex_meadow_list_.end(), list.begin(), list.end());
    vertex_meadow_first_.push_back(static_cast<int>(vertex_meadow_list_.size()));
  }
}

std::optional<std::vector<Vec2>> Navigator::anyAngle(const Vec2& start, const Vec2& goal, const std::vector<double>& tau,
                                                      bool all_open, int* expanded) const {
  const auto& ms = meadows_->meadows;
  // By value: asked for every edge the search looks through, it should not reload the flag.
  const double* const tau_m = tau.data();
  auto open_meadow = [all_open, tau_m](int m) { return m >= 0 && (all_open || std::isfinite(tau_m[m])); };
  // Corners: ends of impassable edges, and of edges into meadows closed for this mission.
  std::vector<char> closed_corner;
  if (!all_open) closed_corner = static_corner_;
  const std::vector<char>& corner = all_open ? static_corner_ : closed_corner;
  for (size_t m = 0; !all_open && m < ms.size(); ++m) {
    const Corner* c = &corners_[static_cast<size_t>(first_corner_[m])];
    const size_t n = static_cast<size_t>(first_corner_[m + 1] - first_corner_[m]);
    for (size_t i = 0; i < n; ++i) {
      if (c[i].through >= 0 && open_meadow(static_cast<int>(m)) != open_meadow(c[i].through)) {
        closed_corner[static_cast<size_t>(c[i].vertex)] = 1;
        closed_corner[static_cast<size_t>(c[(i + 1) % n].vertex)] = 1;
      }
    }
  }
  const std::vector<int> goal_in = [&] {
    std::vector<int> g;
    for (int m : locateAll(goal))
      if (open_meadow(m)) g.push_back(m);
    return g;
  }();
  // Asked at every step: the goal is mostly in one meadow (several only on an edge or vertex).
  const int goal_first = goal_in.empty() ? -3 : goal_in.front();
  const bool goal_several = goal_in.size() > 1;
  auto holdsGoal = [goal_first, goal_several, &goal_in](int m) {
    return m == goal_first || (goal_several && std::find(goal_in.begin() + 1, goal_in.end(), m) != goal_in.end());
  };

  struct Node {
    Vec2 root;
    int root_vertex;  // -1: the start
    Vec2 right, left;  // the interval, seen from the root (right clockwise of left)
    int meadow;        // the meadow beyond the interval; -2: the goal
    int edge;          // edge index of the interval in `meadow`
    double g;          // of the path to the root (goal nodes: to the goal); f = g + h is the open list's
    int parent;        // node whose root precedes this root (-1: none)
    int side = 0;      // which way the path bends round its root corner (0 none, 1 right, 2 left)
  };
  // An open-list entry: f and the node's id in one 128-bit key, f's bits above the id's. f is
  // never negative (lengths), and the bits of doubles >= 0 order as the doubles do, so the keys
  // order as (f, id): least f first, then the earlier node. A total order (ids are unique), so
  // any heap pops the open list in the same order; one integer comparison, which the heap's
  // choice between two children makes without a branch to mispredict.
  struct Entry {
    unsigned __int128 key;
    static Entry of(double f, int id) {
      uint64_t bits;
      std::memcpy(&bits, &f, sizeof bits);
      return {(static_cast<unsigned __int128>(bits) << 32) | static_cast<uint32_t>(id)};
    }
    double f() const {
      const uint64_t bits = static_cast<uint64_t>(key >> 32);
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    int id() const { return static_cast<int>(static_cast<uint32_t>(key)); }
  };
  // Per-thread scratch reused across queries: the node store, the open list, and the best g per
  // corner and side (infinite between queries: a query puts back what it set, so it allocates
  // and clears nothing the size of the map, and the array is half the size stamps made it).
  struct Scratch {
    std::vector<Node> nodes;
    std::vector<Entry> open;
    std::vector<double> best;
    std::vector<uint32_t> touched;  // the slots of `best` this query set
  };
  thread_local Scratch tls_scratch;
  // The thread-local's address once, not at every use: the compiler otherwise takes a name
  // bound to it for the thread-local itself and asks the dynamic linker for its address
  // (__tls_get_addr) at every use inside the loop (7% of the search's instructions). The empty
  // asm hides where the pointer came from.
  Scratch* scratch_ptr = &tls_scratch;
  asm("" : "+r"(scratch_ptr));
  Scratch& scratch = *scratch_ptr;
  std::vector<Node>& nodes = scratch.nodes;
  nodes.clear();
  const size_t root_slots = 3 * mesh_points_.size();
  if (scratch.best.size() < root_slots) scratch.best.resize(root_slots, kInf);
  struct PutBack {  // however the query ends
    Scratch& s;
    ~PutBack() {
      for (uint32_t k : s.touched) s.best[k] = kInf;
      s.touched.clear();
    }
  } put_back{scratch};
  // The open list: a binary heap (the least key on top) in the scratch's storage.
  std::vector<Entry>& open = scratch.open;
  open.clear();
  auto heap_push = [&open](const Entry e) {
    size_t i = open.size();
    open.push_back(e);
    Entry* h = open.data();
    while (i > 0) {
      const size_t up = (i - 1) / 2;
      if (!(e.key < h[up].key)) break;
      h[i] = h[up];
      i = up;
    }
    h[i] = e;
  };
  auto heap_pop = [&open]() {
    Entry* h = open.data();
    const Entry top = h[0];
    const size_t n = open.size() - 1;  // the last entry, h[n], fills the hole
    const Entry last = h[n];
    size_t i = 0;
    for (;;) {
      size_t c = 2 * i + 1;
      if (c >= n) break;
      // The lesser child; h[c + 1] exists (at worst it is `last`) and counts only below n.
      c += static_cast<size_t>((c + 1 < n) & (h[c + 1].key < h[c].key));
      if (!(h[c].key < last.key)) break;
      h[i] = h[c];
      i = c;
    }
    h[i] = last;
    open.pop_back();
    return top;
  };
  // Root-level pruning, per corner and per side the path bends round it.
  double* const best = scratch.best.data();
  auto best_root = [best](size_t k) { return best[k]; };
  auto set_best_root = [&](size_t k, double g) {
    if (best[k] == kInf) scratch.touched.push_back(static_cast<uint32_t>(k));
    best[k] = g;
  };

  // h: the shortest way from the root through the interval to the goal (goal reflected when
  // it lies on the root's side of the interval's line).
  auto heuristic = [&](const Vec2& r, const Vec2& R, const Vec2& L) {
    Vec2 g = goal;
    const Vec2 d = L - R;
    const double len2 = d.squaredNorm();
    if (len2 > 0) {
      const double sr = cross(d, r - R), sg = cross(d, g - R);
      if ((sr > 0 && sg > 0) || (sr < 0 && sg < 0)) g = g - 2 * (cross(d, g - R) / len2) * Vec2(-d.y(), d.x());
    }
    // Does the segment r -> g pass through the interval?
    const double a = cross(R - r, g - r), b = cross(g - r, L - r);
    if (a >= 0 && b >= 0) return (g - r).norm();
    return a < 0 ? (R - r).norm() + (g - R).norm() : (L - r).norm() + (g - L).norm();
  };
  auto fOf = [&](const Node& n) { return n.meadow == -2 ? n.g : n.g + heuristic(n.root, n.right, n.left); };
  auto queue = [&](const Node& n, double f) {
    nodes.push_back(n);
    heap_push(Entry::of(f, static_cast<int>(nodes.size() - 1)));
  };
  auto push = [&](const Node& n) { queue(n, fOf(n)); };
  // Nodes for every edge of meadow m seen from a root inside it or at its vertex rv.
  // turn: 0, or for a corner reached from `from`, the side (-1 right, +1 left) the path must
  // bend to round it; a taut path bends only that way, so of each edge only the part round the
  // corner (beyond the line from `from` through it, with a hair's margin) becomes an interval:
  // the rest the earlier root sees itself, more cheaply.
  auto fromRoot = [&](const Vec2& r, int rv, int m, double g, int parent, const Vec2& from, int turn) {
    const Corner* c = &corners_[static_cast<size_t>(first_corner_[static_cast<size_t>(m)])];
    const size_t n = static_cast<size_t>(first_corner_[static_cast<size_t>(m) + 1] - first_corner_[static_cast<size_t>(m)]);
    const int side = turn < 0 ? 1 : turn > 0 ? 2 : 0;
    if (holdsGoal(m)) push({r, rv, goal, goal, -2, -1, g + (goal - r).norm(), parent, side});
    const Vec2 d = r - from;
    const double tol = turn != 0 ? 1e-9 * d.norm() : 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (!open_meadow(c[i].go)) continue;
      const size_t i1 = i + 1 < n ? i + 1 : 0;
      if (rv >= 0 && (c[i].vertex == rv || c[i1].vertex == rv)) continue;  // the root is an end of this edge
      const Vec2 &p = c[i].p, &q = c[i1].p;
      Vec2 R = p, L = q;  // seen from inside m, p -> q (counter-clockwise) runs right to left
      if (turn != 0) {  // first: it turns down most edges
        const double cp = cross(d, p - r) * turn, cq = cross(d, q - r) * turn;
        if (cp <= tol && cq <= tol) continue;  // nothing of it round the corner
        if (cp < -tol || cq < -tol) {
          // The edge crosses the line: keep where cp + u (cq - cp) >= -tol.
          const double u = (-tol - cp) / (cq - cp);
          if (cp < -tol) R = p + u * (q - p);
          else L = p + u * (q - p);
          if ((L - R).squaredNorm() < 1e-24) continue;
        }
      }
      // The root on this edge otherwise (collinear corners); the bound by |x| + |y| >= the length
      // spares the square root where the root is plainly off the edge's line.
      const Vec2 pq = q - p;
      const double off = std::fabs(cross(pq, r - p));
      if (off <= 1e-12 * (std::fabs(pq.x()) + std::fabs(pq.y())) + 1e-15 && off <= 1e-12 * pq.norm() + 1e-15) continue;
      push({r, rv, R, L, c[i].through, c[i].twin, g, parent, side});
    }
  };
  // A corner becomes a root: every meadow round it, seen from it.
  auto fromCorner = [&](int v, double g, int parent, const Vec2& from, int turn) {
    const Vec2& pv = mesh_points_[static_cast<size_t>(v)];
    if ((pv - from).squaredNorm() < 1e-24) turn = 0;
    const size_t slot = 3 * static_cast<size_t>(v) + (turn < 0 ? 1 : turn > 0 ? 2 : 0);
    if (g >= best_root(slot) - 1e-12) return;
    set_best_root(slot, g);
    for (int k = vertex_meadow_first_[static_cast<size_t>(v)]; k < vertex_meadow_first_[static_cast<size_t>(v) + 1]; ++k) {
      const int m = vertex_meadow_list_[static_cast<size_t>(k)];
      if (open_meadow(m)) fromRoot(pv, v, m, g, parent, from, turn);
    }
  };

  // 1% of the straight-line distance: about the best on the benchmark maps (0.5-2% alike).
  const double slack = 0.01 * (goal - start).norm();
  // Start: in every open meadow that holds it.
  const auto start_in = locateAll(start);
  for (int m : start_in)
    if (open_meadow(m)) {
      if (holdsGoal(m)) return std::vector<Vec2>{start, goal};
      fromRoot(start, -1, m, 0.0, -1, start, 0);
    }
  if (expanded) *expanded = 0;
  while (!open.empty()) {
    const Entry top = heap_pop();
    // The node taken, and the one it carries on with through a meadow that lets it out one way
    // only: two slots used in turn, so that going on copies nothing.
    Node slot_a = nodes[static_cast<size_t>(top.id())], slot_b;
    Node *now = &slot_a, *next = &slot_b;
    const Node& nd = slot_a;
    // A better way to this node's root was found since it was made (goal nodes carry the whole
    // length in g, interval nodes the root's).
    if (nd.meadow != -2 && nd.root_vertex >= 0 &&
        nd.g > best_root(3 * static_cast<size_t>(nd.root_vertex) + static_cast<size_t>(nd.side)) + 1e-9)
      continue;
    if (expanded) ++*expanded;
    if (nd.meadow == -2) {
      std::vector<Vec2> path{goal};
      for (int k = top.id(); k >= 0; k = nodes[static_cast<size_t>(k)].parent) {
        const Node& x = nodes[static_cast<size_t>(k)];
        if ((path.back() - x.root).norm() > 1e-12) path.push_back(x.root);
      }
      if ((path.back() - start).norm() > 1e-12) path.push_back(start);
      std::reverse(path.begin(), path.end());
      return path;
    }
    // Expand; while a meadow lets the interval out through one edge only (and holds no goal),
    // go straight on into the next without queueing (Polyanya's intermediate pruning), but only
    // while the node's f (which only grows on the way: the interval narrows) stays within
    // `slack` of the open list's best; past that it is queued and carried on if it comes up
    // again. Without the bound, half the meadows swept were swept for nodes dearer than the
    // optimum (1,000-obstacle maps); with none at all, nodes would bounce in and out of the
    // queue at every step. Either way the first goal node taken is optimal: going on early only
    // adds work, and goal nodes are always queued.
    const int self = top.id();
    for (;;) {
    const Node& nd = *now;
    Node& first = *next;
    const int m = nd.meadow;
    const Corner* c = &corners_[static_cast<size_t>(first_corner_[static_cast<size_t>(m)])];
    const size_t n = static_cast<size_t>(first_corner_[static_cast<size_t>(m) + 1] - first_corner_[static_cast<size_t>(m)]);
    const size_t ei = static_cast<size_t>(nd.edge);
    // In meadow m the interval's edge runs c[ei] -> c[ei+1]; the root is outside, so seen from it
    // c[ei+1] is on the right and c[ei] on the left.
    const Vec2& r = nd.root;
    // Corners at the interval's ends: the path may bend there into what the root cannot see.
    const Corner &cr = c[ei + 1 < n ? ei + 1 : 0], &cl = c[ei];
    if ((nd.right - cr.p).squaredNorm() < 1e-18 && corner[static_cast<size_t>(cr.vertex)])
      fromCorner(cr.vertex, nd.g + (cr.p - r).norm(), self, r, -1);
    if ((nd.left - cl.p).squaredNorm() < 1e-18 && corner[static_cast<size_t>(cl.vertex)])
      fromCorner(cl.vertex, nd.g + (cl.p - r).norm(), self, r, +1);
    // The goal, if it lies in m and the root sees it through the interval.
    if (holdsGoal(m)) {
      const double a = cross(nd.right - r, goal - r), b = cross(goal - r, nd.left - r);
      const double tol = 1e-12 * (goal - r).norm();
      if (a >= -tol && b >= -tol) push({r, nd.root_vertex, goal, goal, -2, -1, nd.g + (goal - r).norm(), nd.parent, nd.side});
    }
    // Project the interval across m: on each edge of the far boundary, the part inside the
    // cone from the root through the interval (by orientation tests, clipped conservatively:
    // a point only just outside the cone is reached by bending at the corner instead).
    const Vec2 dR = nd.right - r, dL = nd.left - r;
    // The successors: the first is held back (it may be the only one, and then carried on
    // with); from the second on they are queued in order, the first before them.
    int n_succ = 0;
    for (size_t k = 1, e = ei; k < n; ++k) {  // the edges after the interval's, in order
      e = e + 1 < n ? e + 1 : 0;
      if (!open_meadow(c[e].go)) continue;
      const Vec2 &p = c[e].p, &q = c[e + 1 < n ? e + 1 : 0].p;
      const Vec2 pq = q - p;
      double lo = 0.0, hi = 1.0;
      // cross(dR, x - r) >= 0 and cross(x - r, dL) >= 0 for x = p + u (q - p).
      // false: nothing of the edge is left. Where the sign of c0 + u c1 is one at both ends
      // (c0 and the rounded c0 + c1 share it, and then so do the exact values), the bound it
      // would compute leaves [lo, hi] as it is (both >= 0) or empty (both < 0): the edge is
      // kept or dropped without dividing, as the division would have it.
      auto clip = [&](double c0, double c1) {  // c0 + u c1 >= 0
        const double c_end = c0 + c1;
        if (c0 >= 0 && c_end >= 0) return true;
        if (c0 < 0 && c_end < 0) return false;
        if (std::fabs(c1) < 1e-300) {
          if (c0 < 0) hi = -1.0;
        } else if (c1 > 0) {
          lo = std::max(lo, -c0 / c1);
        } else {
          hi = std::min(hi, -c0 / c1);
        }
        return true;
      };
      if (!clip(cross(dR, p - r), cross(dR, pq)) || !clip(cross(p - r, dL), cross(pq, dL))) continue;
      if (hi - lo < 1e-12) continue;
      const Vec2 R = p + lo * pq, L = p + hi * pq;
      if ((L - R).squaredNorm() < 1e-24) continue;
      if (n_succ == 0) {
        first = {r, nd.root_vertex, R, L, c[e].through, c[e].twin, nd.g, nd.parent, nd.side};
      } else {
        if (n_succ == 1) push(first);
        push({r, nd.root_vertex, R, L, c[e].through, c[e].twin, nd.g, nd.parent, nd.side});
      }
      ++n_succ;
    }
    if (n_succ == 1) {
      if (!holdsGoal(first.meadow)) {
        const double f = fOf(first);
        if (open.empty() || f <= open.front().f() + slack) {
          std::swap(now, next);
          continue;
        }
        queue(first, f);
      } else {
        push(first);
      }
    }
    break;
    }
  }
  return std::nullopt;
}

}  // namespace nav
}  // namespace aura
