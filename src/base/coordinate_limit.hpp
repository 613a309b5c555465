#pragma once
// The largest coordinate magnitude an input may have: the squares of differences of coordinates
// up to this size (distances, areas, the fits' moments) stay finite. Readers refuse larger ones.
namespace meshspline::base {

inline constexpr double kLargestCoordinate = 1e150;

}  // namespace meshspline::base
