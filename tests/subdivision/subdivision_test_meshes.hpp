#pragma once
// Small meshes built by hand for the subdivision tests.
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "meshspline/mesh.hpp"

namespace meshspline::test {

inline PolyMesh make_mesh(std::vector<Eigen::Vector3d> positions,
                          const std::vector<std::vector<int>>& faces) {
  PolygonSoup soup;
  soup.positions = std::move(positions);
  for (const std::vector<int>& face : faces) {
    std::vector<VertexId>& corners = soup.faces.emplace_back();
    for (int v : face) corners.push_back(VertexId(v));
  }
  return PolyMesh(soup);
}

// The cube [-1, 1]^3: vertex x + 2 y + 4 z for the coordinates (x, y, z) in {0, 1} -> {-1, 1}.
inline std::vector<Eigen::Vector3d> cube_positions() {
  std::vector<Eigen::Vector3d> positions;
  for (int v = 0; v < 8; ++v) positions.emplace_back(2 * (v & 1) - 1, (v & 2) - 1, (v & 4) / 2 - 1);
  return positions;
}

inline std::vector<std::vector<int>> cube_faces() {
  return {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
}

// An n x n vertex grid of unit spacing in x and y with heights z(i, j).
inline PolyMesh height_grid(int n, const std::function<double(int, int)>& z) {
  std::vector<Eigen::Vector3d> positions;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) positions.emplace_back(i, j, z(i, j));
  }
  std::vector<std::vector<int>> faces;
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      faces.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
    }
  }
  return make_mesh(std::move(positions), faces);
}

// A closed prism over a regular n-gon: face 0 the bottom, 1 the top, then n side quads.
inline PolyMesh prism(int n) {
  std::vector<Eigen::Vector3d> positions;
  for (double z : {-1.0, 1.0}) {
    for (int k = 0; k < n; ++k) {
      const double angle = 2 * std::numbers::pi * k / n;
      positions.emplace_back(std::cos(angle), std::sin(angle), z);
    }
  }
  std::vector<int> bottom;
  std::vector<int> top;
  for (int k = 0; k < n; ++k) {
    bottom.push_back(n - 1 - k);
    top.push_back(n + k);
  }
  std::vector<std::vector<int>> faces = {bottom, top};
  for (int k = 0; k < n; ++k) faces.push_back({k, (k + 1) % n, n + (k + 1) % n, n + k});
  return make_mesh(std::move(positions), faces);
}

}  // namespace meshspline::test
