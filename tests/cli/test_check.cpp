// meshspline check / fairness / distance on result files written here from patches with
// known answers (the same constructions as tests/analysis, closed forms in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "analysis/test_patches.hpp"
#include "base/atomic_file.hpp"
#include "io/native_format.hpp"
#include "meshspline/differential_geometry.hpp"
#include "run_cli.hpp"

namespace meshspline {
namespace {

using Vec = Eigen::Vector3d;

std::string write_result(const PatchSet& set, const std::string& name = "result.msp") {
  const std::filesystem::path path = test::cli_scratch_dir() / name;
  base::write_file_atomically(path, [&](std::ostream& out) { io::write_native(out, set, "test"); });
  return path.string();
}

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

BSplineSurface parallelogram(const Vec& origin, const Vec& du, const Vec& dv) {
  return testing::bezier_patch({{origin, origin + dv}, {origin + du, origin + du + dv}});
}

// A plane and a plane turned by theta about their common side x = 0.
PatchSet kink(double theta, bool sewn) {
  PatchSet set;
  set.method = "test";
  set.patches.push_back(
      testing::patch_of(parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0))));
  set.patches.push_back(testing::patch_of(
      parallelogram(Vec(0, 0, 0), Vec(std::cos(theta), 0, std::sin(theta)), Vec(0, 1, 0))));
  if (sewn) set.adjacency.push_back(testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest));
  return set;
}

nlohmann::json check_json(const std::string& result, const std::string& extra = "") {
  const std::string json = (test::cli_scratch_dir() / "report.json").string();
  const test::CliResult r =
      test::run_cli("check " + quoted(result) + " --json " + quoted(json) + " " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(test::slurp(json));
}

TEST(CliCheck, KinkAngleIsReportedInJsonAndSummary) {
  const double theta = 0.3;
  const std::string result = write_result(kink(theta, true));
  const nlohmann::json j = check_json(result);
  EXPECT_EQ(j["patches"], 2);
  EXPECT_EQ(j["shared_edges"], 1);
  EXPECT_EQ(j["adjacency"], "provenance");
  EXPECT_NEAR(j["g1_max_rad"].get<double>(), theta, 1e-12);
  EXPECT_LT(j["g2_max_abs"].get<double>(), 1e-12);
  EXPECT_TRUE(j["interp_pos_max"].is_null());
  EXPECT_TRUE(j["interior_g1_max_rad"].is_null());
  EXPECT_EQ(j["worst"]["g1"]["a"]["side"], "east");
  EXPECT_EQ(j["edges"][0]["samples"], 33);

  const test::CliResult r = test::run_cli("check " + quoted(result));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3.000e-01"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 shared boundaries (from provenance)"), std::string::npos) << r.out;
}

TEST(CliCheck, UnsewnResultIsMatchedGeometrically) {
  const nlohmann::json j = check_json(write_result(kink(0.2, false)), "--samples 65");
  EXPECT_EQ(j["adjacency"], "geometric");
  EXPECT_EQ(j["shared_edges"], 1);
  EXPECT_EQ(j["unmatched_boundaries"], 6);
  EXPECT_EQ(j["samples_per_edge"], 65);
  EXPECT_NEAR(j["g1_max_rad"].get<double>(), 0.2, 1e-12);
}

// The two-quad OBJ the flat two-patch set kink(0, true) passes through, normals +z; vertex 3
// lifted by `lift` and its normal turned by `turn` radians.
std::string write_two_quads(const std::string& name, double lift, double turn) {
  const std::filesystem::path path = test::cli_scratch_dir() / name;
  std::ofstream out(path);
  out << std::setprecision(17);
  out << "v -1 0 0\nv 0 0 0\nv 1 0 0\nv 1 1 " << lift << "\nv 0 1 0\nv -1 1 0\n";
  out << "vn 0 0 1\nvn " << std::sin(turn) << " 0 " << std::cos(turn) << "\n";
  out << "f 1//1 2//1 5//1 6//1\nf 2//1 3//1 4//2 5//1\n";
  return path.string();
}

TEST(CliCheck, MeshInterpolationUsesTheInputVerticesAndNormals) {
  const std::string result = write_result(kink(0, true));
  const nlohmann::json exact =
      check_json(result, "--mesh " + quoted(write_two_quads("exact.obj", 0, 0)));
  EXPECT_LT(exact["interp_pos_max"].get<double>(), 1e-15);
  EXPECT_LT(exact["interp_normal_max_rad"].get<double>(), 1e-15);
  const nlohmann::json moved =
      check_json(result, "--mesh " + quoted(write_two_quads("moved.obj", 0.01, 0.1)));
  // D is the input mesh's bounding-box diagonal: sqrt(4 + 1 + 0.01^2).
  const double d = std::sqrt(5 + 1e-4);
  EXPECT_NEAR(moved["diagonal"].get<double>(), d, 1e-15);
  EXPECT_NEAR(moved["interp_pos_max"].get<double>(), 0.01 / d, 1e-12);
  EXPECT_NEAR(moved["interp_normal_max_rad"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(moved["worst"]["interp_pos"]["mesh_vertex"], 3);
}

// --normals says which normals of the input the result was built to interpolate, as build's
// option does: the file's turned normal (auto, the default) or the estimated ones, here +z.
TEST(CliCheck, NormalsOptionChoosesTheInputNormals) {
  const std::string result = write_result(kink(0, true));
  const std::string mesh = quoted(write_two_quads("turned.obj", 0, 0.1));
  EXPECT_NEAR(check_json(result, "--mesh " + mesh)["interp_normal_max_rad"].get<double>(), 0.1,
              1e-12);
  EXPECT_LT(check_json(result, "--mesh " + mesh + " --normals estimated")["interp_normal_max_rad"]
                .get<double>(),
            1e-15);
  test::CliResult r = test::run_cli("check " + quoted(result) + " --mesh " + mesh + " --normals x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--normals must be auto, file or estimated, not 'x'"), std::string::npos)
      << r.err;
  r = test::run_cli("check " + quoted(result) + " --normals file");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--normals applies with --mesh only"), std::string::npos) << r.err;
}

TEST(CliCheck, RejectsTooFewSamplesAndMissingFiles) {
  const std::string result = write_result(kink(0.1, true));
  test::CliResult r = test::run_cli("check " + quoted(result) + " --samples 10");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--samples must be at least 33"), std::string::npos) << r.err;
  r = test::run_cli("check " + quoted((test::cli_scratch_dir() / "none.msp").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("none.msp"), std::string::npos) << r.err;
  r = test::run_cli("check " + quoted(result) + " --adjacency sideways");
  EXPECT_NE(r.status, 0);
}

TEST(CliFairness, ParabolicCylinderEnergyMatchesClosedForm) {
  // z = x^2 / (2 r) on [0, 1]^2 with r = 2: energy (1 / r) (S - S^3 / 3), S = 1 / sqrt(1 + r^2);
  // area (r / 2) (s sqrt(1 + s^2) + asinh s), s = 1 / r (see tests/analysis/test_fairness.cpp).
  const double r = 2;
  PatchSet set;
  set.patches.push_back(
      testing::patch_of(testing::bezier_patch({{Vec(0, 0, 0), Vec(0, 1, 0)},
                                               {Vec(0.5, 0, 0), Vec(0.5, 1, 0)},
                                               {Vec(1, 0, 1 / (2 * r)), Vec(1, 1, 1 / (2 * r))}})));
  const std::string json = (test::cli_scratch_dir() / "fairness.json").string();
  const test::CliResult run =
      test::run_cli("fairness " + quoted(write_result(set)) + " --order 16 --json " + quoted(json));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("thin-plate energy"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  const double big_s = 1 / std::sqrt(1 + r * r);
  const double s = 1 / r;
  EXPECT_NEAR(j["thin_plate_energy"].get<double>(), (big_s - big_s * big_s * big_s / 3) / r, 1e-13);
  EXPECT_NEAR(j["area"].get<double>(), 0.5 * r * (s * std::sqrt(1 + s * s) + std::asinh(s)), 1e-13);
  EXPECT_EQ(j["quadrature_order"], 16);
}

TEST(CliDistance, TangentPlaneAgainstSphereAndTorus) {
  // Plane z = 1 over [-0.5, 0.5]^2: to the unit sphere the largest distance is at a corner,
  // sqrt(1.5) - 1; to the torus R = 3, r = 1 about z through (-3, 0, 0) the plane touches
  // its top circle at x = 0 and the largest distance is again at a corner, by the closed form.
  PatchSet set;
  set.patches.push_back(
      testing::patch_of(parallelogram(Vec(-0.5, -0.5, 1), Vec(1, 0, 0), Vec(0, 1, 0))));
  const std::string result = write_result(set);
  const std::string json = (test::cli_scratch_dir() / "distance.json").string();
  test::CliResult run =
      test::run_cli("distance " + quoted(result) + " --sphere 0 0 0 1 --json " + quoted(json));
  ASSERT_EQ(run.status, 0) << run.err;
  nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  EXPECT_NEAR(j["max_abs"].get<double>(), std::sqrt(1.5) - 1, 1e-15);
  EXPECT_EQ(j["size"], 1.0);

  run = test::run_cli("distance " + quoted(result) + " --torus -3 0 0 3 1 --json " + quoted(json));
  ASSERT_EQ(run.status, 0) << run.err;
  j = nlohmann::json::parse(test::slurp(json));
  double expected = 0;
  for (double x : {-0.5, 0.5}) {
    for (double y : {-0.5, 0.5}) {
      const double rho = std::hypot(x + 3, y);
      expected = std::max(expected, std::abs(std::hypot(rho - 3, 1.0) - 1));
    }
  }
  EXPECT_NEAR(j["max_abs"].get<double>(), expected, 1e-15);
  EXPECT_EQ(j["size_is"], "tube radius r");

  run = test::run_cli("distance " + quoted(result));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("exactly one of"), std::string::npos) << run.err;
  run = test::run_cli("distance " + quoted(result) + " --sphere 0 0 0 -1");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("radius"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace meshspline
