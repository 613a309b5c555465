// meshspline render end to end: a PNG of the requested size, the same bytes twice, and clear
// errors for bad options.
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace meshspline::test {
namespace {

std::string build_cube(const std::filesystem::path& dir) {
  const std::string result = (dir / "cube.msp").string();
  const CliResult built = run_cli("build '" + std::string(MESHSPLINE_TEST_DATA) +
                                  "/corpus/generated/cube.obj' --method g2 -o '" + result + "'");
  EXPECT_EQ(built.status, 0) << built.err;
  return result;
}

// Width and height from the PNG header (IHDR follows the 8-byte signature and chunk header).
std::pair<unsigned, unsigned> png_size(const std::string& bytes) {
  const auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(RenderCli, EveryModeWritesAPngOfTheGivenSizeTheSameBytesTwice) {
  const auto dir = cli_scratch_dir();
  const std::string result = build_cube(dir);
  for (const char* mode : {"shaded", "zebra", "reflection", "gauss", "mean", "max", "min"}) {
    std::string bytes[2];
    for (int k = 0; k < 2; ++k) {
      const std::string image = (dir / (std::string(mode) + std::to_string(k) + ".png")).string();
      const CliResult r = run_cli("render '" + result + "' -o '" + image + "' --mode " + mode +
                                  " --size 200x150 --view 30,20 --edges");
      ASSERT_EQ(r.status, 0) << mode << ": " << r.err;
      bytes[k] = slurp(image);
    }
    ASSERT_GT(bytes[0].size(), 8u) << mode;
    EXPECT_EQ(bytes[0].substr(1, 3), "PNG") << mode;
    EXPECT_EQ(png_size(bytes[0]), std::make_pair(200u, 150u)) << mode;
    EXPECT_EQ(bytes[0], bytes[1]) << mode;
  }
}

TEST(RenderCli, StepAndIgesOfAResultGiveThePictureOfItsMspFile) {
  const auto dir = cli_scratch_dir();
  const std::string mesh = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cutcube.obj";
  std::string bytes[3];
  int k = 0;
  for (const char* extension : {".msp", ".step", ".igs"}) {
    const std::string result = (dir / (std::string("cutcube") + extension)).string();
    ASSERT_EQ(run_cli("build '" + mesh + "' --method g2 -o '" + result + "'").status, 0);
    const std::string image = result + ".png";
    const CliResult r =
        run_cli("render '" + result + "' -o '" + image + "' --mode mean --size 160x120");
    ASSERT_EQ(r.status, 0) << extension << ": " << r.err;
    bytes[k++] = slurp(image);
  }
  EXPECT_EQ(bytes[1], bytes[0]);
  EXPECT_EQ(bytes[2], bytes[0]);
}

TEST(RenderCli, BadOptionsAreNamed) {
  const auto dir = cli_scratch_dir();
  const std::string result = build_cube(dir);
  const std::string image = (dir / "x.png").string();
  const struct {
    std::string options;
    std::string message;
  } cases[] = {
      {"--mode bumpy", "--mode: expected shaded"},
      {"--view 10", "--view: expected iso"},
      {"--view 0,100", "elevation must lie in [-90, 90]"},
      {"--size 100", "--size: expected WIDTHxHEIGHT"},
      {"--size 8x8", "picture size must lie in 16..8192"},
      {"--stripes 0", "--stripes must lie in 1..1000"},
      {"--mode mean --range 1:0", "--range: expected low:high with low < high"},
      {"--mode zebra --range 0:1", "--range applies to the curvature maps"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli("render '" + result + "' -o '" + image + "' " + c.options);
    EXPECT_EQ(r.status, 1) << c.options;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.options << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(image));
  const CliResult missing =
      run_cli("render '" + (dir / "none.msp").string() + "' -o '" + image + "'");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("none.msp"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace meshspline::test
