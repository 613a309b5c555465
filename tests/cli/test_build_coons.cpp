// End-to-end: the G2 and G1 Coons constructions of seed 000 on closed meshes of the corpus,
// measured by the continuity checker (an independent sampling of the patches) against the
// acceptance figures of issue 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "coons/quad_mesh.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/error.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

struct Measured {
  ContinuityReport report;
  double corner_mismatch = 0;
};

Measured build_and_check(const std::string& name, CoonsContinuity continuity,
                         CoonsTangentLength length = CoonsTangentLength::kProjection) {
  const PolygonSoup soup = test::corpus_soup(name);
  const CoonsSurface build =
      build_coons_surface(soup, {continuity, CoonsTangents::kRevolution, length});
  Measured m{test::check_against_mesh(build.patches, PolyMesh(soup)), build.max_corner_mismatch};
  const ContinuityMaxima& x = m.report.maxima;
  std::cout << name << (continuity == CoonsContinuity::kG2 ? " g2" : " g1")
            << (length == CoonsTangentLength::kChord ? " chord" : "") << ": interpolation "
            << m.report.interpolation->position_max << " D, normal "
            << m.report.interpolation->normal_max << " rad; edges G0 " << x.g0.value << " G1 "
            << x.g1.value << " G2 " << x.g2_rel.value << "; vertices G0 " << x.vertex_g0.value
            << " G1 " << x.vertex_g1.value << " G2 " << x.vertex_g2_rel.value << "; interior G0 "
            << x.interior_g0.value << " G1 " << x.interior_g1.value << " G2 "
            << x.interior_g2_rel.value << " (" << m.report.knot_lines.size()
            << " knot lines); corner mismatch " << m.corner_mismatch << ", Sec. 6.5-6.6 residual "
            << build.max_compatibility_residual << '\n';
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

class CoonsG2 : public ::testing::TestWithParam<const char*> {};
class CoonsG2ChordLengths : public ::testing::TestWithParam<const char*> {};
class CoonsG1 : public ::testing::TestWithParam<const char*> {};

TEST_P(CoonsG2, MeetsTheAcceptanceFigures) {
  expect_g2(build_and_check(GetParam(), CoonsContinuity::kG2));
}

TEST_P(CoonsG2ChordLengths, MeetsTheAcceptanceFigures) {
  expect_g2(build_and_check(GetParam(), CoonsContinuity::kG2, CoonsTangentLength::kChord));
}

TEST_P(CoonsG1, MeetsTheAcceptanceFigures) {
  expect_g1(build_and_check(GetParam(), CoonsContinuity::kG1));
}

// Quad meshes as they are, and meshes with triangles and pentagons through Sec. 5. Valences
// after quadrangulation (CoonsCoverage below checks them): 3 on cube, cutcube, the
// nonplanar hexahedron, the quadrangulated triangle meshes, genus2_voxels, catmark_toroidal_tet;
// 5 on cutcube, genus2_voxels, uv_sphere_5; 6 on the quadrangulated triangle meshes; 8 on
// uv_sphere_8 and torus_10x8_tri.
constexpr const char* kPassing[] = {
    "generated/cube.obj",
    "extra/nonplanar_hexahedron.obj",  // non-planar faces, estimated normals
    "generated/torus_6x4.obj",
    "generated/torus_10x8.obj",
    "generated/torus_20x16.obj",
    "generated/cubesphere_1.obj",
    "generated/cubesphere_2.obj",
    "generated/cubesphere_4.obj",
    "generated/cubesphere_8.obj",
    "generated/cutcube.obj",
    "generated/cubesphere_4_tri.obj",
    "generated/torus_10x8_tri.obj",
    "generated/torus_10x8_tri3quads.obj",
    "real/catmark_cube.obj",
    "real/catmark_torus.obj",
    "real/catmark_toroidal_tet.obj",  // genus 3
    "extra/genus2_voxels.obj",        // genus 2, valences 3-5, estimated normals
    "extra/uv_sphere_5.obj",          // poles of valence 5 after quadrangulation
    "extra/uv_sphere_8.obj",          // valence 8
    "extra/uv_sphere_12.obj",         // valence 12
    "real/dodecahedron_poly.obj",
    "real/tet.obj",
    "real/catmark_lefthanded.obj",  // thin plate; see CoonsLimits below
};
INSTANTIATE_TEST_SUITE_P(Corpus, CoonsG2, ::testing::ValuesIn(kPassing));
INSTANTIATE_TEST_SUITE_P(Corpus, CoonsG2ChordLengths, ::testing::ValuesIn(kPassing));
INSTANTIATE_TEST_SUITE_P(Corpus, CoonsG1, ::testing::ValuesIn(kPassing));

// Seed 000 (issue 4) asks for vertices of valence 3, 5, 6 and 8: the list above has them all.
TEST(CoonsCoverage, PassingMeshesHaveVerticesOfValence3568) {
  std::map<std::size_t, std::vector<std::string>> meshes_of_valence;
  for (const char* name : kPassing) {
    const coons::QuadMesh quads = coons::quadrangulate(PolyMesh(test::corpus_soup(name)));
    std::set<std::size_t> valences;
    for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v)
      valences.insert(quads.mesh.valence(VertexId(v)));
    for (const std::size_t valence : valences) meshes_of_valence[valence].push_back(name);
  }
  for (const auto& [valence, names] : meshes_of_valence) {
    std::cout << "valence " << valence << ":";
    for (const std::string& name : names) std::cout << ' ' << name;
    std::cout << '\n';
  }
  for (const std::size_t valence : {3, 5, 6, 8}) EXPECT_TRUE(meshes_of_valence.contains(valence));
}

// catmark_lefthanded was refused at mesh vertex 101, which is not folded: its Eq. 10 tangents
// turn 49, 46, 129, 136 degrees around the Sec. 4 normal (and around the file's normals or the
// area-weighted one alike). Its opposite edges are not opposite (edges 0 and 2 meet at 90
// degrees), all four passed the threshold |[[T_i]] . l| > h, and projecting them all with N-hat
// folded the star. The revolution method now leaves such stars to Eq. 10 (vertex_frame_test).
// Its Sec. 6.5-6.6 systems are the worst conditioned of the corpus: before the rank threshold
// was set ahead of the decomposition (edge_end_conditions.cpp) their residuals changed from run
// to run (6e-5 .. 0.048) and G1 failed; now the residual is 6e-8 and the mesh passes above.
TEST(CoonsLimits, LefthandedMeshBuildsTheSameTwice) {
  const Measured first = build_and_check("real/catmark_lefthanded.obj", CoonsContinuity::kG2);
  const Measured second = build_and_check("real/catmark_lefthanded.obj", CoonsContinuity::kG2);
  EXPECT_EQ(first.corner_mismatch, second.corner_mismatch);
  EXPECT_EQ(first.report.maxima.g1.value, second.report.maxima.g1.value);
  EXPECT_EQ(first.report.maxima.g2_rel.value, second.report.maxima.g2_rel.value);
}

// Across the interior knot lines u, v = 1/3, 2/3 (which the checker skips where the patch is
// C2 by its knot multiplicity): the largest jump of a partial of order 1 or 2 between the two
// knot spans, relative to the largest such partial on the line.
double interior_jump(const PatchSet& set, int order) {
  double worst = 0;
  for (const Patch& patch : set.patches) {
    const BSplineSurface& s = patch.surface;
    for (const int direction : {0, 1}) {
      const std::vector<double>& knots = direction == 0 ? s.knots_u() : s.knots_v();
      std::vector<double> interior;
      for (const double k : knots)
        if (k > 0 && k < 1 && (interior.empty() || interior.back() != k)) interior.push_back(k);
      for (const double knot : interior) {
        double jump = 0, scale = 0;
        for (int t = 0; t <= 16; ++t) {
          const double other = t / 16.0;
          const double u = direction == 0 ? knot : other, v = direction == 0 ? other : knot;
          const KnotSide left_u = direction == 0 ? KnotSide::kLeft : KnotSide::kRight;
          const KnotSide left_v = direction == 0 ? KnotSide::kRight : KnotSide::kLeft;
          const SurfacePartials a = s.derivatives(u, v, 2, 2, left_u, left_v);
          const SurfacePartials b = s.derivatives(u, v, 2, 2);
          for (int k = 0; k <= order; ++k) {
            const int l = order - k;
            jump = std::max(jump, (a(k, l) - b(k, l)).norm());
            scale = std::max({scale, a(k, l).norm(), b(k, l).norm()});
          }
        }
        worst = std::max(worst, jump / scale);
      }
    }
  }
  return worst;
}

// The paper's cubic curves with knots 1/3, 2/3 (kept for g1) make the second derivatives jump
// inside every patch; the g2 curves (I degree 7, T degree 5, E and p..d cubic) do not.
TEST(CoonsInterior, G2PatchesAreC2AcrossTheirInteriorKnots) {
  for (const char* name : {"generated/torus_10x8.obj", "generated/cutcube.obj"}) {
    const PatchSet g2 = test::build_corpus_coons(name, {CoonsContinuity::kG2}).patches;
    const PatchSet g1 = test::build_corpus_coons(name, {CoonsContinuity::kG1}).patches;
    const double g2_first = interior_jump(g2, 1), g2_second = interior_jump(g2, 2);
    const double g1_first = interior_jump(g1, 1), g1_second = interior_jump(g1, 2);
    std::cout << name << ": relative jump across interior knots, first / second partials: g2 "
              << g2_first << " / " << g2_second << ", g1 (paper's cubics) " << g1_first << " / "
              << g1_second << '\n';
    EXPECT_LE(g2_first, 1e-10) << name;
    EXPECT_LE(g2_second, 1e-9) << name;
    EXPECT_LE(g1_first, 1e-10) << name;
    EXPECT_GT(g1_second, 1e-3) << name;
  }
}

}  // namespace
}  // namespace meshspline
