#include "meshspline/coons.hpp"

#include <chrono>

#include "coons/coons_build.hpp"
#include "coons/quad_mesh.hpp"
#include "coons/quadrangulation.hpp"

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
  options.method = coons.tangents == CoonsTangents::kClassic ? coons::TangentMethod::classic
                                                             : coons::TangentMethod::revolution;
  options.length = coons.tangent_length == CoonsTangentLength::kChord
                       ? coons::TangentLength::chord
                       : coons::TangentLength::projection;
  return options;
}

// Sec. 5 quadrangulation, then the construction of coons_build.hpp on the quads.
CoonsSurface build_validated(const PolyMesh& mesh, const CoonsOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  coons::QuadrangulationOptions quadrangulation;
  quadrangulation.tangents = tangent_options(options);
  const coons::QuadMesh quads = coons::quadrangulate(mesh, quadrangulation);
  const double quadrangulation_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  coons::CoonsOptions coons_options;
  coons_options.method =
      options.continuity == CoonsContinuity::kG1 ? coons::CoonsMethod::g1 : coons::CoonsMethod::g2;
  coons_options.tangents = quadrangulation.tangents;
  coons::CoonsBuild built = coons::build_coons(quads, coons_options);

  CoonsSurface surface;
  surface.patches = std::move(built.patches);
  surface.quads = quads.mesh.num_faces();
  surface.max_corner_mismatch = built.max_corner_mismatch;
  surface.max_compatibility_residual = built.max_compatibility_residual;
  surface.seconds = {quadrangulation_seconds, built.seconds.vertices, built.seconds.edges,
                     built.seconds.faces};
  return surface;
}

}  // namespace

CoonsSurface build_coons_surface(const PolyMesh& mesh, const CoonsOptions& options) {
  coons::validate_coons_input(soup_of(mesh));
  return build_validated(mesh, options);
}

CoonsSurface build_coons_surface(const PolygonSoup& soup, const CoonsOptions& options) {
  coons::validate_coons_input(soup);
  return build_validated(PolyMesh(soup), options);
}

}  // namespace meshspline
