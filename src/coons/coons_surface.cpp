#include "meshspline/coons.hpp"

#include <memory>
#include <utility>

#include "base/stopwatch.hpp"
#include "meshspline/error.hpp"

#include "coons/coons_build.hpp"
#include "coons/coons_patch_source.hpp"
#include "coons/quad_mesh.hpp"
#include "coons/quadrangulation.hpp"
#include "mesh/bounding_box.hpp"
#include "spline/moved_patches.hpp"

namespace meshspline {
namespace {

// The soup a PolyMesh stands for (vertices in PolyMesh order, faces from corner 0, one
// listed normal per corner the mesh has a normal at), so that validate_coons_input can judge it.
PolygonSoup soup_of(const PolyMesh& mesh) {
  PolygonSoup soup;
  soup.positions = mesh.positions();
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    std::vector<VertexId> face;
    std::vector<std::int32_t> normals;
    for (const HalfedgeId h : mesh.face_halfedges(FaceId(f))) {
      face.push_back(mesh.tail(h));
      if (!mesh.has_corner_normals() || mesh.corner_normal(h).isZero()) {
        normals.push_back(-1);
        continue;
      }
      normals.push_back(static_cast<std::int32_t>(soup.normals.size()));
      soup.normals.push_back(mesh.corner_normal(h));
    }
    soup.faces.push_back(std::move(face));
    if (mesh.has_corner_normals()) soup.corner_normals.push_back(std::move(normals));
  }
  return soup;
}

coons::TangentOptions tangent_options(const CoonsOptions& coons) {
  coons::TangentOptions options;
  switch (coons.tangents) {
    case CoonsTangents::kSpread:
      options.method = coons::TangentMethod::spread;
      break;
    case CoonsTangents::kRevolution:
      options.method = coons::TangentMethod::revolution;
      break;
    case CoonsTangents::kClassic:
      options.method = coons::TangentMethod::classic;
      break;
  }
  options.length = coons.tangent_length == CoonsTangentLength::kChord
                       ? coons::TangentLength::chord
                       : coons::TangentLength::projection;
  return options;
}

// The quad mesh of Sec. 5 and the options of the construction on it.
struct Quadrangulated {
  coons::QuadMesh quads;
  coons::CoonsOptions options;
  double seconds = 0;
};

Quadrangulated quadrangulated(const PolyMesh& mesh, const VertexNormals& normals,
                              const CoonsOptions& options) {
  const base::Stopwatch watch;
  coons::QuadrangulationOptions quadrangulation;
  quadrangulation.tangents = tangent_options(options);
  quadrangulation.centre = options.centres == CoonsCentres::kPaper ? coons::CentrePoint::paper
                                                                   : coons::CentrePoint::fitted;
  quadrangulation.pair_triangles = options.triangles == Triangles::kPaired;
  Quadrangulated result{coons::quadrangulate(mesh, normals.normals, quadrangulation), {}, 0};
  coons::validate_valences(result.quads);
  result.seconds = watch.seconds();
  result.options.method =
      options.continuity == CoonsContinuity::kG1 ? coons::CoonsMethod::g1 : coons::CoonsMethod::g2;
  result.options.tangents = quadrangulation.tangents;
  result.options.fair_second_cross = options.second_cross == CoonsSecondCross::kFair;
  result.options.fair_interior = options.interior == CoonsInterior::kFair;
  return result;
}

// The input vertices of the quad mesh made from `mesh` (moved), by their number in `mesh`.
CoonsInterpolatedVertices interpolated_vertices(const coons::QuadMesh& quads,
                                                const PolyMesh& mesh) {
  CoonsInterpolatedVertices vertices{mesh.positions(),
                                     std::vector<Eigen::Vector3d>(mesh.num_vertices())};
  for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v) {
    const VertexId input = quads.source_vertex[v];
    if (input.valid())
      vertices.normals[input.index()] = quads.normals[v].value_or(Eigen::Vector3d::Zero());
  }
  return vertices;
}

// seconds: of the stages after the quadrangulation.
CoonsFigures figures_of(const PolyMesh& mesh, const VertexNormals& normals, const Quadrangulated& q,
                        double max_compatibility_residual, CoonsStageSeconds seconds,
                        const coons::CoonsFacesSummary& faces) {
  seconds.quadrangulation = q.seconds;
  return {q.quads.mesh.num_faces(),
          faces.max_corner_mismatch,
          max_compatibility_residual,
          faces.degree_u,
          faces.degree_v,
          seconds,
          interpolated_vertices(q.quads, mesh),
          normals.replaced};
}

// The patches are built on the mesh moved to its local origin (moved_patches.hpp).
CoonsSurface build_validated(const PolyMesh& mesh, const CoonsOptions& options) {
  const Eigen::Vector3d origin = mesh::local_origin(mesh.positions());
  const PolyMesh local = mesh.moved(-origin);
  const VertexNormals normals = vertex_normals(local, options.normals);
  const Quadrangulated q = quadrangulated(local, normals, options);
  coons::CoonsBuild built = coons::build_coons(q.quads, q.options);
  spline::move_patches(built.patches, origin);
  return {
      figures_of(mesh, normals, q, built.max_compatibility_residual, built.seconds, built.faces),
      std::move(built.patches)};
}

CoonsSource source_validated(const PolyMesh& mesh, const CoonsOptions& options) {
  const Eigen::Vector3d origin = mesh::local_origin(mesh.positions());
  const PolyMesh local = mesh.moved(-origin);
  const VertexNormals normals = vertex_normals(local, options.normals);
  Quadrangulated q = quadrangulated(local, normals, options);
  coons::CoonsEdgeData edges = coons::coons_edge_data(q.quads, q.options);
  CoonsStageSeconds seconds = edges.seconds;
  const base::Stopwatch watch;
  const coons::CoonsFacesSummary faces = coons::summarize_faces(q.quads, edges);
  seconds.faces = watch.seconds();
  CoonsSource source{figures_of(mesh, normals, q, edges.max_compatibility_residual, seconds, faces),
                     {}};
  source.patches = spline::moved_patches(
      std::make_unique<coons::CoonsPatchSource>(std::move(q.quads), std::move(edges)), origin);
  return source;
}

}  // namespace

CoonsTangents coons_tangents(std::string_view name, std::string_view option) {
  if (name == "spread") return CoonsTangents::kSpread;
  if (name == "revolution") return CoonsTangents::kRevolution;
  if (name == "classic") return CoonsTangents::kClassic;
  throw InputError(std::string(option) + " must be spread, revolution or classic, not '" +
                   std::string(name) + "'");
}

CoonsSurface build_coons_surface(const PolyMesh& mesh, const CoonsOptions& options) {
  coons::validate_coons_input(soup_of(mesh));
  return build_validated(mesh, options);
}

CoonsSurface build_coons_surface(const PolygonSoup& soup, const CoonsOptions& options) {
  coons::validate_coons_input(soup);
  require_defined_normals(soup, options.normals);
  return build_validated(PolyMesh(soup), options);
}

CoonsSource build_coons_source(const PolyMesh& mesh, const CoonsOptions& options) {
  coons::validate_coons_input(soup_of(mesh));
  return source_validated(mesh, options);
}

CoonsSource build_coons_source(const PolygonSoup& soup, const CoonsOptions& options) {
  coons::validate_coons_input(soup);
  require_defined_normals(soup, options.normals);
  return source_validated(PolyMesh(soup), options);
}

}  // namespace meshspline
