#include "analysis/triangle_tree.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>

namespace meshspline::analysis {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Aabb = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 point(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

}  // namespace

struct TriangleTree::Tree {
  Triangles triangles;
  Aabb aabb;
};

TriangleTree::TriangleTree(const std::vector<Triangle>& triangles) : tree_(new Tree) {
  for (const Triangle& t : triangles)
    tree_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  tree_->aabb.insert(tree_->triangles.begin(), tree_->triangles.end());
  tree_->aabb.build();
  tree_->aabb.accelerate_distance_queries();
}

TriangleTree::~TriangleTree() = default;

double TriangleTree::distance(const Eigen::Vector3d& p) const {
  return std::sqrt(tree_->aabb.squared_distance(point(p)));
}

std::vector<Triangle> face_triangles(const PolygonSoup& mesh) {
  std::vector<Triangle> triangles;
  for (const std::vector<VertexId>& face : mesh.faces) {
    const auto at = [&](std::size_t k) { return mesh.positions[face[k % face.size()].index()]; };
    if (face.size() == 3) {
      triangles.push_back({at(0), at(1), at(2)});
      continue;
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < face.size(); ++k) centroid += at(k);
    centroid /= static_cast<double>(face.size());
    for (std::size_t k = 0; k < face.size(); ++k) triangles.push_back({centroid, at(k), at(k + 1)});
  }
  return triangles;
}

std::vector<Eigen::Vector3d> triangle_samples(const std::vector<Triangle>& triangles, int n) {
  std::vector<Eigen::Vector3d> points;
  for (const Triangle& t : triangles) {
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j)
        points.push_back(t[0] + (double(i) / n) * (t[1] - t[0]) + (double(j) / n) * (t[2] - t[0]));
    }
  }
  return points;
}

}  // namespace meshspline::analysis
