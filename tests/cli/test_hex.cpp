// meshspline hex: the cube-sphere ball curved and written as .msh, .vtu and .vtk, and the
// broken inputs of tests/data/hex refused with one clear line.
#include <gtest/gtest.h>

#include <algorithm>

#include "run_cli.hpp"

namespace meshspline {
namespace {

const std::string kHex = std::string(MESHSPLINE_TEST_DATA) + "/hex/";

TEST(CliHex, CurvesTheBallToEveryFormat) {
  for (const std::string out : {"ball.msh", "ball.vtu", "ball.vtk"}) {
    const std::filesystem::path path = test::cli_scratch_dir() / out;
    const test::CliResult r =
        test::run_cli("hex '" + kHex + "ball.msh' -o '" + path.string() + "' --normals sphere");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("135 hexahedra, 54 boundary quads"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("54 biquartic patches (sphere normals)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("min scaled Jacobian"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1215 nodes"), std::string::npos) << r.out;  // 176 + 472 + 432 + 135
    EXPECT_TRUE(std::filesystem::exists(path));
  }
  const std::string msh = test::slurp(test::cli_scratch_dir() / "ball.msh");
  EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  EXPECT_NE(msh.find("\n3 1 12 135\n"), std::string::npos);  // one block of 135 27-node hexes
  EXPECT_NE(test::slurp(test::cli_scratch_dir() / "ball.vtu").find("NumberOfCells=\"135\""),
            std::string::npos);
}

TEST(CliHex, SameOutputTwice) {
  const std::filesystem::path a = test::cli_scratch_dir() / "a.msh";
  const std::filesystem::path b = test::cli_scratch_dir() / "b.msh";
  ASSERT_EQ(test::run_cli("hex '" + kHex + "ball.vtk' -o '" + a.string() + "' --order 3").status,
            0);
  ASSERT_EQ(test::run_cli("hex '" + kHex + "ball.vtk' -o '" + b.string() + "' --order 3").status,
            0);
  EXPECT_EQ(test::slurp(a), test::slurp(b));
}

void expect_refused(const std::string& input, const std::vector<std::string>& parts) {
  const std::filesystem::path out = test::cli_scratch_dir() / "out.msh";
  const test::CliResult r = test::run_cli("hex '" + kHex + input + "' -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 1) << input;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& part : parts) {
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << r.err << "' lacks '" << part << "'";
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << input;
}

TEST(CliHex, BrokenInputsAreRefused) {
  expect_refused("inverted.msh", {"element 0 (file tag 1)", "inverted"});
  expect_refused("mixed.vtk", {"element 2 is a Tetrahedron", "only 8-node hexahedra"});
  expect_refused("truncated.msh", {"truncated.msh"});
  // Sharp rims: the G1 surface folds the hexes there (tests/hexmesh/curved_ball_test.cpp).
  expect_refused("cylinder.msh",
                 {"non-positive Jacobian determinant", "element", "nothing written"});
}

TEST(CliHex, CenterWithoutSphereNormalsIsRefused) {
  const std::filesystem::path out = test::cli_scratch_dir() / "center.msh";
  std::filesystem::remove(out);
  const test::CliResult r =
      test::run_cli("hex '" + kHex + "ball.msh' -o '" + out.string() + "' --center 0 0 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--center is the centre of --normals sphere"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace meshspline
