// The scene the DRV's camera sees, rendered in software: a z-buffered rasterizer of flat-shaded
// convex faces over an analytic ground (and optional ceiling) plane, through the project's one
// camera model (aura_perception/camera_model.h). ROS-free; Eigen and OpenCV only.
//
// Why no OpenGL: a run must repeat bit for bit (lockstep simulation), so the renderer holds no
// GL context and no threads, and the same inputs give the same bytes on every machine built with
// the same compiler; and it knows the scene, so it can also say which true edges are visible
// (the ground truth of the line finder's benchmarks).
//
// The image is monochrome, as HARV's digitizer was (L2964). The text digitizes 512 x 480 and
// averages to 256 x 256 before processing (L2888): render at 512 x 480 and call averageDown, or
// render directly through Intrinsics::scaled(256, 256).
//
// Beyond the text throughout: the text describes no scene model for its camera; grey levels,
// textures, lighting and noise here are chosen to give a plausible monochrome image in which a
// sidewalk's edge against grass, a building's corner and a lamppost are real image edges.
#pragma once

#include "aura_cartographer/map_file.h"
#include "aura_perception/camera_model.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aura {
namespace drv {

// How a terrain type looks: its mean grey level and a value-noise texture fixed in world
// coordinates, hashed from integer lattice cells (cell size and amplitude of the coarse octave; a
// finer octave of a third the cell and half the amplitude is added where the terrain raster can
// hold it). The texture is baked into the terrain raster at its cell centres and interpolated
// bilinearly; it fades out as a pixel's footprint on the ground outgrows the cell.
struct TerrainLook {
  double grey = 128.0;     // grey level 0..255
  double cell = 0.1;       // m
  double amplitude = 8.0;  // grey levels
};

struct RenderParams {
  RenderParams();

  // Ground.
  std::map<std::string, TerrainLook> terrain;  // by terrain type; defaults in the constructor
  TerrainLook unknown_terrain{128.0, 0.1, 8.0};
  double terrain_raster_cell = 0.05;           // m: the terrain-type and texture raster (5 m around
                                               // the border and regions; beyond, the default type)
  double horizon_distance = 300.0;             // m: ground this far (depth) is horizon grey
  double horizon_fade_start = 150.0;           // m: from here the ground fades toward it
  double horizon_grey = 172.0;
  double sky_grey_horizon = 200.0, sky_grey_zenith = 222.0;
  double ceiling_height = 0.0;                 // m above the floor; 0: no ceiling
  double ceiling_grey = 190.0;

  // Solids: albedo grey levels, shaded flat per face (Lambert: ambient + sun + a weak fill).
  double building_albedo = 160.0;   // map obstacles and border walls
  double border_wall_height = 2.44; // m: 8 ft, the hall of Table 2 (ceiling about 95-96 in)
  double border_wall_thickness = 0.1;
  double unmodeled_albedo = 120.0;
  double moving_albedo = 90.0;
  double lamppost_albedo = 60.0, pole_albedo = 45.0, door_frame_albedo = 30.0, other_landmark_albedo = 128.0;
  double default_landmark_radius = 0.15;  // m, lamppost / pole / other when the map gives none
  double default_landmark_height = 3.0;   // m, when the map gives none
  // m: a vertical_line's frame, a dark square post half proud of the wall, so that it still shows
  // when the wall is seen at a grazing angle down a hall.
  double door_frame_width = 0.1, door_frame_depth = 0.1;
  double path_stripe_width = 0.1;                          // m: a path_edge painted on the ground
  double path_stripe_grey = 205.0;
  double path_edge_on_boundary = 0.05;  // m: a path_edge this close to a region edge is that edge
  int cylinder_sides = 16;
  Eigen::Vector3d sun = Eigen::Vector3d(-0.383, -0.663, 0.643);  // towards the sun (normalized)
  Eigen::Vector3d fill = Eigen::Vector3d(0.813, 0.470, 0.342);   // towards the fill light
  double ambient = 0.5, sun_gain = 0.6, fill_gain = 0.15;

  double near_clip = 0.02;  // m along the optical axis

  // Per-frame exposure (gain ~ N(1, gain_sigma), offset ~ N(0, offset_sigma)) and pixel noise
  // (Gaussian), both drawn from the frame seed only.
  bool exposure_noise = true;
  double gain_sigma = 0.03, offset_sigma = 1.5;
  bool pixel_noise = true;
  double pixel_noise_sigma = 2.0;

  // visibleEdges: an edge point is visible when some pixel of the 3x3 block around its
  // projection sees no surface nearer than its depth less (abs + rel * depth).
  double edge_depth_tolerance_abs = 0.02;  // m
  double edge_depth_tolerance_rel = 0.01;
  double crease_min_grey = 2.0;  // two faces meeting at a corner differ by this to make an edge
};

struct Frame {
  cv::Mat image;  // CV_8UC1
  cv::Mat depth;  // CV_32FC1, m along the optical axis; +inf where nothing is (sky)
};

// The image segment of a true scene edge that is visible in a frame.
struct TrueEdge {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  // pixels
  // vertical_edge (a prism's corner), silhouette (a cylinder's side), base, top,
  // terrain_boundary, path_edge (a painted stripe's side), door_frame.
  std::string kind;
  std::string object;   // the obstacle, landmark, region or wall it belongs to
  double contrast = 0;  // mean |grey difference| across the segment, 2 px either side, in the frame
};

class SceneRenderer {
 public:
  explicit SceneRenderer(const ltm::WorldFile& world, const RenderParams& params = RenderParams());

  // The image and depth the camera sees. moving_positions[i] is where world.moving_obstacles[i]
  // stands (m, map frame); obstacles without a position are not drawn. The exposure change and
  // the pixel noise come from frame_seed alone (std::mt19937_64): the same arguments give the
  // same bytes. Holds no state between calls; safe to call from several threads.
  Frame render(const vision::PinholeCamera& camera, const std::vector<Eigen::Vector2d>& moving_positions,
               uint64_t frame_seed) const;

  // The visible image segments of the scene's true edges in `frame` (rendered by this renderer
  // through `camera` with the same moving positions), runs shorter than min_length_px dropped:
  // prism corners where a silhouette or a crease between differently shaded faces shows,
  // cylinder silhouettes, prism base and top lines, terrain region boundaries and painted
  // stripes (nearer than horizon_fade_start), door-frame strip sides. A point of an edge is
  // visible when the frame's depth does not put a surface in front of it and it is not inside
  // another solid.
  std::vector<TrueEdge> visibleEdges(const vision::PinholeCamera& camera, const Frame& frame,
                                     const std::vector<Eigen::Vector2d>& moving_positions,
                                     double min_length_px) const;

  const RenderParams& params() const { return params_; }

  struct Scene;  // the world as faces, solids and a terrain raster (scene_renderer.cpp)

  // How the scene is built, beyond the map: lamppost, pole and any other landmark class stand
  // as cylinders; a small obstacle (all within 0.5 m) holding such a landmark's position is drawn
  // as that cylinder only. building_corner adds nothing; a path_edge adds a painted stripe unless
  // it lies along a region's edge or a solid's base, which is the visible line already. Heights
  // are cut at the ceiling when there is one.

 private:
  RenderParams params_;
  std::shared_ptr<const Scene> scene_;
};

// The 512 x 480 digitized frame averaged to the processed resolution (L2888): area averaging.
cv::Mat averageDown(const cv::Mat& image, int width, int height);
// The depth counterpart: the depth of the source pixel under each target pixel's centre.
cv::Mat averageDownDepth(const cv::Mat& depth, int width, int height);

}  // namespace drv
}  // namespace aura
