// meshspline repair IN -o OUT and build --repair on a cube broken three ways
// (tests/data/bad/broken_cube.obj: a duplicated vertex, a reversed face, a zero-area sliver).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace meshspline {
namespace {

const std::string kData = MESHSPLINE_TEST_DATA;
const std::string kBroken = "'" + kData + "/bad/broken_cube.obj'";

nlohmann::json info_of(const std::filesystem::path& mesh) {
  const std::filesystem::path json = test::cli_scratch_dir() / "info.json";
  const test::CliResult r =
      test::run_cli("info '" + mesh.string() + "' --json '" + json.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(test::slurp(json));
}

TEST(CliRepair, WritesAMeshThatG2BuildsWithTheExpectedCounts) {
  const std::filesystem::path dir = test::cli_scratch_dir();
  for (const char* name : {"fixed.obj", "fixed.off", "fixed.ply"}) {
    const std::filesystem::path out = dir / name;
    const test::CliResult r = test::run_cli("repair " + kBroken + " -o '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out,
              "merged 1 coincident vertices (within 1e-09 x diagonal)\n"
              "removed 1 zero-area faces, their corners put into the face across their longest "
              "side\n"
              "removed 1 unused vertices\n"
              "reversed 1 faces to agree with their neighbours\n"
              "wrote " +
                  out.string() + ": 9 vertices, 8 faces\n");
    const nlohmann::json j = info_of(out);
    EXPECT_EQ(j["vertices"], 9);
    EXPECT_EQ(j["faces"], 8);
    EXPECT_EQ(j["edges"], 15);
    EXPECT_EQ(j["closed"], true);
    EXPECT_EQ(j["oriented"], true);
    EXPECT_EQ(j["degenerate_faces"], 0);
    const test::CliResult built = test::run_cli("build '" + out.string() + "' --method g2 -o '" +
                                                (dir / "s.msp").string() + "'");
    EXPECT_EQ(built.status, 0) << name << ": " << built.err;
  }
}

TEST(CliRepair, RefusesAMergeToleranceOutsideZeroToOne) {
  const test::CliResult r =
      test::run_cli("repair " + kBroken + " -o '" + (test::cli_scratch_dir() / "a.obj").string() +
                    "' --merge-tolerance -1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "meshspline: error: --merge-tolerance must be a number from 0 to below 1 (a fraction "
            "of the bounding-box diagonal), not -1\n");
}

TEST(CliRepair, SaysNothingToRepairOnACleanMesh) {
  const std::filesystem::path out = test::cli_scratch_dir() / "same.obj";
  const test::CliResult r =
      test::run_cli("repair '" + kData + "/corpus/generated/cube.obj' -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "nothing to repair");
}

// The output is written to a temporary name and renamed: a missing folder is refused before the
// input is read, and no file is left anywhere.
TEST(CliRepair, AMissingOutputFolderIsAClearErrorAndLeavesNoFile) {
  const std::filesystem::path dir = test::cli_scratch_dir() / "missing";
  const test::CliResult r =
      test::run_cli("repair " + kBroken + " -o '" + (dir / "fixed.obj").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "meshspline: error: cannot write '" + (dir / "fixed.obj").string() +
                       "': folder '" + dir.string() + "' does not exist\n");
  EXPECT_FALSE(std::filesystem::exists(dir));
  const test::CliResult stl = test::run_cli("repair " + kBroken + " -o '" +
                                            (test::cli_scratch_dir() / "a.stl").string() + "'");
  EXPECT_EQ(stl.status, 1);
  EXPECT_NE(stl.err.find("cannot write a mesh as '.stl' (expected .obj, .off or .ply)"),
            std::string::npos)
      << stl.err;
  for (const auto& entry : std::filesystem::directory_iterator(test::cli_scratch_dir()))
    EXPECT_TRUE(entry.path().filename() == "stdout" || entry.path().filename() == "stderr")
        << entry.path();
}

TEST(CliRepair, BuildRefusesTheBrokenMeshNamingTheCommandAndBuildsItWithRepair) {
  // std::string first: GCC 12 at -O3 warns (-Wrestrict, a false positive) on "'" + string&&.
  const std::string out = std::string("'") + (test::cli_scratch_dir() / "s.msp").string() + "'";
  const test::CliResult refused = test::run_cli("build " + kBroken + " --method g2 -o " + out);
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("run `meshspline repair " + kData + "/bad/broken_cube.obj -o " +
                             kData + "/bad/broken_cube_repaired.obj`, or build with --repair"),
            std::string::npos)
      << refused.err;
  const test::CliResult built =
      test::run_cli("build " + kBroken + " --method g2 --repair -o " + out);
  ASSERT_EQ(built.status, 0) << built.err;
  EXPECT_NE(built.err.find("meshspline: note: --repair: merged 1 coincident vertices"),
            std::string::npos)
      << built.err;
  EXPECT_NE(built.err.find("meshspline: note: --repair: reversed 1 faces"), std::string::npos)
      << built.err;
  const test::CliResult ct = test::run_cli("build " + kBroken + " --method ct --repair -o " + out);
  EXPECT_EQ(ct.status, 1);
  EXPECT_NE(ct.err.find("--repair is an option of --method g2 and g1 and biquartic"),
            std::string::npos)
      << ct.err;
}

}  // namespace
}  // namespace meshspline
