#pragma once
// Shape-interrogation pictures of a PatchSet, drawn from the patches themselves: every pixel
// carries (patch, u, v) from the rasterizer and its normal and curvatures are evaluated from
// the patch's analytic derivatives there (docs/render.md).
//
//   shaded      Lambert shading from a light above-left of the viewer.
//   zebra       stripes of the angle between the normal and the image's up axis: phase
//               stripes * angle / pi, black where floor(phase) is odd.
//   reflection  reflection lines: the view ray reflected at the surface, against parallel light
//               lines at infinity along the image's x axis; phase stripes * theta / pi, theta
//               the angle of the reflected ray about that axis.
//   gauss, mean, max, min  K, H, k1, k2 (differential_geometry.hpp sign convention: positive
//               where the surface bends towards S_u x S_v) on a fixed colour map, with a colour
//               bar and its numeric range.
#include <optional>
#include <string>
#include <vector>

#include "meshspline/patch_set.hpp"
#include "render/camera.hpp"
#include "render/colour_map.hpp"
#include "render/fragment_buffer.hpp"
#include "render/image.hpp"

namespace meshspline::render {

enum class RenderMode { shaded, zebra, reflection, gauss, mean, max, min };

// Throws InputError for a name not in the list above.
RenderMode parse_render_mode(const std::string& name);
const char* mode_name(RenderMode mode);
bool is_curvature_map(RenderMode mode);

struct RenderOptions {
  RenderMode mode = RenderMode::shaded;
  ViewDirection view;
  int width = 800;
  int height = 600;
  int stripes = 12;                  // zebra, reflection: stripes per pi radians
  bool edges = false;                // draw patch boundaries
  std::optional<ColourRange> range;  // curvature maps; default: robust_range of the picture's
};

struct Rendering {
  Image image;
  Camera camera;
  FragmentBuffer fragments;
  // Per pixel, row-major: the stripe phase (zebra, reflection), the curvature (maps) or the
  // shading intensity (shaded); NaN on the background and where the normal is undefined.
  std::vector<double> field;
  ColourRange range;     // curvature maps: the range of the colour bar
  double clipped = 0.0;  // curvature maps: the share of the picture's values outside it
};

// Throws InputError for an empty set, a picture smaller than 16 x 16 or larger than
// 8192 x 8192 pixels, fewer than 1 or more than 1000 stripes, or an empty range.
Rendering render(const PatchSet& set, const RenderOptions& options);

// Width in pixels kept free on the right for the colour bar of curvature maps.
int colour_bar_width(int width);

}  // namespace meshspline::render
