// The floor as a camera sees it, painted on the CPU a row of pixels at a time beneath what OpenGL
// draws: the checker squares of kFloorTile_m on the world's grid within the floor's square, and
// the background beyond it and above the horizon. llvmpipe drew it as a textured quad at 4 ns a
// pixel, a third of a video frame's view. Along a row of pixels the floor point moves along a
// line, its coordinates ratios of linear functions of the pixel's column: the columns where a
// square's edge is crossed are solved for, and the runs between them filled.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "render/scene.h"

namespace amr {

// The floor's squares (greys 0.86 and 0.80, blue 2 % more) as the scene's light draws them: the
// ambient 0.2 + 0.38 and the directional 0.7 × 0.84 (its cosine to the floor's normal) scale them
// to 1.0 (clamped) and 0.93; the floor is flat and the light directional, so its shading is the
// same everywhere. The background: the picture where no floor is.
constexpr std::uint8_t kFloorLightRgb[3] = {255, 255, 255}, kFloorDarkRgb[3] = {238, 238, 243};
constexpr std::uint8_t kBackgroundRgb[3] = {237, 242, 250};

// The floor's square [lo, hi] of `scene`: centred on floor_centre_m, else on the waypoints'
// centre, whole squares of the world's grid (the pattern is the same wherever it is centred)
// reaching floor_extent_m or a little more.
struct FloorSquare {
  Eigen::Vector2d lo_m, hi_m;
};
FloorSquare floorSquare(const Scene& scene);

class FloorChecker {
 public:
  // `clip_from_world`: the camera's projection × view; a picture of width_px × height_px pixels.
  // A pixel shows the floor at its centre.
  FloorChecker(const Eigen::Matrix4d& clip_from_world, int width_px, int height_px,
               const FloorSquare& floor);
  // Row `y` (0 the bottom, as OpenGL's) as RGB: width_px × 3 bytes at `rgb`.
  void row(int y, std::uint8_t* rgb) const;

 private:
  int width_;
  // At pixel (x, y): q = a·x + b0 + by·y holds (floor x, floor y, 1)/w and the depth in normalised
  // device coordinates, w the clip coordinate (q[2] ≤ 0: behind the camera).
  Eigen::Vector4d a_, b0_, by_;
  bool sees_floor_ = true;  // false: the camera lies in the floor's plane
  Eigen::Vector2d lo_, hi_;
  int squares_;  // along each side
  int parity_;   // of the square at lo (counted on the world's grid from the origin)
};

}  // namespace amr
