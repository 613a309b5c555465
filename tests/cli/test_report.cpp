// meshspline report end to end: one self-contained HTML page with the checker's figures (the
// same as `check --json` gives), eleven embedded pictures, the sections drawing, and timings
// only when asked for: without them two runs give the same bytes.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReportCli, OnePageWithFiguresPicturesAndSections) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cutcube.obj";
  const std::string result = (dir / "cutcube.msp").string();
  ASSERT_EQ(run_cli("build '" + mesh + "' --method g2 -o '" + result + "'").status, 0);
  const std::string out = (dir / "report").string();
  const CliResult r = run_cli("report '" + result + "' --mesh '" + mesh + "' -o '" + out +
                              "' --width 160 --height 120");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(dir / "report" / "report.html");
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 11u);
  EXPECT_EQ(count(html, "<svg"), 1u);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org"));  // only the SVG namespace
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<h2>Timings</h2>"), std::string::npos);

  // The page's figures are those of `check` on the same files.
  const std::string json = (dir / "check.json").string();
  ASSERT_EQ(run_cli("check '" + result + "' --mesh '" + mesh + "' --json '" + json + "'").status,
            0);
  const auto checked = nlohmann::json::parse(slurp(json));
  const auto reported = nlohmann::json::parse(slurp(dir / "report" / "continuity.json"));
  EXPECT_EQ(reported["g2_max_rel"], checked["g2_max_rel"]);
  EXPECT_EQ(reported["g1_max_rad"], checked["g1_max_rad"]);
  char g1[32];
  std::snprintf(g1, sizeof g1, "%.3e", checked["g1_max_rad"].get<double>());
  EXPECT_NE(html.find(g1), std::string::npos) << g1;
}

TEST(ReportCli, SameInputGivesSameBytesAndTimingsOnlyWhenAsked) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cube.obj";
  const std::string result = (dir / "cube.mspb").string();
  ASSERT_EQ(run_cli("build '" + mesh + "' --method g2 -o '" + result + "'").status, 0);
  const auto report = [&](const std::string& folder, const std::string& flags) {
    const CliResult r = run_cli("report '" + result + "' --mesh '" + mesh + "' -o '" +
                                (dir / folder).string() + "' --width 96 --height 72" + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(dir / folder / "report.html");
  };
  const std::string first = report("first", ""), second = report("second", "");
  EXPECT_TRUE(first == second) << "report.html differs between two runs";
  EXPECT_EQ(slurp(dir / "first" / "continuity.json"), slurp(dir / "second" / "continuity.json"));
  EXPECT_TRUE(slurp(dir / "first" / "viewer.html") == slurp(dir / "second" / "viewer.html"));
  EXPECT_EQ(count(first, "src=\"data:image/png;base64,"), 11u);
  // The viewer beside the pictures: its page in the folder, in a frame of the report.
  EXPECT_EQ(count(first, "<iframe src=\"viewer.html\""), 1u);
  EXPECT_NE(slurp(dir / "first" / "viewer.html").find("\"patches\":6"), std::string::npos);

  // --timings adds one row per step (1 check, 2 reads, 11 pictures, the viewer, sections) and
  // the total.
  const std::string timed = report("timed", " --timings");
  const std::size_t at = timed.find("<h2>Timings</h2>");
  ASSERT_NE(at, std::string::npos);
  EXPECT_TRUE(timed.substr(0, at) == first.substr(0, first.rfind("</body>")));
  EXPECT_NE(timed.find("continuity check"), std::string::npos);
  EXPECT_EQ(count(timed.substr(at), "<tr>"), 17u);
}

TEST(ReportCli, MissingMeshIsNamed) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cube.obj";
  const std::string result = (dir / "cube.msp").string();
  ASSERT_EQ(run_cli("build '" + mesh + "' --method g2 -o '" + result + "'").status, 0);
  const CliResult r = run_cli("report '" + result + "' --mesh '" + (dir / "none.obj").string() +
                              "' -o '" + (dir / "report").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("none.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "report" / "report.html"));
}

// --normals as for build and check: a name it does not know is refused before anything is
// written.
TEST(ReportCli, UnknownNormalsPolicyIsRefused) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cube.obj";
  const std::string result = (dir / "cube.msp").string();
  ASSERT_EQ(run_cli("build '" + mesh + "' --method g2 -o '" + result + "'").status, 0);
  const CliResult r = run_cli("report '" + result + "' --mesh '" + mesh + "' --normals given -o '" +
                              (dir / "report-normals").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--normals must be auto, file or estimated, not 'given'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "report-normals" / "report.html"));
}

}  // namespace
}  // namespace meshspline::test
