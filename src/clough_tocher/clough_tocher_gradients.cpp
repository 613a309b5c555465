#include "meshspline/clough_tocher_gradients.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/hilbert_sort.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <utility>

#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

constexpr int kNeighbours = 12;
constexpr int kQuadratic = 5, kLinear = 2;  // unknowns of each fit

// The sites adjacent to each site in a triangulation, as compressed rows.
struct Adjacency {
  std::vector<int> start;  // site i's neighbours are neighbours[start[i] .. start[i + 1])
  std::vector<int> neighbours;
};

Adjacency adjacency(std::size_t sites, const std::vector<Triangle>& triangles) {
  std::vector<int> count(sites + 1, 0);
  for (const Triangle& t : triangles)
    for (int v : t) count[static_cast<std::size_t>(v) + 1] += 2;
  for (std::size_t i = 0; i < sites; ++i) count[i + 1] += count[i];
  std::vector<int> both(static_cast<std::size_t>(count[sites]));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      both[fill[t[k]]++] = t[(k + 1) % 3];
      both[fill[t[k]]++] = t[(k + 2) % 3];
    }
  Adjacency a;  // each interior edge was listed twice: keep it once
  a.start.reserve(sites + 1);
  a.neighbours.reserve(both.size() / 2 + sites);
  for (std::size_t i = 0; i < sites; ++i) {
    a.start.push_back(static_cast<int>(a.neighbours.size()));
    std::sort(both.begin() + count[i], both.begin() + count[i + 1]);
    std::unique_copy(both.begin() + count[i], both.begin() + count[i + 1],
                     std::back_inserter(a.neighbours));
  }
  a.start.push_back(static_cast<int>(a.neighbours.size()));
  return a;
}

using Near = std::pair<double, int>;  // (squared distance, site): ties go to the lower index

// The k sites nearest to site i, nearest first, found by growing the set along the
// triangulation's edges (Renka's GETNP): exact on a Delaunay triangulation, where the next
// nearest site is always adjacent to one already found. `seen` holds i where a site was
// met for site i.
int nearest_sites(const std::vector<Eigen::Vector2d>& sites, const Adjacency& adjacent, int i,
                  int k, std::vector<int>& seen, std::array<Near, kNeighbours>& nearest) {
  std::vector<Near> candidates;  // a min-heap
  candidates.reserve(64);
  auto meet = [&](int v) {
    for (int a = adjacent.start[v]; a < adjacent.start[v + 1]; ++a) {
      const int j = adjacent.neighbours[a];
      if (seen[j] == i) continue;
      seen[j] = i;
      candidates.emplace_back((sites[j] - sites[i]).squaredNorm(), j);
      std::push_heap(candidates.begin(), candidates.end(), std::greater<>());
    }
  };
  seen[i] = i;
  meet(i);
  int n = 0;
  while (n < k && !candidates.empty()) {
    std::pop_heap(candidates.begin(), candidates.end(), std::greater<>());
    nearest[n++] = candidates.back();
    candidates.pop_back();
    meet(nearest[n - 1].second);
  }
  return n;
}

// The site indices along a Hilbert curve: visiting the sites in this order keeps their
// neighbours in cache (each gradient depends only on the neighbours, not on the order).
std::vector<std::size_t> hilbert_order(const std::vector<Eigen::Vector2d>& sites) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> points;
  points.reserve(sites.size());
  for (const Eigen::Vector2d& s : sites) points.emplace_back(s.x(), s.y());
  std::vector<std::size_t> order(sites.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  using Map = CGAL::Pointer_property_map<Kernel::Point_2>::const_type;
  const Map map = CGAL::make_property_map(std::as_const(points));
  CGAL::hilbert_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_2<Kernel, Map>(map));
  return order;
}

using Normal = Eigen::Matrix<double, kQuadratic, kQuadratic>;
using Moment = Eigen::Matrix<double, kQuadratic, 1>;

// The weighted least-squares fit on the first `unknowns` monomials, from the normal equations
// (the monomials are scaled to the unit disc, so they are well conditioned); returns the
// gradient, or nothing if the sites do not determine the fit (pivot ratio below 1e-12).
std::optional<Eigen::Vector2d> solve(const Normal& normal, const Moment& moment, int unknowns) {
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kQuadratic, kQuadratic>;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kQuadratic, 1>;
  const Eigen::LDLT<Square> ldlt(normal.topLeftCorner(unknowns, unknowns));
  const Vector d = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-12 * d.maxCoeff())) return std::nullopt;
  const Vector x = ldlt.solve(moment.head(unknowns));
  return Eigen::Vector2d(x[0], x[1]);
}

// f - f_i ~ g . d + d^T H d / 2 fitted to the nearest sites.
Eigen::Vector2d fitted_gradient(const std::vector<Eigen::Vector2d>& sites,
                                const std::vector<double>& values, int i,
                                const std::array<Near, kNeighbours>& nearest, int n) {
  const double radius = 1.1 * std::sqrt(nearest[n - 1].first);
  Normal normal = Normal::Zero();
  Moment moment = Moment::Zero();
  for (int r = 0; r < n; ++r) {
    const int j = nearest[r].second;
    const double distance = std::sqrt(nearest[r].first);
    const double w = (radius - distance) / (radius * distance);
    const double x = (sites[j].x() - sites[i].x()) / radius;
    const double y = (sites[j].y() - sites[i].y()) / radius;
    Moment row;
    row << x, y, x * x / 2, x * y, y * y / 2;
    normal.noalias() += (w * w) * row * row.transpose();
    moment += (w * w * (values[j] - values[i])) * row;
  }
  for (int unknowns : {kQuadratic, kLinear})
    if (n >= unknowns)
      if (const auto g = solve(normal, moment, unknowns)) return *g / radius;
  return Eigen::Vector2d::Zero();
}

}  // namespace

std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values,
                                                const std::vector<Triangle>& delaunay) {
  const Adjacency adjacent = adjacency(sites.size(), delaunay);
  std::vector<Eigen::Vector2d> gradients(sites.size(), Eigen::Vector2d::Zero());
  std::vector<int> seen(sites.size(), -1);
  std::array<Near, kNeighbours> nearest;
  for (const std::size_t site : hilbert_order(sites)) {
    const int i = static_cast<int>(site);
    const int n = nearest_sites(sites, adjacent, i, kNeighbours, seen, nearest);
    if (n >= kLinear) gradients[i] = fitted_gradient(sites, values, i, nearest, n);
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
