// The Clough-Tocher builders on scattered points decoded from the input: up to 48 points with
// coordinates on a coarse integer grid (so that coincident, collinear and cocircular sites are
// common) times a scale the input picks, as a height field (Delaunay or the data-dependent
// swaps) or a surface. Beyond the common oracle: a built height field interpolates its points.
#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cmath>
#include <vector>

#include "fuzz/fuzz_support.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_interpolant.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meshspline;
  using clough_tocher::TriangulationMethod;
  FuzzedDataProvider in(data, size);
  constexpr std::array<double, 5> kScales = {1e-9, 1e-3, 1.0, 1e3, 1e12};
  const double scale = kScales[in.ConsumeIntegralInRange<std::size_t>(0, kScales.size() - 1)];
  const bool surface = in.ConsumeBool();
  const TriangulationMethod method =
      in.ConsumeBool() ? TriangulationMethod::kDelaunay : TriangulationMethod::kDataDependent;
  std::vector<Eigen::Vector3d> points;
  while (points.size() < 48 && in.remaining_bytes() >= 3) {
    points.emplace_back(scale * in.ConsumeIntegralInRange<int>(-8, 8),
                        scale * in.ConsumeIntegralInRange<int>(-8, 8),
                        scale * in.ConsumeIntegralInRange<int>(-8, 8));
  }
  fuzz::refusals_allowed([&] {
    if (surface) {
      clough_tocher::build_surface(points, method);
      return;
    }
    const auto built = clough_tocher::build_height_field(points, method);
    const auto& field = built.interpolant;
    for (std::size_t t = 0; t < field.triangles().size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const double value = field.value(t, Eigen::Vector3d::Unit(k));
        const double site = points[static_cast<std::size_t>(field.triangles()[t][k])].z();
        fuzz::expect(
            std::isfinite(value) && field.gradient(t, Eigen::Vector3d::Unit(k)).allFinite(),
            "a value or gradient at a site is not finite");
        fuzz::expect(std::abs(value - site) <= 1e-9 * 16 * scale, "the height field misses a site");
      }
    }
  });
  return 0;
}
