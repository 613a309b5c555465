#pragma once
// The fixed colour map of curvature pictures: blue (low) - cyan - green - yellow - red (high),
// piecewise linear in t; and the range of values it spans by default.
#include <vector>

#include "render/image.hpp"

namespace meshspline::render {

// t is clamped to [0, 1].
Rgb colour_map(double t);

struct ColourRange {
  double low = 0.0;
  double high = 0.0;
};

// Percentiles of the finite values for the low and the high end of a colour bar.
inline constexpr double kRangeLowPercentile = 2.0;
inline constexpr double kRangeHighPercentile = 98.0;

// The kRangeLowPercentile..kRangeHighPercentile percentiles (nearest rank) of the finite
// values, so that a few spikes do not make the rest of a map one colour; {0, 0} without any.
ColourRange robust_range(std::vector<double> values);

// The share of the finite values outside the range, in [0, 1].
double clipped_share(const std::vector<double>& values, const ColourRange& range);

}  // namespace meshspline::render
