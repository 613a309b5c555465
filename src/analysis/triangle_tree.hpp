#pragma once
// Closest-point distances to a set of triangles (CGAL's AABB tree), for the Hausdorff distance
// between a surface and the input mesh.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::analysis {

using Triangle = std::array<Eigen::Vector3d, 3>;

class TriangleTree {
 public:
  explicit TriangleTree(const std::vector<Triangle>& triangles);  // at least one
  ~TriangleTree();
  TriangleTree(const TriangleTree&) = delete;
  TriangleTree& operator=(const TriangleTree&) = delete;

  // Safe to call from several threads at once.
  double distance(const Eigen::Vector3d& point) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

// The faces of the soup, each a fan of triangles from its centroid (a triangle as it is).
std::vector<Triangle> face_triangles(const PolygonSoup& mesh);

// Points a + (i / n)(b - a) + (j / n)(c - a) for i + j <= n on every triangle.
std::vector<Eigen::Vector3d> triangle_samples(const std::vector<Triangle>& triangles, int n);

}  // namespace meshspline::analysis
