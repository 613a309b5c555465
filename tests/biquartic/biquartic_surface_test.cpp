// The public facade (meshspline/biquartic.hpp) hands on the folds the build finds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "biquartic/biquartic_build.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

TEST(BiquarticSurface, ReportsTheFoldsOfTheBuild) {
  const PolyMesh mesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" /
                                        "real/catmark_lefthanded.obj"));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  const BiquarticSurface surface = build_biquartic_surface(mesh, normals);
  const biquartic::BiquarticBuild build =
      biquartic::build_on_polygons(mesh, normals, biquartic::PatchKind::kBiquartic);
  ASSERT_FALSE(build.folds.empty());
  ASSERT_EQ(surface.folds.size(), build.folds.size());
  for (std::size_t k = 0; k < build.folds.size(); ++k) {
    EXPECT_EQ(surface.folds[k].patch, build.folds[k].patch);
    EXPECT_LE(surface.folds[k].cosine, 0);
  }
  EXPECT_EQ(surface.overturned_edges, static_cast<int>(build.net.overturned.size()));
  const std::string text = describe_folds(surface);
  EXPECT_EQ(text, biquartic::describe_folds(build));
  EXPECT_NE(text.find(std::to_string(build.folds.size()) + " of 434 patches fold"),
            std::string::npos)
      << text;

  const BiquarticSurface cube = build_biquartic_surface(PolyMesh(read_polygon_soup(
      std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / "generated/cube.obj")));
  EXPECT_TRUE(cube.folds.empty());
  EXPECT_EQ(describe_folds(cube), "");
}

// On a mesh that is quadrangulated first (cutcube: pentagons and a triangle), the patches
// interpolate the normals the caller gives, not the mesh's own.
TEST(BiquarticSurface, InterpolatesTheGivenNormalsOnAQuadrangulatedMesh) {
  const PolyMesh mesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" /
                                        "generated/cutcube.obj"));
  std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  for (Eigen::Vector3d& n : normals) {
    const Eigen::Vector3d axis = n.unitOrthogonal();
    n = Eigen::AngleAxisd(0.1, axis) * n;
  }
  const BiquarticSurface surface = build_biquartic_surface(mesh, normals);
  int checked = 0;
  for (const Patch& patch : surface.patches.patches) {
    const BSplineSurface& s = patch.surface;
    const std::array<std::array<double, 2>, 4> corner_uv = {{{s.u_start(), s.v_start()},
                                                             {s.u_end(), s.v_start()},
                                                             {s.u_end(), s.v_end()},
                                                             {s.u_start(), s.v_end()}}};
    for (int k = 0; k < 4; ++k) {
      const VertexId v = patch.corners[static_cast<std::size_t>(k)];
      if (!v.valid()) continue;
      const auto [u, w] = corner_uv[static_cast<std::size_t>(k)];
      const SurfacePartials d = s.derivatives(u, w, 1, 1);
      const Eigen::Vector3d n = d(1, 0).cross(d(0, 1)).normalized();
      const Eigen::Vector3d& given = normals[v.index()];
      EXPECT_LE(std::atan2(n.cross(given).norm(), n.dot(given)), 1e-10) << "vertex " << v.index();
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// The cube with the normal at corner 6 turned to 92 degrees from the face x = 1: auto replaces
// it by the estimate and says so; file refuses it as before.
TEST(BiquarticSurface, NormalPolicies) {
  PolygonSoup soup =
      read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus/generated/cube.obj");
  const double a = 92 * std::numbers::pi / 180;
  soup.normals[6] = {std::cos(a), std::sin(a), 0};
  const PolyMesh mesh(soup);
  const BiquarticSurface surface = build_biquartic_surface(mesh);
  ASSERT_EQ(surface.replaced_normals.size(), 1u);
  EXPECT_EQ(surface.replaced_normals[0].vertex, VertexId(6));
  EXPECT_NEAR(surface.replaced_normals[0].degrees, 92, 1e-12);
  EXPECT_EQ(surface.patches.patches.size(), 6u);
  try {
    build_biquartic_surface(mesh, BiquarticOptions{BiquarticKind::kBiquartic, NormalPolicy::kFile});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "the normal at vertex 6 (counted from 0) is 92 degrees from face"),
              std::string::npos)
        << e.what();
  }
}

// A quad the quadrangulation makes can face away from the normal of an input vertex although
// every input face at it is within 90 degrees (catmark_car triangulated: triangle 538 stands
// nearly on edge to the normal at vertex 276, 89.3 degrees from it). The error names the input
// face it comes from, not the quad's number.
TEST(BiquarticSurface, AFoldedSubQuadIsNamedByItsInputFace) {
  const PolyMesh mesh(read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) +
                                        "/../../corpus/derived/catmark_car_tri.obj"));
  try {
    build_biquartic_surface(mesh);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("the normal at mesh vertex 276 (0-based) is 90.97"), 0u) << what;
    EXPECT_NE(what.find("degrees from the quad the quadrangulation made in mesh face "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("(the quadrangulation's quad folds over at the vertex"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace meshspline
