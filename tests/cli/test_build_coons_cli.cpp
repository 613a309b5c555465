// meshspline build --method g2|g1 end to end: the written result read back by `meshspline
// check` against the input mesh, the summary, and the errors for input the method cannot take.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

// Quoted for the shell. (Built with append: GCC 12's -Wrestrict misfires on "'" + string.)
std::string corpus(const std::string& name) {
  std::string quoted = "'";
  quoted.append(test::corpus_path(name).string());
  quoted.append("'");
  return quoted;
}

nlohmann::json check_against_mesh(const std::string& result, const std::string& mesh) {
  const std::string json = (test::cli_scratch_dir() / "report.json").string();
  const test::CliResult r =
      test::run_cli("check '" + result + "' --mesh " + mesh + " --json '" + json + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(test::slurp(json));
}

TEST(BuildCoonsCli, G2IsTheDefaultForMeshesAndTheWrittenFileMeetsTheFigures) {
  const std::string result = (test::cli_scratch_dir() / "cutcube.msp").string();
  const test::CliResult r =
      test::run_cli("build " + corpus("generated/cutcube.obj") + " -o '" + result + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("7 faces, 10 vertices -> 30 quads"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("30 g2 Coons patches of degree (11, 11)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("corner compatibility mismatch"), std::string::npos) << r.out;
  const nlohmann::json j = check_against_mesh(result, corpus("generated/cutcube.obj"));
  EXPECT_EQ(j["patches"], 30);
  EXPECT_EQ(j["shared_edges"], 60);
  EXPECT_LE(j["interp_pos_max"].get<double>(), 1e-12);
  EXPECT_LE(j["interp_normal_max_rad"].get<double>(), 1e-8);
  EXPECT_LE(j["g0_max"].get<double>(), 1e-10);
  EXPECT_LE(j["g1_max_rad"].get<double>(), 1e-8);
  EXPECT_LE(j["g2_max_rel"].get<double>(), 1e-6);
  EXPECT_LE(j["vertex_g2_max_rel"].get<double>(), 1e-6);
}

TEST(BuildCoonsCli, G1GivesDegreeSixPatchesThatAreG1) {
  const std::string result = (test::cli_scratch_dir() / "torus.msp").string();
  const test::CliResult r = test::run_cli("build " + corpus("generated/torus_6x4.obj") +
                                          " --method g1 --tangents classic -o '" + result + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("24 g1 Coons patches of degree (6, 6), tangents classic"), std::string::npos)
      << r.out;
  const nlohmann::json j = check_against_mesh(result, corpus("generated/torus_6x4.obj"));
  EXPECT_LE(j["g0_max"].get<double>(), 1e-10);
  EXPECT_LE(j["g1_max_rad"].get<double>(), 1e-8);
  // The cubic Bezier scalar functions do not carry curvature across the edges.
  EXPECT_GT(j["g2_max_rel"].get<double>(), 1e-2);
}

TEST(BuildCoonsCli, OpenMeshIsRefusedWithTheMethodThatTakesIt) {
  const test::CliResult r = test::run_cli("build " + corpus("real/cube_fholes.obj") + " -o '" +
                                          (test::cli_scratch_dir() / "x.msp").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("open: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--method ct"), std::string::npos) << r.err;
}

TEST(BuildCoonsCli, UnknownTangentsAndMethodAreRefused) {
  const std::string out = " -o '" + (test::cli_scratch_dir() / "x.msp").string() + "'";
  test::CliResult r =
      test::run_cli("build " + corpus("generated/cube.obj") + " --tangents spline" + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--tangents must be spread, revolution or classic, not 'spline'"),
            std::string::npos)
      << r.err;
  r = test::run_cli("build " + corpus("generated/cube.obj") + " --method g3" + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--method 'g3' is not known"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace meshspline
