#include "render/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

}  // namespace meshspline::render
