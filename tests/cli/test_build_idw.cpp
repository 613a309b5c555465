// build --method idw end to end (seed 001 Sec. 4.1): the B-spline fits written to .msp and
// measured by `meshspline check` (watertight, interpolating, G1 at the vertices, G1 along the
// edges to the fit's accuracy) and against
// the exact IDW patches computed here (fit error within --fit-tol); the .obj tessellation
// sampled from the exact patches, not from the fits; bad input named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "biquartic/idw_build.hpp"
#include "io/read_result.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "run_cli.hpp"

namespace meshspline {
namespace {

using test::cli_scratch_dir;
using test::CliResult;
using test::run_cli;

const std::string kSphere =
    std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/cubesphere_2.obj";

struct Exact {
  PolyMesh mesh;
  biquartic::IdwBuild build;
  double diagonal;
};

Exact exact_idw(const std::string& path) {
  PolyMesh mesh(read_polygon_soup(path));
  biquartic::IdwBuild build = biquartic::build_idw(mesh, vertex_normals(mesh).normals, {1e300, 1});
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.positions()) box.extend(p);
  return {std::move(mesh), std::move(build), box.diagonal().norm()};
}

TEST(BuildIdwCli, FitsAreWatertightInterpolatingAndWithinTheirTolerance) {
  const std::filesystem::path out = cli_scratch_dir() / "sphere.msp";
  const std::filesystem::path json = cli_scratch_dir() / "check.json";
  const CliResult r =
      run_cli("build '" + kSphere + "' --method idw --fit-tol 1e-3 -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("24 exact IDW patches"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("degree (3, 3)"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const CliResult c = run_cli("check '" + out.string() + "' --mesh '" + kSphere + "' --json '" +
                              json.string() + "'");
  ASSERT_EQ(c.status, 0) << c.err;
  std::cout << c.out;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(json));
  EXPECT_EQ(report["unmatched_boundaries"], 0);
  EXPECT_LE(report["g0_max"].get<double>(), 1e-10);
  EXPECT_LE(report["vertex_g0_max"].get<double>(), 1e-10);
  EXPECT_LE(report["interp_pos_max"].get<double>(), 1e-12);
  EXPECT_LE(report["interp_normal_max_rad"].get<double>(), 1e-10);
  // The fits keep the exact corner tangents, so all corners at a vertex share its normal.
  EXPECT_LE(report["vertex_g1_max_rad"].get<double>(), 1e-8);
  // Along the edges G1 is at the fit's accuracy (measured 3.7e-3 rad at --fit-tol 1e-3;
  // 2.0e-1 without the cross-boundary fit).
  EXPECT_LE(report["g1_max_rad"].get<double>(), 4.5e-3);

  // Fit error on a grid the fit's own check does not use (47 intervals).
  const PatchSet set = io::read_result(out);
  EXPECT_EQ(set.method, "idw");
  const Exact exact = exact_idw(kSphere);
  ASSERT_EQ(set.patches.size(), exact.build.exact.size());
  double error = 0;
  for (std::size_t p = 0; p < set.patches.size(); ++p)
    for (int i = 0; i <= 47; ++i)
      for (int j = 0; j <= 47; ++j) {
        const double u = i / 47.0, v = j / 47.0;
        error = std::max(
            error,
            (set.patches[p].surface.evaluate(u, v) - exact.build.exact[p].position(u, v)).norm() /
                exact.diagonal);
      }
  std::cout << "largest |fit - exact| on a 48 x 48 grid per patch: " << error << " D\n";
  EXPECT_LE(error, 1e-3);
  EXPECT_GT(error, 0);  // the IDW surface is not polynomial: a cubic fit cannot be exact
}

// The fits' second control rows come from the exact cross-boundary derivatives, so they meet
// with G1 along the edges to the fit's accuracy (the fits without them: 9.0e-2 and 6.2e-2 rad).
TEST(BuildIdwCli, FitsMeetWithG1AlongEdgesToTheFitAccuracy) {
  // Measured at --fit-tol 1e-4: 5.0e-4 rad (cubesphere_4), 2.2e-3 rad (torus_10x8).
  for (const auto& [name, bound] : {std::pair<std::string, double>{"cubesphere_4", 6e-4},
                                    std::pair<std::string, double>{"torus_10x8", 2.5e-3}}) {
    const std::string in = std::string(MESHSPLINE_TEST_DATA) + "/corpus/generated/" + name + ".obj";
    const std::filesystem::path out = cli_scratch_dir() / (name + ".msp");
    const std::filesystem::path json = cli_scratch_dir() / (name + ".json");
    const CliResult r =
        run_cli("build '" + in + "' --method idw --fit-tol 1e-4 -o '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const CliResult c =
        run_cli("check '" + out.string() + "' --mesh '" + in + "' --json '" + json.string() + "'");
    ASSERT_EQ(c.status, 0) << c.err;
    const nlohmann::json report = nlohmann::json::parse(test::slurp(json));
    const double g1 = report["g1_max_rad"].get<double>();
    std::cout << name << ": edges G1 " << g1 << " rad, G0 " << report["g0_max"].get<double>()
              << " D\n";
    EXPECT_LE(g1, bound) << name;
    EXPECT_LE(report["g0_max"].get<double>(), 1e-10) << name;
  }
}

TEST(BuildIdwCli, ObjVerticesLieOnTheExactPatches) {
  const std::filesystem::path out = cli_scratch_dir() / "sphere.obj";
  const CliResult r = run_cli(
      "build '" + kSphere + "' --method idw --fit-tol 1e-2 --samples 5 -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const PolygonSoup obj = read_polygon_soup(out);
  const Exact exact = exact_idw(kSphere);
  std::vector<Eigen::Vector3d> samples;
  for (const biquartic::IdwPatch& patch : exact.build.exact)
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j) samples.push_back(patch.position(i / 4.0, j / 4.0));
  double worst = 0;
  for (const Eigen::Vector3d& p : obj.positions) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& q : samples) nearest = std::min(nearest, (p - q).norm());
    worst = std::max(worst, nearest / exact.diagonal);
  }
  EXPECT_FALSE(obj.positions.empty());
  EXPECT_LE(worst, 1e-12);  // (the fits at --fit-tol 1e-2 are up to 1e-2 D away)
}

TEST(BuildIdwCli, WritesStep) {
  const std::filesystem::path out = cli_scratch_dir() / "sphere.step";
  const CliResult r =
      run_cli("build '" + kSphere + "' --method idw --fit-tol 1e-2 -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(test::slurp(out).find("B_SPLINE_SURFACE"), std::string::npos);
}

// catmark_toroidal_tet has patch corners sharper than the IDW blend stands (docs/idw.md): the
// surface is still written, and the warning names the folded patches.
TEST(BuildIdwCli, WarnsAboutFoldedPatches) {
  const std::filesystem::path out = cli_scratch_dir() / "tet.msp";
  const CliResult r =
      run_cli("build '" + std::string(MESHSPLINE_TEST_DATA) +
              "/corpus/real/catmark_toroidal_tet.obj' --method idw -o '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 12 of 24 patches fold"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("patch 12 (face 12"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(BuildIdwCli, RejectsBadInputByName) {
  const std::filesystem::path out = cli_scratch_dir() / "bad.msp";
  std::filesystem::remove(out);
  CliResult r =
      run_cli("build '" + kSphere + "' --method idw --fit-tol 0 -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--fit-tol must be a number > 0"), std::string::npos) << r.err;
  r = run_cli("build '" + std::string(MESHSPLINE_TEST_DATA) +
              "/corpus/real/tet.obj' --method idw -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("face 0 (counted from 0) has 3 corners: --method idw needs a quad mesh"),
            std::string::npos)
      << r.err;
  // The normal at vertex 1 points along edge 0 - 1: no Eq. 4.58 tangent there (--normals file:
  // auto replaces a normal 90 degrees from the face by the estimate, with a warning).
  const std::filesystem::path in = cli_scratch_dir() / "along.obj";
  std::ofstream(in) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "vn 0 0 1\nvn 1 0 0\nvn 0 0 1\nvn 0 0 1\n"
                       "f 1//1 2//2 3//3 4//4\n";
  r = run_cli("build '" + in.string() + "' --method idw --normals file -o '" + out.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("edge 0 (vertices 0 and 1, counted from 0) is parallel to the normal"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace meshspline
