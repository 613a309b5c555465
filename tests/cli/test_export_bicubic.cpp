// export --bicubic N: bicubic approximations of the G2 patches, their distance printed, the
// file read back as bicubic patches that meet without a gap and keep the corners' normals.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

TEST(ExportBicubic, StepOfApproximationsIsCheckedLikeAnyResult) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/torus_6x4.obj";
  const std::string result = (dir / "torus.msp").string(), step = (dir / "torus.step").string();
  ASSERT_EQ(run_cli("build '" + mesh + "' -o '" + result + "'").status, 0);
  const CliResult r = run_cli("export '" + result + "' --bicubic 4 -o '" + step + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("24 bicubic patches, 4 x 4 spans each; largest distance from the patches"),
            std::string::npos)
      << r.out;
  const std::string json = (dir / "check.json").string();
  const CliResult c = run_cli("check '" + step + "' --mesh '" + mesh + "' --json '" + json + "'");
  ASSERT_EQ(c.status, 0) << c.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(report["patches"], 24);
  EXPECT_EQ(report["shared_edges"], 48);
  EXPECT_LT(report["g0_max"].get<double>(), 1e-12);
  EXPECT_LT(report["vertex_g1_max_rad"].get<double>(), 1e-10);  // corners' tangent planes kept
  EXPECT_LT(report["interp_normal_max_rad"].get<double>(), 1e-10);
  EXPECT_LT(report["g1_max_rad"].get<double>(), 0.05);  // along the sides, to the fit's accuracy
  const CliResult bad = run_cli("export '" + result + "' --bicubic 40 -o '" + step + "'");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("1 to 16 spans per patch side, not 40"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace meshspline::test
