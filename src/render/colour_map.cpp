#include "render/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace meshspline::render {

Rgb colour_map(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kAnchors = {
      {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double s = t * (kAnchors.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(s), kAnchors.size() - 2);
  const double w = s - static_cast<double>(k);
  Rgb c;
  for (int i = 0; i < 3; ++i) {
    c[i] =
        static_cast<std::uint8_t>(std::lround((1 - w) * kAnchors[k][i] + w * kAnchors[k + 1][i]));
  }
  return c;
}

ColourRange robust_range(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return {0.0, 0.0};
  const auto at = [&](double percent) {
    const auto rank =
        static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(values.size())));
    const std::size_t k = std::clamp<std::size_t>(rank, 1, values.size()) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
  };
  return {at(kRangeLowPercentile), at(kRangeHighPercentile)};
}

double clipped_share(const std::vector<double>& values, const ColourRange& range) {
  std::size_t finite = 0, outside = 0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    ++finite;
    if (v < range.low || v > range.high) ++outside;
  }
  return finite == 0 ? 0.0 : static_cast<double>(outside) / static_cast<double>(finite);
}

}  // namespace meshspline::render
