#include "aura_cartographer/terrain.h"

namespace aura {
namespace ltm {

std::optional<TerrainErrorStats> table3Stats(const std::string& terrain) {
  // Columns of Table 3 (L3130-3143), in the order of TerrainErrorStats.
  static const std::map<std::string, TerrainErrorStats> kTable3 = {
      {"tile", {0.042, 0.0084, 0.0028, 0.27, 0.12, 0.018, 0.006, 0.0013, 0.00013}},
      {"concrete", {0.044, 0.0084, 0.0019, 0.30, 0.14, 0.017, 0.003, 0.0014, 0.00029}},
      {"gravel", {0.038, 0.0084, 0.0017, 0.29, 0.14, 0.016, 0.003, 0.0014, 0.00014}},
      {"grass", {0.026, 0.0084, 0.0042, 0.28, 0.14, 0.016, 0.003, 0.0012, 0.00014}},
  };
  const std::string key = terrain == "parking" ? "concrete" : terrain;
  auto it = kTable3.find(key);
  if (it == kTable3.end()) return std::nullopt;
  return it->second;
}

const std::map<std::string, double>& defaultTraversability() {
  static const std::map<std::string, double> kDefaults = {
      {"concrete", 1.0}, {"parking", 1.0}, {"gravel", 1.2}, {"grass", 1.5}, {"tile", 1.0}};
  return kDefaults;
}

}  // namespace ltm
}  // namespace aura
