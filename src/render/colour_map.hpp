#pragma once
// The fixed colour map of curvature pictures: blue (low) - cyan - green - yellow - red (high),
// piecewise linear in t.
#include "render/image.hpp"

namespace meshspline::render {

// t is clamped to [0, 1].
Rgb colour_map(double t);

}  // namespace meshspline::render
