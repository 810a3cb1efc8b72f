// Terrain knowledge of long-term memory: traversability factors (L1860, L1890) and the
// odometric error statistics of Table 3 (L3126-3151), in the text's units (ft, deg).
#pragma once

#include <map>
#include <optional>
#include <string>

namespace aura {
namespace ltm {

// Table 3 row set for one terrain. Units are the dissertation's: ft per ft, ft, deg per ft,
// deg per deg, ft per deg (L3130-3143).
struct TerrainErrorStats {
  double mean_translational_error;  // ft/ft
  double mean_inertial_error;       // ft per move
  double translational_stddev;      // ft/ft
  double mean_drift;                // deg/ft
  double drift_stddev;              // deg/ft
  double mean_rotational_error;     // deg/deg
  double rotational_stddev;         // deg/deg
  double skitter;                   // ft/deg
  double skitter_stddev;            // ft/deg
};

// Table 3 for tile, concrete, gravel and (dry) grass. "parking" (the GRC parking lot, an asphalt
// surface the text does not measure) uses the concrete column: the closest hard surface.
// Returns nothing for a terrain the table does not cover.
std::optional<TerrainErrorStats> table3Stats(const std::string& terrain);

// Default traversability factors (L1890): concrete 1.0, parking 1.0, gravel 1.2, grass 1.5;
// tile 1.0 is not in the text (indoor floors are treated like concrete).
const std::map<std::string, double>& defaultTraversability();

}  // namespace ltm
}  // namespace aura
