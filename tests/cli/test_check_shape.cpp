// The shape section of meshspline check and build: the figures in the text and the JSON, and the
// warning for a spiked result but not for a fair one (tests/analysis/shape_patches.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/shape_patches.hpp"
#include "base/atomic_file.hpp"
#include "io/native_format.hpp"
#include "meshspline/shape.hpp"
#include "run_cli.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

// The raised grid as a result file and its mesh as an OBJ, both in the test's folder.
struct Files {
  std::string result;
  std::string mesh;
};

Files write_raised_grid(int degree, double lift) {
  const std::filesystem::path dir = test::cli_scratch_dir();
  Files files{(dir / "result.msp").string(), (dir / "grid.obj").string()};
  const PatchSet set = testing::raised_grid(degree, lift);
  base::write_file_atomically(files.result,
                              [&](std::ostream& out) { io::write_native(out, set, "test"); });
  std::ofstream obj(files.mesh);
  const PolygonSoup mesh = testing::flat_grid_mesh();
  for (const Eigen::Vector3d& p : mesh.positions) obj << "v " << p.x() << ' ' << p.y() << " 0\n";
  for (const std::vector<VertexId>& face : mesh.faces) {
    obj << 'f';
    for (const VertexId v : face) obj << ' ' << v.value + 1;
    obj << '\n';
  }
  return files;
}

test::CliResult check(const Files& files, const std::string& json) {
  return test::run_cli("check '" + files.result + "' --mesh '" + files.mesh + "' --json '" + json +
                       "'");
}

TEST(CheckShape, SpikedResultIsWarnedAboutNamingThePatch) {
  const double lift = 40;
  const Files files = write_raised_grid(6, lift);
  const std::string json = (test::cli_scratch_dir() / "report.json").string();
  const test::CliResult r = check(files, json);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("shape: dev/h max"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning: shape: patch 4 strays"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  // The default 16 x 16 grid misses the tip at (1/2, 1/2): dev is at most the tip's height / h.
  EXPECT_LE(j["shape_dev_max"].get<double>(),
            testing::raised_height(6, lift) / std::sqrt(2.0) * (1 + 1e-12));
  EXPECT_GT(j["shape_dev_max"].get<double>(), kShapeDevLimit);
  EXPECT_EQ(j["shape_dev_worst_patch"], 4);
  EXPECT_GT(j["shape_kh_p99"].get<double>(), kShapeKhP99Limit);
  EXPECT_TRUE(j["shape_hausdorff_rel"].is_number());
  EXPECT_EQ(j["shape_self_intersections"], 0);
  EXPECT_TRUE(j["g1_max_rad"].is_number());  // the continuity keys stay
}

TEST(CheckShape, FairResultHasNoWarningAndHausdorffNeedsTheMesh) {
  const Files files = write_raised_grid(2, 0.4);
  const std::string json = (test::cli_scratch_dir() / "report.json").string();
  test::CliResult r = check(files, json);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("shape: dev/h max"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  r = test::run_cli("check '" + files.result + "' --json '" + json + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  EXPECT_TRUE(j["shape_hausdorff_rel"].is_null());
  for (const char* key : {"shape_dev_max", "shape_dev_p99", "shape_kh_p50", "shape_kh_p90",
                          "shape_kh_p99", "shape_kh_max", "shape_thin_plate_energy"})
    EXPECT_TRUE(j[key].is_number()) << key;
}

TEST(CheckShape, BuildPrintsTheShapeLine) {
  const std::string result = (test::cli_scratch_dir() / "cube.msp").string();
  const test::CliResult r = test::run_cli(
      "build '" + test::corpus_path("generated/cube.obj").string() + "' -o '" + result + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("  shape: dev/h max"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace meshspline
