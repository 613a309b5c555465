#include "analysis/triangle_tree.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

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

Eigen::Vector3d TriangleTree::closest_point(const Eigen::Vector3d& p) const {
  const Kernel::Point_3 q = tree_->aabb.closest_point(point(p));
  return {q.x(), q.y(), q.z()};
}

Eigen::Vector3d TriangleTree::closest_point(const Eigen::Vector3d& p,
                                            const Eigen::Vector3d& hint) const {
  const Kernel::Point_3 q = tree_->aabb.closest_point(point(p), point(hint));
  return {q.x(), q.y(), q.z()};
}

double distance(const Triangle& t, const Eigen::Vector3d& p) {
  return std::sqrt(
      CGAL::squared_distance(point(p), Kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]))));
}

double largest_distance(const TriangleTree& tree, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Triangle>& near) {
  std::vector<std::pair<double, std::size_t>> bounds;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double bound = std::numeric_limits<double>::infinity();
    for (const Triangle& t : near) bound = std::min(bound, distance(t, points[i]));
    bounds.emplace_back(bound, i);
  }
  std::sort(bounds.begin(), bounds.end(), std::greater<>());
  double largest = 0;
  for (const auto& [bound, i] : bounds) {
    if (bound <= largest) break;
    largest = std::max(largest, tree.distance(points[i]));
  }
  return largest;
}

std::vector<std::vector<Triangle>> face_triangles(const PolygonSoup& mesh) {
  std::vector<std::vector<Triangle>> faces;
  for (const std::vector<VertexId>& face : mesh.faces) {
    std::vector<Triangle>& triangles = faces.emplace_back();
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
  return faces;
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
