// scripts/cad-check on the STEP of small corpus meshes: FreeCAD (freecadcmd, installed by
// scripts/setup) finds each valid, one closed solid (open meshes: one shell) and check(True)
// clean; and it fails a surface whose faces cross.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/run_cli.hpp"

namespace meshspline {
namespace {

namespace fs = std::filesystem;

const fs::path kScript = fs::path(MESHSPLINE_TEST_DATA) / ".." / ".." / "scripts" / "cad-check";

fs::path build_step(const std::string& mesh, const std::string& method) {
  const fs::path step =
      test::cli_scratch_dir() / (fs::path(mesh).stem().string() + "_" + method + ".step");
  const test::CliResult built =
      test::run_cli("build '" + (fs::path(MESHSPLINE_TEST_DATA) / "corpus" / mesh).string() +
                    "' --method " + method + " -o '" + step.string() + "'");
  EXPECT_EQ(built.status, 0) << mesh << " " << method << ": " << built.err;
  return step;
}

// The script's status and output (stdout and stderr) on the files.
test::CliResult cad_check(const std::vector<fs::path>& files, const std::string& flags = "") {
  const fs::path out = test::cli_scratch_dir() / "out";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string.
  std::string command = "'";
  command += kScript.string();
  command += "' ";
  command += flags;
  for (const fs::path& file : files) command += " '" + file.string() + "'";
  const int raw = std::system((command + " > '" + out.string() + "' 2>&1").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, test::slurp(out), ""};
}

// Occurrences of text in s.
int count(const std::string& s, const std::string& text) {
  int n = 0;
  for (std::size_t at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) ++n;
  return n;
}

TEST(CadCheck, FreeCadFindsSmallClosedSurfacesValidSolidsWithoutSelfIntersection) {
  std::vector<fs::path> files;
  for (const char* mesh : {"real/tet.obj", "real/catmark_cube.obj", "generated/cubesphere_1.obj"}) {
    for (const char* method : {"g2", "g1", "biquartic"}) files.push_back(build_step(mesh, method));
  }
  const test::CliResult r = cad_check(files);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(count(r.out, "valid yes"), 9) << r.out;
  EXPECT_EQ(count(r.out, "1 solids, 1 shells (1 closed)"), 9) << r.out;
  EXPECT_EQ(count(r.out, "check(True) clean"), 9) << r.out;
  EXPECT_EQ(count(r.out, ": ok\n"), 9) << r.out;
}

TEST(CadCheck, OpenBiquarticSurfaceIsOneValidShellWithOpen) {
  const fs::path step = build_step("real/catmark_fvar_bound0.obj", "biquartic");
  EXPECT_EQ(cad_check({step}).status, 1);  // not a solid
  const test::CliResult r = cad_check({step}, "--open");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0 solids, 1 shells (0 closed)"), std::string::npos) << r.out;
}

// Two bilinear patches crossing along x = 1/2, z = 0 (the g1 surface of catmark_toroidal_tet,
// which did until session 7, no longer intersects itself).
TEST(CadCheck, SelfIntersectingFacesFail) {
  const fs::path msp = test::cli_scratch_dir() / "crossing.msp";
  const fs::path step = test::cli_scratch_dir() / "crossing.step";
  const std::string patch =
      R"({"degree_u": 1, "degree_v": 1, "knots_u": [0, 0, 1, 1], "knots_v": [0, 0, 1, 1],
          "count_u": 2, "count_v": 2, "face": null, "corners": [null, null, null, null],
          "edges": [null, null, null, null], "control_points": )";
  std::ofstream(msp) << (R"({"format": "meshspline-patchset", "version": 1, "method": "test",
      "source": "", "adjacency": [], "patches": [)" +
                         patch + "[0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0]}, " + patch +
                         "[0.5, 0, -0.5, 0.5, 1, -0.5, 0.5, 0, 0.5, 0.5, 1, 0.5]}]}");
  const test::CliResult exported =
      test::run_cli("export '" + msp.string() + "' -o '" + step.string() + "'");
  ASSERT_EQ(exported.status, 0) << exported.err;
  const test::CliResult r = cad_check({step}, "--open");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("BOPAlgo SelfIntersect"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAILED"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace meshspline
