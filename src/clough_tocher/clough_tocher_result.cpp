#include "meshspline/clough_tocher_result.hpp"

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>

#include "clough_tocher/cubic_triangle.hpp"
#include "clough_tocher/triangle_locator.hpp"
#include "meshspline/clough_tocher_interpolant.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/error.hpp"

namespace meshspline::clough_tocher {
namespace {

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// Closest point of triangle t to x, as barycentric coordinates (Ericson, Real-Time Collision
// Detection, 5.1.5).
Eigen::Vector3d closest_barycentric(const std::array<Eigen::Vector3d, 3>& t,
                                    const Eigen::Vector3d& p) {
  const Eigen::Vector3d &a = t[0], &b = t[1], &c = t[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return {1 - v - w, v, w};
}

}  // namespace

CloughTocherResult::CloughTocherResult(const PatchSet& set, std::optional<Kind> kind) {
  if (starts_with(set.method, kHeightFieldMethodPrefix))
    height_field_ = true;
  else if (kind)
    height_field_ = *kind == Kind::kHeightField;
  else if (!starts_with(set.method, kSurfaceMethodPrefix))
    throw InputError("result method is '" + set.method + "', not a Clough-Tocher result ('" +
                     kHeightFieldMethodPrefix + "' or '" + kSurfaceMethodPrefix +
                     "'); for a CAD file say which with --mode height|surface");
  if (set.patches.empty() || set.patches.size() % 3 != 0)
    throw InputError("a Clough-Tocher result has three patches per triangle; this one has " +
                     std::to_string(set.patches.size()));
  for (std::size_t f = 0; f < set.patches.size() / 3; ++f) {
    std::array<CubicNet<Eigen::Vector3d>, 3> nets;
    for (int k = 0; k < 3; ++k) {
      try {
        nets[k] = cubic_triangle_of(set.patches[3 * f + k].surface);
      } catch (const InputError& e) {
        throw InputError("patch " + std::to_string(3 * f + k) + ": " + e.what());
      }
    }
    for (int k = 0; k < 3; ++k) {
      Piece piece{{}, nets[k]};
      if (height_field_) {
        for (int i = 0; i < 3; ++i)
          piece.domain[i] = nets[k][cubic_index(i == 0 ? 3 : 0, i == 1 ? 3 : 0, i == 2 ? 3 : 0)];
        for (auto& p : piece.domain) p.z() = 0.0;
      } else {
        const Eigen::Vector3d p1 = nets[0][cubic_index(0, 3, 0)],
                              p2 = nets[1][cubic_index(0, 3, 0)],
                              p3 = nets[2][cubic_index(0, 3, 0)];
        piece.domain = sub_triangle({p1, p2, p3}, k);
        if (k == 0) faces_.push_back({p1, p2, p3});
      }
      pieces_.push_back(piece);
    }
  }
  if (height_field_) {
    std::vector<std::array<Eigen::Vector2d, 3>> triangles;
    for (const Piece& p : pieces_)
      triangles.push_back({p.domain[0].head<2>(), p.domain[1].head<2>(), p.domain[2].head<2>()});
    locator_ = std::make_shared<const TriangleLocator>(std::move(triangles));
  }
}

std::optional<CloughTocherResult::HeightSample> CloughTocherResult::evaluate(
    const Eigen::Vector2d& x) const {
  if (!height_field_) throw InputError("this result is a surface: evaluate it at points in R^3");
  const std::optional<Location> l = locator_->locate(x);
  if (!l) return std::nullopt;
  const Piece& piece = pieces_[static_cast<std::size_t>(l->triangle)];
  const CubicJet<Eigen::Vector3d> jet = evaluate_cubic(piece.net, l->barycentric);
  const auto g = barycentric_gradients(piece.domain);
  const Eigen::Vector3d gradient = jet.d[0].z() * g[0] + jet.d[1].z() * g[1] + jet.d[2].z() * g[2];
  return HeightSample{jet.value.z(), gradient.head<2>()};
}

CloughTocherResult::SurfaceSample CloughTocherResult::evaluate(const Eigen::Vector3d& x) const {
  if (height_field_)
    throw InputError("this result is a height field: evaluate it at points (x, y)");
  std::size_t best = 0;
  Eigen::Vector3d best_l;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Eigen::Vector3d l = closest_barycentric(faces_[f], x);
    const double d = (l[0] * faces_[f][0] + l[1] * faces_[f][1] + l[2] * faces_[f][2] - x).norm();
    if (d < best_distance) best = f, best_l = l, best_distance = d;
  }
  const PieceCoordinates pc = piece_coordinates(best_l);
  const Piece& piece = pieces_[3 * best + static_cast<std::size_t>(pc.piece)];
  const CubicJet<Eigen::Vector3d> jet = evaluate_cubic(piece.net, pc.barycentric);
  // Tangents along the piece's edges (A -> B and A -> C directions in barycentric terms).
  const Eigen::Vector3d normal = (jet.d[1] - jet.d[0]).cross(jet.d[2] - jet.d[0]).normalized();
  return {jet.value, normal, best_distance};
}

}  // namespace meshspline::clough_tocher
