#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "base/decimal.hpp"
#include "mesh/corner_normals.hpp"
#include "mesh/vector_area.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"

namespace meshspline {
namespace mesh {

AveragedNormals average_corner_normals(std::size_t num_vertices,
                                       const std::vector<CornerNormal>& corners) {
  AveragedNormals result;
  result.normals.assign(num_vertices, Eigen::Vector3d::Zero());
  for (const CornerNormal& c : corners) {
    if (c.normal.norm() > 0.0) result.normals[c.vertex] += c.normal.normalized();
  }
  for (Eigen::Vector3d& n : result.normals) {
    if (n.norm() > 0.0) {
      n.normalize();
      ++result.agreement.vertices_with_normals;
    }
  }
  std::vector<double> max_angle(num_vertices, 0.0);
  for (const CornerNormal& c : corners) {
    const Eigen::Vector3d& mean = result.normals[c.vertex];
    if (c.normal.norm() == 0.0 || mean.norm() == 0.0) continue;
    double angle =
        std::atan2(c.normal.normalized().cross(mean).norm(), c.normal.normalized().dot(mean)) *
        180.0 / std::numbers::pi;
    max_angle[c.vertex] = std::max(max_angle[c.vertex], angle);
  }
  for (double a : max_angle) {
    if (a > kNormalAgreementDegrees) ++result.agreement.disagreeing_vertices;
    result.agreement.max_angle_degrees = std::max(result.agreement.max_angle_degrees, a);
  }
  return result;
}

}  // namespace mesh

namespace {

// The unit sum of the Newell area vectors of the faces around v (zero if they cancel): the
// normal where the Sec. 4 sum vanishes, as at a vertex of valence 2 whose two edges are collinear.
Eigen::Vector3d face_area_normal(const PolyMesh& mesh, VertexId v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const HalfedgeId out : mesh.outgoing(v)) {
    if (!mesh.is_boundary(out)) sum += mesh::vector_area(mesh, mesh.face(out));
  }
  return sum.normalized();
}

}  // namespace

// Seed 000, Sec. 4 ("Structural derivatives"): for a vertex v with neighbours
// v_0, ..., v_{nn-1} anti-clockwise, N = [[ sum_{i=0}^{nn-1} (v_i - v) x (v_{(i+1) mod nn} - v) ]]
// with [[x]] = x / |x|. Consecutive neighbours a = head(h), b = head(rotate(h)) span the face
// of h; at a boundary vertex the outgoing boundary halfedge has no face and its pair is left out.
std::vector<Eigen::Vector3d> estimated_vertex_normals(const PolyMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.num_vertices());
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    const VertexId v(i);
    const Eigen::Vector3d& p = mesh.position(v);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (HalfedgeId h : mesh.outgoing(v)) {
      if (mesh.is_boundary(h)) continue;
      sum += (mesh.position(mesh.head(h)) - p).cross(mesh.position(mesh.head(mesh.rotate(h))) - p);
    }
    normals[i] = sum.norm() > 0.0 ? sum.normalized() : face_area_normal(mesh, v);
  }
  return normals;
}

namespace {

std::vector<Eigen::Vector3d> face_areas(const PolyMesh& mesh) {
  std::vector<Eigen::Vector3d> areas;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    areas.push_back(mesh::vector_area(mesh, FaceId(f)));
  return areas;
}

// The face at v furthest from the unit normal n, and the cosine of their angle (1 when every
// face at v has no area).
struct FurthestFace {
  FaceId face;
  double cosine = 1;
};

FurthestFace furthest_face(const PolyMesh& mesh, const std::vector<Eigen::Vector3d>& areas,
                           VertexId v, const Eigen::Vector3d& n) {
  FurthestFace furthest;
  for (const HalfedgeId h : mesh.outgoing(v)) {
    if (mesh.is_boundary(h)) continue;
    const Eigen::Vector3d& area = areas[mesh.face(h).index()];
    if (!(area.norm() > 0)) continue;
    const double cosine = n.dot(area.normalized());
    if (cosine < furthest.cosine) furthest = {mesh.face(h), cosine};
  }
  return furthest;
}

// Less than 90 degrees from every face at v.
bool faces_agree(const PolyMesh& mesh, const std::vector<Eigen::Vector3d>& areas, VertexId v,
                 const Eigen::Vector3d& n) {
  return n.allFinite() && n.norm() > 0 && furthest_face(mesh, areas, v, n).cosine > 0;
}

// Thuermer and Wuethrich 1998: sum over the faces at v of the corner angle times the unit face
// normal, made unit.
Eigen::Vector3d angle_weighted_normal(const PolyMesh& mesh,
                                      const std::vector<Eigen::Vector3d>& areas, VertexId v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& p = mesh.position(v);
  for (const HalfedgeId h : mesh.outgoing(v)) {
    if (mesh.is_boundary(h) || !(areas[mesh.face(h).index()].norm() > 0)) continue;
    const Eigen::Vector3d a = mesh.position(mesh.head(h)) - p;
    const Eigen::Vector3d b = mesh.position(mesh.tail(mesh.prev(h))) - p;
    sum += std::atan2(a.cross(b).norm(), a.dot(b)) * areas[mesh.face(h).index()].normalized();
  }
  return sum.normalized();
}

// The unit normal furthest from the nearest face at v: n = p / |p| for p the point of the convex
// hull of the unit face normals f_i nearest the origin, since max over |n| = 1 of min_i n . f_i
// is |p| (positive when a hemisphere holds every f_i). p by Frank-Wolfe with exact line search
// from the mean of the f_i; it stops where no f_i is nearer to the origin along p.
Eigen::Vector3d cone_centre_normal(const PolyMesh& mesh, const std::vector<Eigen::Vector3d>& areas,
                                   VertexId v) {
  std::vector<Eigen::Vector3d> faces;
  for (const HalfedgeId h : mesh.outgoing(v)) {
    if (!mesh.is_boundary(h) && areas[mesh.face(h).index()].norm() > 0)
      faces.push_back(areas[mesh.face(h).index()].normalized());
  }
  if (faces.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& f : faces) p += f / static_cast<double>(faces.size());
  constexpr int kSteps = 200;
  for (int step = 0; step < kSteps; ++step) {
    const Eigen::Vector3d& nearest = *std::min_element(
        faces.begin(), faces.end(),
        [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return p.dot(a) < p.dot(b); });
    const Eigen::Vector3d d = nearest - p;
    if (!(p.dot(d) < 0)) break;
    p += std::min(1.0, -p.dot(d) / d.squaredNorm()) * d;
  }
  return p.normalized();
}

// Sec. 4's estimate where it is less than 90 degrees from every face at the vertex; elsewhere the
// first of the angle-weighted normal and the cone centre that is, else the one of the three
// closest to the faces.
std::vector<Eigen::Vector3d> consistent_estimated_normals(
    const PolyMesh& mesh, const std::vector<Eigen::Vector3d>& areas) {
  std::vector<Eigen::Vector3d> normals = estimated_vertex_normals(mesh);
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    const VertexId v(i);
    if (faces_agree(mesh, areas, v, normals[i])) continue;
    double best = normals[i].norm() > 0 ? furthest_face(mesh, areas, v, normals[i]).cosine : -2.0;
    for (const Eigen::Vector3d& candidate :
         {angle_weighted_normal(mesh, areas, v), cone_centre_normal(mesh, areas, v)}) {
      if (!(candidate.norm() > 0) || !candidate.allFinite()) continue;
      const double cosine = furthest_face(mesh, areas, v, candidate).cosine;
      if (cosine <= best) continue;
      normals[i] = candidate;
      best = cosine;
      if (cosine > 0) break;
    }
  }
  return normals;
}

// The file's corner normals averaged per vertex (zero where it gives none).
mesh::AveragedNormals file_normals(const PolyMesh& mesh) {
  std::vector<mesh::CornerNormal> corners;
  corners.reserve(mesh.num_halfedges());
  for (std::size_t h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary(HalfedgeId(h))) {
      corners.push_back({mesh.tail(HalfedgeId(h)).index(), mesh.corner_normal(HalfedgeId(h))});
    }
  }
  return mesh::average_corner_normals(mesh.num_vertices(), corners);
}

}  // namespace

NormalPolicy normal_policy(std::string_view name, std::string_view option) {
  if (name == "auto") return NormalPolicy::kAuto;
  if (name == "file") return NormalPolicy::kFile;
  if (name == "estimated") return NormalPolicy::kEstimated;
  throw InputError(std::string(option) + " must be auto, file or estimated, not '" +
                   std::string(name) + "'");
}

VertexNormals vertex_normals(const PolyMesh& mesh, NormalPolicy policy) {
  VertexNormals result;
  const std::vector<Eigen::Vector3d> areas =
      policy == NormalPolicy::kFile ? std::vector<Eigen::Vector3d>{} : face_areas(mesh);
  const auto estimate = [&] {
    return policy == NormalPolicy::kFile ? estimated_vertex_normals(mesh)
                                         : consistent_estimated_normals(mesh, areas);
  };
  if (!mesh.has_corner_normals() || policy == NormalPolicy::kEstimated) {
    result.normals = estimate();
    result.estimated = mesh.num_vertices();
    return result;
  }
  mesh::AveragedNormals averaged = file_normals(mesh);
  result.agreement = averaged.agreement;
  result.normals = std::move(averaged.normals);
  result.source = NormalSource::kFile;
  std::vector<std::size_t> replaced;  // of result.replaced, numbered as the mesh numbers them
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    const VertexId v(i);
    const Eigen::Vector3d& n = result.normals[i];
    if (n.norm() == 0.0) {
      replaced.push_back(i);
      result.replaced.push_back({mesh.source_vertex(v), NormalDefect::kMissing, {}, 0});
    } else if (policy == NormalPolicy::kAuto && !faces_agree(mesh, areas, v, n)) {
      const FurthestFace face = furthest_face(mesh, areas, v, n);
      replaced.push_back(i);
      result.replaced.push_back(
          {mesh.source_vertex(v), NormalDefect::kFacingAway, face.face,
           std::acos(std::clamp(face.cosine, -1.0, 1.0)) * 180 / std::numbers::pi});
    }
  }
  if (result.replaced.empty()) return result;
  const std::vector<Eigen::Vector3d> estimated = estimate();
  for (const std::size_t i : replaced) result.normals[i] = estimated[i];
  result.estimated = result.replaced.size();
  result.source = NormalSource::kFileAndEstimated;
  return result;
}

void require_defined_normals(const PolygonSoup& soup, NormalPolicy policy) {
  if (policy == NormalPolicy::kFile && soup.dangling_normal_corners > 0)
    throw InputError(soup.dangling_normal);
}

std::string describe_replaced_normals(const std::vector<ReplacedNormal>& replaced,
                                      std::size_t num_vertices, const PolygonSoup& soup,
                                      NormalPolicy policy) {
  constexpr std::size_t kNamed = 3;
  std::string text;
  if (policy == NormalPolicy::kEstimated) return text;
  if (!replaced.empty()) {
    text = "the file's normal is not used at " + std::to_string(replaced.size()) + " of " +
           std::to_string(num_vertices) + " vertices, estimated there instead: ";
    for (std::size_t i = 0; i < std::min(replaced.size(), kNamed); ++i) {
      const ReplacedNormal& r = replaced[i];
      text += (i == 0 ? "" : "; ") + describe_vertex(soup, r.vertex) +
              (r.defect == NormalDefect::kMissing
                   ? std::string(" has none (or a zero one)")
                   : " is " + base::decimal(r.degrees) + " degrees from " +
                         describe_face(soup, r.face) + ", which it touches");
    }
    if (replaced.size() > kNamed)
      text += "; and " + std::to_string(replaced.size() - kNamed) + " more";
  }
  if (soup.dangling_normal_corners > 0) {
    text +=
        (text.empty() ? "" : "; ") + std::to_string(soup.dangling_normal_corners) +
        " face corners name normals the file does not define (" + soup.dangling_normal + ")" +
        (replaced.empty() && soup.corner_normals.empty() ? ", so every normal is estimated" : "");
  }
  return text;
}

}  // namespace meshspline
