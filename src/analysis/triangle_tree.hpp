#pragma once
// Closest-point distances to a set of triangles (CGAL's AABB tree), for the Hausdorff distance
// between a surface and the input mesh.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <span>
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
  // The closest point of the triangles.
  Eigen::Vector3d closest_point(const Eigen::Vector3d& point) const;
  // The same, the search starting from hint (a point of a triangle
  // near the answer, such as the previous answer of a nearby query).
  Eigen::Vector3d closest_point(const Eigen::Vector3d& point, const Eigen::Vector3d& hint) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

double distance(const Triangle& triangle, const Eigen::Vector3d& point);

// The largest distance of the points from the tree's triangles, the same as querying every point
// but querying only those whose distance to `near` (some of the tree's triangles, possibly none)
// exceeds the largest found so far, farthest from `near` first.
double largest_distance(const TriangleTree& tree, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Triangle>& near);

// The faces of the soup, each a fan of triangles from its centroid (a triangle as it is).
std::vector<std::vector<Triangle>> face_triangles(const PolygonSoup& mesh);

// Points a + (i / n)(b - a) + (j / n)(c - a) for i + j <= n on every triangle.
std::vector<Eigen::Vector3d> triangle_samples(const std::vector<Triangle>& triangles, int n);

}  // namespace meshspline::analysis
