// The Expecter of Ch. VII §5.1 (L3315-3323, Figs. 76-78): from the spatial uncertainty map, a
// landmark's position and extent in LTM and the camera model, the image window that holds the
// landmark's projection from every pose the map allows ("to a known probability", L3317: the
// probability with which the map holds the robot). ROS-free.
//
// The text's worst-case rule (L3317-3319) takes the top of the window from the map point closest
// to the landmark, the bottom from the farthest (the feature above the camera), the sides from the
// cw / ccw heading limits applied at the map vertices, then enlarges the window for the perceptual
// algorithm (Fig. 77) and clips it to the image. Beyond the text: the bound is computed exactly
// rather than from those few poses, so it holds for any landmark height, camera pitch and a
// landmark partly behind the camera (see expecter.cpp).
#pragma once

#include "aura_perception/camera_model.h"
#include "aura_perception/spatial_uncertainty_map.h"

namespace aura {
namespace vision {

// What of the landmark must be inside the window. Map frame, metres.
struct LandmarkExtent {
  enum class Kind { kVertical, kGroundSegment };
  Kind kind = Kind::kVertical;
  // kVertical: a post, vertical line or building corner standing at `base` from bottom_z to top_z
  // above the ground, of `radius` (0 for a line or corner). Class I / II landmarks.
  Vec2 base = Vec2::Zero();
  double bottom_z = 0.0, top_z = 0.0;
  double radius = 0.0;
  // kGroundSegment: a line on the ground (z = 0) from a to b, e.g. a path edge. Class III.
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();

  static LandmarkExtent vertical(const Vec2& base, double bottom_z, double top_z, double radius = 0.0);
  static LandmarkExtent groundSegment(const Vec2& a, const Vec2& b);
};

struct ExpectedWindow {
  // The landmark can appear in the image from some pose of the map. When false the window and
  // the cut flags are meaningless (the likely_* fields still hold).
  bool visible = false;
  // A vertical landmark whose footprint meets the position polygon: the robot may stand next to
  // it facing any way, so the window is the whole image (the conservative answer; the map is too
  // coarse for the landmark to restrict the search).
  bool landmark_in_map = false;
  // The window, pixels (u right, v down, pixel centres at integers): [u0, u1] x [v0, v1], the
  // landmark's bound enlarged by the margin and clipped to the image [-0.5, width - 0.5] x
  // [-0.5, height - 0.5] (the area Intrinsics::inside accepts).
  double u0 = 0.0, v0 = 0.0, u1 = 0.0, v1 = 0.0;
  // The landmark's bound (before the margin) reaches past this image border: e.g. the top of a
  // Class I post cut off by the top of the image.
  bool cut_left = false, cut_top = false, cut_right = false, cut_bottom = false;
  // The landmark's two ends (vertical: bottom and top; segment: a and b, clipped to the part in
  // front of the camera) seen from the most likely pose (the map's centre and heading), pixels,
  // possibly outside the image; likely_in_front is false when none of it is in front from there.
  bool likely_in_front = false;
  Vec2 likely_a = Vec2::Zero(), likely_b = Vec2::Zero();

  double width() const { return visible ? u1 - u0 : 0.0; }
  double height() const { return visible ? v1 - v0 : 0.0; }
  double area() const { return width() * height(); }
  bool contains(double u, double v) const { return visible && u >= u0 && u <= u1 && v >= v0 && v <= v1; }
};

// The window where `lm` must appear from every pose of `sum` (every position in the polygon with
// every heading in the wedge), enlarged on each side by `margin_px` (the perceptual algorithm's
// need for context around the feature, Fig. 77: large for the FLF, small for the Moravec
// operator) and clipped to the image. Not visible when from no pose any part of the landmark is in
// front of the camera inside the image. An empty polygon stands for the centre alone; cw + ccw of
// 2 pi or more means any heading. A pure function, a few microseconds for a post and tens for a
// long path edge (the cost grows with the wedge, in 10 degree cells, and with the polygon's
// vertex count).
ExpectedWindow expect(const uncertainty::PoseRegion& sum, const LandmarkExtent& lm, const Intrinsics& k,
                      const CameraMount& mount, double margin_px);

}  // namespace vision
}  // namespace aura
