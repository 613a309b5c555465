#include "meshspline/clough_tocher_gradients.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointAndIndex = std::tuple<Kernel::Point_2, int>;
using Traits =
    CGAL::Search_traits_adapter<PointAndIndex, CGAL::Nth_of_tuple_property_map<0, PointAndIndex>,
                                CGAL::Search_traits_2<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;

constexpr int kNeighbours = 12;

// At most kNeighbours rows: fixed-capacity matrices, no allocation per site.
using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kNeighbours, 5>;
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kNeighbours, 1>;
using Solution = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;

// Weighted least squares for the first `unknowns` columns of rows; returns the solution
// if the system has full column rank.
bool solve(const Rows& rows, const Column& rhs, int unknowns, Solution& x) {
  const Eigen::ColPivHouseholderQR<Rows> qr(rows.leftCols(unknowns));
  if (qr.rank() < unknowns) return false;
  x = qr.solve(rhs);
  return true;
}

}  // namespace

std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values) {
  std::vector<PointAndIndex> points;
  points.reserve(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i)
    points.emplace_back(Kernel::Point_2(sites[i].x(), sites[i].y()), static_cast<int>(i));
  const Tree tree(points.begin(), points.end());
  const int k = std::min<int>(kNeighbours, static_cast<int>(sites.size()) - 1);
  std::vector<Eigen::Vector2d> gradients(sites.size(), Eigen::Vector2d::Zero());
  if (k < 2) return gradients;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Search search(tree, Kernel::Point_2(sites[i].x(), sites[i].y()),
                        static_cast<unsigned>(k + 1));
    std::vector<std::pair<double, int>> near;  // (distance, index), the site itself excluded
    for (const auto& [point, squared] : search) {
      const int j = std::get<1>(point);
      if (j != static_cast<int>(i)) near.emplace_back(std::sqrt(squared), j);
    }
    std::sort(near.begin(), near.end());
    if (near.size() > static_cast<std::size_t>(k)) near.resize(static_cast<std::size_t>(k));
    const double radius = 1.1 * near.back().first;
    const int n = static_cast<int>(near.size());
    Rows rows(n, 5);
    Column rhs(n);
    for (int r = 0; r < n; ++r) {
      const auto [distance, j] = near[static_cast<std::size_t>(r)];
      const double w = (radius - distance) / (radius * distance);
      const Eigen::Vector2d d = (sites[static_cast<std::size_t>(j)] - sites[i]) / radius;
      rows.row(r) << d.x(), d.y(), 0.5 * d.x() * d.x(), d.x() * d.y(), 0.5 * d.y() * d.y();
      rows.row(r) *= w;
      rhs[r] = w * (values[static_cast<std::size_t>(j)] - values[i]);
    }
    Solution x;
    if ((n >= 5 && solve(rows, rhs, 5, x)) || solve(rows, rhs, 2, x))
      gradients[i] = Eigen::Vector2d(x[0], x[1]) / radius;
  }
  return gradients;
}

std::vector<Eigen::Vector3d> vertex_normals(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Triangle>& triangles) {
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  for (const Triangle& t : triangles) {
    const Eigen::Vector3d n =
        (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = points[t[(k + 1) % 3]] - points[t[k]];
      const Eigen::Vector3d b = points[t[(k + 2) % 3]] - points[t[k]];
      normals[t[k]] += std::atan2(a.cross(b).norm(), a.dot(b)) * n;
    }
  }
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const double length = normals[v].norm();
    if (!(length > 1e-12))
      throw InputError(
          "vertex " + std::to_string(v) +
          " has no normal: it is in no triangle, or its triangles' normals cancel out");
    normals[v] /= length;
  }
  return normals;
}

Eigen::Matrix3d tangent_projection(const Eigen::Vector3d& n) {
  return Eigen::Matrix3d::Identity() - n * n.transpose();
}

}  // namespace meshspline::clough_tocher
