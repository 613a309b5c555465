// For every construction method the CLI offers: build a result, export it to STEP and IGES,
// read those back and compare with the native result at 1000 random parameters per patch;
// tessellate closed results and count boundary edges.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>

#include "analysis/patch_bounds.hpp"
#include "cli/run_cli.hpp"
#include "io/read_result.hpp"

namespace meshspline {
namespace {

namespace fs = std::filesystem;

struct MethodCase {
  std::string name;
  std::string input;  // below tests/data/corpus
  std::string method;
  bool closed;
};

void PrintTo(const MethodCase& c, std::ostream* os) {
  *os << c.name;
}

class ExportEveryMethod : public ::testing::TestWithParam<MethodCase> {};

double max_deviation(const BSplineSurface& a, const BSplineSurface& b, std::mt19937& random) {
  std::uniform_real_distribution<double> u(a.u_start(), a.u_end()), v(a.v_start(), a.v_end());
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const double s = u(random), t = v(random);
    worst = std::max(worst, (a.evaluate(s, t) - b.evaluate(s, t)).norm());
  }
  return worst;
}

// Boundary edges of an ascii PLY triangle mesh (edges used by one face only).
int boundary_edges_of_ascii_ply(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  long vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    long n = 0;
    words >> a >> b >> n;
    if (a == "element" && b == "vertex") vertices = n;
    if (a == "element" && b == "face") faces = n;
  }
  for (long k = 0; k < vertices; ++k) std::getline(in, line);
  std::map<std::pair<long, long>, int> uses;
  for (long f = 0; f < faces; ++f) {
    long n, a, b, c;
    in >> n >> a >> b >> c;
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      ++uses[std::minmax(x, y)];
  }
  int boundary = 0;
  for (const auto& [edge, n] : uses) boundary += n == 1;
  return faces > 0 ? boundary : -1;
}

TEST_P(ExportEveryMethod, StepAndIgesHoldTheExactPatches) {
  const MethodCase& c = GetParam();
  const fs::path dir = test::cli_scratch_dir();
  const fs::path msp = dir / (c.name + ".msp");
  const std::string input = std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + c.input;
  const test::CliResult built =
      test::run_cli("build '" + input + "' --method " + c.method + " -o '" + msp.string() + "'");
  ASSERT_EQ(built.status, 0) << built.err;
  const PatchSet result = io::read_result(msp);
  const double tolerance = 1e-12 * analysis::control_point_diagonal(result);
  if (c.closed) {
    const fs::path ply = dir / (c.name + ".ply");
    const test::CliResult tessellated = test::run_cli("export '" + msp.string() + "' -o '" +
                                                      ply.string() + "' --ascii --samples 5");
    ASSERT_EQ(tessellated.status, 0) << tessellated.err;
    EXPECT_EQ(boundary_edges_of_ascii_ply(test::slurp(ply)), 0);
  }
  for (const std::string extension : {".step", ".igs"}) {
    const fs::path out = dir / (c.name + extension);
    const test::CliResult exported =
        test::run_cli("export '" + msp.string() + "' -o '" + out.string() + "'");
    EXPECT_EQ(exported.status, 0) << extension << ": " << exported.err;
    if (exported.status != 0) continue;
    const PatchSet back = io::read_result(out);
    ASSERT_EQ(back.patches.size(), result.patches.size()) << extension;
    std::mt19937 random(11);
    for (std::size_t i = 0; i < result.patches.size(); ++i)
      EXPECT_LE(max_deviation(result.patches[i].surface, back.patches[i].surface, random),
                tolerance)
          << extension << " patch " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, ExportEveryMethod,
    ::testing::Values(MethodCase{"ct", "scattered/sharma_problem1.xyz", "ct", false},
                      MethodCase{"g2", "generated/cubesphere_2.obj", "g2", true},
                      MethodCase{"g1", "generated/cubesphere_2.obj", "g1", true},
                      MethodCase{"biquartic", "generated/cubesphere_2.obj", "biquartic", true},
                      MethodCase{"bicubic", "generated/torus_6x4.obj", "bicubic", true}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace meshspline
