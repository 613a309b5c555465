#pragma once
// Hand-built PatchSets for the io tests (no construction method is needed to make them).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "meshspline/patch_set.hpp"

namespace meshspline::io::testing {

inline std::vector<double> bezier_knots(int degree, double start = 0.0, double end = 1.0) {
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), start);
  knots.resize(static_cast<std::size_t>(2 * degree + 2), end);
  return knots;
}

inline Eigen::Vector3d corner_point(const BSplineSurface& s, int corner) {
  const int i = (corner == 1 || corner == 2) ? s.count_u() - 1 : 0;
  const int j = (corner == 2 || corner == 3) ? s.count_v() - 1 : 0;
  return s.control_point(i, j);
}

// Finds the sides that meet by their end control points (exact equality): side k runs from
// corner k to corner k + 1, so two meeting sides run between the same points in opposite
// directions.
inline std::vector<PatchAdjacency> adjacency_by_corners(const std::vector<Patch>& patches) {
  std::vector<PatchAdjacency> adjacency;
  for (std::size_t a = 0; a < patches.size(); ++a)
    for (int sa = 0; sa < 4; ++sa)
      for (std::size_t b = a; b < patches.size(); ++b)
        for (int sb = (b == a ? sa + 1 : 0); sb < 4; ++sb) {
          const BSplineSurface& pa = patches[a].surface;
          const BSplineSurface& pb = patches[b].surface;
          if (corner_point(pa, sa) == corner_point(pb, (sb + 1) % 4) &&
              corner_point(pa, (sa + 1) % 4) == corner_point(pb, sb))
            adjacency.push_back({{PatchId(a), static_cast<PatchSide>(sa)},
                                 {PatchId(b), static_cast<PatchSide>(sb)}});
        }
  return adjacency;
}

// The six faces of the cube [-1, 1]^3 as Bezier patches of the given degree, normals
// S_u x S_v pointing outward. The control net of each face is a regular grid on the face;
// with `bulge` > 0 the control points inside a face (not on a cube edge) move outward,
// giving curved faces that still meet exactly: points on cube edges are computed from the
// same grid values for both faces, so shared boundary rows are bitwise equal.
inline PatchSet pillowed_cube(int degree, double bulge) {
  std::vector<double> grid(static_cast<std::size_t>(degree + 1));
  for (int k = 0; k <= degree; ++k) grid[k] = -1.0 + 2.0 * k / degree;
  PatchSet set;
  set.method = "test-cube";
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      // e_b x e_c = e_axis, so (u, v) = (b, c) faces +axis and (c, b) faces -axis.
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      const int axis_u = sign > 0 ? b : c, axis_v = sign > 0 ? c : b;
      std::vector<Eigen::Vector3d> points;
      for (int i = 0; i <= degree; ++i)
        for (int j = 0; j <= degree; ++j) {
          Eigen::Vector3d p;
          p[axis] = sign;
          p[axis_u] = grid[i];
          p[axis_v] = grid[j];
          const bool on_cube_edge = i == 0 || j == 0 || i == degree || j == degree;
          if (!on_cube_edge) p[axis] += sign * bulge;
          points.push_back(p);
        }
      Patch patch;
      patch.surface = BSplineSurface(degree, degree, bezier_knots(degree), bezier_knots(degree),
                                     degree + 1, degree + 1, points);
      patch.face = FaceId(set.patches.size());
      set.patches.push_back(patch);
    }
  set.adjacency = adjacency_by_corners(set.patches);
  return set;
}

// One B-spline patch (degrees 3 x 2, an interior knot of multiplicity 2 in u, non-uniform
// knots in v, domain [2, 5] x [-1, 0.5]) whose control points lie on a sphere of radius 2:
// exercises knots with multiplicities and a domain other than [0, 1]^2.
inline PatchSet sphere_like_patch() {
  const std::vector<double> knots_u = {2, 2, 2, 2, 3.5, 3.5, 5, 5, 5, 5};
  const std::vector<double> knots_v = {-1, -1, -1, -0.25, 0.1, 0.5, 0.5, 0.5};
  const int count_u = 6, count_v = 5;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count_u; ++i)
    for (int j = 0; j < count_v; ++j) {
      const double longitude = 0.3 * i - 0.7, latitude = 0.25 * j - 0.4;
      points.push_back(2.0 * Eigen::Vector3d(std::cos(latitude) * std::cos(longitude),
                                             std::cos(latitude) * std::sin(longitude),
                                             std::sin(latitude)));
    }
  PatchSet set;
  set.method = "test-sphere";
  Patch patch;
  patch.surface = BSplineSurface(3, 2, knots_u, knots_v, count_u, count_v, points);
  patch.face = FaceId(0);
  patch.corners = {VertexId(0), VertexId(1), VertexId(), VertexId(7)};
  patch.edges = {EdgeId(3), EdgeId(), EdgeId(2), EdgeId(9)};
  set.patches.push_back(patch);
  return set;
}

}  // namespace meshspline::io::testing
