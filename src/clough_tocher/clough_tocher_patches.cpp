#include "meshspline/clough_tocher_patches.hpp"

#include <algorithm>
#include <map>

#include "clough_tocher/cubic_triangle.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

double binomial(int n, int k) {
  static constexpr double kTable[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  return (k < 0 || k > n) ? 0.0 : kTable[n][k];
}

// The graph (x, y, f) of a height-field piece: the domain points (i A + j B + k C) / 3
// lifted by the coefficients.
CubicNet<Eigen::Vector3d> graph_net(const std::array<Eigen::Vector3d, 3>& piece,
                                    const CubicNet<double>& b) {
  CubicNet<Eigen::Vector3d> net;
  for (int m = 0; m < 10; ++m) {
    const int* e = kCubicExponents[m];
    net[m] = (e[0] * piece[0] + e[1] * piece[1] + e[2] * piece[2]) / 3.0;
    net[m].z() = b[m];
  }
  return net;
}

template <class T, class NetOf>
PatchSet patches(const CloughTocherInterpolant<T>& ct, const std::string& method, NetOf net_of) {
  std::map<std::pair<int, int>, int> edge_ids;
  for (const Triangle& t : ct.triangles())
    for (int k = 0; k < 3; ++k) edge_ids.emplace(std::minmax(t[k], t[(k + 1) % 3]), 0);
  int next = 0;
  for (auto& [e, id] : edge_ids) id = next++;

  PatchSet set;
  set.method = method;
  std::map<std::pair<int, int>, PatchBoundary> open_edges;  // directed macro edge -> patch side
  for (std::size_t t = 0; t < ct.triangles().size(); ++t) {
    const Triangle& v = ct.triangles()[t];
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      Patch patch;
      patch.surface = collapsed_bicubic(net_of(t, k));
      patch.face = FaceId(t);
      patch.corners = {VertexId(), VertexId(a), VertexId(b), VertexId()};
      patch.edges = {EdgeId(), EdgeId(edge_ids.at(std::minmax(a, b))), EdgeId(), EdgeId()};
      const PatchId id(set.patches.size());
      set.patches.push_back(std::move(patch));
      // South side (P4 -> Pk) of piece k meets the north side (Pk -> P4) of piece k - 1.
      const PatchId previous(3 * t + (k + 2) % 3);
      set.adjacency.push_back({{id, PatchSide::kSouth}, {previous, PatchSide::kNorth}});
      const auto twin = open_edges.find({b, a});
      if (twin != open_edges.end()) {
        set.adjacency.push_back({twin->second, {id, PatchSide::kEast}});
        open_edges.erase(twin);
      } else {
        open_edges.emplace(std::pair{a, b}, PatchBoundary{id, PatchSide::kEast});
      }
    }
  }
  return set;
}

}  // namespace

BSplineSurface collapsed_bicubic(const CubicNet<Eigen::Vector3d>& b) {
  std::vector<Eigen::Vector3d> q(16, Eigen::Vector3d::Zero());
  for (int m = 0; m <= 3; ++m)
    for (int l = 0; l <= 3; ++l)
      for (int k = std::max(0, l - (3 - m)); k <= std::min(m, l); ++k)
        q[4 * m + l] += b[cubic_index(3 - m, m - k, k)] *
                        (binomial(m, k) * binomial(3 - m, l - k) / binomial(3, l));
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  return BSplineSurface(3, 3, knots, knots, 4, 4, std::move(q));
}

CubicNet<Eigen::Vector3d> cubic_triangle_of(const BSplineSurface& s) {
  const std::vector<double> bezier = {0, 0, 0, 0, 1, 1, 1, 1};
  if (s.degree_u() != 3 || s.degree_v() != 3 || s.knots_u() != bezier || s.knots_v() != bezier)
    throw InputError(
        "patch is not a bicubic Bezier patch on [0, 1]^2, so not a Clough-Tocher piece");
  CubicNet<Eigen::Vector3d> b;
  for (int m = 0; m <= 3; ++m) {
    b[cubic_index(3 - m, m, 0)] = s.control_point(m, 0);
    b[cubic_index(3 - m, 0, m)] = s.control_point(m, 3);
  }
  b[cubic_index(0, 2, 1)] = s.control_point(3, 1);
  b[cubic_index(0, 1, 2)] = s.control_point(3, 2);
  b[cubic_index(1, 1, 1)] = (3.0 * s.control_point(2, 1) - b[cubic_index(1, 2, 0)]) / 2.0;
  const BSplineSurface check = collapsed_bicubic(b);
  double scale = 1.0, error = 0.0;
  for (std::size_t i = 0; i < 16; ++i) {
    scale = std::max(scale, s.control_points()[i].norm());
    error = std::max(error, (s.control_points()[i] - check.control_points()[i]).norm());
  }
  if (error > 1e-9 * scale)
    throw InputError(
        "bicubic patch is not a cubic triangle with a collapsed side (control points off by " +
        std::to_string(error) + ")");
  return b;
}

PatchSet height_field_patches(const ScalarInterpolant& field, const std::string& method) {
  for (std::size_t i = 0; i < field.sites().size(); ++i)
    if (field.sites()[i].z() != 0.0)
      throw InputError("height field site " + std::to_string(i) + " is not in the plane z = 0");
  return patches(field, method, [&](std::size_t t, int k) {
    return graph_net(sub_triangle(field.corners(t), k), piece_net(field.net(t), k));
  });
}

PatchSet surface_patches(const SurfaceInterpolant& surface, const std::string& method) {
  return patches(surface, method,
                 [&](std::size_t t, int k) { return piece_net(surface.net(t), k); });
}

}  // namespace meshspline::clough_tocher
