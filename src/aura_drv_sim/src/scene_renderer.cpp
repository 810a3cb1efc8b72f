#include "aura_drv_sim/scene_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace aura {
namespace drv {

using geom::Polygon;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

RenderParams::RenderParams() {
  // Grass coarse and strong, gravel fine and strong, the hard surfaces fine and weak, so that
  // each region reads as a texture of its own and its boundary as a step of the mean grey.
  terrain = {{"concrete", {150.0, 0.06, 5.0}}, {"tile", {165.0, 0.05, 3.0}}, {"gravel", {120.0, 0.07, 18.0}},
             {"parking", {95.0, 0.10, 8.0}},   {"grass", {75.0, 0.25, 22.0}}};
}

namespace render_detail {

constexpr double kPi = 3.14159265358979323846;
constexpr uint8_t kMixedCell = 255;      // a raster cell a patch boundary crosses: look up exactly
constexpr double kBurialMargin = 1e-3;   // m: a point this deep inside another solid is hidden
// A texture's weight as the pixel's footprint q (in texture cells) grows: 1 / (1 + q^2), less its
// value at q = kLodCutoff so that it reaches 0 there without a step; tabulated in 1/kLodSteps.
constexpr double kLodCutoff = 3.0;
constexpr int kLodSteps = 32;
constexpr double kRasterMargin = 5.0;    // m
constexpr int kBlockBits = 4;            // blocks of 16 x 16 cells
constexpr size_t kMaxRasterCells = size_t(1) << 24;
constexpr int kGaussBits = 12;           // the pixel-noise table: 2^12 quantiles of N(0, 1)

struct Lighting {
  Vec3 sun = Vec3::UnitZ(), fill = Vec3::UnitZ();
  double ambient = 0.5, sun_gain = 0.6, fill_gain = 0.0;
  // Flat Lambert shading of a face of normal n (beyond the text: a weak fill light makes the
  // faces turned from the sun differ too, as sky light does).
  double shade(const Vec3& n, double albedo) const {
    const double k = ambient + sun_gain * std::max(0.0, n.dot(sun)) + fill_gain * std::max(0.0, n.dot(fill));
    return std::clamp(albedo * k, 0.0, 255.0);
  }
};

// Planar convex faces, each with its outward normal and the plane offset (n . x = offset).
struct FaceSet {
  struct Face {
    int first = 0, count = 0;
    Vec3 normal = Vec3::UnitZ();
    double offset = 0.0;
    uint8_t shade = 0;
  };
  std::vector<Vec3> verts;
  std::vector<Face> faces;

  void add(const std::vector<Vec3>& poly, const Vec3& normal, double shade) {
    Face f;
    f.first = static_cast<int>(verts.size());
    f.count = static_cast<int>(poly.size());
    f.normal = normal;
    f.offset = normal.dot(poly.front());
    f.shade = static_cast<uint8_t>(std::lround(std::clamp(shade, 0.0, 255.0)));
    verts.insert(verts.end(), poly.begin(), poly.end());
    faces.push_back(f);
  }
};

// A solid as the edge finder sees it: a prism over a ring or a vertical cylinder.
struct Solid {
  std::string name;
  bool cylinder = false;
  Polygon ring;  // prism: counter-clockwise; the border: clockwise, so its normals face the room
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double height = 0.0;
  std::vector<double> side_shade;  // per ring edge i (ring[i] -> ring[i+1])
  std::string vertical_kind = "vertical_edge";
  bool base_top = true;  // base and top edges are ground truth too
  bool buries = true;    // hides what lies inside it
  geom::Box box;
};

struct GroundType {
  float grey = 128.0f, inv_cell = 10.0f, amp = 8.0f, cell = 0.1f;
  uint32_t salt = 0;
  bool fine_octave = true;
};

// A piece of ground of one type, in precedence order (stripes, then the map's regions).
struct GroundPatch {
  std::string name;
  Polygon ring;
  geom::Box box;
  uint8_t type = 0;
  bool stripe = false;
};

struct Mover {
  std::string name;
  double radius = 0.0, height = 0.0;
};

}  // namespace render_detail

using namespace render_detail;

struct SceneRenderer::Scene {
  Lighting light;
  FaceSet faces;
  std::vector<Solid> solids;
  std::vector<GroundType> types;
  uint8_t default_type = 0;
  std::vector<GroundPatch> patches;
  // Terrain-type raster over the patches' bounding box; outside it, the default terrain.
  double x0 = 0.0, y0 = 0.0, inv_cell = 1.0, cell = 1.0;
  int nx = 0, ny = 0;
  std::vector<uint8_t> cells;
  std::vector<int8_t> texture;  // per cell, half grey levels at the cell's centre
  int nbx = 0, nby = 0;
  std::vector<uint8_t> blocks;  // per block of 2^kBlockBits cells square: its type, or kMixedCell
  std::vector<Mover> movers;
};

namespace {

// ---------------------------------------------------------------- small helpers

bool insideRing(const Polygon& ring, double x, double y) {
  bool in = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > y) != (b.y() > y) && x < a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) in = !in;
  }
  return in;
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

double ringDistance(const Vec2& p, const Polygon& ring) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ring.size(); ++i) best = std::min(best, segmentDistance(p, ring[i], ring[(i + 1) % ring.size()]));
  return best;
}

bool inBox(const geom::Box& b, double x, double y) {
  return x >= b.min.x() && x <= b.max.x() && y >= b.min.y() && y <= b.max.y();
}

// Drops consecutive repeated vertices; counter-clockwise.
Polygon cleanRing(const Polygon& p) {
  Polygon out;
  for (const Vec2& v : geom::counterClockwise(p))
    if (out.empty() || (v - out.back()).norm() > 1e-9) out.push_back(v);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-9) out.pop_back();
  return out;
}

Vec2 outwardNormal(const Vec2& a, const Vec2& b) {  // of edge a -> b of a counter-clockwise ring
  const Vec2 d = (b - a).normalized();
  return Vec2(d.y(), -d.x());
}

uint32_t nameSalt(const std::string& s) {  // FNV-1a: a texture of its own per terrain type
  uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

// Lattice value in [-1, 1] of integer texture cell (i, j).
inline float lattice(int32_t i, int32_t j, uint32_t salt) {
  uint32_t h = (static_cast<uint32_t>(i) * 0x9E3779B1u) ^ (static_cast<uint32_t>(j) * 0x85EBCA77u) ^ salt;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return static_cast<float>(h >> 8) * (2.0f / 16777216.0f) - 1.0f;
}

// Value noise: the lattice values blended with smoothstep weights. Neighbouring pixels mostly
// fall in the same lattice cell, so the cell's four values are kept until the cell changes.
class ValueNoise {
 public:
  float operator()(double x, double y, double inv_cell, uint32_t salt) {
    const double fx = x * inv_cell, fy = y * inv_cell;
    const double ix = std::floor(fx), iy = std::floor(fy);
    const int32_t i = static_cast<int32_t>(ix), j = static_cast<int32_t>(iy);
    if (i != i_ || j != j_ || salt != salt_) {
      i_ = i, j_ = j, salt_ = salt;
      a_ = lattice(i, j, salt);
      b_ = lattice(i + 1, j, salt) - a_;
      c_ = lattice(i, j + 1, salt) - a_;
      d_ = lattice(i + 1, j + 1, salt) - a_ - b_ - c_;
    }
    const float tx = static_cast<float>(fx - ix), ty = static_cast<float>(fy - iy);
    const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
    return a_ + b_ * sx + c_ * sy + d_ * sx * sy;
  }

 private:
  int32_t i_ = 0, j_ = 0;
  uint32_t salt_ = 0;
  float a_ = lattice(0, 0, 0), b_ = lattice(1, 0, 0) - a_, c_ = lattice(0, 1, 0) - a_, d_ = lattice(1, 1, 0) - a_ - b_ - c_;
};

// A terrain type's texture at (x, y), grey levels: a coarse octave and one of a third the cell
// and half the amplitude (left out where it is finer than the terrain raster, which could not
// hold it).
template <class Noise>
double textureAt(const GroundType& t, double x, double y, Noise& coarse, Noise& fine) {
  double n = coarse(x, y, t.inv_cell, t.salt);
  if (t.fine_octave) n += 0.5 * fine(x, y, 3.0 * t.inv_cell, t.salt ^ 0x5bd1e995u);
  return t.amp * n;
}

// Quantile of N(0, 1): Abramowitz & Stegun 26.2.22 as the start, then Newton on erfc.
double normalQuantile(double p) {
  const double q = std::min(p, 1.0 - p);
  const double t = std::sqrt(-2.0 * std::log(q));
  double x = t - (2.30753 + 0.27061 * t) / (1.0 + 0.99229 * t + 0.04481 * t * t);
  if (p < 0.5) x = -x;
  for (int k = 0; k < 3; ++k) {
    const double err = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    x -= err / (std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi));
  }
  return x;
}

const std::vector<float>& gaussTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(size_t(1) << kGaussBits);
    for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<float>(normalQuantile((i + 0.5) / t.size()));
    return t;
  }();
  return table;
}

// N(0, 1) from the engine: a 53-bit uniform through the quantile function, so that the draw is
// the same with every standard library (std::normal_distribution is not specified exactly).
double gaussian(std::mt19937_64& rng) { return normalQuantile(((rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0)); }

// ---------------------------------------------------------------- building the scene

// The ground type at (x, y), exactly: the first patch holding it, else the default.
uint8_t exactType(const SceneRenderer::Scene& s, double x, double y) {
  for (const GroundPatch& g : s.patches)
    if (inBox(g.box, x, y) && insideRing(g.ring, x, y)) return g.type;
  return s.default_type;
}

void addPrismFaces(FaceSet& fs, const Polygon& ring, double height, double albedo, const Lighting& light) {
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = ring[i], &b = ring[(i + 1) % n];
    const Vec2 nn = outwardNormal(a, b);
    const Vec3 normal(nn.x(), nn.y(), 0.0);
    fs.add({Vec3(a.x(), a.y(), 0.0), Vec3(b.x(), b.y(), 0.0), Vec3(b.x(), b.y(), height), Vec3(a.x(), a.y(), height)},
           normal, light.shade(normal, albedo));
  }
  const double top = light.shade(Vec3::UnitZ(), albedo);
  for (const auto& t : geom::triangulate(ring))
    fs.add({Vec3(t[0].x(), t[0].y(), height), Vec3(t[1].x(), t[1].y(), height), Vec3(t[2].x(), t[2].y(), height)},
           Vec3::UnitZ(), top);
}

Polygon circleRing(const Vec2& c, double r, int sides) {
  Polygon ring;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * kPi * k / sides;
    ring.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return ring;
}

void addCylinderFaces(FaceSet& fs, const Vec2& c, double r, double height, int sides, double albedo,
                      const Lighting& light) {
  const Polygon ring = circleRing(c, r, sides);
  for (int k = 0; k < sides; ++k) {
    const Vec2 &a = ring[k], &b = ring[(k + 1) % sides];
    const Vec2 m = 0.5 * (a + b) - c;
    const Vec3 normal = Vec3(m.x(), m.y(), 0.0).normalized();
    fs.add({Vec3(a.x(), a.y(), 0.0), Vec3(b.x(), b.y(), 0.0), Vec3(b.x(), b.y(), height), Vec3(a.x(), a.y(), height)},
           normal, light.shade(normal, albedo));
  }
  std::vector<Vec3> top;
  for (const Vec2& v : ring) top.emplace_back(v.x(), v.y(), height);
  fs.add(top, Vec3::UnitZ(), light.shade(Vec3::UnitZ(), albedo));
}

Solid prismSolid(const std::string& name, const Polygon& ring, double height, double albedo, const Lighting& light) {
  Solid s;
  s.name = name;
  s.ring = ring;
  s.height = height;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2 nn = outwardNormal(ring[i], ring[(i + 1) % ring.size()]);
    s.side_shade.push_back(light.shade(Vec3(nn.x(), nn.y(), 0.0), albedo));
  }
  s.box = geom::boundingBox(ring);
  return s;
}

Solid cylinderSolid(const std::string& name, const Vec2& c, double r, double height) {
  Solid s;
  s.name = name;
  s.cylinder = true;
  s.centre = c;
  s.radius = r;
  s.height = height;
  s.vertical_kind = "silhouette";
  s.box = geom::Box{c - Vec2(r, r), c + Vec2(r, r)};
  return s;
}

class SceneBuilder {
 public:
  SceneBuilder(const ltm::WorldFile& world, const RenderParams& p, SceneRenderer::Scene& s)
      : world_(world), p_(p), s_(s) {}

  void build() {
    s_.light.sun = p_.sun.normalized();
    s_.light.fill = p_.fill.normalized();
    s_.light.ambient = p_.ambient;
    s_.light.sun_gain = p_.sun_gain;
    s_.light.fill_gain = p_.fill_gain;
    buildGround();
    std::vector<bool> drawn_as_landmark(world_.map.obstacles.size(), false);
    addLandmarks(drawn_as_landmark);
    addObstacles(drawn_as_landmark);
    addBorderWalls();
    addUnmodeled();
    for (const ltm::MovingObstacle& m : world_.moving_obstacles) s_.movers.push_back({m.name, m.radius, clipHeight(m.height)});
  }

 private:
  double clipHeight(double h) const { return p_.ceiling_height > 0.0 ? std::min(h, p_.ceiling_height) : h; }

  uint8_t typeIndex(const std::string& type) {
    for (size_t i = 0; i < type_names_.size(); ++i)
      if (type_names_[i] == type) return static_cast<uint8_t>(i);
    if (type_names_.size() >= kMixedCell) throw std::invalid_argument("SceneRenderer: too many terrain types");
    const auto it = p_.terrain.find(type);
    TerrainLook look = it != p_.terrain.end() ? it->second : p_.unknown_terrain;
    if (type == kStripeType) look = TerrainLook{p_.path_stripe_grey, 0.03, 3.0};
    GroundType g;
    g.grey = static_cast<float>(look.grey);
    g.cell = static_cast<float>(std::max(look.cell, 1e-3));
    g.inv_cell = 1.0f / g.cell;
    g.amp = static_cast<float>(look.amplitude);
    g.salt = nameSalt(type);
    s_.types.push_back(g);
    type_names_.push_back(type);
    return static_cast<uint8_t>(type_names_.size() - 1);
  }

  // A path_edge lies along an edge already drawn when every point of it is that close to a
  // region's boundary or to a solid's base (a building's base line): that edge is the visible line.
  bool alongDrawnEdge(const Vec2& a, const Vec2& b) const {
    std::vector<const Polygon*> rings;
    for (const ltm::TerrainRegion& r : world_.map.regions) rings.push_back(&r.polygon);
    for (const ltm::Obstacle& o : world_.map.obstacles) rings.push_back(&o.polygon);
    for (const ltm::UnmodeledObstacle& u : world_.unmodeled_obstacles)
      if (u.shape == ltm::UnmodeledObstacle::Shape::kPolygon) rings.push_back(&u.polygon);
    if (world_.border_walls) rings.push_back(&world_.map.border);
    for (int k = 0; k <= 10; ++k) {
      const Vec2 q = a + (b - a) * (k / 10.0);
      double best = std::numeric_limits<double>::infinity();
      for (const Polygon* r : rings) best = std::min(best, ringDistance(q, *r));
      if (best > p_.path_edge_on_boundary) return false;
    }
    return true;
  }

  void buildGround() {
    s_.default_type = typeIndex(world_.map.default_terrain);
    for (const ltm::Landmark& l : world_.map.landmarks) {
      if (l.cls != "path_edge" || l.segment.size() != 2) continue;
      const Vec2 a = l.segment[0], b = l.segment[1];
      if ((b - a).norm() < 1e-6 || alongDrawnEdge(a, b)) continue;
      const Vec2 n = outwardNormal(a, b) * (0.5 * p_.path_stripe_width);
      GroundPatch g;
      g.name = l.name;
      g.ring = cleanRing({a - n, b - n, b + n, a + n});
      g.type = typeIndex(kStripeType);
      g.stripe = true;
      s_.patches.push_back(g);
    }
    for (const ltm::TerrainRegion& r : world_.map.regions) {
      GroundPatch g;
      g.name = r.name;
      g.ring = cleanRing(r.polygon);
      g.type = typeIndex(r.type);
      if (g.ring.size() >= 3) s_.patches.push_back(g);
    }
    for (GroundPatch& g : s_.patches) g.box = geom::boundingBox(g.ring);
    buildRaster();
  }

  // The raster covers the patches and the border, and a margin around them where the default
  // terrain still shows near the camera.
  void buildRaster() {
    std::vector<geom::Box> boxes;
    for (const GroundPatch& g : s_.patches) boxes.push_back(g.box);
    if (world_.map.border.size() >= 3) boxes.push_back(geom::boundingBox(world_.map.border));
    if (boxes.empty()) return;
    geom::Box box = boxes.front();
    for (const geom::Box& b : boxes) {
      box.min = box.min.cwiseMin(b.min);
      box.max = box.max.cwiseMax(b.max);
    }
    box.min -= Vec2::Constant(kRasterMargin);
    box.max += Vec2::Constant(kRasterMargin);
    double cell = p_.terrain_raster_cell;
    const Vec2 size = box.max - box.min;
    if (size.x() * size.y() / (cell * cell) > kMaxRasterCells) cell = std::sqrt(size.x() * size.y() / kMaxRasterCells);
    s_.cell = cell;
    s_.inv_cell = 1.0 / cell;
    for (GroundType& t : s_.types) t.fine_octave = t.cell / 3.0 >= cell;
    s_.x0 = box.min.x() - cell;
    s_.y0 = box.min.y() - cell;
    s_.nx = static_cast<int>(std::ceil(size.x() / cell)) + 2;
    s_.ny = static_cast<int>(std::ceil(size.y() / cell)) + 2;
    fillCells();
    markBoundaryCells();
    buildBlocks();
    bakeTexture();
  }

  // Each cell takes the type at its centre, from scanlines through the patches.
  void fillCells() {
    s_.cells.assign(size_t(s_.nx) * s_.ny, s_.default_type);
    std::vector<double> xs;
    for (int iy = 0; iy < s_.ny; ++iy) {
      const double y = s_.y0 + (iy + 0.5) * s_.cell;
      uint8_t* row = &s_.cells[size_t(iy) * s_.nx];
      // Later patches first, so that the earlier (the one terrainAt finds first) wins.
      for (auto it = s_.patches.rbegin(); it != s_.patches.rend(); ++it) {
        if (y < it->box.min.y() || y > it->box.max.y()) continue;
        xs.clear();
        const Polygon& r = it->ring;
        for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
          if ((r[i].y() > y) != (r[j].y() > y))
            xs.push_back(r[i].x() + (y - r[i].y()) * (r[j].x() - r[i].x()) / (r[j].y() - r[i].y()));
        std::sort(xs.begin(), xs.end());
        for (size_t k = 0; k + 1 < xs.size(); k += 2) {
          const int i0 = std::max(0, static_cast<int>(std::ceil((xs[k] - s_.x0) * s_.inv_cell - 0.5)));
          const int i1 = std::min(s_.nx - 1, static_cast<int>(std::floor((xs[k + 1] - s_.x0) * s_.inv_cell - 0.5)));
          for (int ix = i0; ix <= i1; ++ix) row[ix] = it->type;
        }
      }
    }
  }

  void buildBlocks() {
    s_.nbx = (s_.nx >> kBlockBits) + 1;
    s_.nby = (s_.ny >> kBlockBits) + 1;
    s_.blocks.assign(size_t(s_.nbx) * s_.nby, kMixedCell);
    std::vector<int> first(s_.blocks.size(), -1);
    for (int iy = 0; iy < s_.ny; ++iy)
      for (int ix = 0; ix < s_.nx; ++ix) {
        const size_t b = size_t(iy >> kBlockBits) * s_.nbx + (ix >> kBlockBits);
        const int c = s_.cells[size_t(iy) * s_.nx + ix];
        if (first[b] == -1) first[b] = c, s_.blocks[b] = static_cast<uint8_t>(c);
        else if (first[b] != c) s_.blocks[b] = kMixedCell;
      }
  }

  // The texture of each cell's terrain at the cell's centre (two octaves of value noise, in half
  // grey levels); the renderer interpolates it bilinearly.
  void bakeTexture() {
    s_.texture.resize(s_.cells.size());
    ValueNoise coarse, fine;
    for (int iy = 0; iy < s_.ny; ++iy) {
      const double y = s_.y0 + (iy + 0.5) * s_.cell;
      for (int ix = 0; ix < s_.nx; ++ix) {
        const double x = s_.x0 + (ix + 0.5) * s_.cell;
        const size_t i = size_t(iy) * s_.nx + ix;
        const uint8_t t = s_.cells[i] == kMixedCell ? exactType(s_, x, y) : s_.cells[i];
        const double v = 2.0 * textureAt(s_.types[t], x, y, coarse, fine);
        s_.texture[i] = static_cast<int8_t>(std::clamp(std::lround(v), -127L, 127L));
      }
    }
  }

  // Every cell a patch edge passes through is looked up exactly: the edge is walked in steps of
  // a quarter cell, and where a step crosses a cell corner the two cells beside it are marked too.
  void markBoundaryCells() {
    auto mark = [&](int x, int y) {
      if (x >= 0 && y >= 0 && x < s_.nx && y < s_.ny) s_.cells[size_t(y) * s_.nx + x] = kMixedCell;
    };
    for (const GroundPatch& g : s_.patches) {
      for (size_t i = 0; i < g.ring.size(); ++i) {
        const Vec2 a = g.ring[i], b = g.ring[(i + 1) % g.ring.size()];
        const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.25 * s_.cell))) + 1;
        int px = 0, py = 0;
        for (int k = 0; k <= steps; ++k) {
          const Vec2 q = a + (b - a) * (static_cast<double>(k) / steps);
          const int cx = static_cast<int>(std::floor((q.x() - s_.x0) * s_.inv_cell));
          const int cy = static_cast<int>(std::floor((q.y() - s_.y0) * s_.inv_cell));
          mark(cx, cy);
          if (k > 0 && cx != px && cy != py) mark(px, cy), mark(cx, py);
          px = cx, py = cy;
        }
      }
    }
  }

  // Lamppost, pole and any other class stand as cylinders. A small obstacle holding the
  // landmark's position is that landmark's footprint in the map (the GRC's lampposts are 1 ft
  // squares): beyond the text, it is drawn as the landmark's cylinder only, its radius, when the
  // map gives none, the distance from the position to the footprint's edge.
  void addLandmarks(std::vector<bool>& drawn_as_landmark) {
    for (const ltm::Landmark& l : world_.map.landmarks) {
      if (l.cls == "vertical_line") {
        addDoorFrame(l);
        continue;
      }
      if (l.cls == "building_corner" || l.cls == "path_edge") continue;
      double albedo = p_.other_landmark_albedo;
      if (l.cls == "lamppost") albedo = p_.lamppost_albedo;
      if (l.cls == "pole") albedo = p_.pole_albedo;
      double radius = l.radius > 0.0 ? l.radius : p_.default_landmark_radius;
      if (l.cls != "lamppost" && l.cls != "pole") radius = std::max(radius, p_.default_landmark_radius);
      double height = l.height > 0.0 ? l.height : p_.default_landmark_height;
      for (size_t o = 0; o < world_.map.obstacles.size(); ++o) {
        const ltm::Obstacle& ob = world_.map.obstacles[o];
        if (drawn_as_landmark[o] || !insideRing(ob.polygon, l.position.x(), l.position.y())) continue;
        bool small = true;
        for (const Vec2& v : ob.polygon) small = small && (v - l.position).norm() <= 0.5;
        if (!small) continue;
        drawn_as_landmark[o] = true;
        if (l.radius <= 0.0) radius = std::max(radius, ringDistance(l.position, ob.polygon));
        if (l.height <= 0.0) height = ob.height;
      }
      height = clipHeight(height);
      addCylinderFaces(s_.faces, l.position, radius, height, p_.cylinder_sides, albedo, s_.light);
      s_.solids.push_back(cylinderSolid(l.name, l.position, radius, height));
    }
  }

  // A door frame (vertical_line) is a dark strip centred at its position, lying along the wall
  // face nearest to it (within 0.3 m; of two equally near, the longer: at a jamb's corner, the
  // wall's face rather than its end), half its depth standing proud of the face. Beyond the
  // text: the map gives the line only.
  void addDoorFrame(const ltm::Landmark& l) {
    const Vec2 p = l.position;
    Vec2 along = Vec2::UnitX();
    double best = 0.3, best_len = 0.0;
    auto consider = [&](const Polygon& ring) {
      for (size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
        const double dist = segmentDistance(p, a, b), len = (b - a).norm();
        if (len < 1e-6 || dist > best + 1e-3 || (dist > best - 1e-3 && len <= best_len)) continue;
        best = std::min(best, dist), best_len = len, along = (b - a) / len;
      }
    };
    for (const ltm::Obstacle& o : world_.map.obstacles) consider(o.polygon);
    if (world_.border_walls) consider(world_.map.border);
    const Vec2 e = 0.5 * p_.door_frame_width * along;
    const Vec2 n = 0.5 * p_.door_frame_depth * Vec2(-along.y(), along.x());
    const Polygon box = cleanRing({p - e - n, p + e - n, p + e + n, p - e + n});
    const double height = clipHeight(l.height > 0.0 ? l.height : p_.default_landmark_height);
    addPrismFaces(s_.faces, box, height, p_.door_frame_albedo, s_.light);
    Solid s = prismSolid(l.name, box, height, p_.door_frame_albedo, s_.light);
    s.vertical_kind = "door_frame";
    s.base_top = false;
    s_.solids.push_back(s);
  }

  void addObstacles(const std::vector<bool>& drawn_as_landmark) {
    for (size_t o = 0; o < world_.map.obstacles.size(); ++o) {
      if (drawn_as_landmark[o]) continue;
      const ltm::Obstacle& ob = world_.map.obstacles[o];
      addPrism(ob.name, ob.polygon, ob.height, p_.building_albedo);
    }
  }

  void addPrism(const std::string& name, const Polygon& polygon, double height, double albedo) {
    const Polygon ring = cleanRing(polygon);
    if (ring.size() < 3) return;
    height = clipHeight(height);
    addPrismFaces(s_.faces, ring, height, albedo, s_.light);
    s_.solids.push_back(prismSolid(name, ring, height, albedo, s_.light));
  }

  // The border as walls of border_wall_height: a thin box outside each border edge, so that the
  // inner faces are the border itself. For the edges, the border is one inside-out prism.
  void addBorderWalls() {
    if (!world_.border_walls) return;
    const Polygon border = cleanRing(world_.map.border);
    if (border.size() < 3) return;
    const double h = clipHeight(p_.border_wall_height), t = p_.border_wall_thickness;
    for (size_t i = 0; i < border.size(); ++i) {
      const Vec2 a = border[i], b = border[(i + 1) % border.size()];
      const Vec2 n = outwardNormal(a, b) * t;
      addPrismFaces(s_.faces, cleanRing({a, a + n, b + n, b}), h, p_.building_albedo, s_.light);
    }
    Polygon inside_out(border.rbegin(), border.rend());
    Solid s = prismSolid("border", inside_out, h, p_.building_albedo, s_.light);
    s.buries = false;
    s_.solids.push_back(s);
  }

  void addUnmodeled() {
    for (const ltm::UnmodeledObstacle& u : world_.unmodeled_obstacles) {
      if (u.shape == ltm::UnmodeledObstacle::Shape::kPolygon) {
        addPrism(u.name, u.polygon, u.height, p_.unmodeled_albedo);
      } else if (u.radius > 0.0) {
        const double h = clipHeight(u.height);
        addCylinderFaces(s_.faces, u.center, u.radius, h, p_.cylinder_sides, p_.unmodeled_albedo, s_.light);
        s_.solids.push_back(cylinderSolid(u.name, u.center, u.radius, h));
      }
    }
  }

  static constexpr const char* kStripeType = "\x01path_stripe";
  const ltm::WorldFile& world_;
  const RenderParams& p_;
  SceneRenderer::Scene& s_;
  std::vector<std::string> type_names_;
};

// ---------------------------------------------------------------- rasterizing

// A camera ready for rasterizing: the optical frame and the view frustum's planes.
struct View {
  Mat3 rt;  // optical from map
  Vec3 c;
  double fx, fy, cx, cy;
  int w, h;
  std::array<Eigen::Vector4d, 5> planes;  // a . X + a4 >= 0 inside (optical frame)

  View(const vision::PinholeCamera& cam, double near) {
    const vision::Intrinsics& k = cam.intrinsics();
    rt = cam.pose().world_from_optical.transpose();
    c = cam.pose().position;
    fx = k.fx, fy = k.fy, cx = k.cx, cy = k.cy, w = k.width, h = k.height;
    planes[0] = Eigen::Vector4d(0, 0, 1, -near);
    planes[1] = Eigen::Vector4d(fx, 0, cx + 0.5, 0);
    planes[2] = Eigen::Vector4d(-fx, 0, w - 0.5 - cx, 0);
    planes[3] = Eigen::Vector4d(0, fy, cy + 0.5, 0);
    planes[4] = Eigen::Vector4d(0, -fy, h - 0.5 - cy, 0);
  }
  static double side(const Eigen::Vector4d& pl, const Vec3& x) { return pl.head<3>().dot(x) + pl[3]; }
};

// Clips a convex polygon (optical frame) to z >= near. The crossing point of an edge is computed
// from its endpoints in a fixed order, so that two faces sharing the edge get the same point.
void clipNear(const std::vector<Vec3>& in, double near, std::vector<Vec3>& out) {
  out.clear();
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3 &a = in[i], &b = in[(i + 1) % in.size()];
    const bool ina = a.z() >= near, inb = b.z() >= near;
    if (ina) out.push_back(a);
    if (ina != inb) {
      const bool ab = std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
      const Vec3 &lo = ab ? a : b, &hi = ab ? b : a;
      const double t = (near - lo.z()) / (hi.z() - lo.z());
      out.push_back(lo + t * (hi - lo));
    }
  }
}

// Fills a convex polygon (pixels) with inverse depth A u + B v + C where it is nearer. Pixel
// centres at integers; a centre on the left or top edge is in, on the right or bottom edge out,
// so faces sharing an edge leave no crack and no overlap.
void fillConvex(const std::vector<Vec2>& p, const std::array<double, 3>& plane, uint8_t shade, const View& view,
                float* invz, uint8_t* shades) {
  double vmin = p[0].y(), vmax = p[0].y();
  for (const Vec2& q : p) vmin = std::min(vmin, q.y()), vmax = std::max(vmax, q.y());
  const int r0 = std::max(0, static_cast<int>(std::ceil(vmin)));
  const int r1 = std::min(view.h - 1, static_cast<int>(std::ceil(vmax)) - 1);
  const size_t n = p.size();
  for (int r = r0; r <= r1; ++r) {
    double xl = std::numeric_limits<double>::infinity(), xr = -xl;
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &a = p[i], &b = p[(i + 1) % n];
      if (a.y() == b.y()) continue;
      const Vec2 &t = a.y() < b.y() ? a : b, &e = a.y() < b.y() ? b : a;
      if (r < t.y() || r >= e.y()) continue;
      const double x = t.x() + (r - t.y()) * (e.x() - t.x()) / (e.y() - t.y());
      xl = std::min(xl, x);
      xr = std::max(xr, x);
    }
    if (!(xl < xr)) continue;
    const int c0 = static_cast<int>(std::max(0.0, std::ceil(xl)));
    const int c1 = static_cast<int>(std::min(view.w - 1.0, std::ceil(xr) - 1.0));
    const double row = plane[1] * r + plane[2];
    float* zr = invz + size_t(r) * view.w;
    uint8_t* sr = shades + size_t(r) * view.w;
    for (int u = c0; u <= c1; ++u) {
      const float iz = static_cast<float>(row + plane[0] * u);
      if (iz > zr[u]) {
        zr[u] = iz;
        sr[u] = shade;
      }
    }
  }
}

void rasterize(const FaceSet& fs, const View& view, double near, cv::Mat& invz, cv::Mat& shades) {
  std::vector<Vec3> cam, clipped;
  std::vector<Vec2> px;
  for (const FaceSet::Face& f : fs.faces) {
    const double s = f.normal.dot(view.c) - f.offset;  // > 0: the camera is in front of the face
    if (s <= 1e-9) continue;
    cam.clear();
    for (int k = 0; k < f.count; ++k) cam.push_back(view.rt * (fs.verts[f.first + k] - view.c));
    bool outside = false;
    for (const auto& pl : view.planes) {
      bool all_out = true;
      for (const Vec3& x : cam) all_out = all_out && View::side(pl, x) < 0.0;
      outside = outside || all_out;
    }
    if (outside) continue;
    clipNear(cam, near, clipped);
    if (clipped.size() < 3) continue;
    px.clear();
    for (const Vec3& x : clipped) px.emplace_back(view.fx * x.x() / x.z() + view.cx, view.fy * x.y() / x.z() + view.cy);
    // The face's plane n . X = -s (optical frame) gives 1/z affine in the pixel.
    const Vec3 n = view.rt * f.normal;
    const std::array<double, 3> plane = {-n.x() / (view.fx * s), -n.y() / (view.fy * s),
                                         -(n.z() - n.x() * view.cx / view.fx - n.y() * view.cy / view.fy) / s};
    fillConvex(px, plane, f.shade, view, invz.ptr<float>(), shades.ptr<uint8_t>());
  }
}

FaceSet movingFaces(const SceneRenderer::Scene& s, const std::vector<Vec2>& positions, const RenderParams& p) {
  FaceSet fs;
  for (size_t i = 0; i < s.movers.size() && i < positions.size(); ++i)
    if (s.movers[i].radius > 0.0 && s.movers[i].height > 0.0)
      addCylinderFaces(fs, positions[i], s.movers[i].radius, s.movers[i].height, p.cylinder_sides, p.moving_albedo, s.light);
  return fs;
}

// ---------------------------------------------------------------- the ground and the sky

// The ground type at (x, y): from the block raster where a block is of one type, else from the
// cell raster, else (a cell a boundary crosses) exactly.
inline uint8_t groundType(const SceneRenderer::Scene& s, double x, double y) {
  const double fx = (x - s.x0) * s.inv_cell, fy = (y - s.y0) * s.inv_cell;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < s.nx && fy < s.ny)) return s.default_type;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const uint8_t block = s.blocks[size_t(iy >> kBlockBits) * s.nbx + (ix >> kBlockBits)];
  if (block != kMixedCell) return block;
  const uint8_t cell = s.cells[size_t(iy) * s.nx + ix];
  return cell == kMixedCell ? exactType(s, x, y) : cell;
}

// The final pass: per pixel the nearest of the rasterized faces and the ground (or ceiling)
// plane, or the sky; then exposure and noise. The faces' inverse depth and shade come in the
// frame's depth and image buffers and are replaced by depth and grey.
class PixelPass {
 public:
  PixelPass(const SceneRenderer::Scene& s, const RenderParams& p, const View& view) : s_(s), p_(p), view_(view) {
    const double h = view.c.z();
    inv_h_ = h > 0.0 ? 1.0 / h : 0.0;
    inv_hc_ = p.ceiling_height > h ? 1.0 / (p.ceiling_height - h) : 0.0;
    inv_fh_ = h > 0.0 ? 1.0 / (view.fy * h) : 0.0;
    fade_scale_ = 1.0 / std::max(1e-6, p.horizon_distance - p.horizon_fade_start);
    const double floor = 1.0 / (1.0 + kLodCutoff * kLodCutoff);
    for (int k = 0; k < kLodSteps * kLodCutoff; ++k) {
      const double q = (k + 0.5) / kLodSteps;
      lod_[k] = (1.0 / (1.0 + q * q) - floor) / (1.0 - floor);
    }
  }

  void run(uint64_t seed, Frame& f) {
    std::mt19937_64 rng(seed);
    float gain = 1.0f, offset = 0.0f;
    if (p_.exposure_noise) {
      gain = static_cast<float>(1.0 + p_.gain_sigma * gaussian(rng));
      offset = static_cast<float>(p_.offset_sigma * gaussian(rng));
    }
    const std::vector<float>& gauss = gaussTable();
    const float sigma = p_.pixel_noise ? static_cast<float>(p_.pixel_noise_sigma) : 0.0f;
    const Mat3 r = view_.rt.transpose();
    const Vec3 du = r.col(0) / view_.fx;
    std::vector<float> grey(view_.w);
    uint64_t bits = 0;
    int bits_left = 0;
    constexpr uint64_t kMask = (uint64_t(1) << kGaussBits) - 1;
    for (int v = 0; v < view_.h; ++v) {
      const Vec3 d0 = r.col(0) * (-view_.cx / view_.fx) + r.col(1) * ((v - view_.cy) / view_.fy) + r.col(2);
      uint8_t* img = f.image.ptr<uint8_t>(v);
      float* dep = f.depth.ptr<float>(v);
      if (du.z() == 0.0 && d0.z() < 0.0 && inv_h_ > 0.0) groundRow(d0, du, img, dep, grey.data());
      else
        for (int u = 0; u < view_.w; ++u) grey[u] = surface(d0 + du * u, dep[u], img[u], &dep[u]);
      for (int u = 0; u < view_.w; ++u) {
        float noise = 0.0f;
        if (sigma > 0.0f) {
          if (bits_left == 0) bits = rng(), bits_left = 64 / kGaussBits;
          noise = sigma * gauss[bits & kMask];
          bits >>= kGaussBits;
          --bits_left;
        }
        img[u] = static_cast<uint8_t>(std::clamp(gain * grey[u] + offset + noise, 0.0f, 255.0f) + 0.5f);
      }
    }
  }

 private:
  // Grey level of what the ray d (optical z = 1) meets first; its depth into *depth.
  float surface(const Vec3& d, float face_invz, uint8_t face_shade, float* depth) {
    double plane_invz = d.z() < 0.0 ? -d.z() * inv_h_ : d.z() * inv_hc_;
    if (plane_invz > face_invz) {
      const double t = 1.0 / plane_invz;
      *depth = static_cast<float>(t);
      if (d.z() > 0.0) return static_cast<float>(p_.ceiling_grey);
      return groundGrey(view_.c.x() + t * d.x(), view_.c.y() + t * d.y(), t);
    }
    if (face_invz > 0.0f) {
      *depth = 1.0f / face_invz;
      return face_shade;
    }
    *depth = std::numeric_limits<float>::infinity();
    const double elevation = std::max(0.0, d.z()) / d.norm();
    return static_cast<float>(p_.sky_grey_horizon + (p_.sky_grey_zenith - p_.sky_grey_horizon) * elevation);
  }

  // A row whose rays all go down equally steeply (the camera does not roll): one ground depth,
  // so the fade and the texture weights are the row's. The same figures as surface() gives.
  void groundRow(const Vec3& d0, const Vec3& du, const uint8_t* shade, float* dep, float* grey) {
    const double plane_invz = -d0.z() * inv_h_, t = 1.0 / plane_invz, fade = fadeAt(t);
    weights_.resize(s_.types.size());
    for (size_t k = 0; k < s_.types.size(); ++k) weights_[k] = lodWeight(s_.types[k], t);
    for (int u = 0; u < view_.w; ++u) {
      if (plane_invz > dep[u]) {
        dep[u] = static_cast<float>(t);
        if (fade >= 1.0) {
          grey[u] = static_cast<float>(p_.horizon_grey);
          continue;
        }
        const Vec3 d = d0 + du * u;
        const double x = view_.c.x() + t * d.x(), y = view_.c.y() + t * d.y();
        const uint8_t type = groundType(s_, x, y);
        grey[u] = blend(s_.types[type], weights_[type], x, y, fade);
      } else if (dep[u] > 0.0f) {
        dep[u] = 1.0f / dep[u];
        grey[u] = shade[u];
      } else {
        grey[u] = surface(d0 + du * u, dep[u], shade[u], &dep[u]);
      }
    }
  }

  double fadeAt(double depth) const {
    return std::clamp((depth - p_.horizon_fade_start) * fade_scale_, 0.0, 1.0);
  }

  // The texture's weight at a depth: it fades as the pixel's footprint outgrows the texture's
  // cell (as a lens averages it).
  double lodWeight(const GroundType& g, double depth) const {
    const double q = depth * depth * inv_fh_ * g.inv_cell;
    return q < kLodCutoff && g.amp != 0.0f ? lod_[static_cast<int>(q * kLodSteps)] : 0.0;
  }

  float blend(const GroundType& g, double weight, double x, double y, double fade) {
    double grey = g.grey;
    if (weight > 0.0) grey += texture(g, x, y) * weight;
    return static_cast<float>(grey + (p_.horizon_grey - grey) * fade);
  }

  // The ground's grey at (x, y), seen at `depth`: the type's mean and its texture, then toward
  // the horizon grey with distance.
  float groundGrey(double x, double y, double depth) {
    const double fade = fadeAt(depth);
    if (fade >= 1.0) return static_cast<float>(p_.horizon_grey);
    const uint8_t type = groundType(s_, x, y);
    return blend(s_.types[type], lodWeight(s_.types[type], depth), x, y, fade);
  }

  // The baked texture, bilinear between cell centres; outside the raster, computed.
  double texture(const GroundType& g, double x, double y) {
    const double fx = (x - s_.x0) * s_.inv_cell - 0.5, fy = (y - s_.y0) * s_.inv_cell - 0.5;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < s_.nx - 1 && fy < s_.ny - 1)) return textureAt(g, x, y, coarse_, fine_);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double tx = fx - ix, ty = fy - iy;
    const int8_t* t = &s_.texture[size_t(iy) * s_.nx + ix];
    const double top = t[0] + (t[1] - t[0]) * tx, bottom = t[s_.nx] + (t[s_.nx + 1] - t[s_.nx]) * tx;
    return 0.5 * (top + (bottom - top) * ty);
  }

  const SceneRenderer::Scene& s_;
  const RenderParams& p_;
  const View& view_;
  double inv_h_ = 0.0, inv_hc_ = 0.0, inv_fh_ = 0.0, fade_scale_ = 1.0;
  ValueNoise coarse_, fine_;
  std::array<double, static_cast<size_t>(kLodSteps * kLodCutoff)> lod_{};
  std::vector<double> weights_;
};

// ---------------------------------------------------------------- true edges

struct Candidate {
  Vec3 a, b;  // map frame
  std::string kind, object;
  bool ground = false;         // a boundary on the ground: visible only where the grey changes
  Vec2 normal = Vec2::Zero();  // ground: across the boundary
};

void solidEdges(const Solid& s, const Vec3& cam, double crease_min, std::vector<Candidate>& out) {
  const double h = s.height;
  if (h <= 0.0) return;
  if (s.cylinder) {
    const Vec2 d = cam.head<2>() - s.centre;
    const double dist = d.norm();
    if (dist <= s.radius) return;
    const double phi = std::atan2(d.y(), d.x()), alpha = std::acos(s.radius / dist);
    for (double a : {phi + alpha, phi - alpha}) {
      const Vec2 q = s.centre + s.radius * Vec2(std::cos(a), std::sin(a));
      out.push_back({Vec3(q.x(), q.y(), 0.0), Vec3(q.x(), q.y(), h), s.vertical_kind, s.name});
    }
    return;
  }
  const size_t n = s.ring.size();
  std::vector<bool> front(n);
  for (size_t i = 0; i < n; ++i)
    front[i] = (cam.head<2>() - s.ring[i]).dot(outwardNormal(s.ring[i], s.ring[(i + 1) % n])) > 0.0;
  const bool top_front = cam.z() > h;
  for (size_t i = 0; i < n; ++i) {
    const size_t prev = (i + n - 1) % n;
    const Vec2 &p = s.ring[i], &q = s.ring[(i + 1) % n];
    const bool crease = front[prev] && front[i] && std::fabs(s.side_shade[prev] - s.side_shade[i]) >= crease_min;
    if (front[prev] != front[i] || crease)
      out.push_back({Vec3(p.x(), p.y(), 0.0), Vec3(p.x(), p.y(), h), s.vertical_kind, s.name});
    if (!s.base_top) continue;
    if (front[i]) out.push_back({Vec3(p.x(), p.y(), 0.0), Vec3(q.x(), q.y(), 0.0), "base", s.name});
    if (front[i] || top_front) out.push_back({Vec3(p.x(), p.y(), h), Vec3(q.x(), q.y(), h), "top", s.name});
  }
}

void groundEdges(const SceneRenderer::Scene& s, std::vector<Candidate>& out) {
  for (const GroundPatch& g : s.patches) {
    for (size_t i = 0; i < g.ring.size(); ++i) {
      const Vec2 &a = g.ring[i], &b = g.ring[(i + 1) % g.ring.size()];
      Candidate c{Vec3(a.x(), a.y(), 0.0), Vec3(b.x(), b.y(), 0.0), g.stripe ? "path_edge" : "terrain_boundary", g.name};
      c.ground = true;
      c.normal = outwardNormal(a, b);
      out.push_back(c);
    }
  }
}

bool buried(const std::vector<const Solid*>& solids, const Vec3& x) {
  for (const Solid* s : solids) {
    if (!s->buries || x.z() >= s->height - kBurialMargin || !inBox(s->box, x.x(), x.y())) continue;
    const Vec2 q = x.head<2>();
    if (s->cylinder) {
      if ((q - s->centre).norm() < s->radius - kBurialMargin) return true;
    } else if (insideRing(s->ring, q.x(), q.y()) && ringDistance(q, s->ring) > kBurialMargin) {
      return true;
    }
  }
  return false;
}

// Samples each candidate along its image (about two samples a pixel, inside the view frustum)
// and keeps the runs of visible samples.
class EdgeSampler {
 public:
  EdgeSampler(const SceneRenderer::Scene& s, const RenderParams& p, const View& view, const Frame& frame,
              const std::vector<const Solid*>& solids)
      : s_(s), p_(p), view_(view), frame_(frame), solids_(solids) {}

  void runs(const Candidate& c, double min_length, std::vector<TrueEdge>& out) const {
    Vec3 a = view_.rt * (c.a - view_.c), b = view_.rt * (c.b - view_.c);
    double t0 = 0.0, t1 = 1.0;
    for (const auto& pl : view_.planes) {
      const double fa = View::side(pl, a), fb = View::side(pl, b);
      if (fa < 0.0 && fb < 0.0) return;
      if (fa < 0.0) t0 = std::max(t0, fa / (fa - fb));
      if (fb < 0.0) t1 = std::min(t1, fa / (fa - fb));
    }
    if (t0 >= t1) return;
    const Vec3 ca = a + t0 * (b - a), cb = a + t1 * (b - a);
    const Vec3 wa = c.a + t0 * (c.b - c.a), wb = c.a + t1 * (c.b - c.a);
    const Vec2 pa = project(ca), pb = project(cb);
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * (pb - pa).norm())) + 1, 2, 8000);
    int run_start = -1;
    Vec2 first = Vec2::Zero(), last = Vec2::Zero();
    for (int k = 0; k <= n; ++k) {
      bool vis = false;
      Vec2 px = Vec2::Zero();
      if (k < n) {
        const double sv = static_cast<double>(k) / (n - 1);
        // Uniform in the image: the map parameter follows from 1/z being affine along the line.
        const double t = sv * ca.z() / (sv * ca.z() + (1.0 - sv) * cb.z());
        const Vec3 cam = ca + t * (cb - ca);
        px = project(cam);
        vis = visible(c, wa + t * (wb - wa), cam.z(), px);
      }
      if (vis) {
        if (run_start < 0) run_start = k, first = px;
        last = px;
      } else if (run_start >= 0) {
        if ((last - first).norm() >= min_length) out.push_back(edge(c, first, last));
        run_start = -1;
      }
    }
  }

 private:
  Vec2 project(const Vec3& x) const {
    return Vec2(view_.fx * x.x() / x.z() + view_.cx, view_.fy * x.y() / x.z() + view_.cy);
  }

  bool visible(const Candidate& c, const Vec3& world, double z, const Vec2& px) const {
    const int iu = std::clamp(static_cast<int>(std::lround(px.x())), 0, view_.w - 1);
    const int iv = std::clamp(static_cast<int>(std::lround(px.y())), 0, view_.h - 1);
    float far = 0.0f;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int x = iu + du, y = iv + dv;
        if (x >= 0 && y >= 0 && x < view_.w && y < view_.h) far = std::max(far, frame_.depth.at<float>(y, x));
      }
    if (far < z - p_.edge_depth_tolerance_abs - p_.edge_depth_tolerance_rel * z) return false;
    if (c.ground) {
      if (z >= p_.horizon_fade_start) return false;
      const double e = 0.02;
      const float ga = s_.types[exactType(s_, world.x() + e * c.normal.x(), world.y() + e * c.normal.y())].grey;
      const float gb = s_.types[exactType(s_, world.x() - e * c.normal.x(), world.y() - e * c.normal.y())].grey;
      return std::fabs(ga - gb) >= 1.0f;
    }
    return !buried(solids_, world);
  }

  TrueEdge edge(const Candidate& c, const Vec2& a, const Vec2& b) const {
    TrueEdge e;
    e.a = a;
    e.b = b;
    e.kind = c.kind;
    e.object = c.object;
    const Vec2 dir = (b - a).normalized(), n(-dir.y(), dir.x());
    const int m = std::clamp(static_cast<int>((b - a).norm()), 2, 20);
    double sum = 0.0;
    int count = 0;
    for (int k = 0; k < m; ++k) {
      const Vec2 q = a + (b - a) * ((k + 0.5) / m);
      const Vec2 l = q + 2.0 * n, r = q - 2.0 * n;
      const int lu = static_cast<int>(std::lround(l.x())), lv = static_cast<int>(std::lround(l.y()));
      const int ru = static_cast<int>(std::lround(r.x())), rv = static_cast<int>(std::lround(r.y()));
      if (lu < 0 || lv < 0 || ru < 0 || rv < 0 || lu >= view_.w || ru >= view_.w || lv >= view_.h || rv >= view_.h) continue;
      sum += std::abs(int(frame_.image.at<uint8_t>(lv, lu)) - int(frame_.image.at<uint8_t>(rv, ru)));
      ++count;
    }
    e.contrast = count > 0 ? sum / count : 0.0;
    return e;
  }

  const SceneRenderer::Scene& s_;
  const RenderParams& p_;
  const View& view_;
  const Frame& frame_;
  const std::vector<const Solid*>& solids_;
};

}  // namespace

// ---------------------------------------------------------------- the renderer

SceneRenderer::SceneRenderer(const ltm::WorldFile& world, const RenderParams& params) : params_(params) {
  auto scene = std::make_shared<Scene>();
  SceneBuilder(world, params_, *scene).build();
  scene_ = scene;
  gaussTable();
}

Frame SceneRenderer::render(const vision::PinholeCamera& camera, const std::vector<Eigen::Vector2d>& moving_positions,
                            uint64_t frame_seed) const {
  const View view(camera, params_.near_clip);
  if (view.w <= 0 || view.h <= 0) throw std::invalid_argument("SceneRenderer::render: empty image size");
  Frame f;
  f.image = cv::Mat::zeros(view.h, view.w, CV_8UC1);   // first the faces' shade,
  f.depth = cv::Mat::zeros(view.h, view.w, CV_32FC1);  // and their inverse depth (0: none)
  rasterize(scene_->faces, view, params_.near_clip, f.depth, f.image);
  rasterize(movingFaces(*scene_, moving_positions, params_), view, params_.near_clip, f.depth, f.image);
  PixelPass(*scene_, params_, view).run(frame_seed, f);
  return f;
}

std::vector<TrueEdge> SceneRenderer::visibleEdges(const vision::PinholeCamera& camera, const Frame& frame,
                                                  const std::vector<Eigen::Vector2d>& moving_positions,
                                                  double min_length_px) const {
  const View view(camera, params_.near_clip);
  if (frame.depth.type() != CV_32FC1 || frame.depth.cols != view.w || frame.depth.rows != view.h ||
      frame.image.type() != CV_8UC1 || frame.image.size() != frame.depth.size())
    throw std::invalid_argument("SceneRenderer::visibleEdges: the frame was not rendered through this camera");
  std::vector<Solid> movers;
  for (size_t i = 0; i < scene_->movers.size() && i < moving_positions.size(); ++i)
    if (scene_->movers[i].radius > 0.0 && scene_->movers[i].height > 0.0)
      movers.push_back(cylinderSolid(scene_->movers[i].name, moving_positions[i], scene_->movers[i].radius,
                                     scene_->movers[i].height));
  std::vector<const Solid*> solids;
  for (const Solid& s : scene_->solids) solids.push_back(&s);
  for (const Solid& s : movers) solids.push_back(&s);
  std::vector<Candidate> candidates;
  for (const Solid* s : solids) solidEdges(*s, view.c, params_.crease_min_grey, candidates);
  groundEdges(*scene_, candidates);
  const EdgeSampler sampler(*scene_, params_, view, frame, solids);
  std::vector<TrueEdge> out;
  for (const Candidate& c : candidates) sampler.runs(c, min_length_px, out);
  return out;
}

cv::Mat averageDown(const cv::Mat& image, int width, int height) {
  cv::Mat out;
  cv::resize(image, out, cv::Size(width, height), 0.0, 0.0, cv::INTER_AREA);
  return out;
}

cv::Mat averageDownDepth(const cv::Mat& depth, int width, int height) {
  CV_Assert(depth.type() == CV_32FC1 && width > 0 && height > 0);
  cv::Mat out(height, width, CV_32FC1);
  const double sx = static_cast<double>(depth.cols) / width, sy = static_cast<double>(depth.rows) / height;
  for (int v = 0; v < height; ++v) {
    const int y = std::min(depth.rows - 1, static_cast<int>((v + 0.5) * sy));
    for (int u = 0; u < width; ++u)
      out.at<float>(v, u) = depth.at<float>(y, std::min(depth.cols - 1, static_cast<int>((u + 0.5) * sx)));
  }
  return out;
}

}  // namespace drv
}  // namespace aura
