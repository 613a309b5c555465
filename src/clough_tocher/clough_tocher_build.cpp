#include "meshspline/clough_tocher_build.hpp"

#include <tbb/parallel_invoke.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <set>
#include <string>

#include "clough_tocher/thin_plate_energy.hpp"
#include "clough_tocher/triangle_locator.hpp"
#include "meshspline/clough_tocher_gradients.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

template <class T>
double triangle_energy(const std::array<Eigen::Vector3d, 3>& p, const std::array<T, 3>& values,
                       const std::array<Gradient<T>, 3>& gradients) {
  const CloughTocherNet<T> net = triangle_net<T>(p, values, gradients);
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += thin_plate_energy(sub_triangle(p, k), piece_net(net, k));
  return sum;
}

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// The triangles, each turned counter-clockwise in the (x, y) plane; throws if one has zero
// area or two overlap along an edge (both on the same side of it).
std::vector<Triangle> checked_height_triangulation(const std::vector<Eigen::Vector2d>& sites,
                                                   std::vector<Triangle> triangles) {
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int v : triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= sites.size())
        throw InputError("triangle " + std::to_string(t) + ": vertex index " + std::to_string(v) +
                         " is out of range (there are " + std::to_string(sites.size()) +
                         " points)");
    const double a =
        signed_area(sites[triangles[t][0]], sites[triangles[t][1]], sites[triangles[t][2]]);
    if (a == 0.0)
      throw InputError("triangle " + std::to_string(t) + " has zero area in the (x, y) plane");
    if (a < 0) std::swap(triangles[t][1], triangles[t][2]);
  }
  std::set<std::pair<int, int>> directed;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (!directed.insert({triangles[t][k], triangles[t][(k + 1) % 3]}).second)
        throw InputError("triangle " + std::to_string(t) +
                         " overlaps another one in the (x, y) plane (both lie on "
                         "the same side of their shared edge): the triangles are not a "
                         "triangulation of a height "
                         "field (use --mode surface)");
  return triangles;
}

std::vector<Eigen::Vector3d> lifted(const std::vector<Eigen::Vector2d>& xy) {
  std::vector<Eigen::Vector3d> p;
  p.reserve(xy.size());
  for (const auto& x : xy) p.emplace_back(x.x(), x.y(), 0.0);
  return p;
}

std::string triangulation_name(TriangulationMethod method, bool given) {
  const std::string start = given ? "given triangulation" : "Delaunay";
  return method == TriangulationMethod::kDataDependent ? start + " + energy edge swaps" : start;
}

// The height field on `triangles`: given ones (checked and oriented here) or Delaunay's.
BuildResult<double> field_on(const std::vector<Eigen::Vector2d>& sites,
                             const std::vector<double>& values,
                             const std::vector<Eigen::Vector2d>& gradients,
                             TriangulationMethod method, std::vector<Triangle> triangles,
                             bool given, const std::string& derivative_source) {
  if (given) triangles = checked_height_triangulation(sites, std::move(triangles));
  std::vector<Eigen::Vector3d> sites3 = lifted(sites);
  std::vector<Eigen::Vector3d> gradients3;
  gradients3.reserve(gradients.size());
  for (const auto& g : gradients) gradients3.emplace_back(g.x(), g.y(), 0.0);
  auto energy = [&](const Triangle& t) {
    return triangle_energy<double>({sites3[t[0]], sites3[t[1]], sites3[t[2]]},
                                   {values[t[0]], values[t[1]], values[t[2]]},
                                   {gradients3[t[0]], gradients3[t[1]], gradients3[t[2]]});
  };
  std::optional<SwapStatistics> swaps;
  if (method == TriangulationMethod::kDataDependent) {
    const double tiny = 1e-12;
    SwapTest test{energy, [&](const Triangle& a, const Triangle& b) {
                    const auto area = [&](const Triangle& t) {
                      return signed_area(sites[t[0]], sites[t[1]], sites[t[2]]);
                    };
                    const double scale = (sites[a[0]] - sites[a[1]]).squaredNorm() +
                                         (sites[b[0]] - sites[b[1]]).squaredNorm();
                    return area(a) > tiny * scale && area(b) > tiny * scale;
                  }};
    swaps = swap_edges_for_energy(triangles, test);
  }
  ScalarInterpolant field(std::move(sites3), values, std::move(gradients3), std::move(triangles));
  const double initial_energy = swaps ? swaps->initial_energy : field.energy();
  const std::string name = std::string(kHeightFieldMethodPrefix) +
                           "; triangulation: " + triangulation_name(method, given) +
                           "; gradients: " + derivative_source;
  return {std::move(field), initial_energy, swaps, name};
}

// InputError unless there are 3 or more points, each finite: the fewest a triangulation takes.
void require_usable_points(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3)
    throw InputError(std::to_string(points.size()) +
                     " points: a triangulation needs 3 or more that are not collinear");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw InputError("point " + std::to_string(i) +
                       " has a coordinate that is not a finite number");
  }
}

}  // namespace

BuildResult<double> build_height_field(const std::vector<Eigen::Vector2d>& sites,
                                       const std::vector<double>& values,
                                       const std::vector<Eigen::Vector2d>& gradients,
                                       TriangulationMethod method,
                                       const std::vector<Triangle>& initial,
                                       const std::string& derivative_source) {
  const bool given = !initial.empty();
  return field_on(sites, values, gradients, method, given ? initial : delaunay_triangulation(sites),
                  given, derivative_source);
}

BuildResult<double> build_height_field(const std::vector<Eigen::Vector3d>& points,
                                       TriangulationMethod method,
                                       const std::vector<Triangle>& initial) {
  require_usable_points(points);
  std::vector<Eigen::Vector2d> sites;
  std::vector<double> values;
  for (const Eigen::Vector3d& p : points) sites.emplace_back(p.x(), p.y()), values.push_back(p.z());
  const bool given = !initial.empty();
  // CGAL's Delaunay triangulation is sequential; the gradient fits need only the nearest
  // sites, so they run beside it (on a second thread, which the first joins when done).
  // Delaunay also rejects coincident sites, whose gradients are then not used.
  std::vector<Triangle> delaunay;
  std::vector<Eigen::Vector2d> gradients;
  tbb::parallel_invoke([&] { delaunay = delaunay_triangulation(sites); },
                       [&] { gradients = estimate_gradients(sites, values); });
  return field_on(sites, values, gradients, method, given ? initial : std::move(delaunay), given,
                  kGradientEstimator);
}

BuildResult<Eigen::Vector3d> build_surface(const std::vector<Eigen::Vector3d>& points,
                                           TriangulationMethod method,
                                           const std::vector<Triangle>& initial) {
  require_usable_points(points);
  std::vector<Triangle> triangles = consistently_oriented(initial);
  if (triangles.empty()) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : points) centre += p;
    centre /= static_cast<double>(points.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : points) covariance += (p - centre) * (p - centre).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d u = eigen.eigenvectors().col(2), v = eigen.eigenvectors().col(1);
    std::vector<Eigen::Vector2d> projected;
    for (const auto& p : points) projected.emplace_back((p - centre).dot(u), (p - centre).dot(v));
    triangles = delaunay_triangulation(projected);
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= points.size())
        throw InputError("triangle " + std::to_string(t) + ": vertex index " + std::to_string(v) +
                         " is out of range (there are " + std::to_string(points.size()) +
                         " points)");
  const std::vector<Eigen::Vector3d> normals = vertex_normals(points, triangles);
  std::vector<Eigen::Matrix3d> jacobians;
  for (const auto& n : normals) jacobians.push_back(tangent_projection(n));
  auto energy = [&](const Triangle& t) {
    return triangle_energy<Eigen::Vector3d>({points[t[0]], points[t[1]], points[t[2]]},
                                            {points[t[0]], points[t[1]], points[t[2]]},
                                            {jacobians[t[0]], jacobians[t[1]], jacobians[t[2]]});
  };
  std::optional<SwapStatistics> swaps;
  if (method == TriangulationMethod::kDataDependent) {
    SwapTest test{energy, [&](const Triangle& a, const Triangle& b) {
                    const Eigen::Vector3d n =
                        normals[a[0]] + normals[a[1]] + normals[a[2]] + normals[b[1]];
                    const auto facing = [&](const Triangle& t) {
                      const Eigen::Vector3d e1 = points[t[1]] - points[t[0]],
                                            e2 = points[t[2]] - points[t[0]];
                      const Eigen::Vector3d c = e1.cross(e2);
                      return c.norm() > 1e-12 * e1.norm() * e2.norm() && c.dot(n) > 0.0;
                    };
                    return facing(a) && facing(b);
                  }};
    swaps = swap_edges_for_energy(triangles, test);
  }
  SurfaceInterpolant surface(points, points, jacobians, std::move(triangles));
  const double initial_energy = swaps ? swaps->initial_energy : surface.energy();
  const std::string name =
      std::string(kSurfaceMethodPrefix) +
      "; triangulation: " + triangulation_name(method, !initial.empty()) +
      "; derivatives: coordinates projected on the tangent plane of the angle-weighted "
      "vertex normal";
  return {std::move(surface), initial_energy, swaps, name};
}

HeightFieldLocator::HeightFieldLocator(const ScalarInterpolant& field) {
  std::vector<std::array<Eigen::Vector2d, 3>> triangles;
  triangles.reserve(field.triangles().size());
  for (std::size_t t = 0; t < field.triangles().size(); ++t) {
    const auto c = field.corners(t);
    triangles.push_back({c[0].head<2>(), c[1].head<2>(), c[2].head<2>()});
  }
  locator_ = std::make_shared<const TriangleLocator>(std::move(triangles));
}

std::optional<HeightFieldLocator::Location> HeightFieldLocator::locate(
    const Eigen::Vector2d& x) const {
  const std::optional<clough_tocher::Location> l = locator_->locate(x);
  if (!l) return std::nullopt;
  return Location{static_cast<std::size_t>(l->triangle), l->barycentric};
}

namespace {

// The n x n grid over the bounding box of the field's sites.
std::vector<Eigen::Vector2d> grid(const ScalarInterpolant& field, int n) {
  Eigen::Vector3d lo = field.sites()[0], hi = lo;
  for (const auto& s : field.sites()) lo = lo.cwiseMin(s), hi = hi.cwiseMax(s);
  std::vector<Eigen::Vector2d> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      points.emplace_back(lo.x() + (hi.x() - lo.x()) * i / (n - 1),
                          lo.y() + (hi.y() - lo.y()) * j / (n - 1));
  return points;
}

// The lattice points with barycentric coordinates (i, j, k) / n of every triangle of s0,
// each once: vertices, then the n - 1 inner points of every edge, then the inner points of
// every triangle.
std::vector<Eigen::Vector2d> triangle_lattice(const ScalarInterpolant& s0, int n) {
  std::vector<Eigen::Vector2d> points;
  const auto site = [&](int v) -> Eigen::Vector2d { return s0.sites()[v].head<2>(); };
  std::set<int> vertices;
  std::set<std::pair<int, int>> edges;
  for (const Triangle& t : s0.triangles())
    for (int k = 0; k < 3; ++k)
      vertices.insert(t[k]), edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  for (int v : vertices) points.push_back(site(v));
  for (const auto& [a, b] : edges)
    for (int i = 1; i < n; ++i) points.push_back(site(a) + (site(b) - site(a)) * i / n);
  for (const Triangle& t : s0.triangles())
    for (int i = 1; i < n; ++i)
      for (int j = 1; i + j < n; ++j)
        points.push_back((site(t[0]) * (n - i - j) + site(t[1]) * i + site(t[2]) * j) / n);
  return points;
}

// s0's values and gradients at the points (those outside it dropped), on the Delaunay
// triangles of the points whose centroid lies in s0's domain, so that a non-convex domain
// is not bridged by long thin triangles.
BuildResult<double> resampled_at(const ScalarInterpolant& s0,
                                 const std::vector<Eigen::Vector2d>& points,
                                 TriangulationMethod method, const std::string& source) {
  const HeightFieldLocator locator(s0);
  std::vector<Eigen::Vector2d> sites, gradients;
  std::vector<double> values;
  for (const Eigen::Vector2d& x : points) {
    const auto l = locator.locate(x);
    if (!l) continue;
    sites.push_back(x);
    values.push_back(s0.value(l->triangle, l->barycentric));
    gradients.push_back(s0.gradient(l->triangle, l->barycentric).head<2>());
  }
  std::vector<Triangle> triangles;
  for (const Triangle& t : delaunay_triangulation(sites))
    if (locator.locate((sites[t[0]] + sites[t[1]] + sites[t[2]]) / 3.0)) triangles.push_back(t);
  return field_on(sites, values, gradients, method, std::move(triangles), false,
                  "values and gradients of the resampled field (" + source +
                      ", Delaunay triangles inside its domain)");
}

}  // namespace

BuildResult<double> resample(const ScalarInterpolant& s0, int n, TriangulationMethod method) {
  if (n < 2 || n > 4096)
    throw InputError("resampling grid needs 2 x 2 to 4096 x 4096 points, got " + std::to_string(n) +
                     " x " + std::to_string(n));
  return resampled_at(s0, grid(s0, n), method,
                      std::to_string(n) + " x " + std::to_string(n) + " grid");
}

BuildResult<double> resample_on_triangles(const ScalarInterpolant& s0, int n,
                                          TriangulationMethod method) {
  if (n < 1 || n > 1024)
    throw InputError("triangular resampling needs 1 to 1024 steps per edge, got " +
                     std::to_string(n));
  return resampled_at(s0, triangle_lattice(s0, n), method,
                      "triangular grid, " + std::to_string(n) + " steps per edge");
}

double max_difference(const ScalarInterpolant& a, const ScalarInterpolant& b, int n) {
  const HeightFieldLocator la(a), lb(b);
  double worst = 0.0;
  for (const Eigen::Vector2d& x : grid(a, n)) {
    const auto pa = la.locate(x), pb = lb.locate(x);
    if (pa && pb)
      worst = std::max(worst, std::abs(a.value(pa->triangle, pa->barycentric) -
                                       b.value(pb->triangle, pb->barycentric)));
  }
  return worst;
}

}  // namespace meshspline::clough_tocher
