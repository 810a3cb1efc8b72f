// aura_field: the combined velocity field of a set of motor schemas over an area, like the
// Ch. V figures (Figs. 47-50), and optionally the path a point robot takes through it
// (p += V each 1 s step at 1 unit/s, the Ch. V simulator, L2360). Writes JSON for
// tools/plot_field.py (`./aura field CONFIG --out field.png`).
//   aura_field CONFIG.yaml --json OUT.json
// Exit status: 0 written; 1 the config was refused (the reason names the file, entry and field);
// 2 bad command line.
#include "aura_schema_manager/schemas.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace aura::schema;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Si {
  std::string type;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();  // goal / centre / path ends
  double gain = 1.0, radius = 0, sphere = 0, width = 0, off_gain = 0, heading = 0, certainty = 1, threshold = 0.5;
  std::shared_ptr<Noise> noise;
};

struct Config {
  std::string title, units = "units";
  double x0 = 0, x1 = 64, y0 = 0, y1 = 64, step = 2, vmax = 2.0;
  std::vector<Si> sis;
  bool trajectory = false;
  Vec2 start = Vec2::Zero();
  int steps = 200;
  double arrive = 0.5;
};

Config load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": not readable YAML: " + e.what());
  }
  auto where = [&](const std::string& what) { return path + ": " + what; };
  auto num = [&](const YAML::Node& n, const std::string& key, const std::string& ctx, double def, bool required) {
    if (!n[key]) {
      if (required) throw ConfigError(where(ctx + ": missing '" + key + "'"));
      return def;
    }
    try {
      const double v = n[key].as<double>();
      if (!std::isfinite(v)) throw ConfigError(where(ctx + ": '" + key + "' must be a finite number"));
      return v;
    } catch (const YAML::Exception&) {
      throw ConfigError(where(ctx + ": '" + key + "' must be a number"));
    }
  };
  auto point = [&](const YAML::Node& n, const std::string& key, const std::string& ctx) {
    if (!n[key] || !n[key].IsSequence() || n[key].size() != 2) throw ConfigError(where(ctx + ": '" + key + "' must be [x, y]"));
    try {
      return Vec2(n[key][0].as<double>(), n[key][1].as<double>());
    } catch (const YAML::Exception&) {
      throw ConfigError(where(ctx + ": '" + key + "' must be two numbers"));
    }
  };
  Config c;
  if (root["title"]) c.title = root["title"].as<std::string>();
  if (root["units"]) c.units = root["units"].as<std::string>();
  if (c.units != "units" && c.units != "feet" && c.units != "meters")
    throw ConfigError(where("units: '" + c.units + "' is none of units, feet, meters"));
  const YAML::Node area = root["area"];
  if (!area) throw ConfigError(where("missing 'area' ({x: [min, max], y: [min, max], step: s})"));
  const Vec2 xr = point(area, "x", "area"), yr = point(area, "y", "area");
  c.x0 = xr.x();
  c.x1 = xr.y();
  c.y0 = yr.x();
  c.y1 = yr.y();
  c.step = num(area, "step", "area", 2.0, false);
  if (!(c.x1 > c.x0) || !(c.y1 > c.y0) || !(c.step > 0)) throw ConfigError(where("area: need min < max and step > 0"));
  if ((c.x1 - c.x0) / c.step * (c.y1 - c.y0) / c.step > 1e6) throw ConfigError(where("area: more than a million arrows"));
  c.vmax = num(root, "v_max_norm", "v_max_norm", 2.0, false);
  const YAML::Node list = root["schemas"];
  if (!list || !list.IsSequence() || list.size() == 0) throw ConfigError(where("'schemas' must be a non-empty list"));
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string ctx = "schemas[" + std::to_string(i) + "]";
    if (!n["type"]) throw ConfigError(where(ctx + ": missing 'type'"));
    Si s;
    s.type = n["type"].as<std::string>();
    s.gain = num(n, "gain", ctx, 1.0, false);
    if (s.type == "move_to_goal") {
      s.a = point(n, "goal", ctx);
    } else if (s.type == "move_ahead") {
      s.heading = num(n, "heading_deg", ctx, 0, true) * kPi / 180;
    } else if (s.type == "avoid_static_obstacle") {
      s.a = point(n, "centre", ctx);
      s.radius = num(n, "radius", ctx, 0, true);
      s.sphere = num(n, "sphere", ctx, 0, true);
      s.certainty = num(n, "certainty", ctx, 1.0, false);
      s.threshold = num(n, "threshold", ctx, 0.5, false);
      if (!(s.sphere > s.radius) || s.radius < 0) throw ConfigError(where(ctx + ": need 0 <= radius < sphere"));
    } else if (s.type == "stay_on_path") {
      s.a = point(n, "from", ctx);
      s.b = point(n, "to", ctx);
      s.width = num(n, "width", ctx, 0, true);
      s.off_gain = num(n, "off_path_gain", ctx, 2.0, false);
      if (!(s.width > 0)) throw ConfigError(where(ctx + ": 'width' must be > 0"));
    } else if (s.type == "noise") {
      s.noise = std::make_shared<Noise>(s.gain, static_cast<int>(num(n, "persistence", ctx, 5, false)), num(n, "jitter", ctx, 0, false),
                                        static_cast<uint32_t>(num(n, "seed", ctx, 1, false)));
    } else {
      throw ConfigError(where(ctx + ": unknown type '" + s.type +
                              "' (move_to_goal, move_ahead, avoid_static_obstacle, stay_on_path, noise)"));
    }
    c.sis.push_back(s);
  }
  if (const YAML::Node t = root["trajectory"]) {
    c.trajectory = true;
    c.start = point(t, "start", "trajectory");
    c.steps = static_cast<int>(num(t, "steps", "trajectory", 200, false));
    c.arrive = num(t, "arrive", "trajectory", 0.5, false);
  }
  return c;
}

// The SIs' outputs at p; noise only when `with_noise` (it has no field, only a path).
std::vector<Output> outputs(Config& c, const Vec2& p, bool with_noise) {
  std::vector<Output> out;
  for (Si& s : c.sis) {
    if (s.type == "move_to_goal") out.push_back(moveToGoal(p, s.a, s.gain, 0.0));
    else if (s.type == "move_ahead") out.push_back(moveAhead(s.heading, s.gain));
    else if (s.type == "avoid_static_obstacle") {
      const double S = certaintySphere(s.certainty, s.radius, s.sphere, s.threshold);
      if (S > 0) out.push_back(avoidStaticObstacle(p, s.a, s.radius, S, s.gain));
    } else if (s.type == "stay_on_path") out.push_back(stayOnPath(p, s.a, s.b, s.width, s.gain, s.off_gain));
    else if (s.type == "noise" && with_noise) out.push_back(s.noise->step());
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string cfg, json;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) json = argv[++i];
    else if (!a.empty() && a[0] != '-' && cfg.empty()) cfg = a;
    else {
      std::cerr << "usage: aura_field CONFIG.yaml --json OUT.json\n";
      return 2;
    }
  }
  if (cfg.empty() || json.empty()) {
    std::cerr << "usage: aura_field CONFIG.yaml --json OUT.json\n";
    return 2;
  }
  Config c;
  try {
    c = load(cfg);
  } catch (const ConfigError& e) {
    std::cerr << "aura field: " << e.what() << "\n";
    return 1;
  }
  std::ofstream o(json);
  if (!o) {
    std::cerr << "aura field: cannot write " << json << "\n";
    return 2;
  }
  o << std::setprecision(8) << "{\"title\": \"";
  for (char ch : c.title) o << (ch == '"' || ch == '\\' ? '\'' : ch);
  o << "\", \"units\": \"" << c.units << "\", \"v_max_norm\": " << c.vmax << ", \"area\": [" << c.x0 << ", " << c.x1 << ", "
    << c.y0 << ", " << c.y1 << "],\n \"arrows\": [";
  bool first = true;
  for (double y = c.y0; y <= c.y1 + 1e-9; y += c.step)
    for (double x = c.x0; x <= c.x1 + 1e-9; x += c.step) {
      const Sum s = combine(outputs(c, Vec2(x, y), false), c.vmax);
      o << (first ? "" : ", ") << "[" << x << ", " << y << ", " << s.v.x() << ", " << s.v.y() << ", " << (s.infinite ? 1 : 0) << "]";
      first = false;
    }
  o << "],\n \"obstacles\": [";
  first = true;
  for (const Si& s : c.sis)
    if (s.type == "avoid_static_obstacle") {
      o << (first ? "" : ", ") << "[" << s.a.x() << ", " << s.a.y() << ", " << s.radius << ", "
        << certaintySphere(s.certainty, s.radius, s.sphere, s.threshold) << "]";
      first = false;
    }
  o << "], \"paths\": [";
  first = true;
  for (const Si& s : c.sis)
    if (s.type == "stay_on_path") {
      o << (first ? "" : ", ") << "[" << s.a.x() << ", " << s.a.y() << ", " << s.b.x() << ", " << s.b.y() << ", " << s.width << "]";
      first = false;
    }
  o << "], \"goals\": [";
  first = true;
  for (const Si& s : c.sis)
    if (s.type == "move_to_goal") {
      o << (first ? "" : ", ") << "[" << s.a.x() << ", " << s.a.y() << "]";
      first = false;
    }
  o << "], \"schemas\": [";
  for (size_t i = 0; i < c.sis.size(); ++i) o << (i ? ", " : "") << "\"" << c.sis[i].type << "\"";
  o << "],\n \"trajectory\": [";
  if (c.trajectory) {
    Vec2 p = c.start;
    o << "[" << p.x() << ", " << p.y() << "]";
    for (int k = 0; k < c.steps; ++k) {
      const auto outs = outputs(c, p, true);
      bool done = false;
      for (const Si& s : c.sis)
        if (s.type == "move_to_goal" && (p - s.a).norm() <= c.arrive) done = true;
      if (done) break;
      p += combine(outs, c.vmax).v;
      o << ", [" << p.x() << ", " << p.y() << "]";
    }
  }
  o << "]}\n";
  std::cout << "field of " << c.sis.size() << " schema instantiations written to " << json << "\n";
  return 0;
}
