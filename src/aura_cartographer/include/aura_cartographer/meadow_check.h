// The invariants of a meadow map (digest §1.3, §9 scenario 1-3), checked after a build: used
// by the tests on every shipped and random map, and by `./aura meadows --check`.
#pragma once

#include "aura_cartographer/meadow_builder.h"

#include <string>
#include <vector>

namespace aura {
namespace ltm {

struct CheckOptions {
  double area_tolerance = 1e-6;       // relative: |sum of meadow areas - free area| / free area
  double overlap_tolerance = 1e-6;    // m^2 of overlap allowed between two meadows
  double clearance_tolerance = 1e-6;  // m: meadows keep d - this from every original edge
  bool check_clearance = true;        // off for chop with chop_distance < d (A1)
};

// Every violated invariant, one line each ("meadow 4: not convex at vertex 2 ..."); empty = OK.
std::vector<std::string> checkMeadowMap(const MapFile& map, const MeadowMapData& m,
                                        const CheckOptions& opt = CheckOptions());

}  // namespace ltm
}  // namespace aura
