#include "coons/coons_build.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <string>

#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

CoonsBuild build_with_threads(const QuadMesh& quads, CoonsMethod method, int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  CoonsOptions options;
  options.method = method;
  return build_coons(quads, options);
}

// The stages run their vertices and faces in parallel; every result must be the same bits with
// one thread as with two (each index writes only its own output, maxima are taken afterwards).
TEST(CoonsBuild, SameResultWithOneAndTwoThreads) {
  for (const char* name : {"generated/cutcube.obj", "generated/torus_10x8_tri3quads.obj"}) {
    const PolyMesh mesh(read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + name));
    const QuadMesh quads = quadrangulate(mesh);
    for (const CoonsMethod method : {CoonsMethod::g2, CoonsMethod::g1}) {
      const CoonsBuild one = build_with_threads(quads, method, 1);
      const CoonsBuild two = build_with_threads(quads, method, 2);
      ASSERT_EQ(one.patches.patches.size(), quads.mesh.num_faces()) << name;
      ASSERT_EQ(two.patches.patches.size(), one.patches.patches.size()) << name;
      for (std::size_t p = 0; p < one.patches.patches.size(); ++p) {
        const BSplineSurface& a = one.patches.patches[p].surface;
        const BSplineSurface& b = two.patches.patches[p].surface;
        EXPECT_EQ(a.knots_u(), b.knots_u()) << name << " patch " << p;
        EXPECT_EQ(a.knots_v(), b.knots_v()) << name << " patch " << p;
        ASSERT_EQ(a.control_points().size(), b.control_points().size()) << name << " patch " << p;
        for (std::size_t k = 0; k < a.control_points().size(); ++k) {
          // Bitwise: == on doubles, not a tolerance.
          EXPECT_EQ(a.control_points()[k], b.control_points()[k]) << name << " patch " << p;
        }
        EXPECT_EQ(one.corner_mismatch[p], two.corner_mismatch[p]) << name << " patch " << p;
      }
      EXPECT_EQ(one.faces.max_corner_mismatch, two.faces.max_corner_mismatch) << name;
      EXPECT_EQ(one.max_compatibility_residual, two.max_compatibility_residual) << name;
      EXPECT_EQ(one.patches.adjacency.size(), two.patches.adjacency.size()) << name;
    }
  }
}

}  // namespace
}  // namespace meshspline::coons
