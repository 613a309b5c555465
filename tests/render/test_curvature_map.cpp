// Curvature maps against closed forms: every pixel of a paraboloid patch carries the
// curvature of the Monge patch z = (x^2 + y^2) / (2 r) at the pixel's own (x, y), and a
// sphere of radius r maps to one colour, of value 1/r.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "interpolated_patch.hpp"
#include "meshspline/differential_geometry.hpp"
#include "paraboloid.hpp"
#include "render/colour_map.hpp"
#include "render/render.hpp"

namespace meshspline::render {
namespace {

// Monge patch z = f(x, y) with f = rho^2 / (2 r), normal (-f_x, -f_y, 1) = S_u x S_v:
// K = f_xx f_yy / (1 + |grad f|^2)^2, and the surface of revolution's principal curvatures
// along the meridian f''/(1 + f'^2)^(3/2) and along the parallel f'/(rho (1 + f'^2)^(1/2)).
double closed_form(RenderMode mode, double x, double y) {
  const double w = 1.0 + (x * x + y * y) / (kRadius * kRadius);
  const double meridian = 1.0 / (kRadius * std::pow(w, 1.5));
  const double parallel = 1.0 / (kRadius * std::sqrt(w));
  switch (mode) {
    case RenderMode::gauss:
      return 1.0 / (kRadius * kRadius * w * w);
    case RenderMode::mean:
      return 0.5 * (meridian + parallel);
    case RenderMode::max:
      return parallel;
    case RenderMode::min:
      return meridian;
    default:
      return std::nan("");
  }
}

TEST(CurvatureMap, ParaboloidPixelsCarryTheClosedFormAtTheirOwnPoint) {
  const PatchSet set = paraboloid();
  for (RenderMode mode : {RenderMode::gauss, RenderMode::mean, RenderMode::max, RenderMode::min}) {
    RenderOptions options;
    options.mode = mode;
    options.view = parse_view("z");
    options.width = 240;
    options.height = 160;
    const Rendering r = render(set, options);
    int covered = 0;
    double worst = 0.0, worst_position = 0.0;
    double low = 1e300, high = -1e300;
    std::vector<double> values;
    for (int y = 0; y < r.fragments.height; ++y) {
      for (int x = 0; x < r.fragments.width; ++x) {
        const Fragment& f = r.fragments.at(x, y);
        if (f.patch < 0) continue;
        ++covered;
        // Looking down Z the pixel centre is the model point (u, v, .) itself (x = u, y = v).
        const Eigen::Vector3d centre =
            r.camera.centre +
            ((x + 0.5) - r.camera.pixel_centre.x()) / r.camera.pixels_per_unit * r.camera.right -
            ((y + 0.5) - r.camera.pixel_centre.y()) / r.camera.pixels_per_unit * r.camera.up;
        worst_position =
            std::max(worst_position, std::hypot(centre.x() - f.u, centre.y() - f.v) / kHalfWidth);
        const double value = r.field[static_cast<std::size_t>(y) * r.fragments.width + x];
        const double expected = closed_form(mode, centre.x(), centre.y());
        worst = std::max(worst, std::abs(value - expected) * kRadius);
        low = std::min(low, value);
        high = std::max(high, value);
        values.push_back(value);
        const double t = (value - r.range.low) / (r.range.high - r.range.low);
        ASSERT_EQ(r.image.at(x, y), colour_map(t)) << mode_name(mode) << " pixel " << x << "," << y;
      }
    }
    EXPECT_GT(covered, 100 * 100) << mode_name(mode);
    EXPECT_LT(worst_position, 1e-12) << mode_name(mode);
    EXPECT_LT(worst, 1e-9) << mode_name(mode) << ": curvature error times r";
    // The default range: the 2nd and 98th percentiles by nearest rank, clipping the rest.
    std::sort(values.begin(), values.end());
    const auto rank = [&](double percent) {
      return values[static_cast<std::size_t>(std::ceil(percent / 100 * values.size())) - 1];
    };
    EXPECT_EQ(r.range.low, rank(2));
    EXPECT_EQ(r.range.high, rank(98));
    const auto outside = std::count_if(values.begin(), values.end(), [&](double v) {
      return v < r.range.low || v > r.range.high;
    });
    EXPECT_EQ(r.clipped, static_cast<double>(outside) / values.size());
    EXPECT_GT(r.clipped, 0.02);
    EXPECT_LT(r.clipped, 0.05);
    // The apex value 1/r (1/r^2 for K) is the largest, the corners' the smallest.
    const double apex = mode == RenderMode::gauss ? 1.0 / (kRadius * kRadius) : 1.0 / kRadius;
    EXPECT_NEAR(high, apex, 1e-3 * apex) << mode_name(mode);
    EXPECT_NEAR(low, closed_form(mode, kHalfWidth, kHalfWidth), 1e-2 * apex) << mode_name(mode);
  }
}

// The sphere of radius r as six patches over the faces of a cube, each the radial projection
// of its face interpolated by a degree-5 spline with 16 x 16 spans; outward normals (S_u x S_v),
// so H = k1 = k2 = -1/r and K = 1/r^2 up to the interpolation error, which the sampling below
// measures independently of the picture.
PatchSet sphere(double r) {
  PatchSet set;
  set.method = "sphere";
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d e = sign * Eigen::Vector3d::Unit(axis);
      const Eigen::Vector3d a = Eigen::Vector3d::Unit((axis + 1) % 3);
      const Eigen::Vector3d b = sign * Eigen::Vector3d::Unit((axis + 2) % 3);
      const auto on_sphere = [&](double s, double t) -> Eigen::Vector3d {
        return r * (e + s * a + t * b).normalized();
      };
      set.patches.push_back({interpolated_patch(on_sphere, 5, 16, -1, 1, -1, 1),
                             FaceId(set.patches.size()),
                             {},
                             {},
                             {}});
    }
  }
  return set;
}

TEST(CurvatureMap, SphereIsOneColourOfValueOneOverR) {
  constexpr double r = 2.0;
  const PatchSet set = sphere(r);
  double deviation = 0.0;  // largest |k_i + 1/r| r on a 21 x 21 grid per patch
  for (const Patch& p : set.patches) {
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; j <= 20; ++j) {
        const auto k = principal_curvatures(surface_jet(p.surface, -1 + i / 10.0, -1 + j / 10.0));
        ASSERT_TRUE(k);
        deviation = std::max({deviation, std::abs(k->k1 * r + 1), std::abs(k->k2 * r + 1)});
      }
    }
  }
  std::printf("sphere r = %g: principal curvatures within %.2e / r of -1/r (sampled)\n", r,
              deviation);
  ASSERT_LT(deviation, 1e-3);
  const double bound = 2.0 * deviation / r;  // the grid misses the extremes by less than that
  for (RenderMode mode : {RenderMode::mean, RenderMode::max, RenderMode::min}) {
    RenderOptions options;
    options.mode = mode;
    options.width = 320;
    options.height = 240;
    const Rendering picture = render(set, options);
    std::printf("%s: colour bar %.6f .. %.6f\n", mode_name(mode), picture.range.low,
                picture.range.high);
    EXPECT_NEAR(picture.range.low, -1.0 / r, bound) << mode_name(mode);
    EXPECT_NEAR(picture.range.high, -1.0 / r, bound) << mode_name(mode);
    // On a colour bar from -2/r to 0 every pixel has the colour of the middle, -1/r, up to one
    // level of rounding.
    options.range = ColourRange{-2.0 / r, 0.0};
    const Rendering fixed = render(set, options);
    const Rgb middle = colour_map(0.5);
    int covered = 0;
    for (int y = 0; y < fixed.fragments.height; ++y) {
      for (int x = 0; x < fixed.fragments.width; ++x) {
        if (fixed.fragments.at(x, y).patch < 0) continue;
        ++covered;
        const Rgb c = fixed.image.at(x, y);
        for (int k = 0; k < 3; ++k) ASSERT_LE(std::abs(c[k] - middle[k]), 1) << x << "," << y;
      }
    }
    EXPECT_GT(covered, 10000);
  }
}

}  // namespace
}  // namespace meshspline::render
