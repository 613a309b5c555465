#include "coons/quadrangulation.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "coons/cap_flips.hpp"
#include "coons/triangle_pairing.hpp"
#include "mesh/vector_area.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "spline/appendix_e.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;
using Loop = std::vector<int>;
using Key = std::pair<int, int>;

Key key(int a, int b) {
  return a < b ? Key{a, b} : Key{b, a};
}

Vector3d project_onto_plane(const Vector3d& vector, const Vector3d& unit_normal) {
  return vector - vector.dot(unit_normal) * unit_normal;
}

// A point with its unit normal: Hermite data of the surface.
struct SurfacePoint {
  Vector3d position;
  Vector3d normal;
};

// The centre of a facet from the least-squares quadric height function z(x, y) over the plane of
// `normal` through the centroid of `points` that fits their positions and their normals' slopes
// (the normal's slope rows scaled by the points' mean distance, so that both kinds of row are
// lengths); the quadric's point and normal above the centroid. Empty where the fit is
// underdetermined, a normal is not within 90 degrees of `normal`, or the point is further from
// the centroid than the points' mean distance from it (a sliver whose normals lean steeply over
// the plane: catmark_lefthanded_tri face 354 put its centre 250 face sizes away).
std::optional<SurfacePoint> fitted_centre(const std::vector<SurfacePoint>& points,
                                          const Vector3d& normal) {
  Vector3d origin = Vector3d::Zero();
  for (const SurfacePoint& p : points) origin += p.position;
  origin /= static_cast<double>(points.size());
  const Vector3d e1 =
      project_onto_plane(std::abs(normal.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY(), normal)
          .normalized();
  const Vector3d e2 = normal.cross(e1);
  double scale = 0;
  for (const SurfacePoint& p : points) scale += (p.position - origin).norm();
  scale /= static_cast<double>(points.size());
  Eigen::MatrixXd a(3 * points.size(), 6);
  Eigen::VectorXd b(3 * points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vector3d d = points[k].position - origin;
    const double x = d.dot(e1), y = d.dot(e2), up = points[k].normal.dot(normal);
    if (!(up > 0)) return std::nullopt;
    a.row(3 * k) << 1, x, y, x * x, x * y, y * y;
    b(3 * k) = d.dot(normal);
    a.row(3 * k + 1) << 0, scale, 0, 2 * scale * x, scale * y, 0;
    b(3 * k + 1) = -scale * points[k].normal.dot(e1) / up;
    a.row(3 * k + 2) << 0, 0, scale, 0, scale * x, 2 * scale * y;
    b(3 * k + 2) = -scale * points[k].normal.dot(e2) / up;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 6) return std::nullopt;
  const Eigen::VectorXd z = qr.solve(b);
  if (!(std::abs(z(0)) <= scale)) return std::nullopt;
  return SurfacePoint{origin + z(0) * normal, (normal - z(1) * e1 - z(2) * e2).normalized()};
}

// Sec. 5.2's test of a corner at `at` between sides to `before` and `after`, extended to reflex
// corners: its angle in the tangent plane, counter-clockwise from the side to `after` to the side
// to `before`, is above pi - eps (for a convex corner, [[V_i]] . [[V_j]] < -cos eps as printed).
// A reflex corner folds the vertex star as a straight one does.
bool is_straight_or_reflex(const Vector3d& before, const Vector3d& at, const Vector3d& after,
                           const Vector3d& unit_normal, double eps) {
  const Vector3d u = project_onto_plane(before - at, unit_normal);
  const Vector3d w = project_onto_plane(after - at, unit_normal);
  if (!(u.norm() > 0 && w.norm() > 0)) return false;
  double angle = std::atan2(unit_normal.dot(w.cross(u)), w.dot(u));
  if (angle < 0) angle += 2 * std::numbers::pi;
  return angle > std::numbers::pi - eps;
}

// A side of the working mesh that is part of an input edge: the edge's spanning curve (in the
// direction of its halfedge 2e) on [start, end], vertex `at_start` at `start`.
struct EdgePart {
  EdgeId edge;
  int at_start = -1;
  double start = 0, end = 1;
};

struct Face {
  Loop corners;
  FaceId source;
};

class Quadrangulator {
 public:
  // `flat`: faces of `mesh` whose middles go on chords (is_flat_side) and whose centres are the
  // mean of their corners.
  Quadrangulator(const PolyMesh& mesh, std::span<const Vector3d> normals,
                 const QuadrangulationOptions& options, std::set<FaceId> flat)
      : mesh_(mesh), options_(options), flat_(std::move(flat)) {
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
      positions_.push_back(mesh.position(VertexId(v)));
      normals_.push_back(normals[v]);
      source_vertex_.emplace_back(v);
    }
    spanning_curves(normals);
    for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
      Face face{{}, FaceId(f)};
      for (const HalfedgeId h : mesh.face_halfedges(FaceId(f)))
        face.corners.push_back(static_cast<int>(mesh.tail(h).index()));
      faces_.push_back(std::move(face));
    }
  }

  QuadMesh run() {
    split_t_corners();
    split_into_quads();
    return quad_mesh();
  }

  // Sec. 4 tangents (with the revolution enhancement) and Eq. 11 second derivatives at both
  // ends give each input edge its spanning curve (Appendix E).
  void spanning_curves(std::span<const Vector3d> normals) {
    std::vector<std::vector<Vector3d>> tangents(mesh_.num_vertices());
    std::vector<int> index(mesh_.num_halfedges(), -1);
    for (std::size_t v = 0; v < mesh_.num_vertices(); ++v) {
      VertexStar star{mesh_.position(VertexId(v)), {}, normals[v]};
      const std::vector<HalfedgeId> out = mesh_.outgoing(VertexId(v));
      for (std::size_t i = 0; i < out.size(); ++i) {
        star.neighbours.push_back(mesh_.position(mesh_.head(out[i])));
        index[out[i].index()] = static_cast<int>(i);
      }
      // At a boundary vertex (the gap across the boundary is no corner) and where even the
      // spread tangents fold, Eq. 10 still defines each edge's tangent.
      if (!mesh_.is_boundary(VertexId(v))) {
        try {
          tangents[v] = vertex_frame(star, options_.tangents).tangents;
          continue;
        } catch (const InputError&) {
        }
      }
      for (const Vector3d& n : star.neighbours)
        tangents[v].push_back(project_onto_plane(n - star.position, normals[v]));
    }
    for (std::size_t e = 0; e < mesh_.num_edges(); ++e) {
      const HalfedgeId h = mesh_.halfedge(EdgeId(e));
      const HalfedgeId o = mesh_.opposite(h);
      const std::size_t a = mesh_.tail(h).index(), b = mesh_.head(h).index();
      const Vector3d va = tangents[a][index[h.index()]], vb = tangents[b][index[o.index()]];
      const Vector3d ca = 2.0 * (positions_[b] - positions_[a]).dot(normals[a]) * normals[a];
      const Vector3d cb = 2.0 * (positions_[a] - positions_[b]).dot(normals[b]) * normals[b];
      curves_.push_back(
          spline::bspline_from_end_jets<3>(positions_[a], va, ca, positions_[b], vb, cb));
      parts_[key(static_cast<int>(a), static_cast<int>(b))] = {EdgeId(e), static_cast<int>(a), 0,
                                                               1};
    }
  }

  // The loop with the middle vertices of its split sides inserted.
  Loop expanded(const Loop& corners) const {
    Loop loop;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      loop.push_back(corners[i]);
      append_middles(corners[i], corners[(i + 1) % corners.size()], loop);
    }
    return loop;
  }

  void append_middles(int a, int b, Loop& loop) const {
    const auto it = middles_.find(key(a, b));
    if (it == middles_.end()) return;
    append_middles(a, it->second, loop);
    loop.push_back(it->second);
    append_middles(it->second, b, loop);
  }

  // Whether the middle of side (a, b) of a facet of input face `face` goes on its chord: on an
  // input edge, where a face of the edge is flat; inside an input face, where that face is.
  bool is_flat_side(int a, int b, FaceId face) const {
    const auto part = parts_.find(key(a, b));
    if (part == parts_.end()) return flat_.contains(face);
    const HalfedgeId h = mesh_.halfedge(part->second.edge);
    return flat_.contains(mesh_.face(h)) || flat_.contains(mesh_.face(mesh_.opposite(h)));
  }

  // The middle vertex of side (a, b) of a facet of input face `face`, made if it does not exist
  // yet.
  int middle(int a, int b, FaceId face) {
    const auto it = middles_.find(key(a, b));
    if (it != middles_.end()) return it->second;
    const Vector3d chord = positions_[b] - positions_[a];
    const bool flat = is_flat_side(a, b, face);
    const auto part = parts_.find(key(a, b));
    if (part != parts_.end()) {
      const EdgePart p = part->second;
      const double t = 0.5 * (p.start + p.end);
      const std::vector<Vector3d> d = curves_[p.edge.index()].derivatives(t, 1);
      const Vector3d position = flat ? Vector3d(positions_[a] + 0.5 * chord) : d[0];
      const Vector3d tangent = flat ? chord : d[1];
      const HalfedgeId h = mesh_.halfedge(p.edge);
      const Vector3d n0 = normals_[mesh_.tail(h).index()], n1 = normals_[mesh_.head(h).index()];
      const Vector3d normal = ((1 - t) * n0 + t * n1).normalized();
      const int other = p.at_start == a ? b : a;
      const int m = add_vertex(position, project_onto_plane(normal, tangent.normalized()));
      parts_[key(p.at_start, m)] = {p.edge, p.at_start, p.start, t};
      parts_[key(m, other)] = {p.edge, m, t, p.end};
      middles_[key(a, b)] = m;
      return m;
    }
    const Vector3d normal = (normals_[a] + normals_[b]).normalized();
    if (flat) {
      const int m =
          add_vertex(positions_[a] + 0.5 * chord, project_onto_plane(normal, chord.normalized()));
      middles_[key(a, b)] = m;
      return m;
    }
    // A side inside an input face: the Appendix E curve of the projected chord (Eq. 10-11).
    const Vector3d va = project_onto_plane(chord, normals_[a]);
    const Vector3d vb = project_onto_plane(-chord, normals_[b]);
    const Vector3d ca = 2.0 * chord.dot(normals_[a]) * normals_[a];
    const Vector3d cb = -2.0 * chord.dot(normals_[b]) * normals_[b];
    const auto curve =
        spline::bspline_from_end_jets<3>(positions_[a], va, ca, positions_[b], vb, cb);
    const std::vector<Vector3d> d = curve.derivatives(0.5, 1);
    const int m = add_vertex(d[0], project_onto_plane(normal, d[1].normalized()));
    middles_[key(a, b)] = m;
    return m;
  }

  int add_vertex(const Vector3d& position, const Vector3d& normal) {
    positions_.push_back(position);
    normals_.push_back(normal.normalized());
    source_vertex_.emplace_back();
    return static_cast<int>(positions_.size()) - 1;
  }

  // Sec. 5.1: the loop's quads around its centre, with the middles of all its sides.
  void quadrangulate(const Loop& loop, FaceId source, std::vector<Face>& out) {
    const int n = static_cast<int>(loop.size());
    std::vector<int> m(n);
    Vector3d centre = Vector3d::Zero(), normal = Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const int vi = loop[i], vj = loop[(i + 1) % n];
      const int vi_minus = loop[(i + n - 1) % n], vj_plus = loop[(i + 2) % n];
      m[i] = middle(vi, vj, source);
      const Vector3d edge_normal = 0.5 * (normals_[vi] + normals_[vj]);
      const Vector3d cross_tangent = (positions_[vi] - positions_[vj]).cross(edge_normal);
      const double reach = ((positions_[vj_plus] - positions_[vj]).norm() +
                            (positions_[vi_minus] - positions_[vi]).norm()) /
                           8.0;
      centre += positions_[m[i]] + reach * cross_tangent.normalized();
      normal += normals_[vi];
    }
    std::vector<SurfacePoint> boundary;
    for (int i = 0; i < n; ++i) {
      boundary.push_back({positions_[loop[i]], normals_[loop[i]]});
      boundary.push_back({positions_[m[i]], normals_[m[i]]});
    }
    const bool flat = flat_.contains(source);
    const std::optional<SurfacePoint> fitted = options_.centre == CentrePoint::fitted && !flat
                                                   ? fitted_centre(boundary, normal.normalized())
                                                   : std::nullopt;
    if (flat) {
      centre = Vector3d::Zero();
      for (const int v : loop) centre += positions_[v];
    }
    const int c =
        fitted ? add_vertex(fitted->position, fitted->normal) : add_vertex(centre / n, normal);
    for (int i = 0; i < n; ++i) out.push_back({{loop[i], m[i], c, m[(i + n - 1) % n]}, source});
  }

  // Whether the corner at loop[i] is a T-corner (Sec. 5.2): between the halves of a side split by
  // a neighbour, between the two input edges of an interior input vertex of valence 2 (its two
  // facets share both), or straight or reflex in its tangent plane.
  bool is_t_corner(const Loop& loop, std::size_t i) const {
    const std::size_t n = loop.size();
    const int before = loop[(i + n - 1) % n], at = loop[i], after = loop[(i + 1) % n];
    const auto it = middles_.find(key(before, after));
    if (it != middles_.end() && it->second == at) return true;
    if (is_valence_two(at) && parts_.contains(key(before, at)) && parts_.contains(key(at, after)))
      return true;
    return is_straight_or_reflex(positions_[before], positions_[at], positions_[after],
                                 normals_[at], options_.t_corner_angle);
  }

  bool is_valence_two(int v) const {
    if (v >= static_cast<int>(mesh_.num_vertices())) return false;
    const VertexId vertex(static_cast<std::size_t>(v));
    return mesh_.valence(vertex) == 2 && !mesh_.is_boundary(vertex);
  }

  // The split that removes a T-corner of the loop: the loop turned to start at the T-corner (a
  // triangle's with the middle of its opposite input edge inserted) and the corner to split it
  // to; empty when no T-corner can be removed.
  std::optional<std::pair<Loop, std::size_t>> t_corner_split(const Loop& loop, FaceId source) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (!is_t_corner(loop, i)) continue;
      Loop turned = loop;
      std::rotate(turned.begin(), turned.begin() + static_cast<long>(i), turned.end());
      if (turned.size() > 3) {
        if (const std::optional<std::size_t> j = opposite_corner(turned)) return {{turned, *j}};
        continue;
      }
      const auto part = parts_.find(key(turned[1], turned[2]));
      if (part == parts_.end() || part->second.start != 0 || part->second.end != 1) continue;
      turned.insert(turned.begin() + 2, middle(turned[1], turned[2], source));
      return {{turned, 2}};
    }
    return std::nullopt;
  }

  // How far from 0 and from pi the angle at `at` between the sides to a and b is, in its
  // tangent plane.
  double distance_from_straight(int a, int at, int b) const {
    const Vector3d u = project_onto_plane(positions_[a] - positions_[at], normals_[at]);
    const Vector3d w = project_onto_plane(positions_[b] - positions_[at], normals_[at]);
    const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
    return std::min(angle, std::numbers::pi - angle);
  }

  // The corner loop[j] (2 <= j <= n - 2) to split the T-corner loop[0] to: of those not joined
  // to it yet (by an input edge or an earlier split), the one whose four new corners stay
  // furthest from straight or zero angles.
  std::optional<std::size_t> opposite_corner(const Loop& loop) const {
    const std::size_t n = loop.size();
    std::optional<std::size_t> best;
    double best_distance = -1;
    for (std::size_t j = 2; j + 1 < n; ++j) {
      const Key diagonal = key(loop[0], loop[j]);
      if (parts_.contains(diagonal) || diagonals_.contains(diagonal)) continue;
      const double distance = std::min({distance_from_straight(loop[n - 1], loop[0], loop[j]),
                                        distance_from_straight(loop[j], loop[0], loop[1]),
                                        distance_from_straight(loop[j - 1], loop[j], loop[0]),
                                        distance_from_straight(loop[0], loop[j], loop[j + 1])});
      if (distance > best_distance) {
        best = j;
        best_distance = distance;
      }
    }
    return best;
  }

  // Sec. 5.2 at the corners of the input facets: a facet is split from a T-corner to an opposite
  // corner until no T-corner a split removes is left; a triangle's T-corner first gets the middle
  // of the opposite input edge, which makes a T-corner in the neighbour. Terminates: a split
  // lowers the sum over facets of (corners - 3) by one, and a middle, made at most once per input
  // edge, raises it by two.
  void split_t_corners() {
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<Face> next;
      for (const Face& face : faces_) {
        Loop loop = expanded(face.corners);
        const auto split = t_corner_split(loop, face.source);
        if (!split) {
          next.push_back({std::move(loop), face.source});
          continue;
        }
        changed = true;
        const auto& [turned, j] = *split;
        diagonals_.insert(key(turned[0], turned[j]));
        const auto end = turned.begin() + static_cast<long>(j) + 1;
        next.push_back({Loop(turned.begin(), end), face.source});
        Loop second(end - 1, turned.end());
        second.push_back(turned[0]);
        next.push_back({std::move(second), face.source});
      }
      faces_ = std::move(next);
    }
  }

  // The sides of the loop to split, given the sides split so far: all of a facet that is not a
  // quad (Sec. 5.1); of a quad, the opposite of a lone split side (a strip of Sec. 5.2), and all
  // four when two adjacent sides or three are split.
  std::vector<bool> sides_to_split(const Loop& loop, const std::set<Key>& split) const {
    const std::size_t n = loop.size();
    std::vector<bool> sides(n);
    for (std::size_t i = 0; i < n; ++i) sides[i] = split.contains(key(loop[i], loop[(i + 1) % n]));
    const auto count = std::count(sides.begin(), sides.end(), true);
    if (n != 4 || count == 3 || (count == 2 && sides[0] != sides[2]))
      return std::vector<bool>(n, true);
    if (count == 1) {
      for (std::size_t i = 0; i < 2; ++i) sides[i] = sides[i + 2] = sides[i] || sides[i + 2];
    }
    return sides;
  }

  // Sec. 5.1 and 5.2 on the facets left by split_t_corners: the split sides are closed under
  // sides_to_split (terminates: each round splits more of the finitely many sides, none twice);
  // then a quad with two opposite sides split becomes two quads, and every other facet with a
  // split side becomes quads around a centre.
  void split_into_quads() {
    std::set<Key> split;
    for (bool changed = true; changed;) {
      changed = false;
      for (const Face& face : faces_) {
        const Loop& loop = face.corners;
        const std::vector<bool> sides = sides_to_split(loop, split);
        for (std::size_t i = 0; i < loop.size(); ++i) {
          if (sides[i]) changed |= split.insert(key(loop[i], loop[(i + 1) % loop.size()])).second;
        }
      }
    }
    std::vector<Face> quads;
    for (const Face& face : faces_) {
      const std::vector<bool> sides = sides_to_split(face.corners, split);
      const auto count = std::count(sides.begin(), sides.end(), true);
      if (count == 0) {
        quads.push_back(face);
      } else if (face.corners.size() == 4 && count == 2) {
        Loop q = face.corners;
        if (!sides[0]) std::rotate(q.begin(), q.begin() + 1, q.end());
        const int m0 = middle(q[0], q[1], face.source), m2 = middle(q[2], q[3], face.source);
        quads.push_back({{q[0], m0, m2, q[3]}, face.source});
        quads.push_back({{m0, q[1], q[2], m2}, face.source});
      } else {
        quadrangulate(face.corners, face.source, quads);
      }
    }
    faces_ = std::move(quads);
  }

  QuadMesh quad_mesh() const {
    PolygonSoup soup;
    soup.positions = positions_;
    for (const Face& face : faces_) {
      std::vector<VertexId> corners;
      for (const int v : face.corners) corners.emplace_back(static_cast<std::size_t>(v));
      soup.faces.push_back(std::move(corners));
    }
    PolyMesh quads_mesh(soup);
    QuadMesh quads{std::move(quads_mesh), {}, {}, {}, {}, {}};
    const PolyMesh& q = quads.mesh;
    for (const Face& face : faces_) quads.source_face.push_back(face.source);
    for (std::size_t v = 0; v < q.num_vertices(); ++v) {
      const std::size_t w = q.source_vertex(VertexId(v)).index();
      quads.source_vertex.push_back(source_vertex_[w]);
      quads.normals.emplace_back(normals_[w]);
    }
    for (std::size_t e = 0; e < q.num_edges(); ++e) {
      const HalfedgeId h = q.halfedge(EdgeId(e));
      const int a = static_cast<int>(q.source_vertex(q.tail(h)).index());
      const int b = static_cast<int>(q.source_vertex(q.head(h)).index());
      const auto part = parts_.find(key(a, b));
      quads.source_edge.push_back(part == parts_.end() ? EdgeId() : part->second.edge);
    }
    replace_folding_normals(quads);
    return quads;
  }

  // An added interior vertex whose interpolated normal the star of the quad mesh cannot take (it
  // points against the star, or even the spread tangents fold) gets the star's Sec. 4 normal.
  void replace_folding_normals(QuadMesh& quads) const {
    const std::vector<VertexStar> stars = vertex_stars(quads);
    for (std::size_t v = 0; v < stars.size(); ++v) {
      if (quads.source_vertex[v].valid() || quads.mesh.is_boundary(VertexId(v))) continue;
      try {
        vertex_frame(stars[v], options_.tangents);
      } catch (const InputError&) {
        VertexStar own = stars[v];
        own.prescribed_normal.reset();
        try {
          quads.normals[v] = vertex_normal(own);
        } catch (const InputError&) {
        }
      }
    }
  }

  const PolyMesh& mesh_;
  QuadrangulationOptions options_;
  std::set<FaceId> flat_;
  std::vector<Vector3d> positions_;
  std::vector<Vector3d> normals_;
  std::vector<VertexId> source_vertex_;
  std::vector<Curve3> curves_;     // per input edge
  std::map<Key, EdgePart> parts_;  // sides on input edges
  std::map<Key, int> middles_;     // split sides
  std::set<Key> diagonals_;        // sides made by T-corner splits
  std::vector<Face> faces_;
};

// The faces of the quadrangulated mesh with a quad that folds at a corner: the normal there is
// 90 degrees or more from the quad's vector area.
std::set<FaceId> faces_with_folded_quads(const QuadMesh& quads) {
  std::set<FaceId> folded;
  for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
    const Vector3d area = mesh::vector_area(quads.mesh, FaceId(f));
    for (const HalfedgeId h : quads.mesh.face_halfedges(FaceId(f))) {
      const std::optional<Vector3d>& normal = quads.normals[quads.mesh.tail(h).index()];
      if (normal && !(normal->dot(area) > 0)) folded.insert(quads.source_face[f]);
    }
  }
  return folded;
}

// The quadrangulation with the middles and centres of the faces whose quads fold placed on
// chords, where that unfolds them (a sliver triangle, whose middles on curved spanning curves
// cross: catmark_bishop face 913); a face whose quads fold on chords too (a reflex corner) goes
// back to curves. Each round but the last makes a face flat or takes one back for good, so the
// rounds end.
QuadMesh quadrangulate_unfolded(const PolyMesh& mesh, std::span<const Vector3d> normals,
                                const QuadrangulationOptions& options) {
  std::set<FaceId> flat, unhelped;
  for (;;) {
    QuadMesh quads = Quadrangulator(mesh, normals, options, flat).run();
    bool changed = false;
    for (const FaceId f : faces_with_folded_quads(quads)) {
      if (flat.contains(f)) {
        flat.erase(f);
        changed |= unhelped.insert(f).second;
      } else if (!unhelped.contains(f)) {
        changed |= flat.insert(f).second;
      }
    }
    if (!changed) return quads;
  }
}

// Adds to `apart` the edge between the two triangles of every pair that the quadrangulation cut
// into four around a centre (its sides split by the middles of the triangles beside it); false
// if none was added. Each call that returns true adds one edge at least, so the pairing rounds
// end.
// The number of quads each face of the paired mesh became.
std::vector<int> quads_per_face(const PairedMesh& paired, const QuadMesh& quads) {
  std::vector<int> parts(paired.mesh.num_faces(), 0);
  for (const FaceId f : quads.source_face) ++parts[f.index()];
  return parts;
}

bool leave_cut_pairs_apart(const PairedMesh& paired, const QuadMesh& quads,
                           std::set<EdgeId>& apart) {
  const std::vector<int> parts = quads_per_face(paired, quads);
  const std::size_t before = apart.size();
  for (std::size_t f = 0; f < parts.size(); ++f) {
    if (parts[f] == 4 && paired.removed_edge[f].valid()) apart.insert(paired.removed_edge[f]);
  }
  return apart.size() > before;
}

}  // namespace

bool needs_quadrangulation(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                           const QuadrangulationOptions& options) {
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.valence(VertexId(v)) == 2 && !mesh.is_boundary(VertexId(v))) return true;
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> hs = mesh.face_halfedges(FaceId(f));
    if (hs.size() != 4) return true;
    for (std::size_t i = 0; i < 4; ++i) {
      const VertexId at = mesh.tail(hs[i]);
      if (is_straight_or_reflex(mesh.position(mesh.tail(hs[(i + 3) % 4])), mesh.position(at),
                                mesh.position(mesh.head(hs[i])), normals[at.index()],
                                options.t_corner_angle))
        return true;
    }
  }
  return false;
}

QuadMesh quadrangulate(const PolyMesh& mesh, const QuadrangulationOptions& options) {
  return quadrangulate(mesh, vertex_normals(mesh).normals, options);
}

QuadMesh quadrangulate(const PolyMesh& mesh, std::span<const Eigen::Vector3d> normals,
                       const QuadrangulationOptions& options) {
  if (normals.size() != mesh.num_vertices()) {
    throw InputError("quadrangulation: " + std::to_string(normals.size()) + " normals for " +
                     std::to_string(mesh.num_vertices()) + " vertices");
  }
  if (!options.pair_triangles) return quadrangulate_unfolded(mesh, normals, options);
  const FlippedMesh flipped = flip_caps(mesh);
  std::set<EdgeId> apart;
  PairedMesh paired = pair_triangles(flipped.mesh);
  QuadMesh quads = quadrangulate_unfolded(paired.mesh, normals, options);
  while (!options.keep_cut_pairs && leave_cut_pairs_apart(paired, quads, apart)) {
    paired = pair_triangles(flipped.mesh, apart);
    quads = quadrangulate_unfolded(paired.mesh, normals, options);
  }
  // The corners of what a quad stands on where that is no input face and the quad is not its
  // whole: a pair of triangles cut into four around a centre, or a triangle made by a flip. (The
  // quads of a pair cut otherwise, by T-corner splits, keep the first triangle as their face.)
  const std::vector<int> parts = quads_per_face(paired, quads);
  const auto corners_of = [](const PolyMesh& m, FaceId f) {
    std::array<VertexId, 4> corners{};
    const std::vector<HalfedgeId> sides = m.face_halfedges(f);
    for (std::size_t k = 0; k < sides.size(); ++k) corners[k] = m.tail(sides[k]);
    return corners;
  };
  bool any_corners = false;
  for (const FaceId f : quads.source_face) {
    std::array<VertexId, 4> corners{};
    if (paired.removed_edge[f.index()].valid() && parts[f.index()] == 4) {
      corners = corners_of(paired.mesh, f);
    } else if (!flipped.source_face[paired.source_face[f.index()].index()].valid()) {
      corners = corners_of(flipped.mesh, paired.source_face[f.index()]);
    }
    any_corners = any_corners || corners[0].valid();
    quads.source_corners.push_back(corners);
  }
  if (!any_corners) quads.source_corners.clear();
  for (FaceId& f : quads.source_face)
    f = flipped.source_face[paired.source_face[f.index()].index()];
  for (EdgeId& e : quads.source_edge) {
    if (e.valid()) e = flipped.source_edge[paired.source_edge[e.index()].index()];
  }
  return quads;
}

}  // namespace meshspline::coons
