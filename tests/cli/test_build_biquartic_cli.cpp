// build --method biquartic | bicubic end to end: the written result read back and measured by
// the checker, and the bicubic variant's degenerate case reported as an error naming the edge.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/read_result.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "run_cli.hpp"

namespace meshspline {
namespace {

using test::cli_scratch_dir;
using test::CliResult;
using test::run_cli;

const std::string kTorus = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/torus_10x8.obj";

TEST(BuildBiquarticCli, WritesAG1ResultThatReadsBack) {
  const std::filesystem::path out = cli_scratch_dir() / "torus.msp";
  const CliResult r =
      run_cli("build '" + kTorus + "' --method biquartic -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("80 biquartic patches"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const PatchSet set = io::read_result(out);
  EXPECT_EQ(set.method, "biquartic");
  ASSERT_EQ(set.patches.size(), 80u);
  const PolyMesh mesh(read_polygon_soup(kTorus));
  const ContinuityReport report =
      check_continuity(set, mesh.positions(), vertex_normals(mesh).normals);
  EXPECT_LE(report.interpolation->position_max, 1e-12);
  EXPECT_LE(report.interpolation->normal_max, 1e-10);
  EXPECT_LE(report.maxima.g1.value, 1e-8);
  EXPECT_LE(report.maxima.vertex_g1.value, 1e-8);
}

// Sec. 4.2's degenerate case: one quad whose edge 0 - 1 (along x) has both normals
// (0.6, 0, 0.8): parallel, and not orthogonal to the edge.
TEST(BuildBiquarticCli, BicubicReportsParallelNormalsNotOrthogonalToTheEdge) {
  const std::filesystem::path in = cli_scratch_dir() / "degenerate.obj";
  std::ofstream(in) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "vn 0.6 0 0.8\nvn 0.6 0 0.8\nvn 0 0 1\nvn 0 0 1\n"
                       "f 1//1 2//2 3//3 4//4\n";
  const std::filesystem::path out = cli_scratch_dir() / "degenerate.msp";
  std::filesystem::remove(out);
  const CliResult r =
      run_cli("build '" + in.string() + "' --method bicubic -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("edge 0 (vertices 0 and 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("parallel but not orthogonal"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // The biquartic construction takes the same mesh.
  EXPECT_EQ(
      run_cli("build '" + in.string() + "' --method biquartic -o '" + out.string() + "'").status,
      0);
}

// n-gons of open meshes are quadrangulated too (seed 000 Sec. 5): a pentagon makes 5 patches.
TEST(BuildBiquarticCli, NGonsOfOpenMeshesAreQuadrangulated) {
  const std::filesystem::path in = cli_scratch_dir() / "open_pentagon.obj";
  std::ofstream(in) << "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.6 0\nv -0.5 1 0\nf 1 2 3 4 5\n";
  const CliResult r = run_cli("build '" + in.string() + "' --method biquartic -o '" +
                              (cli_scratch_dir() / "c.msp").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1 faces -> 5 biquartic patches"), std::string::npos) << r.out;
}

// catmark_lefthanded folds (test_build_biquartic_acceptance.cpp): the result is still
// written, with a warning naming a folded patch and its face.
TEST(BuildBiquarticCli, FoldedPatchesAreReported) {
  const std::string mesh =
      std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/catmark_lefthanded.obj";
  const std::filesystem::path out = cli_scratch_dir() / "folded.msp";
  const CliResult r = run_cli("build '" + mesh + "' --method biquartic -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" patches fold "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(face "), std::string::npos) << r.err;
}

// cube_fholes has 49 vertices no face uses: patch corners name the mesh's vertices (not the
// file's), so the build's summary, `check --mesh` and the idw build all take them (they failed
// naming vertex 355 of 337).
TEST(BuildBiquarticCli, MeshWithUnusedVerticesIsCheckedAgainstItsOwn) {
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/cube_fholes.obj";
  for (const std::string method : {"biquartic", "idw"}) {
    const std::filesystem::path out = cli_scratch_dir() / ("fholes_" + method + ".msp");
    const CliResult r =
        run_cli("build '" + mesh + "' --method " + method + " -o '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    EXPECT_NE(r.out.find("interpolation: distance/D 0.00e+00"), std::string::npos) << r.out;
    const CliResult check = run_cli("check '" + out.string() + "' --mesh '" + mesh + "'");
    ASSERT_EQ(check.status, 0) << method << ": " << check.err;
    EXPECT_NE(check.out.find("interpolation"), std::string::npos) << check.out;
  }
}

// A zero `vn` (or a vertex the file gives no normal while others have one) is estimated, and the
// build says so; a file with every normal, none estimated, gets no warning.
TEST(BuildBiquarticCli, EstimatedNormalsAmongTheFilesAreAWarning) {
  const auto write = [](const std::filesystem::path& path, const std::string& fifth_normal) {
    std::ofstream out(path);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out << "v " << i << ' ' << j << " 0\n";
    for (int k = 0; k < 9; ++k) out << (k == 4 ? fifth_normal : "vn 0 0 1") << '\n';
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const int a = 3 * i + j + 1, b = a + 3;
        out << "f " << a << "//" << a << ' ' << b << "//" << b << ' ' << b + 1 << "//" << b + 1
            << ' ' << a + 1 << "//" << a + 1 << '\n';
      }
  };
  const std::filesystem::path zero = cli_scratch_dir() / "zero_normal.obj";
  const std::filesystem::path full = cli_scratch_dir() / "all_normals.obj";
  write(zero, "vn 0 0 0");
  write(full, "vn 0 0 1");
  const std::string out = (cli_scratch_dir() / "r.msp").string();
  const CliResult with_zero =
      run_cli("build '" + zero.string() + "' --method biquartic -o '" + out + "'");
  ASSERT_EQ(with_zero.status, 0) << with_zero.err;
  EXPECT_NE(
      with_zero.err.find("warning: the file's normal is not used at 1 of 9 vertices, estimated "
                         "there instead: vertex 4 (line 5) has none (or a zero one)\n"),
      std::string::npos)
      << with_zero.err;
  const CliResult with_all =
      run_cli("build '" + full.string() + "' --method biquartic -o '" + out + "'");
  ASSERT_EQ(with_all.status, 0) << with_all.err;
  EXPECT_EQ(with_all.err.find("warning"), std::string::npos) << with_all.err;
}

}  // namespace
}  // namespace meshspline
