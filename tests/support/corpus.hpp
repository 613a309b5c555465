#pragma once
// Test support shared by the api and cli tests, on the public headers only: the meshes of
// tests/data/corpus, a Coons build of one, and the checker's report of a result against the
// mesh it was built from.
#include <filesystem>
#include <string>

#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::test {

inline std::filesystem::path corpus_path(const std::string& name) {
  return std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name;
}

inline PolygonSoup corpus_soup(const std::string& name) {
  return read_polygon_soup(corpus_path(name));
}

inline CoonsSurface build_corpus_coons(const std::string& name, const CoonsOptions& options = {}) {
  return build_coons_surface(corpus_soup(name), options);
}

// Interpolation of the mesh's vertices and of the normals the builders use; D from the
// result's control points.
inline ContinuityReport check_against_mesh(const PatchSet& set, const PolyMesh& mesh) {
  return check_continuity(set, mesh.positions(), vertex_normals(mesh).normals);
}

}  // namespace meshspline::test
