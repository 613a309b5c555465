// meshspline view: the page's data (the library's samples of every patch, the input mesh, the
// worst places, the robust colour ranges) and the command's errors. The browser test
// (tests/browser/test_viewer.py) opens such a page in chromium.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

const std::string kCube = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cube.obj";

nlohmann::json page_data(const std::string& page) {
  const std::string start = "const DATA = ";
  const std::size_t from = page.find(start);
  EXPECT_NE(from, std::string::npos);
  const std::size_t to = page.find(";\n", from);
  return nlohmann::json::parse(page.substr(from + start.size(), to - from - start.size()));
}

TEST(ViewCli, PageHoldsTheSamplesTheMeshAndTheWorstPlaces) {
  const auto dir = cli_scratch_dir();
  const std::string result = (dir / "cube.msp").string(), page = (dir / "cube.html").string();
  ASSERT_EQ(run_cli("build '" + kCube + "' --method g2 -o '" + result + "'").status, 0);
  const CliResult r =
      run_cli("view '" + result + "' --mesh '" + kCube + "' -o '" + page + "' --samples 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("6 patches"), std::string::npos) << r.out;
  const std::string text = slurp(page);
  EXPECT_EQ(text.find("/*MESHSPLINE_DATA*/"), std::string::npos);
  EXPECT_EQ(text.find("http"), std::string::npos) << "the page must not reach the network";
  const nlohmann::json data = page_data(text);
  EXPECT_EQ(data["k"], 5);
  EXPECT_EQ(data["patches"], 6);
  // 6 patches x 25 samples: 3 floats of 4 bytes each for points and normals, 2 for curvatures.
  const auto base64_size = [](std::size_t bytes) { return 4 * ((bytes + 2) / 3); };
  EXPECT_EQ(data["positions"].get<std::string>().size(), base64_size(6 * 25 * 12));
  EXPECT_EQ(data["normals"].get<std::string>().size(), base64_size(6 * 25 * 12));
  EXPECT_EQ(data["curvatures"].get<std::string>().size(), base64_size(6 * 25 * 8));
  EXPECT_EQ(data["domains"].get<std::string>().size(), base64_size(6 * 16));
  // The cube's 8 vertices and 12 edges.
  EXPECT_EQ(data["mesh"]["positions"].get<std::string>().size(), base64_size(8 * 12));
  EXPECT_EQ(data["mesh"]["edges"].get<std::string>().size(), base64_size(12 * 8));
  for (const char* mode : {"gauss", "mean", "max", "min"}) {
    EXPECT_LT(data["ranges"][mode][0].get<double>(), data["ranges"][mode][1].get<double>());
  }
  // The G2 cube bulges outward: its mean curvature (towards S_u x S_v) is negative.
  EXPECT_LT(data["ranges"]["mean"][1].get<double>(), 0.0);
  // G1 and G2 jump by rounding only, but not by zero: both are marked.
  ASSERT_TRUE(data["marks"].is_array());
  ASSERT_GE(data["marks"].size(), 2u);
  for (const nlohmann::json& mark : data["marks"]) {
    EXPECT_TRUE(mark["kind"] == "G0" || mark["kind"] == "G1" || mark["kind"] == "G2");
    EXPECT_EQ(mark["position"].size(), 3u);
  }
}

TEST(ViewCli, ErrorsNameTheCause) {
  const auto dir = cli_scratch_dir();
  const std::string result = (dir / "cube.msp").string();
  ASSERT_EQ(run_cli("build '" + kCube + "' --method g2 -o '" + result + "'").status, 0);
  const auto refused = [&](const std::string& arguments, const std::string& words) {
    const CliResult r = run_cli("view " + arguments);
    EXPECT_NE(r.status, 0) << arguments;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  };
  const std::string quoted = "'" + result + "'";
  const std::string html = (dir / "x.html").string();
  refused(quoted + " -o '" + (dir / "x.png").string() + "'", "output must be .html");
  refused(quoted + " -o '" + html + "' --samples 1",
          "samples per patch side must be 2 to 65, not 1");
  refused(std::string("'") + (dir / "none.msp").string() + "' -o '" + html + "'", "none.msp");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.html"));
}

}  // namespace
}  // namespace meshspline::test
