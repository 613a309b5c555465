#pragma once
// From scattered points to a Clough-Tocher interpolant, as the CLI's `build --method ct` does:
// triangulate (Delaunay, a given triangulation, or the data-dependent one of Algorithm 2),
// estimate derivatives, split every triangle (Theorem 1).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meshspline/clough_tocher_interpolant.hpp"
#include "meshspline/clough_tocher_triangulation.hpp"

namespace meshspline::clough_tocher {

enum class TriangulationMethod {
  kDelaunay,       // Algorithm 1: keep the starting triangulation
  kDataDependent,  // Algorithm 2: then swap edges while the energy drops
};

template <class T>
struct BuildResult {
  CloughTocherInterpolant<T> interpolant;
  double initial_energy = 0.0;          // on the starting triangulation (Delaunay or given)
  std::optional<SwapStatistics> swaps;  // for kDataDependent
  std::string method;                   // PatchSet::method: kind and derivative estimator
};

// (a) Height field: points (x, y, z), z the value at (x, y). Starts from `initial` if it is
// not empty (it must be a triangulation of the (x, y) sites: all triangles of one
// orientation, edges shared by at most two; else InputError), else from Delaunay.
BuildResult<double> build_height_field(const std::vector<Eigen::Vector3d>& points,
                                       TriangulationMethod method,
                                       const std::vector<Triangle>& initial = {});

// Same from sites with values and gradients already known.
BuildResult<double> build_height_field(const std::vector<Eigen::Vector2d>& sites,
                                       const std::vector<double>& values,
                                       const std::vector<Eigen::Vector2d>& gradients,
                                       TriangulationMethod method,
                                       const std::vector<Triangle>& initial,
                                       const std::string& derivative_source);

// (b) Surface through points in R^3: the triangulation is `initial` or, if that is empty,
// the Delaunay triangulation of the points projected on their least-squares plane. Each
// coordinate is interpolated with the derivatives of the coordinate functions on the
// tangent plane of the angle-weighted vertex normal (tangent_projection). Data-dependent
// swaps keep the vertex normals of the starting triangulation and refuse a swap whose new
// triangles face away from the normals of the four vertices.
BuildResult<Eigen::Vector3d> build_surface(const std::vector<Eigen::Vector3d>& points,
                                           TriangulationMethod method,
                                           const std::vector<Triangle>& initial = {});

class TriangleLocator;

// Where a point of the plane lies in a height field's triangulation.
class HeightFieldLocator {
 public:
  explicit HeightFieldLocator(const ScalarInterpolant& field);
  struct Location {
    std::size_t triangle;
    Eigen::Vector3d barycentric;
  };
  std::optional<Location> locate(const Eigen::Vector2d& x) const;

 private:
  std::shared_ptr<const TriangleLocator> locator_;
};

// The paper's resampling step (Section 5, step 2 of Algorithms 1 and 2): the field s0 is
// sampled, value and gradient, on an n x n grid over its sites' bounding box (grid points
// outside the triangulation are dropped), and a new field is built on the samples with the
// given triangulation method, starting from the Delaunay triangles whose centroid lies in
// s0's domain (a grid point outside every kept triangle is then unused).
BuildResult<double> resample(const ScalarInterpolant& s0, int n, TriangulationMethod method);

// The same on the paper's triangular grid (Section 4: for input points in a triangular
// pattern): the points with barycentric coordinates (i, j, k) / n of every triangle of s0.
BuildResult<double> resample_on_triangles(const ScalarInterpolant& s0, int n,
                                          TriangulationMethod method);

// max |a - b| over the points of an n x n grid over a's bounding box that lie in both
// triangulations.
double max_difference(const ScalarInterpolant& a, const ScalarInterpolant& b, int n);

}  // namespace meshspline::clough_tocher
