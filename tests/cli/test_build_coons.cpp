// End-to-end: the G2 and G1 Coons constructions of seed 000 on closed meshes of the corpus,
// measured by the continuity checker (an independent sampling of the patches) against the
// acceptance figures of issue 4.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "coons/coons_build.hpp"
#include "coons/quad_mesh.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

struct Measured {
  ContinuityReport report;
  double corner_mismatch = 0;
};

Measured build_and_check(const std::string& name, coons::CoonsMethod method) {
  const PolygonSoup soup =
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name);
  coons::validate_coons_input(soup);
  const coons::QuadMesh quads = coons::quad_mesh_of(soup);
  coons::CoonsOptions options;
  options.method = method;
  const coons::CoonsBuild build = coons::build_coons(quads, options);
  // The normals the construction interpolates, per soup vertex.
  const std::vector<Eigen::Vector3d> mesh_normals = vertex_normals(quads.mesh).normals;
  std::vector<Eigen::Vector3d> normals(soup.positions.size(), Eigen::Vector3d::Zero());
  for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v)
    normals[quads.source_vertex[v].index()] = mesh_normals[v];
  Measured m{check_continuity(build.patches, soup.positions, normals), build.max_corner_mismatch};
  const ContinuityMaxima& x = m.report.maxima;
  std::cout << name << (method == coons::CoonsMethod::g2 ? " g2" : " g1") << ": interpolation "
            << m.report.interpolation->position_max << " D, normal "
            << m.report.interpolation->normal_max << " rad; edges G0 " << x.g0.value << " G1 "
            << x.g1.value << " G2 " << x.g2_rel.value << "; vertices G0 " << x.vertex_g0.value
            << " G1 " << x.vertex_g1.value << " G2 " << x.vertex_g2_rel.value << "; interior G0 "
            << x.interior_g0.value << " G1 " << x.interior_g1.value << " G2 "
            << x.interior_g2_rel.value << " (" << m.report.knot_lines.size()
            << " knot lines); corner mismatch " << m.corner_mismatch << '\n';
  return m;
}

void expect_g1(const Measured& m) {
  const ContinuityReport& r = m.report;
  EXPECT_TRUE(r.unmatched.empty());
  EXPECT_EQ(r.orientation_conflicts, 0);
  ASSERT_TRUE(r.interpolation.has_value());
  EXPECT_LE(r.interpolation->position_max, 1e-12);
  EXPECT_LE(r.interpolation->normal_max, 1e-8);
  EXPECT_LE(r.maxima.g0.value, 1e-10);
  EXPECT_LE(r.maxima.g1.value, 1e-8);
  EXPECT_LE(r.maxima.vertex_g0.value, 1e-10);
  EXPECT_LE(r.maxima.vertex_g1.value, 1e-8);
  EXPECT_LE(r.maxima.interior_g0.value, 1e-10);
  EXPECT_LE(r.maxima.interior_g1.value, 1e-8);
}

void expect_g2(const Measured& m) {
  expect_g1(m);
  EXPECT_LE(m.report.maxima.g2_rel.value, 1e-6);
  EXPECT_LE(m.report.maxima.vertex_g2_rel.value, 1e-6);
  EXPECT_LE(m.report.maxima.interior_g2_rel.value, 1e-6);
}

class CoonsOnQuadMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(CoonsOnQuadMesh, G2MeetsTheAcceptanceFigures) {
  expect_g2(build_and_check(GetParam(), coons::CoonsMethod::g2));
}

TEST_P(CoonsOnQuadMesh, G1MeetsTheAcceptanceFigures) {
  expect_g1(build_and_check(GetParam(), coons::CoonsMethod::g1));
}

INSTANTIATE_TEST_SUITE_P(Corpus, CoonsOnQuadMesh,
                         ::testing::Values("generated/cube.obj", "generated/torus_6x4.obj",
                                           "generated/torus_10x8.obj", "generated/cubesphere_1.obj",
                                           "generated/cubesphere_2.obj",
                                           "generated/cubesphere_4.obj",
                                           "generated/cubesphere_8.obj"));

}  // namespace
}  // namespace meshspline
