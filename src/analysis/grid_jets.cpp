#include "analysis/grid_jets.hpp"

#include "spline/grid_partials.hpp"

namespace meshspline::analysis {

using Eigen::Vector3d;

std::vector<SurfaceJet> grid_jets(const BSplineSurface& s, std::span<const double> us,
                                  std::span<const double> vs) {
  const std::size_t n = us.size() * vs.size();
  std::array<std::vector<Vector3d>, 6> partials;
  spline::GridPartials out;
  for (int p = 0; p < 6; ++p) {
    partials[p].resize(n);
    out[p] = partials[p].data();
  }
  spline::grid_partials(s, us, vs, 2, out);
  std::vector<SurfaceJet> jets(n);
  for (std::size_t b = 0; b < us.size(); ++b) {
    for (std::size_t a = 0; a < vs.size(); ++a) {
      const std::size_t at = b * vs.size() + a;
      jets[a * us.size() + b] = {partials[0][at], partials[1][at], partials[2][at],
                                 partials[3][at], partials[4][at], partials[5][at]};
    }
  }
  return jets;
}

}  // namespace meshspline::analysis
