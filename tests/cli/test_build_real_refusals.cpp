// Real meshes the Coons methods used to refuse (issue 17): folded vertex stars at added vertices
// (loop_toroidal_tet), at quad-mesh vertices of a triangulated torus, and T-corner splits that did
// not terminate (catmark_lefthanded_tri, spot_control_mesh_tri) now build. Where the result misses
// the method's continuity limits (a fold the construction could not avoid: the coarse cage of
// catmark_lefthanded), the build says so, naming the patches.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_cli.hpp"

namespace meshspline {
namespace {

using test::cli_scratch_dir;
using test::CliResult;
using test::run_cli;

const std::filesystem::path kCorpus =
    std::filesystem::path(MESHSPLINE_TEST_DATA) / ".." / ".." / "corpus";

CliResult build(const std::string& mesh, const std::string& method) {
  return run_cli("build '" + (kCorpus / mesh).string() + "' --method " + method + " -o '" +
                 (cli_scratch_dir() / "refusal.msp").string() + "'");
}

TEST(BuildRealRefusals, FoldedStarsBuildWithinTheContinuityLimits) {
  for (const std::string mesh :
       {"real-more/loop_toroidal_tet.obj", "derived/catmark_torus_tri.obj"}) {
    for (const std::string method : {"g2", "g1"}) {
      SCOPED_TRACE(mesh + " " + method);
      const CliResult r = build(mesh, method);
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.err.find("warning: continuity"), std::string::npos) << r.err;
    }
  }
}

TEST(BuildRealRefusals, AFoldThatRemainsIsNamed) {
  const CliResult r = build("derived/catmark_lefthanded_cage.obj", "g2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("meshspline: warning: continuity: G1 jump of "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" between patches "), std::string::npos) << r.err;
}

// OpenSubdiv's catmark_val2_back2back: four flat polygons, each twice with opposite orientations,
// closed and manifold but enclosing nothing; the refusal says so instead of naming a vertex of
// valence 2.
TEST(BuildRealRefusals, BackToBackFacesAreNamed) {
  for (const std::string method : {"g2", "g1"}) {
    const CliResult r = build("real-more/catmark_val2_back2back.obj", method);
    EXPECT_NE(r.status, 0) << method;
    EXPECT_NE(r.err.find("face 0 (line 14) and face 1 (line 15) are back to back"),
              std::string::npos)
        << r.err;
  }
}

}  // namespace
}  // namespace meshspline
