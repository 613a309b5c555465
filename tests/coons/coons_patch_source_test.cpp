#include "coons/coons_patch_source.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>
#include <vector>

#include "meshspline/coons.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

void expect_same_patch(const Patch& a, const Patch& b, const std::string& where) {
  EXPECT_EQ(a.face, b.face) << where;
  EXPECT_EQ(a.corners, b.corners) << where;
  EXPECT_EQ(a.edges, b.edges) << where;
  EXPECT_EQ(a.surface.degree_u(), b.surface.degree_u()) << where;
  EXPECT_EQ(a.surface.degree_v(), b.surface.degree_v()) << where;
  EXPECT_EQ(a.surface.knots_u(), b.surface.knots_u()) << where;
  EXPECT_EQ(a.surface.knots_v(), b.surface.knots_v()) << where;
  ASSERT_EQ(a.surface.control_points().size(), b.surface.control_points().size()) << where;
  for (std::size_t k = 0; k < a.surface.control_points().size(); ++k) {
    // Bitwise: == on doubles, not a tolerance.
    ASSERT_EQ(a.surface.control_points()[k], b.surface.control_points()[k])
        << where << " control point " << k;
  }
}

void expect_same_boundary(const PatchBoundary& a, const PatchBoundary& b,
                          const std::string& where) {
  EXPECT_EQ(a.patch, b.patch) << where;
  EXPECT_EQ(a.side, b.side) << where;
}

// The source makes each patch from the edge data when asked; it must give the bits that
// build_coons_surface holds, in any order and from several threads at once, with the same
// summary figures.
TEST(CoonsPatchSource, PatchesEqualTheHeldBuildBitForBit) {
  for (const char* name : {"generated/cutcube.obj", "generated/torus_10x8_tri3quads.obj",
                           "real/catmark_toroidal_tet.obj", "real/dodecahedron_poly.obj"}) {
    const PolygonSoup soup =
        read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + name);
    for (const CoonsContinuity continuity : {CoonsContinuity::kG2, CoonsContinuity::kG1}) {
      const meshspline::CoonsOptions options{continuity, CoonsTangents::kRevolution,
                                             CoonsTangentLength::kProjection};
      const std::string where =
          std::string(name) + (continuity == CoonsContinuity::kG2 ? " g2" : " g1");
      const CoonsSurface held = build_coons_surface(soup, options);
      const CoonsSource source = build_coons_source(soup, options);
      const PatchSource& patches = *source.patches;

      EXPECT_EQ(patches.method(), held.patches.method) << where;
      ASSERT_EQ(patches.size(), held.patches.patches.size()) << where;
      EXPECT_EQ(source.quads, held.quads) << where;
      EXPECT_EQ(source.max_corner_mismatch, held.max_corner_mismatch) << where;
      EXPECT_EQ(source.max_compatibility_residual, held.max_compatibility_residual) << where;
      int degree_u = 0, degree_v = 0;
      for (const Patch& p : held.patches.patches) {
        degree_u = std::max(degree_u, p.surface.degree_u());
        degree_v = std::max(degree_v, p.surface.degree_v());
      }
      EXPECT_EQ(source.degree_u, degree_u) << where;
      EXPECT_EQ(source.degree_v, degree_v) << where;
      EXPECT_EQ(held.degree_u, degree_u) << where;
      EXPECT_EQ(held.degree_v, degree_v) << where;
      EXPECT_EQ(degree_u, continuity == CoonsContinuity::kG2 ? 11 : 6) << where;
      ASSERT_EQ(patches.adjacency().size(), held.patches.adjacency.size()) << where;
      for (std::size_t e = 0; e < patches.adjacency().size(); ++e) {
        const std::string entry = where + " adjacency " + std::to_string(e);
        expect_same_boundary(patches.adjacency()[e].a, held.patches.adjacency[e].a, entry);
        expect_same_boundary(patches.adjacency()[e].b, held.patches.adjacency[e].b, entry);
      }

      // Every patch asked for twice, last to first, on two threads.
      const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
      const std::size_t n = patches.size();
      std::vector<Patch> made(2 * n);
      tbb::parallel_for(std::size_t{0}, 2 * n,
                        [&](std::size_t i) { made[i] = patches.patch(PatchId(n - 1 - i % n)); });
      for (std::size_t i = 0; i < 2 * n; ++i) {
        const std::size_t p = n - 1 - i % n;
        expect_same_patch(made[i], held.patches.patches[p], where + " patch " + std::to_string(p));
      }
    }
  }
}

}  // namespace
}  // namespace meshspline::coons
