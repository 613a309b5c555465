#include "coons/vertex_frame.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>

#include "meshspline/error.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

// Relative size below which a cross product counts as zero.
constexpr double kDegenerateSine = 1e-12;

Vector3d project_onto_plane(const Vector3d& vector, const Vector3d& unit_normal) {
  return vector - vector.dot(unit_normal) * unit_normal;
}

std::vector<Vector3d> edge_vectors(const VertexStar& star) {
  std::vector<Vector3d> edges;
  edges.reserve(star.neighbours.size());
  for (const Vector3d& neighbour : star.neighbours) edges.push_back(neighbour - star.position);
  return edges;
}

// Sec. 4, Fig. 9: N-hat = [[(T0 x T2) x (T1 x T3)]], the direction common to the planes of the two
// "circles" through the vertex, and l = [[N x N-hat]]. Returns false where either is undefined.
bool revolution_normal(const std::vector<Vector3d>& edges, const Vector3d& normal,
                       Vector3d& normal_hat, Vector3d& direction) {
  const Vector3d plane02 = edges[0].cross(edges[2]);
  const Vector3d plane13 = edges[1].cross(edges[3]);
  const Vector3d common = plane02.cross(plane13);
  const double scale = edges[0].norm() * edges[1].norm() * edges[2].norm() * edges[3].norm();
  if (!(common.norm() > kDegenerateSine * scale)) return false;
  normal_hat = common.normalized();
  const Vector3d l = normal.cross(normal_hat);
  if (!(l.norm() > kDegenerateSine)) return false;
  direction = l.normalized();
  return true;
}

// Fig. 9: the star is two "circles" crossing at v, and the edges along l are the two of one
// circle, an opposite pair. Where the threshold selects anything else (a valence-4 vertex that is
// not on such a grid, catmark_lefthanded vertex 101: three or four edges along l), projecting
// with N-hat can fold the star; Eq. 10 is used there.
bool is_one_circle(const std::vector<bool>& along_circle) {
  return along_circle[0] == along_circle[2] && along_circle[1] == along_circle[3] &&
         along_circle[0] != along_circle[1];
}

// What makes the tangents unusable (empty if nothing): a vanishing tangent, two consecutive ones
// not strictly counter-clockwise within (0, pi), or a winding number other than one.
std::string star_defect(const VertexFrame& frame, const std::vector<Vector3d>& edges) {
  const int n = static_cast<int>(frame.tangents.size());
  double winding = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vector3d& vi = frame.tangents[i];
    const Vector3d& vj = frame.tangents[(i + 1) % n];
    if (!(vi.norm() > kDegenerateSine * edges[i].norm())) {
      return "vertex star: the tangent of edge " + std::to_string(i) +
             " vanishes (the edge is parallel to the vertex normal)";
    }
    const double sine = frame.normal.dot(vi.cross(vj));
    if (!(sine > kDegenerateSine * vi.norm() * vj.norm())) {
      return "vertex star: tangents of edges " + std::to_string(i) + " and " +
             std::to_string((i + 1) % n) +
             " are not strictly counter-clockwise within (0, pi) around the normal";
    }
    winding += std::atan2(sine, vi.dot(vj));
  }
  if (std::abs(winding - 2.0 * std::numbers::pi) > 1e-6) {
    return "vertex star: the tangents wind " + std::to_string(winding / (2.0 * std::numbers::pi)) +
           " times around the normal instead of once";
  }
  return {};
}

// The angle between two edges of the star (in 3D, not projected).
double corner_angle(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Whether the normal is on the side the star faces: N . sum_i a_i [[e_i x e_{i+1}]] > 0, the
// corner normals weighted by the corner angles a_i, so that tangents counter-clockwise around N
// keep the star's orientation.
bool faces_the_normal(const std::vector<Vector3d>& edges, const Vector3d& normal) {
  double side = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Vector3d& a = edges[i];
    const Vector3d& b = edges[(i + 1) % edges.size()];
    if (a.cross(b).norm() > 0.0) side += corner_angle(a, b) * normal.dot(a.cross(b).normalized());
  }
  return side > 0.0;
}

// The spread tangents: the corner angles a_i between edges i and i + 1, scaled to sum to 2 pi,
// laid out around the normal (the angle-normalized flattening of the one-ring used for
// parametrizations, e.g. the geodesic polar map), turned to fit the projected edges best, with
// the lengths `length` says.
std::vector<Vector3d> spread_tangents(const std::vector<Vector3d>& edges, const Vector3d& normal,
                                      TangentLength length) {
  const std::size_t n = edges.size();
  std::vector<double> turn(n, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    turn[i] = total;
    total += corner_angle(edges[i], edges[(i + 1) % n]);
  }
  const Eigen::Matrix<double, 3, 2> basis = tangent_plane_basis(
      normal, std::abs(normal.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY());
  std::complex<double> fit = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    turn[i] *= 2.0 * std::numbers::pi / total;
    const Eigen::Vector2d p = basis.transpose() * edges[i];
    fit += std::complex<double>(p.x(), p.y()) * std::polar(1.0, -turn[i]);
  }
  const double offset = std::arg(fit);
  std::vector<Vector3d> tangents;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = offset + turn[i];
    const double size = length == TangentLength::chord
                            ? edges[i].norm()
                            : project_onto_plane(edges[i], normal).norm();
    tangents.push_back(size * (std::cos(angle) * basis.col(0) + std::sin(angle) * basis.col(1)));
  }
  return tangents;
}

// The frame with the spread tangents of the given lengths. Throws InputError where the normal
// points against the star's orientation or where even the spread tangents fold.
VertexFrame spread_frame(VertexFrame frame, const std::vector<Vector3d>& edges,
                         TangentLength length) {
  if (!faces_the_normal(edges, frame.normal)) {
    throw InputError(
        "vertex star: the normal points against the star's orientation (against its corner "
        "normals weighted by their angles): a flipped normal, or faces folded over at the "
        "vertex (the mesh report lists the reflex corners of twisted or concave faces)");
  }
  frame.tangents = spread_tangents(edges, frame.normal, length);
  const std::string defect = star_defect(frame, edges);
  if (!defect.empty()) {
    throw InputError(defect +
                     ", even with the corner angles spread over the tangent plane (a corner of "
                     "half the star's total angle or more)");
  }
  return frame;
}

}  // namespace

Vector3d vertex_normal(const VertexStar& star) {
  const int n = star.valence();
  if (n < 3) {
    throw InputError("vertex star: valence " + std::to_string(n) + " (at least 3 edges needed)");
  }
  if (star.prescribed_normal) {
    if (!(star.prescribed_normal->norm() > 0.0) || !star.prescribed_normal->allFinite()) {
      throw InputError("vertex star: the prescribed normal is zero or not finite");
    }
    return star.prescribed_normal->normalized();
  }
  const std::vector<Vector3d> edges = edge_vectors(star);
  Vector3d sum = Vector3d::Zero();
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    sum += edges[i].cross(edges[(i + 1) % n]);
    scale += edges[i].norm() * edges[(i + 1) % n].norm();
  }
  if (!(sum.norm() > kDegenerateSine * scale)) {
    throw InputError("vertex star: the normal is undefined (the edge cross products cancel)");
  }
  return sum.normalized();
}

VertexFrame vertex_frame(const VertexStar& star, const TangentOptions& options) {
  VertexFrame frame;
  frame.normal = vertex_normal(star);
  const std::vector<Vector3d> edges = edge_vectors(star);
  if (options.method == TangentMethod::spread) {
    return spread_frame(std::move(frame), edges, options.length);
  }

  Vector3d normal_hat = Vector3d::Zero(), direction = Vector3d::Zero();
  std::vector<bool> along_circle(edges.size(), false);
  if (options.method == TangentMethod::revolution && star.valence() == 4 &&
      revolution_normal(edges, frame.normal, normal_hat, direction)) {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      along_circle[i] =
          std::abs(edges[i].normalized().dot(direction)) > options.revolution_threshold;
    }
    if (!is_one_circle(along_circle)) along_circle.assign(edges.size(), false);
  }
  frame.tangents.reserve(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Vector3d& edge = edges[i];
    Vector3d tangent = project_onto_plane(edge, frame.normal);  // Eq. 10
    if (along_circle[i]) {
      // Sec. 4 projects with N-hat; projecting once more onto the plane of N keeps G1 exact.
      tangent = project_onto_plane(project_onto_plane(edge, normal_hat), frame.normal);
    }
    if (options.length == TangentLength::chord && tangent.norm() > kDegenerateSine * edge.norm()) {
      tangent *= edge.norm() / tangent.norm();
    }
    frame.tangents.push_back(tangent);
  }
  if (star_defect(frame, edges).empty()) return frame;
  // Projected lengths are what folds (an edge along the normal): the chords instead.
  return spread_frame(std::move(frame), edges, TangentLength::chord);
}

Eigen::Matrix<double, 3, 2> tangent_plane_basis(const Vector3d& normal, const Vector3d& tangent) {
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = project_onto_plane(tangent, normal).normalized();
  basis.col(1) = normal.cross(basis.col(0));
  return basis;
}

}  // namespace meshspline::coons
