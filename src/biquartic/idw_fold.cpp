#include "biquartic/idw_fold.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>

namespace meshspline::biquartic {
namespace {

// The Coons interpolant of the side normals (on a side it is that side's IDW normal).
Eigen::Vector3d expected_normal(const IdwSides& s, double u, double v) {
  const auto side = [](const IdwEdge& e, double t) { return edge_normal(e, t).value; };
  const Eigen::Vector3d ruled = (1 - v) * side(s.south, u) + v * side(s.north, u) +
                                (1 - u) * side(s.west, v) + u * side(s.east, v);
  const Eigen::Vector3d bilinear = (1 - u) * (1 - v) * s.south.n0 + u * (1 - v) * s.south.n1 +
                                   (1 - u) * v * s.north.n0 + u * v * s.north.n1;
  return ruled - bilinear;
}

}  // namespace

std::optional<PatchFold> find_idw_fold(const IdwPatch& patch, int n) {
  std::optional<PatchFold> worst;
  const auto sample = [&](double u, double v) {
    const IdwJet j = patch.jet(u, v);
    const Eigen::Vector3d normal = j.su.cross(j.sv);
    const Eigen::Vector3d expected = expected_normal(patch.sides(), u, v);
    const double length = normal.norm() * expected.norm();
    const double cosine = length > 0 ? normal.dot(expected) / length : 0.0;
    if (cosine <= 0 && (!worst || cosine < worst->cosine)) worst = PatchFold{u, v, cosine};
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) sample(static_cast<double>(i) / n, static_cast<double>(j) / n);
  constexpr std::array<double, 4> kDistances = {1e-9, 1e-6, 1e-3, 1e-2};
  for (const double cu : {0.0, 1.0})
    for (const double cv : {0.0, 1.0})
      for (int i = 1; i < n; ++i) {
        const double a = std::numbers::pi / 2 * i / n;
        for (const double r : kDistances)
          sample(cu + (cu == 0 ? 1 : -1) * r * std::cos(a),
                 cv + (cv == 0 ? 1 : -1) * r * std::sin(a));
      }
  return worst;
}

}  // namespace meshspline::biquartic
