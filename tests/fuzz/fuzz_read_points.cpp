// A point file (.xyz: x y z per line) as `build --method ct` reads it, then the Clough-Tocher
// height field through the points when there are few.
#include "fuzz/fuzz_support.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/scattered_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meshspline;
  const auto path = fuzz::input_file({data, size}, ".xyz");
  fuzz::refusals_allowed([&] {
    const clough_tocher::ScatteredPoints points = clough_tocher::read_scattered_points(path);
    if (points.points.size() <= 64)
      clough_tocher::build_height_field(points.points,
                                        clough_tocher::TriangulationMethod::kDelaunay);
  });
  return 0;
}
