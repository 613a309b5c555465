#pragma once
// A flat 3 x 3 grid of unit quads in z = 0 as an input mesh, and a Bezier patch on every face
// with the centre one raised: a bump or a spike of known height (docs/measuring-smoothness.md,
// "Shape", known answers).
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "analysis/test_patches.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::testing {

inline PolygonSoup flat_grid_mesh() {
  PolygonSoup soup;
  for (int j = 0; j <= 3; ++j) {
    for (int i = 0; i <= 3; ++i) soup.positions.emplace_back(i, j, 0);
  }
  const auto id = [](int i, int j) { return VertexId(static_cast<std::size_t>(4 * j + i)); };
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i)
      soup.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  return soup;
}

// Bernstein polynomial B_k^n(t).
inline double bernstein(int n, int k, double t) {
  double binomial = 1;
  for (int i = 1; i <= k; ++i) binomial = binomial * (n - k + i) / i;
  return binomial * std::pow(t, k) * std::pow(1 - t, n - k);
}

// Degree-n Bezier patches on the faces of flat_grid_mesh, x along u and y along v, flat but for
// the centre face (4), whose middle control point (n / 2, n / 2) is raised by lift: its height at
// (1/2, 1/2) is lift B_{n/2}^n(1/2)^2. n even.
inline PatchSet raised_grid(int n, double lift) {
  PatchSet set;
  set.method = "test";
  const PolygonSoup mesh = flat_grid_mesh();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const double x0 = static_cast<double>(f % 3), y0 = static_cast<double>(f / 3);
    Net net(static_cast<std::size_t>(n + 1), std::vector<Eigen::Vector3d>(n + 1));
    for (int a = 0; a <= n; ++a) {
      for (int b = 0; b <= n; ++b)
        net[a][b] = Eigen::Vector3d(x0 + double(a) / n, y0 + double(b) / n,
                                    f == 4 && a == n / 2 && b == n / 2 ? lift : 0.0);
    }
    Patch patch = patch_of(bezier_patch(net));
    patch.face = FaceId(f);
    for (int k = 0; k < 4; ++k) patch.corners[k] = mesh.faces[f][k];
    set.patches.push_back(patch);
  }
  return set;
}

inline double raised_height(int n, double lift) {
  return lift * std::pow(bernstein(n, n / 2, 0.5), 2);
}

}  // namespace meshspline::testing
