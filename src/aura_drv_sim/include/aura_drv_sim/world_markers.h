// rviz markers of a world file: walls and obstacles as prisms of their height, terrain regions
// as tinted floor, unmodeled obstacles (not in the map) in orange, moving obstacles, the goal.
#pragma once

#include <aura_cartographer/map_file.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace aura {
namespace drv {

// The static part, latched once (frame `map`).
visualization_msgs::MarkerArray worldMarkers(const ltm::WorldFile& world, const std::string& frame);
// The moving obstacles at their current positions.
visualization_msgs::MarkerArray movingMarkers(const ltm::WorldFile& world, const std::vector<Eigen::Vector2d>& at,
                                              const std::string& frame);

}  // namespace drv
}  // namespace aura
