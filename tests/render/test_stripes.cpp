// Zebra and reflection phases against closed forms: on the paraboloid seen from +Z (image up
// = +Y, towards the viewer = +Z) the unit normal at (x, y) is (-x/r, -y/r, 1) / |.|.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "paraboloid.hpp"
#include "render/render.hpp"

namespace meshspline::render {
namespace {

double closed_form_phase(RenderMode mode, double x, double y, int stripes) {
  const Eigen::Vector3d n = Eigen::Vector3d(-x / kRadius, -y / kRadius, 1.0).normalized();
  if (mode == RenderMode::zebra) return stripes * std::acos(n.y()) / std::numbers::pi;
  // The view ray (0, 0, -1) reflected: r = e - 2 (e.n) n.
  const Eigen::Vector3d e(0, 0, -1);
  const Eigen::Vector3d r = e - 2 * e.dot(n) * n;
  return stripes * std::atan2(r.y(), r.z()) / std::numbers::pi;
}

TEST(Stripes, PhaseOfEveryPixelIsTheClosedFormAtItsPoint) {
  const PatchSet set = paraboloid();
  for (RenderMode mode : {RenderMode::zebra, RenderMode::reflection}) {
    RenderOptions options;
    options.mode = mode;
    options.view = parse_view("z");
    options.width = 200;
    options.height = 200;
    options.stripes = 7;
    const Rendering r = render(set, options);
    ASSERT_LT((r.camera.up - Eigen::Vector3d::UnitY()).norm(), 1e-15);
    ASSERT_LT((r.camera.toward - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
    int covered = 0;
    double worst = 0.0;
    for (int y = 0; y < r.fragments.height; ++y) {
      for (int x = 0; x < r.fragments.width; ++x) {
        const Fragment& f = r.fragments.at(x, y);
        if (f.patch < 0) continue;
        ++covered;
        const double model_x =
            r.camera.centre.x() + (x + 0.5 - r.camera.pixel_centre.x()) / r.camera.pixels_per_unit;
        const double model_y =
            r.camera.centre.y() - (y + 0.5 - r.camera.pixel_centre.y()) / r.camera.pixels_per_unit;
        const double phase = r.field[static_cast<std::size_t>(y) * r.fragments.width + x];
        worst = std::max(worst, std::abs(phase - closed_form_phase(mode, model_x, model_y, 7)));
      }
    }
    EXPECT_GT(covered, 150 * 150) << mode_name(mode);
    EXPECT_LT(worst, 1e-9) << mode_name(mode);
  }
}

TEST(Stripes, SameBytesTwice) {
  RenderOptions options;
  options.mode = RenderMode::reflection;
  options.edges = true;
  const Rendering a = render(paraboloid(), options), b = render(paraboloid(), options);
  EXPECT_EQ(a.image.rgb, b.image.rgb);
}

}  // namespace
}  // namespace meshspline::render
