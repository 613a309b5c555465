#pragma once
// What each pixel sees: the patch and its parameters (u, v) at the pixel centre, found by
// rasterizing a fine parameter grid of every patch with a depth buffer and interpolating
// (u, v) barycentrically inside each grid triangle, then moving (u, v) by Newton steps until
// the surface point projects onto the pixel centre. Normals and curvatures are then
// evaluated from the patch's own derivatives at that (u, v), not taken from the grid.
#include <limits>
#include <vector>

#include "meshspline/patch_set.hpp"
#include "render/camera.hpp"

namespace meshspline::render {

struct Fragment {
  int patch = -1;  // -1: background
  double u = 0.0;
  double v = 0.0;
  double depth = -std::numeric_limits<double>::infinity();
};

struct FragmentBuffer {
  int width = 0;
  int height = 0;
  std::vector<Fragment> fragments;  // row-major, row 0 at the top

  const Fragment& at(int x, int y) const {
    return fragments[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x)];
  }
};

// Grid cells of each patch are at most about `cell_pixels` pixels across on screen.
FragmentBuffer rasterize(const PatchSet& set, const Camera& camera, double cell_pixels = 2.0);

}  // namespace meshspline::render
