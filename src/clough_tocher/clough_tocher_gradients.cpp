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
#include <string>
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

using Near = std::pair<double, int>;  // (squared distance, site): ties go to the lower number

// The k sites nearest to a site, nearest first, found by growing the set along the
// triangulation's edges (Renka's GETNP): exact on a Delaunay triangulation, where the next
// nearest site is always adjacent to one already found.
class NearestSites {
 public:
  NearestSites(const std::vector<Eigen::Vector2d>& sites, const std::vector<Triangle>& delaunay)
      : sites_(sites), adjacent_(adjacency(sites.size(), delaunay)), seen_(sites.size(), -1) {}

  // The number found: k, or fewer if fewer are connected to site i.
  int find(int i, int k, std::array<Near, kNeighbours>& nearest) {
    candidates_.clear();
    seen_[i] = i;
    meet(i, i);
    int n = 0;
    while (n < k && !candidates_.empty()) {
      std::pop_heap(candidates_.begin(), candidates_.end(), std::greater<>());
      nearest[n++] = candidates_.back();
      candidates_.pop_back();
      meet(i, nearest[n - 1].second);
    }
    return n;
  }

 private:
  void meet(int i, int v) {
    for (int a = adjacent_.start[v]; a < adjacent_.start[v + 1]; ++a) {
      const int j = adjacent_.neighbours[a];
      if (seen_[j] == i) continue;
      seen_[j] = i;
      candidates_.emplace_back((sites_[j] - sites_[i]).squaredNorm(), j);
      std::push_heap(candidates_.begin(), candidates_.end(), std::greater<>());
    }
  }

  const std::vector<Eigen::Vector2d>& sites_;
  Adjacency adjacent_;
  std::vector<int> seen_;         // seen_[j] == i: site j was met while searching for site i
  std::vector<Near> candidates_;  // a min-heap of the sites met but not taken
};

// The site indices along a Hilbert curve.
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
template <int unknowns>
std::optional<Eigen::Vector2d> solve(const Normal& normal, const Moment& moment) {
  const Eigen::LDLT<Eigen::Matrix<double, unknowns, unknowns>> ldlt(
      normal.topLeftCorner<unknowns, unknowns>());
  const Eigen::Matrix<double, unknowns, 1> d = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-12 * d.maxCoeff())) return std::nullopt;
  const Eigen::Matrix<double, unknowns, 1> x = ldlt.solve(moment.head<unknowns>());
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
  std::optional<Eigen::Vector2d> g;
  if (n >= kQuadratic) g = solve<kQuadratic>(normal, moment);
  if (!g) g = solve<kLinear>(normal, moment);
  return g ? Eigen::Vector2d(*g / radius) : Eigen::Vector2d::Zero();
}

}  // namespace

std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values,
                                                const std::vector<Triangle>& delaunay) {
  // The sites renumbered along a Hilbert curve, so that neighbours are near in memory too
  // (each gradient depends only on the neighbours, not on the numbering).
  for (std::size_t t = 0; t < delaunay.size(); ++t)
    for (int v : delaunay[t])
      if (v < 0 || static_cast<std::size_t>(v) >= sites.size())
        throw InputError("triangle " + std::to_string(t) + ": vertex index " + std::to_string(v) +
                         " is out of range (there are " + std::to_string(sites.size()) + " sites)");
  if (values.size() != sites.size())
    throw InputError(std::to_string(sites.size()) + " sites but " + std::to_string(values.size()) +
                     " values");
  const std::vector<std::size_t> order = hilbert_order(sites);
  std::vector<int> rank(sites.size());
  std::vector<Eigen::Vector2d> ordered_sites;
  std::vector<double> ordered_values;
  ordered_sites.reserve(sites.size());
  ordered_values.reserve(sites.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = static_cast<int>(k);
    ordered_sites.push_back(sites[order[k]]);
    ordered_values.push_back(values[order[k]]);
  }
  std::vector<Triangle> triangles = delaunay;
  for (Triangle& t : triangles)
    for (int& v : t) v = rank[v];
  NearestSites search(ordered_sites, triangles);
  std::vector<Eigen::Vector2d> gradients(sites.size(), Eigen::Vector2d::Zero());
  std::array<Near, kNeighbours> nearest;
  for (int k = 0; k < static_cast<int>(order.size()); ++k) {
    const int n = search.find(k, kNeighbours, nearest);
    if (n >= kLinear)
      gradients[order[k]] = fitted_gradient(ordered_sites, ordered_values, k, nearest, n);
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
