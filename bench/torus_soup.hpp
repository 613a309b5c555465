#pragma once
// The n x m quad torus of the Coons and continuity benchmarks: major radius 2, minor radius 1,
// vertex (i, j) at angles 2 pi i / n around the axis and 2 pi j / m around the tube.
#include <cmath>
#include <numbers>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::bench {

inline PolygonSoup torus_soup(int n, int m) {
  PolygonSoup soup;
  const double R = 2.0, r = 1.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      soup.positions.emplace_back((R + r * std::cos(v)) * std::cos(u),
                                  (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  const auto id = [&](int i, int j) { return VertexId((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      soup.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return soup;
}

}  // namespace meshspline::bench
